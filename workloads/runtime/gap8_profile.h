/*
 * gap8_profile.h - region markers for gap8sim's profiler.
 *
 * A program marks a region (a layer, a kernel) by storing to gap8sim's virtual-platform profiling
 * window at 0x1A120000 (next to the stdout peripheral at 0x1A110000; like it, it exists only on the
 * simulator). gap8sim makes these stores cost no simulated cycles, so marking a region does not
 * change the cycles measured.
 *
 *   +0x0 REGION_MACS   the MAC count of the next region begun by this core (optional)
 *   +0x4 REGION_BEGIN  value: address of the region's NUL-terminated name (in L2 or a TCDM)
 *   +0x8 REGION_END    value: address of the same name (regions nest; the innermost must end first)
 *
 * Each core (FC or cluster core) has its own region stack. A cluster region is usually begun and
 * ended by core 0 of the team, after a barrier, so that it spans all cores' work.
 */
#ifndef GAP8_PROFILE_H
#define GAP8_PROFILE_H

#include <stdint.h>

#define GAP8_PROFILE_BASE 0x1A120000u
#define GAP8_PROFILE_REGION_MACS (GAP8_PROFILE_BASE + 0x0u)
#define GAP8_PROFILE_REGION_BEGIN (GAP8_PROFILE_BASE + 0x4u)
#define GAP8_PROFILE_REGION_END (GAP8_PROFILE_BASE + 0x8u)

static inline void gap8_region_begin(const char *name, uint32_t macs)
{
    *(volatile uint32_t *)GAP8_PROFILE_REGION_MACS = macs;
    *(volatile uint32_t *)GAP8_PROFILE_REGION_BEGIN = (uint32_t)(uintptr_t)name;
}

static inline void gap8_region_end(const char *name)
{
    *(volatile uint32_t *)GAP8_PROFILE_REGION_END = (uint32_t)(uintptr_t)name;
}

#endif
