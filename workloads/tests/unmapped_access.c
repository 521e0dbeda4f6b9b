/*
 * unmapped_access.c - loads a word from 0x30000000, where nothing is mapped
 * in the GAP8 memory map.  The simulator must report an error and stop with a
 * failure status (or, if it models a bus-error trap, the runtime's default
 * handler exits with 0x7F).  If the load silently succeeds, main returns 0,
 * which counts as a failure of this test.
 * No output.  Expected exit: "error" (nonzero / simulator error).
 */
#include <stdint.h>

int main(void)
{
    volatile uint32_t *p = (volatile uint32_t *)0x30000000u;
    uint32_t v = *p;
    (void)v;
    return 0;
}
