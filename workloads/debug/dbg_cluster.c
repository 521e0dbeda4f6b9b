/*
 * dbg_cluster.c - the program the GDB tests debug (tests/debug.cmake). The FC fills an L1 array
 * with 0..63 and offloads to the cluster; each of the 8 cores runs dbg_kernel(core, bias), the sum
 * of its slice of the array plus bias (0), into partial[core]. The FC adds the partial sums and
 * exits with (total - 2016 + dbg_bias) & 0xFF: 0 when nothing is changed. The GDB test changes
 * bias in a register of one cluster core (+5) and dbg_bias in L2 (30): exit status 35.
 */
#include <stdio.h>

#include "gap8_cluster.h"

#define N 64

static volatile uint32_t data[N] GAP8_L1_BSS;
static volatile uint32_t partial[8] GAP8_L1_BSS;
volatile uint32_t dbg_bias; /* L2 */

__attribute__((noinline)) uint32_t dbg_kernel(unsigned core, uint32_t bias)
{
    uint32_t s = 0;
    for (unsigned i = core; i < N; i += 8)
        s += data[i];
    return s + bias;
}

static void worker(void *arg)
{
    (void)arg;
    unsigned c = gap8_core_id();
    partial[c] = dbg_kernel(c, 0);
}

static int offloaded(void *arg)
{
    gap8_team_fork(8, worker, arg);
    return 0;
}

int main(void)
{
    for (unsigned i = 0; i < N; i++)
        data[i] = i;
    gap8_cluster_start(8);
    gap8_cluster_call(offloaded, 0);
    uint32_t total = 0;
    for (unsigned c = 0; c < 8; c++)
        total += partial[c];
    printf("total %u\n", (unsigned)total);
    return (int)((total - 2016u + dbg_bias) & 0xFFu);
}
