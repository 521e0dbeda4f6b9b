/*
 * sdk_spim_rpt.c - SPIM repeat commands (dma/udma_streams.hpp "SpimStream"; SDK udma_spim_v2.h
 * SPI_CMD_RPT(n) / SPI_CMD_RPT_END): CFG, SOT, RPT(3) { TX_DATA 32 bits "AB12" } RPT_END, TX_DATA
 * 16 bits "!\n", EOT with event.  The repeated payload reaches the --spim stream three times.
 * Run with --spim - : expected stdout (sdk_spim_rpt.expected) holds the SPIM bytes
 * "AB12AB12AB12!\n" before the program's own line.  Exit status 0.
 */
#include "sdk_soc.h"

#define UDMA_CG 0x1A102780u
#define UDMA_SPIM1_TX 0x1A102110u

static uint32_t cmd[10];

int main(void)
{
    REG(UDMA_CG) = 1u << 2;
    cmd[0] = 0x00000004u; /* CFG */
    cmd[1] = 0x10000000u; /* SOT cs0 */
    cmd[2] = 0x80000003u; /* RPT 3 */
    cmd[3] = 0x6000001Fu; /* TX_DATA 32 bits */
    cmd[4] = 'A' | ('B' << 8) | ('1' << 16) | ((uint32_t)'2' << 24);
    cmd[5] = 0xA0000000u; /* RPT_END */
    cmd[6] = 0x6000000Fu; /* TX_DATA 16 bits */
    cmd[7] = '!' | ('\n' << 8);
    cmd[8] = 0x90000001u; /* EOT, event 23 */
    REG(UDMA_SPIM1_TX + 0x0) = (uint32_t)(uintptr_t)cmd;
    REG(UDMA_SPIM1_TX + 0x4) = 9 * 4;
    REG(UDMA_SPIM1_TX + 0x8) = 1u << 4;
    while (REG(UDMA_SPIM1_TX + 0x8) & ((1u << 4) | (1u << 5)))
        ;
    printf("spim1: RPT 3 sent its body three times\n");
    return 0;
}
