/* trace_demo_main.c - calls trace_demo (trace_demo.S) once and checks its result: exit 0. */
#include <stdint.h>
#include <stdio.h>

uint32_t trace_demo(volatile uint32_t *buf);

static volatile uint32_t buf[4];

int main(void)
{
    uint32_t r = trace_demo(buf);
    printf("trace_demo %u\n", (unsigned)r);
    return r == 36 ? 0 : 1;
}
