/*
 * cl_deadlock.c - every core waits for an event nobody sends: the FC sleeps
 * in gap8_cluster_call, and the offloaded function forks on the 8 cluster
 * cores, each of which waits for software event 7. gap8sim must stop with
 * exit 71 and list every core's state. If the run goes on, exit 1.
 */
#include <stdio.h>

#include "gap8_cluster.h"

static void wait_forever(void *arg)
{
    (void)arg;
    gap8_evt_wait_clear(1u << 7);
}

static int run(void *arg)
{
    (void)arg;
    gap8_team_fork(8, wait_forever, 0);
    return 0;
}

int main(void)
{
    printf("every core waits for event 7\n");
    gap8_cluster_start(8);
    gap8_cluster_call(run, 0);
    printf("not reached\n");
    return 1;
}
