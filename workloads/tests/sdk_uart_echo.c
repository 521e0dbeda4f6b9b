/*
 * sdk_uart_echo.c - a UART console on the uDMA (peripheral 4): SETUP sets the clock divider, RX
 * transfers of one byte receive the bytes given with --uart-in (SoC event 8 = 2 x 4), each line is
 * echoed on TX (event 9) until the line "quit". The first byte takes 10 bit times of
 * (divider + 1) SoC cycles (dma/udma.hpp). Expected stdout: sdk_uart_echo.expected, exit 0; with an
 * input that has no "quit" line the last RX never completes (sdk_uart_starved: exit 71).
 */
#include <string.h>

#include "sdk_soc.h"

#define UART_RX 0x1A102200u
#define UART_TX 0x1A102210u
#define UART_SETUP 0x1A102224u
#define EVT_UART_RX 8
#define EVT_UART_TX 9
#define DIV 49 /* bit time 50 FC cycles at 50 MHz: 1 Mbaud */

static volatile uint32_t soc_events;

void sdk_irq(uint32_t mcause)
{
    CHECK(mcause == (0x80000000u | FC_EVT_SOC), 50);
    uint32_t v = REG(FC_SOC_FIFO);
    REG(FC_EU_BUFFER_CLEAR) = 1u << FC_EVT_SOC;
    if (v >> 31) soc_events |= 1u << (v & 31);
}

static void uart(uint32_t ch, const void *l2, uint32_t size)
{
    unsigned event = ch == UART_RX ? EVT_UART_RX : EVT_UART_TX;
    REG(ch + 0x0) = (uint32_t)(uintptr_t)l2;
    REG(ch + 0x4) = size;
    REG(ch + 0x8) = 1u << 4;
    sdk_wait_flag(&soc_events, 1u << event);
    soc_events &= ~(1u << event);
}

static char line[80] __attribute__((aligned(4)));
static char out[96] __attribute__((aligned(4)));
static uint8_t c __attribute__((aligned(4)));

int main(void)
{
    sdk_set_handler(FC_EVT_SOC);
    sdk_unmask(FC_EVT_SOC);
    irq_enable();
    REG(0x1A102780u) = 1u << 4;                            /* UART clock */
    REG(UART_SETUP) = (DIV << 16) | (1u << 9) | (1u << 8) | (3u << 1); /* divider, RX/TX on, 8 bits */

    uint32_t t0 = gap8_mcycle();
    uart(UART_RX, &c, 1);
    uint32_t d = gap8_mcycle() - t0;
    CHECK(d >= 10 * (DIV + 1) && d <= 10 * (DIV + 1) + 300, 1);
    printf("first byte after 10 bit times\n");
    unsigned n = 0, lines = 0;
    for (;;) {
        if (c == '\n') {
            line[n] = 0;
            if (strcmp(line, "quit") == 0)
                break;
            unsigned k = (unsigned)strlen("echo: ");
            memcpy(out, "echo: ", k);
            memcpy(out + k, line, n);
            out[k + n] = '\n';
            uart(UART_TX, out, k + n + 1);
            lines++;
            n = 0;
        } else if (n < sizeof line - 1) {
            line[n++] = (char)c;
        }
        uart(UART_RX, &c, 1);
    }
    printf("%u lines echoed, then quit\n", lines);
    return 0;
}
