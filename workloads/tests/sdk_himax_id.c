/*
 * sdk_himax_id.c - I2C reads answered by the HiMax HM01B0's register file at 0x48
 * (dma/udma_streams.hpp "HimaxRegisters"), as the SDK's himax driver checks the sensor: MODEL_ID_H
 * 0x0000 = 0x01 and MODEL_ID_L 0x0001 = 0xB0 (read one by one and as one 2-byte sequential read);
 * MODE_SELECT 0x0100 reads 0 after reset and then what was written; the model id is read-only; a
 * read from an address with no device (0x60) returns 0xFF (GAP8's I2C v2 reports no NACK), which
 * gap8sim reports once.
 * Expected stdout: sdk_himax_id.expected.  Exit status 0.
 */
#include "sdk_soc.h"

#define UDMA_CG 0x1A102780u
#define UDMA_CH(p, tx) (0x1A102000u + 0x80u * (p) + ((tx) ? 0x10u : 0u))

static uint8_t cmd[32] __attribute__((aligned(4)));
static uint8_t rx[4] __attribute__((aligned(4)));

void sdk_irq(uint32_t mcause) { sdk_soc_event_irq(mcause); }

static void wait_event(unsigned id) { sdk_wait_soc_event(id); }

static void go(int tx, const void *buf, uint32_t size)
{
    REG(UDMA_CH(6, tx) + 0x0) = (uint32_t)(uintptr_t)buf;
    REG(UDMA_CH(6, tx) + 0x4) = size;
    REG(UDMA_CH(6, tx) + 0x8) = 1u << 4;
}

static void send(const uint8_t *c, unsigned n)
{
    for (unsigned i = 0; i < n; ++i) cmd[i] = c[i];
    go(1, cmd, n);
    wait_event(13);
}

static void reg_write(uint8_t dev, uint16_t reg, uint8_t val)
{
    uint8_t c[] = {0x00, 0x80, dev, 0x80, (uint8_t)(reg >> 8), 0x80, (uint8_t)reg, 0x80, val, 0x20};
    send(c, sizeof c);
}

/* n bytes from reg: START WR dev, WR reg (2 bytes), START WR dev|1, [RPT n-1 RD_ACK,] RD_NACK, STOP */
static void reg_read(uint8_t dev, uint16_t reg, unsigned n)
{
    uint8_t c[16];
    unsigned k = 0;
    c[k++] = 0x00; c[k++] = 0x80; c[k++] = dev;
    c[k++] = 0x80; c[k++] = (uint8_t)(reg >> 8); c[k++] = 0x80; c[k++] = (uint8_t)reg;
    c[k++] = 0x00; c[k++] = 0x80; c[k++] = (uint8_t)(dev | 1);
    if (n > 1) { c[k++] = 0xC0; c[k++] = (uint8_t)(n - 1); c[k++] = 0x40; }
    c[k++] = 0x60; c[k++] = 0x20;
    for (unsigned i = 0; i < 4; ++i) rx[i] = 0xAA;
    go(0, rx, n);
    for (unsigned i = 0; i < k; ++i) cmd[i] = c[i];
    go(1, cmd, k);
    wait_event(13); /* TX: the commands went out */
    wait_event(12); /* RX: the bytes read */
}

int main(void)
{
    sdk_set_handler(FC_EVT_SOC);
    sdk_unmask(FC_EVT_SOC);
    irq_enable();
    REG(UDMA_CG) = 1u << 6;

    reg_read(0x48, 0x0000, 1);
    uint8_t hi = rx[0];
    reg_read(0x48, 0x0001, 1);
    uint8_t lo = rx[0];
    printf("HiMax model id 0x%02x%02x\n", hi, lo);
    CHECK(hi == 0x01 && lo == 0xB0, 1);
    reg_read(0x48, 0x0000, 2);
    CHECK(rx[0] == 0x01 && rx[1] == 0xB0 && rx[2] == 0xAA, 2);
    printf("sequential read: 0x%02x 0x%02x\n", rx[0], rx[1]);

    reg_read(0x48, 0x0100, 1);
    CHECK(rx[0] == 0x00, 3);
    reg_write(0x48, 0x0100, 0x01); /* MODE_SELECT: streaming */
    reg_write(0x48, 0x0000, 0x55); /* read-only */
    reg_read(0x48, 0x0100, 1);
    CHECK(rx[0] == 0x01, 4);
    reg_read(0x48, 0x0000, 1);
    CHECK(rx[0] == 0x01, 5);
    printf("mode select 0 after reset, 1 as written; the model id is read-only\n");

    reg_read(0x60, 0x0000, 1);
    CHECK(rx[0] == 0xFF, 6);
    printf("no device at 0x60: 0xff\n");
    return 0;
}
