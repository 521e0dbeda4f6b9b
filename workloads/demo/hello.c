/*
 * hello.c - first program for the GAP8 fabric controller.
 *
 * Prints the hart id read from mhartid, does a little arithmetic (including a
 * variable kept in the FC TCDM) and exits with status 0.
 */
#include <stdio.h>
#include <stdint.h>

#include "gap8.h"

/* Initialised data placed in the FC TCDM (0x1B000000), loaded by the ELF loader. */
static volatile uint32_t tcdm_counter GAP8_FC_TCDM = 1000;

static uint32_t sum_of_squares(uint32_t n)
{
    uint32_t s = 0;
    for (uint32_t i = 1; i <= n; i++)
        s += i * i;
    return s;
}

static uint32_t fib(uint32_t n)
{
    uint32_t a = 0, b = 1;
    while (n--) {
        uint32_t t = a + b;
        a = b;
        b = t;
    }
    return a;
}

int main(void)
{
    uint32_t id = gap8_hartid();

    printf("Hello from the GAP8 fabric controller (hartid 0x%03x)\n", (unsigned)id);
    printf("cluster %u, core %u\n", (unsigned)((id >> 5) & 0x3f), (unsigned)(id & 0xf));
    printf("sum of squares 1..100 = %u\n", (unsigned)sum_of_squares(100));
    printf("fib(40) = %u\n", (unsigned)fib(40));

    for (int i = 0; i < 10; i++)
        tcdm_counter += (uint32_t)i;
    printf("FC TCDM counter = %u\n", (unsigned)tcdm_counter);
    return 0;
}
