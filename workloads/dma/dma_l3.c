/*
 * dma_l3: the micro-DMA's HyperBus channel from the FC.
 *   - L2 -> HyperRAM -> L2 round trips (sizes 1..4096, odd addresses);
 *   - HyperFlash contents loaded from the file given with --flash
 *     (workloads/dma/flash.bin: byte i = (7 i + 3) ^ (i >> 8)), read at two
 *     offsets; a write to flash (the program command sequence, then the status register polled
 *     until ready, dma/hyperbus_memories.hpp) and its read-back;
 *   - the duration of a 1024-byte HyperRAM read, polled on CFG (up to 12 cycles of poll loop): 12 + 512
 *     bus clocks, the bus clock being the FC's 50 MHz (dma/udma.hpp);
 *   - L2 -> L2 copy through the uDMA (id 7), and UART TX (id 4).
 */
#include <stdio.h>
#include <string.h>

#include "gap8_cluster.h"
#include "gap8_dma.h"

static uint8_t a[4100], b[4100];

static int round_trip(uint32_t l3, unsigned size, unsigned off)
{
    for (unsigned i = 0; i < size; i++)
        a[off + i] = (uint8_t)(i * 31u + size);
    memset(b, 0, sizeof b);
    gap8_hyper_write(l3, a + off, size);
    gap8_hyper_wait();
    gap8_hyper_read(l3, b + off, size);
    gap8_hyper_wait();
    return memcmp(a + off, b + off, size) != 0;
}

static uint16_t cmd[2] __attribute__((aligned(4)));

static void flash_cmd(uint32_t word_addr, uint16_t value)
{
    cmd[0] = value;
    gap8_hyper_write(GAP8_HYPER_FLASH_BASE | (word_addr << 1), cmd, 2);
    gap8_hyper_wait();
}

/* HyperFlash programming as the SDK's driver does it: AA@555 55@2AA A0@555, the data (inside one
 * 512-byte line), then the status register (70@555 and a read) until DRB (bit 7). */
static int flash_round_trip(uint32_t off, unsigned size, unsigned l2off)
{
    for (unsigned i = 0; i < size; i++)
        a[l2off + i] = (uint8_t)(i * 31u + size);
    memset(b, 0, sizeof b);
    flash_cmd(0x555, 0xAA);
    flash_cmd(0x2AA, 0x55);
    flash_cmd(0x555, 0xA0);
    gap8_hyper_write(GAP8_HYPER_FLASH_BASE + off, a + l2off, size);
    gap8_hyper_wait();
    do {
        flash_cmd(0x555, 0x70);
        gap8_hyper_read(GAP8_HYPER_FLASH_BASE, cmd, 4);
        gap8_hyper_wait();
    } while (!(cmd[0] & 0x80));
    gap8_hyper_read(GAP8_HYPER_FLASH_BASE + off, b + l2off, size);
    gap8_hyper_wait();
    return memcmp(a + l2off, b + l2off, size) != 0;
}

static uint8_t flash_byte(unsigned i) { return (uint8_t)(((i * 7u + 3u) ^ (i >> 8)) & 0xFFu); }

int main(void)
{
    gap8_udma_enable(GAP8_UDMA_ID_HYPER);
    gap8_evt_mask_set(1u << GAP8_EVT_SOC);
    static const unsigned sizes[] = {1, 3, 64, 255, 1024, 4096};
    int bad = 0;
    for (unsigned k = 0; k < 6; k++)
        bad += round_trip(0x1000u * k + k, sizes[k], k);
    bad += round_trip(0x7FF000u, 4096, 0); /* the end of the 8 MB */
    printf("HyperRAM round trips: %s\n", bad ? "FAIL" : "ok");

    gap8_hyper_read(GAP8_HYPER_FLASH_BASE, b, 1024);
    gap8_hyper_wait();
    bad = 0;
    for (unsigned i = 0; i < 1024; i++)
        bad += b[i] != flash_byte(i);
    gap8_hyper_read(GAP8_HYPER_FLASH_BASE + 1000, b, 24);
    gap8_hyper_wait();
    for (unsigned i = 0; i < 24; i++)
        bad += b[i] != flash_byte(1000 + i);
    gap8_hyper_read(GAP8_HYPER_FLASH_BASE + 1024, b, 4);
    gap8_hyper_wait();
    bad += b[0] != 0xFF; /* erased beyond the file */
    printf("HyperFlash from file: %s\n", bad ? "FAIL" : "ok");
    printf("HyperFlash round trip: %s\n", flash_round_trip(0x100001u, 511, 1) ? "FAIL" : "ok");

    /* Duration of a 1024-byte read, polled; the second run, with the code in the icache. */
    uint32_t rx = GAP8_UDMA_RX(GAP8_UDMA_ID_HYPER);
    for (int run = 0; run < 2; run++) {
        gap8_write32(GAP8_HYPER_EXT_ADDR, 0);
        gap8_write32(rx + GAP8_UDMA_SADDR, (uint32_t)b);
        gap8_write32(rx + GAP8_UDMA_SIZE, 1024);
        gap8_perf_reset();
        gap8_perf_start();
        gap8_write32(rx + GAP8_UDMA_CFG, GAP8_UDMA_CFG_EN);
        while (gap8_read32(rx + GAP8_UDMA_CFG) & GAP8_UDMA_CFG_EN)
            ;
        gap8_perf_stop();
    }
    unsigned m = gap8_perf_read(GAP8_PERF_CYCLES), model = 12 + 1024 / 2;
    printf("1024-byte HyperRAM read: %s\n", m >= model && m <= model + 12 ? "ok" : "FAIL");
    if (!(m >= model && m <= model + 12))
        printf("  measured %u, model %u\n", m, model);

    gap8_udma_enable(GAP8_UDMA_ID_MEMCPY);
    for (unsigned i = 0; i < 1000; i++)
        a[i] = (uint8_t)(i ^ 0x5A);
    memset(b, 0, sizeof b);
    gap8_udma_memcpy(b + 3, a + 1, 997);
    printf("L2 copy: %s\n", memcmp(b + 3, a + 1, 997) || b[2] || b[1000] ? "FAIL" : "ok");

    fflush(stdout);
    gap8_udma_enable(GAP8_UDMA_ID_UART);
    static const char msg[] = "UART: hello from the uDMA\n";
    gap8_uart_write(msg, sizeof msg - 1);
    return 0;
}
