/*
 * bench_dot.h - the inner product of the cluster benchmarks (cl_compute, cl_dma): the PULP-NN
 * inner-loop shape, 4 int8 lanes per word with pv.sdotsp.b and post-increment loads.
 */
#ifndef BENCH_DOT_H
#define BENCH_DOT_H

#include <stdint.h>

#include "xpulp.h"

/* sum of a[k] * b[k] for k < n (n a multiple of 4; a and b word-aligned). */
static int32_t bench_dot(const int8_t *a, const int8_t *b, int n)
{
    int32_t acc = 0;
    const int8_t *pa = a, *pb = b;
    for (int k = 0; k < n; k += 4) {
        int32_t va = XP_LW_PI(pa, 4);
        int32_t vb = XP_LW_PI(pb, 4);
        acc = __builtin_pulp_sdotsp4(va, vb, acc);
    }
    return acc;
}

#endif
