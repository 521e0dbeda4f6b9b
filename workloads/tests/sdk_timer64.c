/*
 * sdk_timer64.c - the FC timer's 64-bit mode (CFG_LO bit 31, sim/soc/fc_timer.hpp): LO and HI are
 * one counter on the SoC clock; LO wraps into HI; the compare is on both halves ({CMP_HI, CMP_LO})
 * and raises IRQ 10 only (a LO-only match after the wrap, and the HI line, stay silent).
 * Expected stdout: sdk_timer64.expected.  Exit status 0.
 */
#include "sdk_soc.h"

static volatile uint32_t irq10, irq11;

void sdk_irq(uint32_t mcause)
{
    if (mcause == (0x80000000u | FC_EVT_TIMER_LO))
        irq10++;
    else if (mcause == (0x80000000u | FC_EVT_TIMER_HI))
        irq11++;
    else
        CHECK(0, 60);
}

int main(void)
{
    sdk_set_handler(FC_EVT_TIMER_HI);
    sdk_set_handler(FC_EVT_TIMER_LO);
    sdk_unmask(FC_EVT_TIMER_HI);
    sdk_unmask(FC_EVT_TIMER_LO);
    irq_enable();

    REG(TIMER_CFG_LO) = 0x80000000u; /* 64-bit mode, stopped */
    REG(TIMER_CNT_LO) = 0xFFFFF000u; /* 4096 cycles before the wrap */
    REG(TIMER_CNT_HI) = 0;
    REG(TIMER_CMP_LO) = 0x00002000u; /* {1, 0x2000}: 0x3000 cycles on */
    REG(TIMER_CMP_HI) = 1;
    REG(TIMER_CFG_HI) = 0x05;        /* ignored in 64-bit mode */
    REG(TIMER_CFG_LO) = 0x80000005u; /* enable | IRQ, SoC clock */
    uint32_t t0 = gap8_mcycle();
    while (gap8_mcycle() - t0 < 0x1800)
        ;
    uint32_t hi = REG(TIMER_CNT_HI), lo = REG(TIMER_CNT_LO);
    CHECK(hi == 1 && lo >= 0x800 && lo < 0x900, 1); /* wrapped: LO carried into HI */
    CHECK(irq10 == 0 && irq11 == 0, 2);
    printf("after 0x1800 cycles: CNT_HI %u, CNT_LO in [0x800, 0x900)\n", (unsigned)hi);

    irq_disable();
    while (irq10 == 0) {
        gap8_elw(FC_EU_EVENT_WAIT);
        irq_enable();
        irq_disable();
    }
    irq_enable();
    uint32_t d = gap8_mcycle() - t0;
    CHECK(d >= 0x3000 && d <= 0x3000 + 200, 3);
    CHECK(irq11 == 0, 4);
    printf("64-bit match {1, 0x2000}: IRQ 10 after 0x3000 cycles, no IRQ 11\n");
    REG(TIMER_CFG_LO) = 0;
    return 0;
}
