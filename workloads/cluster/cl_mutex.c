/*
 * cl_mutex.c - 8 cores each add 1 to a shared L1 counter INCS times, first
 * under the event unit's hardware mutex (p.elw on demux 0xC0 locks, a store
 * unlocks), then under a test-and-set spin lock (loads from L1 + 1 MB).
 * The read-modify-write is split by a few instructions so that an unlocked
 * version would lose updates. Expected total 8 * INCS both times.
 * Exit 0, 1: mutex total wrong, 2: test-and-set total wrong, 3: the lock
 * word is not free afterwards.
 */
#include <stdio.h>

#include "gap8_cluster.h"

#define INCS 1000u

static volatile uint32_t counter GAP8_L1_BSS;
static volatile uint32_t tas_word GAP8_L1_BSS;

static inline void slow_increment(void)
{
    uint32_t v = counter;
    __asm__ volatile("nop\n\tnop\n\tnop");
    counter = v + 1;
}

static void with_mutex(void *arg)
{
    (void)arg;
    for (uint32_t i = 0; i < INCS; i++) {
        gap8_mutex_lock();
        slow_increment();
        gap8_mutex_unlock();
    }
}

static void with_tas(void *arg)
{
    (void)arg;
    for (uint32_t i = 0; i < INCS; i++) {
        gap8_tas_lock(&tas_word);
        slow_increment();
        gap8_tas_unlock(&tas_word);
    }
}

static int run(void *arg)
{
    counter = 0;
    gap8_team_fork(8, (void (*)(void *))arg, 0);
    return (int)counter;
}

int main(void)
{
    gap8_cluster_start(8);
    uint32_t m = (uint32_t)gap8_cluster_call(run, (void *)with_mutex);
    printf("hardware mutex: counter %u (expected %u)\n", (unsigned)m, 8 * INCS);
    uint32_t t = (uint32_t)gap8_cluster_call(run, (void *)with_tas);
    printf("test-and-set lock: counter %u (expected %u), lock word 0x%08x\n", (unsigned)t,
           8 * INCS, (unsigned)tas_word);
    if (m != 8 * INCS)
        return 1;
    if (t != 8 * INCS)
        return 2;
    return tas_word == 0 ? 0 : 3;
}
