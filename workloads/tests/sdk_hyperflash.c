/*
 * sdk_hyperflash.c - the HyperBus as the GAP SDK's drivers drive it (dma/hyperbus_memories.hpp):
 *   - __pi_hyper_settings: MBR0 = 0, MBR1 = REG_MBR1 >> 24, DT0 = RAM, DT1 = flash, CRT0/CRT1 = 0;
 *   - HyperRAM register space (MEM_CFG3 bit 3): ID0/ID1 and CR0/CR1 read, CR0 written with a 3-clock
 *     initial latency and read back; a 1024-byte HyperRAM read before and after takes
 *     12 + 512 and 6 + 512 bus clocks (the latency scales with CR0, dma/udma.hpp);
 *   - HyperFlash (pmsis_bsp hyperflash.c sequences): status register read (70@555, then a read),
 *     program (AA 55 A0, then at most 512 bytes inside a 512-byte line), polled every 250 us as the
 *     driver does until DRB; sector erase (AA 55 80 AA 55 30@SA) polled every 100 ms; programming
 *     cannot set bits (PSB, cleared by 71); chip erase; everything read back byte for byte.
 * Run with --flash ../dma/flash.bin (byte i = (7 i + 3) ^ (i >> 8)). Expected stdout:
 * sdk_hyperflash.expected.  Exit status 0.
 */
#include <string.h>

#include "sdk_soc.h"

#define HYPER_RX 0x1A102180u
#define HYPER_TX 0x1A102190u
#define HYPER_EXT_ADDR 0x1A1021A0u
#define HYPER_MEM_CFG0 0x1A1021A8u
#define HYPER_MEM_CFG3 0x1A1021B4u
#define HYPER_MEM_CFG4 0x1A1021B8u
#define HYPER_MEM_CFG7 0x1A1021C4u
#define REG_MBR1 0x01000000u
#define EVT_HYPER_RX 6
#define EVT_HYPER_TX 7

static volatile uint32_t soc_events, timer_irqs;

void sdk_irq(uint32_t mcause)
{
    if (mcause == (0x80000000u | FC_EVT_TIMER_HI)) {
        timer_irqs++;
        REG(TIMER_CFG_HI) = 0x81; /* enable | 32 kHz, IRQ off */
        return;
    }
    CHECK(mcause == (0x80000000u | FC_EVT_SOC), 50);
    uint32_t v = REG(FC_SOC_FIFO);
    REG(FC_EU_BUFFER_CLEAR) = 1u << FC_EVT_SOC;
    if (v >> 31) soc_events |= 1u << (v & 31);
}

/* rt_time_wait_us on the 32 kHz HI counter (IRQ 11). */
static void wait_us(uint32_t us)
{
    uint32_t ticks = (uint32_t)(((uint64_t)us * 32768u + 999999u) / 1000000u);
    uint32_t n = timer_irqs;
    REG(TIMER_CMP_HI) = REG(TIMER_CNT_HI) + ticks;
    REG(TIMER_CFG_HI) = 0x85; /* enable | IRQ | 32 kHz */
    irq_disable();
    while (timer_irqs == n) {
        gap8_elw(FC_EU_EVENT_WAIT);
        irq_enable();
        irq_disable();
    }
    irq_enable();
}

static void hyper(uint32_t ch, uint32_t ext, const void *l2, uint32_t size)
{
    unsigned event = ch == HYPER_RX ? EVT_HYPER_RX : EVT_HYPER_TX;
    REG(HYPER_EXT_ADDR) = ext;
    REG(ch + 0x0) = (uint32_t)(uintptr_t)l2;
    REG(ch + 0x4) = size;
    REG(ch + 0x8) = (2u << 1) | (1u << 4); /* 32-bit data size (UDMA_CFG_DATA_SIZE), EN */
    sdk_wait_flag(&soc_events, 1u << event);
    soc_events &= ~(1u << event);
}

static uint16_t udma_buffer[2] __attribute__((aligned(4)));

/* hyperflash_set_reg_exec / hyperflash_get_status_reg of pmsis_bsp hyperflash.c */
static void flash_set_reg(uint32_t addr, uint16_t value)
{
    udma_buffer[0] = value;
    hyper(HYPER_TX, REG_MBR1 | addr, udma_buffer, 2);
}

