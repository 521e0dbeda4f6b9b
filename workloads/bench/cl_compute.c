/*
 * cl_compute.c - the 8-core benchmark kernel for gap8sim-bench: every cluster core computes rows
 * of an int8 matrix product out of L1 with pv.sdotsp.b and post-increment loads (the PULP-NN inner
 * loop, here a counted loop with a branch: the compiler emits no hardware loop), all cores reading
 * the same weight matrix, so the TCDM banks see real contention. Repeated REPS times; prints a
 * checksum. Deterministic.
 */
#include <stdint.h>
#include <stdio.h>

#include "gap8_cluster.h"
#include "bench_dot.h"

#ifndef REPS
#define REPS 1200
#endif

/* C[M][N] = A[M][K] * B[N][K]^T, int8 -> int32. Rows of KPAD bytes: the cores' A rows start in
 * different banks, while B is read by every core at once (bank contention, as in a real kernel). */
enum { M = 32, K = 64, KPAD = 68, N = 32 };

static int8_t A[M][KPAD] GAP8_L1_BSS __attribute__((aligned(4)));
static int8_t B[N][KPAD] GAP8_L1_BSS __attribute__((aligned(4)));
static int32_t C[M][N] GAP8_L1_BSS;
static volatile uint32_t sums[8] GAP8_L1_BSS;

static void worker(void *arg)
{
    (void)arg;
    unsigned id = gap8_core_id(), n = gap8_nb_cores();
    uint32_t s = 0;
    for (int r = 0; r < REPS; r++)
        for (unsigned i = id; i < M; i += n)
            for (int j = 0; j < N; j++) {
                int32_t v = bench_dot(A[i], B[j], K) + r;
                C[i][j] = v;
                s = s * 31u + (uint32_t)v;
            }
    sums[id] = s;
}

static int entry(void *arg)
{
    gap8_team_fork(gap8_nb_cores(), worker, arg);
    return 0;
}

int main(void)
{
    for (int i = 0; i < M; i++)
        for (int k = 0; k < K; k++) A[i][k] = (int8_t)((i * 7 + k * 13) % 251 - 125);
    for (int j = 0; j < N; j++)
        for (int k = 0; k < K; k++) B[j][k] = (int8_t)((j * 11 + k * 5) % 241 - 120);
    gap8_cluster_start(8);
    gap8_cluster_call(entry, 0);
    uint32_t total = 0;
    for (int c = 0; c < 8; c++) total ^= sums[c];
    printf("cl_compute: reps %d checksum 0x%08x C[31][31] %d\n", REPS, (unsigned)total, (int)C[31][31]);
    return 0;
}
