/*
 * dma_timing: the cluster DMA's timing seen from cluster core 0.
 *
 * 1. Duration: a transfer's cycles from its last command word to the STATUS
 *    read that sees it done, by polling (the performance counter stops while
 *    a core sleeps). The model (dma/mchan.hpp, defaults): an EXT2LOC of N
 *    bytes (N a multiple of 8) ends L + N/8 cycles after it is queued
 *    (L = 19, 8 B/cycle, bursts of 256 B pipelined); LOC2EXT also ends after
 *    L + N/8 (the last burst's write response). The poll adds up to one
 *    loop (lw STATUS, load-use, andi, bnez taken: about 6 cycles) and the
 *    counter start and the last store: measured - (L + N/8) must be in [0, 12].
 * 2. Contention: the core issues 512 back-to-back loads from bank 0 while the
 *    DMA writes 4096 bytes into L1 (64-byte aligned, so every 16th word, 64
 *    beats in all, lands in bank 0). Each bank-0 beat meets a core load;
 *    the bank's round-robin pointer was last moved by the core (id 0), so
 *    the DMA port (id >= 8) wins every time, so each bank-0 beat that meets
 *    a core load costs the core one cycle. The core issues a load in all but
 *    a few cycles of its run (hardware-loop start, icache refills: about 28
 *    cycles of 540), so TCDM_CONT must be 56..64 and CYCLES about the run
 *    without the DMA + TCDM_CONT.
 */
#include <stdio.h>

#include "gap8_dma.h"
#include "xpulp.h"

static uint8_t l2buf[4096] __attribute__((aligned(64)));
static uint8_t l1dst[4096] GAP8_L1_BSS __attribute__((aligned(64)));
static volatile uint32_t bank0_word[16] GAP8_L1_BSS __attribute__((aligned(64)));

static unsigned measure(unsigned size, int ext2loc)
{
    uint32_t base = GAP8_DMA_DEMUX;
    uint32_t id = gap8_read32(base + GAP8_DMA_QUEUE);
    gap8_write32(base + GAP8_DMA_QUEUE, size | GAP8_DMA_CMD_INC | (ext2loc ? GAP8_DMA_CMD_EXT2LOC : 0));
    gap8_write32(base + GAP8_DMA_QUEUE, (uint32_t)l1dst);
    gap8_perf_reset();
    gap8_perf_start();
    gap8_write32(base + GAP8_DMA_QUEUE, (uint32_t)l2buf);
    while (gap8_read32(base + GAP8_DMA_STATUS) & (1u << id))
        ;
    gap8_perf_stop();
    gap8_write32(base + GAP8_DMA_STATUS, 1u << id);
    return gap8_perf_read(GAP8_PERF_CYCLES);
}

/* 512 loads of bank 0 into 8 rotating registers (no load-use stalls), in a
 * hardware loop of 64 x 8 (no loop overhead, and a body the icache holds). */
static void hammer(volatile uint32_t *p)
{
    __asm__ volatile(
        XP_HWLOOP_BEGIN
        XP_LP_SETUPI(0, "64", "1f")
        "lw t0, 0(%0)\n\tlw t1, 0(%0)\n\tlw t2, 0(%0)\n\tlw t3, 0(%0)\n\t"
        "lw t4, 0(%0)\n\tlw t5, 0(%0)\n\tlw t6, 0(%0)\n\t"
        "1: lw a5, 0(%0)\n\t"
        XP_HWLOOP_END
        ::"r"(p) : "t0", "t1", "t2", "t3", "t4", "t5", "t6", "a5", "memory");
}

static int on_cluster(void *arg)
{
    (void)arg;
    static const unsigned sizes[] = {8, 64, 256, 1024, 4096};
    for (unsigned k = 0; k < 5; k++)
        for (int dir = 1; dir >= 0; dir--) {
            unsigned n = sizes[k];
            unsigned model = 19 + n / 8;
            measure(n, dir); /* warm the instruction cache */
            unsigned m = measure(n, dir);
            printf("%s %4u bytes: %s\n", dir ? "EXT2LOC" : "LOC2EXT", n,
                   m >= model && m <= model + 12 ? "ok" : "FAIL");
            if (!(m >= model && m <= model + 12))
                printf("  measured %u, model %u\n", m, model);
        }

    hammer(bank0_word); /* warm the instruction cache */
    gap8_perf_reset();
    gap8_perf_start();
    hammer(bank0_word);
    gap8_perf_stop();
    unsigned alone = gap8_perf_read(GAP8_PERF_CYCLES);

    uint32_t base = GAP8_DMA_DEMUX;
    uint32_t id = gap8_read32(base + GAP8_DMA_QUEUE);
    gap8_write32(base + GAP8_DMA_QUEUE, 4096 | GAP8_DMA_CMD_INC | GAP8_DMA_CMD_EXT2LOC);
    gap8_write32(base + GAP8_DMA_QUEUE, (uint32_t)l1dst);
    gap8_write32(base + GAP8_DMA_QUEUE, (uint32_t)l2buf);
    gap8_perf_reset();
    gap8_perf_start();
    hammer(bank0_word);
    gap8_perf_stop();
    gap8_dma_wait((int)id);
    unsigned cyc = gap8_perf_read(GAP8_PERF_CYCLES), cont = gap8_perf_read(GAP8_PERF_TCDM_CONT);
    int ok = cont >= 56 && cont <= 64 && cyc + 24 >= alone + cont && cyc <= alone + cont + 24;
    printf("contention: %s\n", ok ? "ok" : "FAIL");
    if (!ok)
        printf("  alone %u cycles, with the DMA %u cycles, TCDM_CONT %u\n", alone, cyc, cont);
    return 0;
}

int main(void)
{
    gap8_cluster_start(1);
    return gap8_cluster_call(on_cluster, 0);
}
