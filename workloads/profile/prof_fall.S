# prof_fall_a(x) falls through into prof_fall_b, the next function symbol, without a jump:
# returns x + 6. The function profile charges prof_fall_a's two instructions to it and
# prof_fall_b's two (the addi and the ret) to prof_fall_b, which is never called.
    .option norvc
    .text
    .globl prof_fall_a
    .type prof_fall_a, @function
prof_fall_a:
    addi  a0, a0, 1
    addi  a0, a0, 2
    .size prof_fall_a, . - prof_fall_a

    .globl prof_fall_b
    .type prof_fall_b, @function
prof_fall_b:
    addi  a0, a0, 3
    ret
    .size prof_fall_b, . - prof_fall_b
