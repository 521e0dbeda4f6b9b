/* Regions with known cycle counts for the profiler's tests (workloads/profile/profile_tests.cmake):
 * "cold" and "warm" run the same 100 single-cycle instructions (prof_nops.S), "warm" from the
 * instruction cache: exactly 100 cycles, 100 MACs, no stall. "outer" nests both. "warm" is reached
 * through a tail call (prof_nops_tail), for the function profile. */
#include <stdio.h>

#include "gap8_profile.h"

void prof_nops(const char *name);
void prof_nops_tail(const char *name);

int main(void)
{
    gap8_region_begin("outer", 0);
    prof_nops("cold");
    prof_nops_tail("warm");
    gap8_region_end("outer");
    printf("prof_regions done\n");
    return 0;
}
