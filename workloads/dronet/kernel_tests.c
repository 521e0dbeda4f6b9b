/*
 * kernel_tests.c - the Dronet kernels (kernels.c) on small shapes, on the 8-core cluster, checked
 * against the host reference: the program prints one checksum line per case ("kernel NAME
 * checksum 0x........") and `dronet_ref --kernel-tests` prints the lines its own (independent,
 * scalar) conv / maxpool / add / linear give on the same generated data; the ctest
 * dronet.kernels compares them.
 *
 * Test data: a 32-bit LCG (x = 1664525 x + 1013904223) seeded per case, in the order documented
 * in tools/dronet/dronet_ref.cpp (kernel_tests): activations uint8 (top byte), weights int8 in
 * [-64, 63] (NEMO's 7-bit weights), kappa 1024 + (x >> 18), lambda (int32)x >> 4.
 * The shapes cover odd channel counts, K mod 4 tails, border tiles (padding on some sides only),
 * a 1-row tile, a 7-row tile on 8 cores, odd pixel counts per core, channel tiles that are not a
 * multiple of 4 for the max pool, add lengths that do not split evenly, and the linear layer.
 */
#include <stdint.h>
#include <stdio.h>

#include "dronet_model.h"
#include "gap8_cluster.h"
#include "kernels.h"

typedef struct {
    const char *name;
    int xh, xw, cin, pt, pb, pl, pr, k, s, cout;
} conv_case_t;

static const conv_case_t convs[] = {
    {"conv_cin3_k3_tail3", 5, 6, 3, 1, 1, 1, 1, 3, 1, 8},  /* K = 27, 5 rows on 8 cores */
    {"conv_cin1_k5_s2", 9, 9, 1, 2, 2, 2, 2, 5, 2, 4},     /* layer 0's shape, K = 25 */
    {"conv_1row_top_border", 2, 7, 32, 1, 0, 1, 1, 3, 2, 4}, /* one output row: one core */
    {"conv_7rows_8cores", 7, 7, 8, 1, 1, 1, 1, 3, 1, 12},  /* 7 rows, 3 channel quads */
    {"conv_k1_s2_odd", 6, 5, 5, 0, 0, 0, 0, 1, 2, 4},      /* K = 5, 3 pixels per core (4x1 tail) */
    {"conv_corner_tile", 4, 5, 4, 1, 0, 1, 0, 3, 1, 4},    /* padding top/left only */
};
typedef struct {
    const char *name;
    int h, w, c;
} pool_case_t;
static const pool_case_t pools[] = {
    {"maxpool_c31", 4, 6, 31}, {"maxpool_c1", 2, 2, 1}, {"maxpool_c8", 6, 4, 8}, {"maxpool_16rows_c3", 16, 2, 3}};
static const int adds[] = {100, 784};
static const int linears[][2] = {{64, 2}, {36, 1}};
#define NCASES (6 + 4 + 2 + 2)

static uint32_t results[NCASES];
static const char *names[NCASES];

static uint8_t x[2048] __attribute__((aligned(8))) GAP8_L1_BSS;
static uint8_t x2[1024] __attribute__((aligned(8))) GAP8_L1_BSS;
static int8_t w[4096] __attribute__((aligned(8))) GAP8_L1_BSS;
static int64_t kl[32] GAP8_L1_BSS;
static uint8_t y[2048] __attribute__((aligned(8))) GAP8_L1_BSS;
static uint8_t im2col[NCORES * 2 * 288] __attribute__((aligned(8))) GAP8_L1_BSS;

static uint32_t rng;
static uint32_t next(void) { return rng = rng * 1664525u + 1013904223u; }
static uint8_t gen_u8(void) { return (uint8_t)(next() >> 24); }
static int8_t gen_s8(void) { return (int8_t)((int8_t)(next() >> 24) >> 1); }

static uint32_t checksum(const uint8_t *p, int n)
{
    uint32_t s = 0;
    for (int i = 0; i < n; ++i) s += p[i] * (((uint32_t)i * 2654435761u) | 1u);
    return s;
}