static uint16_t flash_status(void)
{
    flash_set_reg(0x555 << 1, 0x70);
    hyper(HYPER_RX, REG_MBR1 | 0, udma_buffer, 4);
    return udma_buffer[0];
}

/* Polls DRB every period_us; returns the number of polls that saw the flash busy. */
static unsigned flash_wait_ready(uint32_t period_us)
{
    unsigned busy = 0;
    while (((flash_status() >> 7) & 1) == 0) {
        busy++;
        wait_us(period_us);
    }
    return busy;
}

static unsigned program_busy_polls;

/* hyperflash_program_async / hyperflash_program_resume */
static void flash_program(uint32_t addr, const uint8_t *data, uint32_t size)
{
    while (size > 0) {
        uint32_t iter = 512 - (addr & 0x1ff);
        if (iter > size)
            iter = size;
        flash_set_reg(0x555 << 1, 0xAA);
        flash_set_reg(0x2AA << 1, 0x55);
        flash_set_reg(0x555 << 1, 0xA0);
        hyper(HYPER_TX, REG_MBR1 | addr, data, iter);
        program_busy_polls += flash_wait_ready(250);
        addr += iter;
        data += iter;
        size -= iter;
    }
}

static void flash_erase_header(void)
{
    flash_set_reg(0x555 << 1, 0xAA);
    flash_set_reg(0x2AA << 1, 0x55);
    flash_set_reg(0x555 << 1, 0x80);
    flash_set_reg(0x555 << 1, 0xAA);
    flash_set_reg(0x2AA << 1, 0x55);
}

static uint8_t buf[1200] __attribute__((aligned(4))), back[1200] __attribute__((aligned(4)));

static uint8_t flash_byte(unsigned i) { return (uint8_t)(((i * 7u + 3u) ^ (i >> 8)) & 0xFFu); }

static int all(const uint8_t *p, unsigned n, uint8_t v)
{
    for (unsigned i = 0; i < n; i++)
        if (p[i] != v)
            return 0;
    return 1;
}

/* A 1024-byte HyperRAM read, polled on CFG with interrupts off: FC cycles from start to end. */
static uint32_t timed_ram_read(void)
{
    irq_disable();
    REG(HYPER_EXT_ADDR) = 0;
    REG(HYPER_RX + 0x0) = (uint32_t)(uintptr_t)back;
    REG(HYPER_RX + 0x4) = 1024;
    uint32_t t0 = gap8_mcycle();
    REG(HYPER_RX + 0x8) = 1u << 4;
    while (REG(HYPER_RX + 0x8) & (1u << 4))
        ;
    uint32_t d = gap8_mcycle() - t0;
    irq_enable();
    sdk_wait_flag(&soc_events, 1u << EVT_HYPER_RX);
    soc_events &= ~(1u << EVT_HYPER_RX);
    return d;
}

