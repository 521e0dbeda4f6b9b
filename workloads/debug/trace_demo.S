/*
 * trace_demo(buf): the function of the golden-trace test (traces/trace_demo.trace). Stores
 * 3, 2, 1 to buf (L2), loads each back and adds it (a load-use stall each time), squares the sum
 * with mul and returns it in a compressed mv: 36.
 */
    .section .text.trace_demo, "ax"
    .globl trace_demo
    .type trace_demo, @function
trace_demo:
    li      t0, 3
    li      t1, 0
1:  sw      t0, 0(a0)
    lw      t2, 0(a0)
    add     t1, t1, t2
    addi    a0, a0, 4
    addi    t0, t0, -1
    bnez    t0, 1b
    mul     t1, t1, t1
    mv      a0, t1
    ret
    .size trace_demo, . - trace_demo