static uint32_t checksum32(const int32_t *p, int n)
{
    uint32_t s = 0;
    for (int i = 0; i < n; ++i) s += (uint32_t)p[i] * (((uint32_t)i * 2654435761u) | 1u);
    return s;
}

static void tests(void *arg)
{
    (void)arg;
    const int core = (int)gap8_core_id();
    int c = 0;
    for (unsigned i = 0; i < sizeof convs / sizeof convs[0]; ++i, ++c) {
        const conv_case_t *t = &convs[i];
        const int kk = t->k * t->k * t->cin, k4 = (kk + 3) & ~3;
        const int yh = (t->xh + t->pt + t->pb - t->k) / t->s + 1, yw = (t->xw + t->pl + t->pr - t->k) / t->s + 1;
        if (core == 0) {
            rng = 12345u + 1000u * (uint32_t)c;
            for (int j = 0; j < t->xh * t->xw * t->cin; ++j) x[j] = gen_u8();
            for (int co = 0; co < t->cout; ++co)
                for (int j = 0; j < k4; ++j) w[co * k4 + j] = j < kk ? gen_s8() : 0;
            for (int co = 0; co < t->cout; ++co) kl[co] = 1024 + (next() >> 18);
            for (int co = 0; co < t->cout; ++co) kl[t->cout + co] = (int32_t)next() >> 4;
            for (int j = 0; j < NCORES * 2 * k4; ++j) im2col[j] = 0;
        }
        gap8_team_barrier();
        conv_tile_t ct = {x, t->xh, t->xw, t->cin, t->pt, t->pb, t->pl, t->pr, w, t->k, t->s, k4, t->cout,
                          kl, kl + t->cout, DRONET_REQ_SHIFT, y, yh, yw, im2col};
        conv_ho_parallel(&ct);
        if (core == 0) names[c] = t->name, results[c] = checksum(y, yh * yw * t->cout);
    }
    for (unsigned i = 0; i < sizeof pools / sizeof pools[0]; ++i, ++c) {
        const pool_case_t *t = &pools[i];
        if (core == 0) {
            rng = 12345u + 1000u * (uint32_t)c;
            for (int j = 0; j < t->h * t->w * t->c; ++j) x[j] = gen_u8();
        }
        gap8_team_barrier();
        maxpool2_parallel(x, t->h, t->w, t->c, y);
        if (core == 0) names[c] = t->name, results[c] = checksum(y, (t->h / 2) * (t->w / 2) * t->c);
    }
    for (unsigned i = 0; i < sizeof adds / sizeof adds[0]; ++i, ++c) {
        const int n = adds[i];
        if (core == 0) {
            rng = 12345u + 1000u * (uint32_t)c;
            for (int j = 0; j < n; ++j) x[j] = gen_u8();
            for (int j = 0; j < n; ++j) x2[j] = gen_u8();
        }
        gap8_team_barrier();
        add_parallel(x, x2, y, n, DRONET_ADD_MUL1, DRONET_ADD_MUL2, DRONET_ADD_SHIFT);
        if (core == 0) names[c] = i ? "add_784" : "add_100", results[c] = checksum(y, n);
    }
    for (unsigned i = 0; i < sizeof linears / sizeof linears[0]; ++i, ++c) {
        const int n = linears[i][0], nout = linears[i][1];
        if (core == 0) {
            rng = 12345u + 1000u * (uint32_t)c;
            for (int j = 0; j < n; ++j) x[j] = gen_u8();
            for (int j = 0; j < nout * n; ++j) w[j] = gen_s8();
        }
        gap8_team_barrier();
        linear_out32_parallel(x, w, n, nout, (int32_t *)y);
        if (core == 0) names[c] = i ? "linear_36x1" : "linear_64x2", results[c] = checksum32((const int32_t *)y, nout);
    }
}

static int cluster_main(void *arg)
{
    gap8_team_fork(NCORES, tests, arg);
    return 0;
}

int main(void)
{
    gap8_cluster_start(NCORES);
    gap8_cluster_call(cluster_main, 0);
    for (int c = 0; c < NCASES; ++c) printf("kernel %s checksum 0x%08lx\n", names[c], (unsigned long)results[c]);
    return 0;
}
