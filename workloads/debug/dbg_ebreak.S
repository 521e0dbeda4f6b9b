/*
 * dbg_ebreak: main executes an ebreak, then returns 7. Without a debugger gap8sim stops at the
 * ebreak (exit 70); under GDB it reports SIGTRAP there, and the test steps the PC over it.
 */
    .section .text.main, "ax"
    .option norvc               /* a 4-byte ebreak: the test steps over it with $pc + 4 */
    .globl main
    .type main, @function
main:
    ebreak
    li      a0, 7
    ret
    .size main, . - main
