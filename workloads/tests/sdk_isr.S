/*
 * sdk_isr.S - the interrupt handler the sdk_* test programs install in vector slots (sdk_soc.h):
 * saves the caller-saved registers, calls sdk_irq(mcause), restores them and returns with mret,
 * as pulp-rt's handlers do.
 */
    .text
    /* sdk_isr_b: a second entry for re-patched slots; it passes mcause | 0x40. */
    .globl sdk_isr_b
    .type sdk_isr_b, @function
    .balign 4
sdk_isr_b:
    addi    sp, sp, -64
    sw      a0, 16(sp)
    csrr    a0, mcause
    ori     a0, a0, 0x40
    j       1f
    .size sdk_isr_b, . - sdk_isr_b

    .globl sdk_isr
    .type sdk_isr, @function
    .balign 4
sdk_isr:
    addi    sp, sp, -64
    sw      a0, 16(sp)
    csrr    a0, mcause
1:
    sw      ra, 0(sp)
    sw      t0, 4(sp)
    sw      t1, 8(sp)
    sw      t2, 12(sp)
    sw      a1, 20(sp)
    sw      a2, 24(sp)
    sw      a3, 28(sp)
    sw      a4, 32(sp)
    sw      a5, 36(sp)
    sw      a6, 40(sp)
    sw      a7, 44(sp)
    sw      t3, 48(sp)
    sw      t4, 52(sp)
    sw      t5, 56(sp)
    sw      t6, 60(sp)
    call    sdk_irq
    lw      ra, 0(sp)
    lw      t0, 4(sp)
    lw      t1, 8(sp)
    lw      t2, 12(sp)
    lw      a0, 16(sp)
    lw      a1, 20(sp)
    lw      a2, 24(sp)
    lw      a3, 28(sp)
    lw      a4, 32(sp)
    lw      a5, 36(sp)
    lw      a6, 40(sp)
    lw      a7, 44(sp)
    lw      t3, 48(sp)
    lw      t4, 52(sp)
    lw      t5, 56(sp)
    lw      t6, 60(sp)
    addi    sp, sp, 64
    mret
    .size sdk_isr, . - sdk_isr
