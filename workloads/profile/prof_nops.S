# prof_nops(name): one region of exactly 100 one-cycle instructions, marked with 100 MACs.
# The marker stores are free (sim/profile/region_device.hpp), so the region measures the nops only:
# 100 cycles when the code is in the instruction cache (the second call), more on the first.
# prof_nops_tail(name) is prof_nops reached by a tail call (a jump to its first instruction).
    .option norvc
    .text
    .globl prof_nops
    .type prof_nops, @function
prof_nops:
    li    t0, 0x1A120000
    li    t1, 100
    sw    t1, 0(t0)        # REGION_MACS
    sw    a0, 4(t0)        # REGION_BEGIN
    .rept 100
    addi  x0, x0, 0
    .endr
    sw    a0, 8(t0)        # REGION_END
    ret
    .size prof_nops, . - prof_nops

    .globl prof_nops_tail
    .type prof_nops_tail, @function
prof_nops_tail:
    j     prof_nops
    .size prof_nops_tail, . - prof_nops_tail
