/*
 * cl_barrier.c - hardware barrier 0 across teams of 2, 4 and 8 cores,
 * ITERS times each.
 *
 * Iteration i of core c: increment the shared counter (hardware mutex),
 * write arrived[c] = i + 1, barrier; now every team member must have
 * arrived: counter == n * (i + 1) and arrived[j] == i + 1 for every j
 * (nobody passed the barrier early, nobody is a whole iteration ahead);
 * barrier again so nobody starts iteration i + 1 before all have checked.
 * Cores outside the team must not have run (their slot stays 0).
 * Exit 0, or 1: counter wrong after a barrier, 2: a core's arrival count
 * wrong, 3: a core outside the team ran.
 */
#include <stdio.h>

#include "gap8_cluster.h"

#define ITERS 200u

static volatile uint32_t counter GAP8_L1_BSS;
static volatile uint32_t arrived[8] GAP8_L1_BSS;
static volatile uint32_t team_n GAP8_L1_BSS;
static volatile uint32_t failures GAP8_L1_BSS;
static volatile uint32_t fail_code GAP8_L1_BSS;

static void fail(uint32_t code)
{
    gap8_mutex_lock();
    if (failures++ == 0)
        fail_code = code;
    gap8_mutex_unlock();
}

static void barrier_loop(void *arg)
{
    (void)arg;
    uint32_t c = gap8_core_id();
    uint32_t n = team_n;
    for (uint32_t i = 0; i < ITERS; i++) {
        gap8_mutex_lock();
        counter = counter + 1;
        gap8_mutex_unlock();
        arrived[c] = i + 1;
        gap8_team_barrier();
        if (counter != n * (i + 1))
            fail(1);
        for (uint32_t j = 0; j < n; j++)
            if (arrived[j] != i + 1)
                fail(2);
        gap8_team_barrier();
    }
}

static int run_team(void *arg)
{
    uint32_t n = (uint32_t)arg;
    counter = 0;
    for (unsigned j = 0; j < 8; j++)
        arrived[j] = 0;
    team_n = n;
    gap8_team_fork(n, barrier_loop, 0);
    for (uint32_t j = n; j < 8; j++)
        if (arrived[j] != 0)
            fail(3);
    return (int)counter;
}

int main(void)
{
    static const uint32_t teams[3] = {2, 4, 8};
    gap8_cluster_start(8);
    for (unsigned t = 0; t < 3; t++) {
        uint32_t n = teams[t];
        uint32_t count = (uint32_t)gap8_cluster_call(run_team, (void *)n);
        printf("%u cores: %u barriers x 2, counter %u (expected %u)\n", (unsigned)n,
               (unsigned)ITERS, (unsigned)count, (unsigned)(n * ITERS));
        if (count != n * ITERS && failures == 0)
            return 1;
    }
    printf("failed checks: %u\n", (unsigned)failures);
    return failures ? (int)fail_code : 0;
}
