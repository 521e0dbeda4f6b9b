/*
 * sdk_hyperflash_bad.c - a HyperFlash command sequence with a wrong unlock address (0x2AB instead
 * of 0x2AA): gap8sim stops with a uDMA fault naming the command, the state of the flash's command
 * state machine and the transfer (dma/hyperbus_memories.hpp). Exit status 70.
 */
#include "sdk_soc.h"

#define HYPER_TX 0x1A102190u
#define HYPER_EXT_ADDR 0x1A1021A0u
#define REG_MBR1 0x01000000u

static volatile uint32_t soc_events;
static uint16_t word[2] __attribute__((aligned(4)));

void sdk_irq(uint32_t mcause)
{
    CHECK(mcause == (0x80000000u | FC_EVT_SOC), 50);
    uint32_t v = REG(FC_SOC_FIFO);
    REG(FC_EU_BUFFER_CLEAR) = 1u << FC_EVT_SOC;
    if (v >> 31) soc_events |= 1u << (v & 31);
}

static void set_reg(uint32_t word_addr, uint16_t value)
{
    word[0] = value;
    REG(HYPER_EXT_ADDR) = REG_MBR1 | (word_addr << 1);
    REG(HYPER_TX + 0x0) = (uint32_t)(uintptr_t)word;
    REG(HYPER_TX + 0x4) = 2;
    REG(HYPER_TX + 0x8) = (2u << 1) | (1u << 4);
    sdk_wait_flag(&soc_events, 1u << 7);
    soc_events &= ~(1u << 7);
}

int main(void)
{
    sdk_set_handler(FC_EVT_SOC);
    sdk_unmask(FC_EVT_SOC);
    irq_enable();
    REG(0x1A102780u) = 1u << 3;
    set_reg(0x555, 0xAA);
    set_reg(0x2AB, 0x55); /* should be 0x2AA */
    printf("not reached\n");
    return 0;
}
