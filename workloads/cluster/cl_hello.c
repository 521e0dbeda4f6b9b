/*
 * cl_hello.c - the FC starts the cluster and offloads a function to core 0,
 * which forks it on the 8 cores; each core writes its id into an L1 array
 * and core 0 prints one line (cluster cores can print). The FC prints the
 * array and checks it. Exit 0, or 1 + the first wrong index.
 */
#include <stdio.h>

#include "gap8_cluster.h"

static volatile uint32_t ids[8] GAP8_L1_BSS;

static void write_id(void *arg)
{
    volatile uint32_t *a = arg;
    a[gap8_core_id()] = 0x100u | gap8_hartid();
}

static int offloaded(void *arg)
{
    printf("cluster core %u (hartid 0x%03x): forking on %u cores\n", (unsigned)gap8_core_id(),
           (unsigned)gap8_hartid(), gap8_nb_cores());
    gap8_team_fork(8, write_id, arg);
    return 42;
}

int main(void)
{
    gap8_cluster_start(8);
    int r = gap8_cluster_call(offloaded, (void *)ids);
    printf("FC: cluster call returned %d\n", r);
    int bad = 0;
    for (unsigned i = 0; i < 8; i++) {
        printf("ids[%u] = 0x%03x\n", i, (unsigned)ids[i]);
        if (ids[i] != (0x100u | i) && !bad)
            bad = 1 + (int)i;
    }
    if (r != 42)
        return 20;
    return bad;
}
