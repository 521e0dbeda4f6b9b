/*
 * cl_dma.c - the "8 cores with DMA traffic" kernel of gap8sim-bench: the PULP-NN/DORY tile loop.
 * Input tiles stream from L2 into two L1 buffers through the cluster DMA while the 8 cores compute
 * on the other buffer (pv.sdotsp.b in a hardware loop, post-increment loads), and each tile's
 * results go back to L2 through the DMA, so the DMA's TCDM beats contend with the cores' accesses
 * in the same banks. Core 0 drives the DMA; a team barrier ends each tile. Prints a checksum.
 * Deterministic.
 */
#include <stdint.h>
#include <stdio.h>

#include "gap8_cluster.h"
#include "gap8_dma.h"
#include "bench_dot.h"

#ifndef TILES
#define TILES 48
#endif
#ifndef REPS
#define REPS 4
#endif

enum { ROWS = 64, K = 64, OUTS = 16, TILE_BYTES = ROWS * K };

static int8_t l2_in[TILES][ROWS][K] __attribute__((aligned(4)));
static int32_t l2_out[TILES][ROWS];
static int8_t in[2][ROWS][K] GAP8_L1_BSS __attribute__((aligned(4)));
static int8_t w[OUTS][K] GAP8_L1_BSS __attribute__((aligned(4)));
static int32_t out[2][ROWS] GAP8_L1_BSS;
static volatile int dma_in, dma_out;

static void worker(void *arg)
{
    (void)arg;
    unsigned id = gap8_core_id(), n = gap8_nb_cores();
    for (unsigned rep = 0; rep < REPS; rep++) {
        if (id == 0)
            dma_in = gap8_dma_memcpy((uint32_t)l2_in[0], (uint32_t)in[0], TILE_BYTES, 1);
        for (unsigned t = 0; t < TILES; t++) {
            unsigned b = t & 1;
            if (id == 0) {
                gap8_dma_wait(dma_in);
                if (t + 1 < TILES)
                    dma_in = gap8_dma_memcpy((uint32_t)l2_in[t + 1], (uint32_t)in[b ^ 1], TILE_BYTES, 1);
            }
            gap8_team_barrier();
            for (unsigned r = id; r < ROWS; r += n) {
                int32_t s = 0;
                for (unsigned o = 0; o < OUTS; o++)
                    s += (bench_dot(in[b][r], w[o], K) >> (o & 3)) + (int32_t)rep;
                out[b][r] = s;
            }
            gap8_team_barrier();
            if (id == 0) {
                if (t > 0)
                    gap8_dma_wait(dma_out);
                dma_out = gap8_dma_memcpy((uint32_t)l2_out[t], (uint32_t)out[b], sizeof out[b], 0);
            }
        }
        if (id == 0)
            gap8_dma_wait(dma_out);
        gap8_team_barrier();
    }
}

static int entry(void *arg)
{
    gap8_team_fork(gap8_nb_cores(), worker, arg);
    return 0;
}

int main(void)
{
    /* Cheap pseudo-random data (a multiply per word, no division), so that the FC's set-up is a
     * small part of the run. */
    uint32_t *p = (uint32_t *)l2_in, x = 12345u;
    for (unsigned i = 0; i < sizeof l2_in / 4; i++) {
        x = x * 1664525u + 1013904223u;
        p[i] = x;
    }
    uint32_t *q = (uint32_t *)w;
    for (unsigned i = 0; i < sizeof w / 4; i++) {
        x = x * 1664525u + 1013904223u;
        q[i] = x;
    }
    gap8_cluster_start(8);
    gap8_cluster_call(entry, 0);
    uint32_t sum = 0;
    for (unsigned t = 0; t < TILES; t++)
        for (unsigned r = 0; r < ROWS; r++) sum = sum * 31u + (uint32_t)l2_out[t][r];
    printf("cl_dma: tiles %d reps %d checksum 0x%08x\n", TILES, REPS, (unsigned)sum);
    return 0;
}