int main(void)
{
    sdk_set_handler(FC_EVT_SOC);
    sdk_set_handler(FC_EVT_TIMER_HI);
    sdk_unmask(FC_EVT_SOC);
    sdk_unmask(FC_EVT_TIMER_HI);
    irq_enable();
    REG(TIMER_CFG_HI) = 0x83;       /* __rt_time_init */
    REG(0x1A102780u) = 1u << 3;     /* HyperBus clock */

    /* __pi_hyper_settings(0) */
    REG(HYPER_MEM_CFG0) = 0;                 /* MBR0 = REG_MBR0 */
    REG(HYPER_MEM_CFG4) = REG_MBR1 >> 24;    /* MBR1 */
    REG(HYPER_MEM_CFG3) = 1u << 2;           /* DT0 = RAM, CRT0 = memory */
    REG(HYPER_MEM_CFG7) = 0;                 /* DT1 = flash, CRT1 = memory */

    /* HyperRAM registers */
    uint32_t d12 = timed_ram_read();
    d12 = timed_ram_read(); /* the second, with the code in the icache */
    REG(HYPER_MEM_CFG3) |= 1u << 3; /* CRT0: register space */
    static uint16_t regs[2] __attribute__((aligned(4)));
    hyper(HYPER_RX, 0x0, regs, 4);
    printf("HyperRAM ID0 0x%04x ID1 0x%04x\n", regs[0], regs[1]);
    hyper(HYPER_RX, 0x800 << 1, regs, 4);
    printf("HyperRAM CR0 0x%04x CR1 0x%04x\n", regs[0], regs[1]);
    regs[0] = 0x8FEF; /* initial latency 3 clocks (1110), fixed */
    hyper(HYPER_TX, 0x800 << 1, regs, 2);
    regs[0] = 0;
    hyper(HYPER_RX, 0x800 << 1, regs, 2);
    printf("HyperRAM CR0 after the write 0x%04x\n", regs[0]);
    REG(HYPER_MEM_CFG3) &= ~(1u << 3);
    uint32_t d6 = timed_ram_read();
    d6 = timed_ram_read();
    /* 50 MHz FC = bus clock: 12 + 512 and 6 + 512 clocks, plus up to 12 cycles of poll loop */
    if (!(d12 >= 524 && d12 <= 524 + 12 && d6 >= 518 && d6 <= 518 + 12))
        printf("measured %u and %u\n", (unsigned)d12, (unsigned)d6);
    CHECK(d12 >= 524 && d12 <= 524 + 12, 1);
    CHECK(d6 >= 518 && d6 <= 518 + 12, 2);
    printf("1024-byte HyperRAM read: 12 + 512 bus clocks at reset CR0, 6 + 512 after\n");

    /* HyperFlash: the file given with --flash, the status register */
    hyper(HYPER_RX, REG_MBR1 | 0, back, 1024);
    int bad = 0;
    for (unsigned i = 0; i < 1024; i++)
        bad += back[i] != flash_byte(i);
    printf("flash from --flash: %s, status 0x%04x\n", bad ? "FAIL" : "ok", flash_status());

    /* Program 1000 bytes at 0x40000 + 100 (sector 1): two bursts, split at 0x40200 */
    for (unsigned i = 0; i < 1000; i++)
        buf[i] = (uint8_t)(i * 13u + 5u);
    hyper(HYPER_RX, REG_MBR1 | 0x40000, back, 1200);
    CHECK(all(back, 1200, 0xFF), 3); /* erased */
    flash_program(0x40000 + 100, buf, 1000);
    hyper(HYPER_RX, REG_MBR1 | 0x40000, back, 1200);
    bad = !all(back, 100, 0xFF) || memcmp(back + 100, buf, 1000) != 0 || !all(back + 1100, 100, 0xFF);
    printf("program 1000 bytes: %s (busy at %u polls)\n", bad ? "FAIL" : "ok", program_busy_polls);
    CHECK(program_busy_polls >= 2, 4); /* 475 us each, polled every 250 us */

    /* Programming 0xFF over it changes nothing and reports PSB; 71 clears it */
    memset(buf, 0xFF, 16);
    flash_program(0x40000 + 100, buf, 16);
    uint16_t st = flash_status();
    hyper(HYPER_RX, REG_MBR1 | (0x40000 + 100), back, 16);
    for (unsigned i = 0; i < 16; i++)
        bad += back[i] != (uint8_t)(i * 13u + 5u);
    flash_set_reg(0x555 << 1, 0x71);
    printf("program 0 -> 1: %s, status 0x%04x, after 71 0x%04x\n", bad ? "FAIL" : "unchanged", st, flash_status());

    /* A byte in sector 0 next to the boundary, then erase sector 1 */
    buf[0] = 0x5A;
    flash_program(0x3FFFF, buf, 1);
    uint32_t t0 = gap8_mcycle();
    flash_erase_header();
    flash_set_reg(0x40000 + 300, 0x30); /* any address inside the sector */
    unsigned polls = flash_wait_ready(100000);
    uint32_t ms = (gap8_mcycle() - t0) / 50000u;
    hyper(HYPER_RX, REG_MBR1 | 0x3FFF0, back, 1200);
    bad = !all(back + 16, 1184, 0xFF) || back[15] != 0x5A; /* beyond the 1 KB file: was erased */
    printf("sector erase: %s, busy for %u polls of 100 ms (%u ms)\n", bad ? "FAIL" : "ok", polls, (unsigned)ms);
    CHECK(ms >= 930 && ms < 1100, 5);

    /* Chip erase: the --flash contents are gone */
    flash_erase_header();
    flash_set_reg(0x555 << 1, 0x10);
    polls = flash_wait_ready(100000);
    hyper(HYPER_RX, REG_MBR1 | 0, back, 1024);
    printf("chip erase: %s after %u polls\n", all(back, 1024, 0xFF) ? "ok" : "FAIL", polls);
    return 0;
}
