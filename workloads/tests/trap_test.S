/*
 * trap_test.S - RI5CY-style exception vectoring.
 * Installs its own 256-byte aligned vector table in mtvec and executes
 * `ecall`.  The core must jump to mtvec + 0x88 (the RI5CY ecall slot); the
 * handler there checks mcause == 11 (environment call from M-mode) and
 * mepc == address of the ecall, sets mepc += 4 and returns with mret.
 * main then checks that the handler ran once and that execution resumed right
 * after the ecall, restores mtvec, prints one line and returns 0.
 * Failures exit with: 10 interrupt slot, 11 reset slot, 12 illegal slot,
 * 13 LSU-error slot, 14 wrong mcause, 15 wrong mepc, 16 handler count or
 * resume point wrong, 17 mtvec did not read back.
 * Expected stdout: trap_test.expected.  Expected exit status: 0.
 */
    .text
    .option push
    .option norvc
    .option norelax
    .balign 256
trap_vectors:
    .rept 32
    j       bad_irq                 /* +0x00..0x7C interrupts */
    .endr
    j       bad_reset               /* +0x80 reset            */
    j       bad_illegal             /* +0x84 illegal insn     */
    j       ecall_handler           /* +0x88 ecall            */
    j       bad_lsu                 /* +0x8C LSU error        */
    .option pop

    .type ecall_handler, @function
ecall_handler:
    csrr    t0, mcause
    li      t1, 11
    bne     t0, t1, bad_mcause
    csrr    t0, mepc
    la      t1, ecall_site
    bne     t0, t1, bad_mepc
    addi    t0, t0, 4
    csrw    mepc, t0
    addi    s1, s1, 1               /* count handler entries */
    mret
    .size ecall_handler, . - ecall_handler

bad_irq:     li a0, 10
             j  _exit
bad_reset:   li a0, 11
             j  _exit
bad_illegal: li a0, 12
             j  _exit
bad_lsu:     li a0, 13
             j  _exit
bad_mcause:  li a0, 14
             j  _exit
bad_mepc:    li a0, 15
             j  _exit

    .globl main
    .type main, @function
main:
    addi    sp, sp, -16
    sw      ra, 12(sp)
    sw      s0, 8(sp)
    sw      s1, 4(sp)

    csrr    s0, mtvec               /* the runtime's table, restored below */
    la      t0, trap_vectors
    csrw    mtvec, t0
    csrr    t1, mtvec
    andi    t1, t1, -256            /* ignore mode / low bits on read-back */
    li      a0, 17
    bne     t1, t0, .Lfail

    li      s1, 0
    .option push
    .option norvc
ecall_site:
    ecall
    addi    s1, s1, 0x100           /* first instruction after the ecall */
    .option pop
    li      t0, 0x101               /* handler once + resumed once */
    li      a0, 16
    bne     s1, t0, .Lfail

    csrw    mtvec, s0
    la      a0, msg
    call    puts
    li      a0, 0
.Lfail:
    lw      ra, 12(sp)
    lw      s0, 8(sp)
    lw      s1, 4(sp)
    addi    sp, sp, 16
    ret
    .size main, . - main

    .section .rodata
msg:
    .asciz "trap_test: ecall trapped to mtvec+0x88, mcause 11, mret resumed"
