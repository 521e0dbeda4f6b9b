/*
 * sdk_uart_poll.c - a UART RX armed with no input (no --uart-in), its end polled on the channel's
 * CFG pending bit, as the runtime's synchronous reads do: the stuck-polling detector names the
 * register, UART_RX_CFG (dma/udma.hpp, sim/soc/peripheral_report.hpp). Exit status 71.
 */
#include "sdk_soc.h"

#define UART_RX 0x1A102200u

static uint8_t c __attribute__((aligned(4)));

int main(void)
{
    REG(0x1A102780u) = 1u << 4;
    REG(UART_RX + 0x0) = (uint32_t)(uintptr_t)&c;
    REG(UART_RX + 0x4) = 1;
    REG(UART_RX + 0x8) = 1u << 4;
    while (REG(UART_RX + 0x8) & (1u << 4))
        ;
    printf("not reached\n");
    return 0;
}
