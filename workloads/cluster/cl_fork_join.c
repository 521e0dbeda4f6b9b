/*
 * cl_fork_join.c - successive team forks with different team sizes and
 * arguments, from one offloaded function and from several offloads.
 *
 * Each fork runs work(arg) on cores 0..n-1: out[core] = base + core * core
 * + n. The master checks after every fork that cores 0..n-1 wrote their
 * value and cores n..7 did not touch their slot (sentinel). The fork only
 * returns after the final barrier, so every write must be visible then.
 * Exit 0, or: 1 wrong result of a team member, 2 a core outside the team ran,
 * 3 wrong return value of an offload.
 */
#include <stdio.h>

#include "gap8_cluster.h"

#define SENTINEL 0xDEADBEEFu

struct job {
    uint32_t base;
    uint32_t n;
    volatile uint32_t out[8];
};

static struct job job GAP8_L1_BSS;
static volatile uint32_t failures GAP8_L1_BSS;
static volatile uint32_t fail_code GAP8_L1_BSS;

static void work(void *arg)
{
    struct job *j = arg;
    uint32_t c = gap8_core_id();
    j->out[c] = j->base + c * c + j->n;
}

static void fail(uint32_t code)
{
    if (failures++ == 0)
        fail_code = code;
}

static void fork_and_check(uint32_t n, uint32_t base)
{
    job.base = base;
    job.n = n;
    for (unsigned i = 0; i < 8; i++)
        job.out[i] = SENTINEL;
    gap8_team_fork(n, work, &job);
    for (uint32_t i = 0; i < 8; i++) {
        if (i < n && job.out[i] != base + i * i + n)
            fail(1);
        if (i >= n && job.out[i] != SENTINEL)
            fail(2);
    }
}

/* Runs on the master: forks with n = 1..8 and back down, 15 forks. */
static int many_forks(void *arg)
{
    uint32_t round = (uint32_t)arg;
    uint32_t sum = 0;
    for (uint32_t n = 1; n <= 8; n++) {
        fork_and_check(n, 1000 * round + 10 * n);
        for (uint32_t i = 0; i < n; i++)
            sum += job.out[i];
    }
    for (uint32_t n = 7; n >= 1; n--) {
        fork_and_check(n, 1000 * round + 100 + n);
        for (uint32_t i = 0; i < n; i++)
            sum += job.out[i];
    }
    return (int)sum;
}

/* The same sums, computed on the FC. */
static uint32_t expected_sum(uint32_t round)
{
    uint32_t sum = 0;
    for (uint32_t n = 1; n <= 8; n++)
        for (uint32_t i = 0; i < n; i++)
            sum += 1000 * round + 10 * n + i * i + n;
    for (uint32_t n = 7; n >= 1; n--)
        for (uint32_t i = 0; i < n; i++)
            sum += 1000 * round + 100 + n + i * i + n;
    return sum;
}

int main(void)
{
    gap8_cluster_start(8);
    int bad_return = 0;
    for (uint32_t round = 1; round <= 3; round++) {
        uint32_t got = (uint32_t)gap8_cluster_call(many_forks, (void *)round);
        uint32_t want = expected_sum(round);
        printf("offload %u: 15 forks (n = 1..8..1), sum %u, expected %u\n", (unsigned)round,
               (unsigned)got, (unsigned)want);
        if (got != want)
            bad_return = 1;
    }
    printf("failed checks: %u\n", (unsigned)failures);
    if (failures)
        return (int)fail_code;
    return bad_return ? 3 : 0;
}
