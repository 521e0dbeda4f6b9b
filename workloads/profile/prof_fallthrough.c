/* The function profile where code falls through from one function symbol into the next
 * (prof_fall.S): 10 calls of prof_fall_a, whose last instruction is followed by prof_fall_b's
 * first. tests/profile_paths_check.py requires the same profile from the fast loop and the traced
 * loop, and prof_fall_a 10 calls and 20 instructions, prof_fall_b none and 20. */
#include <stdio.h>

int prof_fall_a(int x);

int main(void)
{
    int x = 0;
    for (int i = 0; i < 10; i++)
        x = prof_fall_a(x);
    printf("prof_fallthrough %d\n", x);
    return x == 60 ? 0 : 1;
}
