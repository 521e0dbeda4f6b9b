/*
 * illegal_insn.S - executes 0x0000, the encoding the RISC-V spec defines as
 * illegal (it would be c.addi4spn with a zero immediate, which is reserved).
 * The core must raise an illegal-instruction exception: with the runtime's
 * vector table that goes to mtvec+0x84 and exits with 0x7F; a simulator may
 * also stop with an error right away.  If the word is wrongly executed, main
 * returns 0, which counts as a failure of this test.
 * No output.  Expected exit: "error" (nonzero; 127 if the trap is modelled).
 */
    .text
    .globl main
    .type main, @function
    .balign 4
main:
    .word   0x00000000
    li      a0, 0
    ret
    .size main, . - main
