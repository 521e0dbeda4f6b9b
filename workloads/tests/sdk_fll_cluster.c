/*
 * sdk_fll_cluster.c - the cluster FLL drives the cluster clock (sim/soc/fll.hpp): a loop of
 * 2,000,000 cluster cycles on cluster core 0 takes 20 ms on the FC's 32,768 Hz timer at the reset
 * 100 MHz, 10 ms after the cluster FLL (0x1A100014) is programmed to mult 6104 (200.015 MHz), and
 * 20 ms again after the runtime's 100 MHz (mult 3052, within 1% of the reset clock, which it
 * selects).  The FC's own clock does not change.
 * Expected stdout: sdk_fll_cluster.expected.  Exit status 0.
 */
#include "sdk_soc.h"

#define LOOP_CYCLES 2000000u

static int spin(void *arg)
{
    (void)arg;
    uint32_t t0 = gap8_mcycle();
    while (gap8_mcycle() - t0 < LOOP_CYCLES)
        ;
    return 0;
}

/* The cluster call's duration in ms (rounded) on the 32 kHz timer. */
static unsigned timed_call(void)
{
    uint32_t c0 = REG(TIMER_CNT_HI);
    CHECK(gap8_cluster_call(spin, 0) == 0, 1);
    uint32_t ticks = REG(TIMER_CNT_HI) - c0;
    return (unsigned)((ticks * 1000u + 16384u) / 32768u);
}

static void cl_freq_set(uint32_t conf1)
{
    REG(FLL_CL_CONF1) = conf1;
    while (REG(FLL_CL_STATUS) != (conf1 & 0xFFFFu))
        ;
}

int main(void)
{
    REG(TIMER_CFG_HI) = 0x83; /* enable | reset | 32 kHz */
    gap8_cluster_start(1);
    printf("reset cluster clock: %u cluster cycles in %u ms\n", LOOP_CYCLES, timed_call());
    cl_freq_set(0x840017D8u); /* mult 6104: 200.015 MHz */
    printf("cluster FLL mult 6104: %u ms\n", timed_call());
    cl_freq_set(0x84000BECu); /* mult 3052: 100.007 MHz -> the reset 100 MHz */
    printf("cluster FLL mult 3052: %u ms\n", timed_call());
    uint32_t t0 = gap8_mcycle(), c0 = REG(TIMER_CNT_HI);
    while (gap8_mcycle() - t0 < 500000u) /* 10 ms of FC cycles at 50 MHz: unchanged */
        ;
    printf("FC: 500000 cycles in %u ms\n", (unsigned)(((REG(TIMER_CNT_HI) - c0) * 1000u + 16384u) / 32768u));
    return 0;
}
