/*
 * dma_double_buffer: a tiled kernel on cluster core 0 that computes on tile
 * k in L1 while tile k+1 arrives from L2 (two L1 buffers), against the same
 * work done serially. Cycle counts come from the performance counter, so the
 * waits poll STATUS (a sleeping core's counter stops).
 *   T_xfer: the 8 transfers alone, each waited for;
 *   T_comp: the 8 computations alone, on data already in L1;
 *   T_seq:  transfer, wait, compute, for each tile;
 *   T_db:   double-buffered.
 * Checks: T_db <= 1.1 * max(T_comp, T_xfer) + 600 (one tile's transfer is not
 * hidden: the first), and T_seq >= 0.95 * (T_comp + T_xfer); the sums match.
 */
#include <stdio.h>

#include "gap8_dma.h"

#define TILE 4096u
#define TILES 8u
static uint32_t src[TILE * TILES / 4];
static uint32_t tile[2][TILE / 4] GAP8_L1_BSS;

static void wait_poll(int id)
{
    while (gap8_read32(GAP8_DMA_DEMUX + GAP8_DMA_STATUS) & (1u << id))
        ;
    gap8_write32(GAP8_DMA_DEMUX + GAP8_DMA_STATUS, 1u << id);
}

static uint32_t compute(const uint32_t *t)
{
    uint32_t s = 0;
    for (unsigned i = 0; i < TILE / 4; i += 2)
        s += (t[i] ^ (s >> 3)) + t[i + 1] * 3u;
    return s;
}

static int start(unsigned k, unsigned buf)
{
    return gap8_dma_memcpy((uint32_t)&src[k * TILE / 4], (uint32_t)tile[buf], TILE, 1);
}

static unsigned cycles(void) { return gap8_perf_read(GAP8_PERF_CYCLES); }

static int on_cluster(void *arg)
{
    (void)arg;
    uint32_t s_seq = 0, s_db = 0;
    gap8_perf_reset();
    gap8_perf_start();
    for (unsigned k = 0; k < TILES; k++)
        wait_poll(start(k, k & 1));
    gap8_perf_stop();
    unsigned t_xfer = cycles();

    gap8_perf_reset();
    gap8_perf_start();
    uint32_t s_comp = 0;
    for (unsigned k = 0; k < TILES; k++)
        s_comp += compute(tile[k & 1]);
    gap8_perf_stop();
    unsigned t_comp = cycles();

    gap8_perf_reset();
    gap8_perf_start();
    for (unsigned k = 0; k < TILES; k++) {
        wait_poll(start(k, k & 1));
        s_seq += compute(tile[k & 1]);
    }
    gap8_perf_stop();
    unsigned t_seq = cycles();

    gap8_perf_reset();
    gap8_perf_start();
    int id = start(0, 0);
    for (unsigned k = 0; k < TILES; k++) {
        wait_poll(id);
        if (k + 1 < TILES)
            id = start(k + 1, (k + 1) & 1);
        s_db += compute(tile[k & 1]);
    }
    gap8_perf_stop();
    unsigned t_db = cycles();

    unsigned mx = t_comp > t_xfer ? t_comp : t_xfer;
    int ok_db = t_db * 10 <= mx * 11 + 6000;
    int ok_seq = t_seq * 100 >= (t_comp + t_xfer) * 95;
    printf("sums: %s\n", s_seq == s_db && s_comp != 0x12345678u ? "equal" : "DIFFER");
    printf("double-buffered close to max(compute, transfer): %s\n", ok_db ? "ok" : "FAIL");
    printf("serial close to compute + transfer: %s\n", ok_seq ? "ok" : "FAIL");
    if (!ok_db || !ok_seq)
        printf("  T_xfer %u T_comp %u T_seq %u T_db %u\n", t_xfer, t_comp, t_seq, t_db);
    return 0;
}

int main(void)
{
    for (unsigned i = 0; i < TILE * TILES / 4; i++)
        src[i] = i * 2654435761u;
    gap8_cluster_start(1);
    return gap8_cluster_call(on_cluster, 0);
}
