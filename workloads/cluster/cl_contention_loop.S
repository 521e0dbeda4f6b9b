/*
 * cl_contention_loop.S - void cc_measure(volatile uint32_t *addr): the
 * measured part of cl_contention, run by every core of an 8-core team.
 *
 *  1. MASK = 1 << 6 only; p.elw EVENT_WAIT_CLEAR: sleep until the FC
 *     triggers software event 6 on all 8 cores at once. Every core is woken
 *     at the same cycle (event time + wake-up latency), so from here on the 8
 *     cores issue the same instructions in the same cycles.
 *  2. Start the counters (the last csrw is counted: 1 cycle, 1 instruction),
 *     16 loads from addr into 8 rotating registers (no load-use, no load WAW:
 *     no load's rd is read or written by the next instruction), stop.
 *  3. Restore MASK and wait at barrier 0, so that no core touches L1 (stack,
 *     results) while others are still in their measured loads.
 * Only event-unit (peripheral) accesses besides the 16 measured loads: they
 * are not TCDM requests.
 */
    .option norvc
    .section .text.cc_measure, "ax", @progbits
    .balign 4
    .globl cc_measure
    .type cc_measure, @function
cc_measure:
    li      t6, 0x00204000          /* own event unit, demux */
    lw      a1, 0x00(t6)            /* old MASK */
    li      a2, 1 << 6
    sw      a2, 0x00(t6)            /* MASK = event 6 only */
    .insn i 0x03, 6, a3, 0x3C(t6)   /* p.elw EVENT_WAIT_CLEAR */
    csrw    0x7A1, zero
    csrw    0x79F, zero
    li      t5, -1
    csrw    0x7A0, t5
    li      t5, 1
    csrw    0x7A1, t5               /* counting starts here */
    .rept 2
    lw      t0, 0(a0)
    lw      t1, 0(a0)
    lw      t2, 0(a0)
    lw      t3, 0(a0)
    lw      t4, 0(a0)
    lw      a4, 0(a0)
    lw      a5, 0(a0)
    lw      a6, 0(a0)
    .endr
    csrw    0x7A1, zero             /* not counted */
    sw      a1, 0x00(t6)            /* MASK restored (barrier event 16) */
    .insn i 0x03, 6, a3, 0x21C(t6)  /* p.elw barrier 0 TRIGGER_WAIT_CLEAR */
    ret
    .size cc_measure, . - cc_measure
