/*
 * dbg_long_cluster.c - a cluster program that runs for a few host seconds, for the GDB test that
 * interrupts the cluster (tests/debug.cmake, debug.interrupt_cluster): the 8 cores hash the words
 * of one L1 array (core c starting c words on, so that staggered cores meet in the banks) for
 * ROUNDS rounds, then the FC prints the hashes' combination and exits 0.
 */
#include <stdint.h>
#include <stdio.h>

#include "gap8_cluster.h"

#define N 256
#define ROUNDS 36000

static volatile uint32_t data[N] GAP8_L1_BSS;
static volatile uint32_t sums[8] GAP8_L1_BSS;

static void worker(void *arg)
{
    (void)arg;
    unsigned c = gap8_core_id();
    uint32_t s = 0;
    for (unsigned r = 0; r < ROUNDS; r++)
        for (unsigned i = 0; i < N; i++)
            s = (s ^ data[(i + c) % N]) * 16777619u;
    sums[c] = s;
}

static int offloaded(void *arg)
{
    gap8_team_fork(8, worker, arg);
    return 0;
}

int main(void)
{
    for (unsigned i = 0; i < N; i++)
        data[i] = i * 2654435761u;
    gap8_cluster_start(8);
    gap8_cluster_call(offloaded, 0);
    uint32_t total = 0;
    for (unsigned c = 0; c < 8; c++)
        total ^= sums[c];
    printf("dbg_long_cluster: 0x%08x\n", (unsigned)total);
    return 0;
}
