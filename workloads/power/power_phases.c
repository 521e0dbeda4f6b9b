/*
 * power_phases: one phase per power domain, each a region marked by the FC,
 * for the power model's tests (tests/power.cmake):
 *   fc_loop      the FC computes alone (SoC domain; the cluster is still off);
 *   cluster_mac  8 cluster cores run dot products on L1 (cluster cores, TCDM);
 *   cluster_dma  cluster core 0 moves 16 KB from L2 to L1 with the DMA;
 *   hyperram     the FC writes 4 KB to the HyperRAM and reads it back (uDMA).
 * Prints a checksum so that the work cannot be optimised away.
 */
#include <stdio.h>

#include "gap8_cluster.h"
#include "gap8_dma.h"
#include "gap8_profile.h"
#include "xpulp.h"

#define WORDS 512u
#define DMA_BYTES 16384u
static uint32_t act[WORDS] GAP8_L1_BSS;
static uint32_t wgt[WORDS] GAP8_L1_BSS;
static uint32_t dma_dst[DMA_BYTES / 4] GAP8_L1_BSS;
static uint32_t dma_src[DMA_BYTES / 4];
static uint8_t l3_buf[4096];
static volatile int32_t sums[8];

static void mac_body(void *arg)
{
    (void)arg;
    unsigned id = gap8_core_id();
    int32_t acc = 0;
    for (unsigned r = 0; r < 40; r++)
        for (unsigned i = id; i < WORDS; i += 8) acc = __builtin_pulp_sdotsp4(act[i], wgt[i], acc);
    sums[id] = acc;
}

static int mac_task(void *arg)
{
    gap8_team_fork(8, mac_body, arg);
    return 0;
}

static int dma_task(void *arg)
{
    (void)arg;
    gap8_dma_wait(gap8_dma_memcpy((uint32_t)dma_src, (uint32_t)dma_dst, DMA_BYTES, 1));
    return 0;
}

int main(void)
{
    uint32_t s = 0;
    gap8_region_begin("fc_loop", 0);
    for (unsigned i = 0; i < 20000; i++) s = s * 1664525u + 1013904223u + (s >> 7);
    gap8_region_end("fc_loop");

    for (unsigned i = 0; i < WORDS; i++) {
        act[i] = i * 0x01010101u;
        wgt[i] = (i ^ 0x55u) * 0x00FF00FFu;
    }
    for (unsigned i = 0; i < DMA_BYTES / 4; i++) dma_src[i] = i * 2654435761u;
    gap8_cluster_start(8);
    gap8_region_begin("cluster_mac", 8u * 40u * (WORDS / 8u) * 4u);
    gap8_cluster_call(mac_task, 0);
    gap8_region_end("cluster_mac");

    gap8_region_begin("cluster_dma", 0);
    gap8_cluster_call(dma_task, 0);
    gap8_region_end("cluster_dma");

    gap8_udma_enable(GAP8_UDMA_ID_HYPER);
    gap8_evt_mask_set(1u << GAP8_EVT_SOC);
    for (unsigned i = 0; i < sizeof l3_buf; i++) l3_buf[i] = (uint8_t)(i * 7u);
    gap8_region_begin("hyperram", 0);
    gap8_hyper_write(0, l3_buf, sizeof l3_buf);
    gap8_hyper_wait();
    gap8_hyper_read(0, l3_buf, sizeof l3_buf);
    gap8_hyper_wait();
    gap8_region_end("hyperram");

    for (unsigned c = 0; c < 8; c++) s += (uint32_t)sums[c];
    s += dma_dst[DMA_BYTES / 4 - 1] + l3_buf[4095];
    printf("power_phases checksum 0x%08lx\n", (unsigned long)s);
    return 0;
}
