/*
 * runaway.S - spins forever without exiting, to exercise the simulator's
 * instruction/cycle limit.  No output.  Expected exit: "timeout".
 */
    .text
    .globl main
    .type main, @function
main:
1:  j       1b
    .size main, . - main
