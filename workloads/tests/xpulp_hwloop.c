/*
 * xpulp_hwloop.c - the hardware-loop macros of workloads/include/xpulp.h on
 * gap8sim: every setup form (lp.setupi, lp.setup, lp.counti/lp.count with
 * lp.starti and lp.endi), counts 1..N, both loop levels nested (loop 0
 * inner), bodies made of compressed instructions, and a dot product of two
 * int8 vectors with __builtin_pulp_sdotsp4's instruction and post-increment
 * loads inside a hardware loop.  Each result is checked against plain C.
 * Counts of 0 are not used: what the silicon does with them is not
 * documented (gap8sim runs the body once, isa/xpulpv2_hwloop.cpp).
 *
 * Prints one PASS/FAIL line per check and a summary; exit status 0 if all
 * pass, 1 otherwise.  Expected stdout: xpulp_hwloop.expected.
 */
#include <stdint.h>
#include <stdio.h>

#include "xpulp.h"

static int failures;

static void check(const char *name, uint32_t got, uint32_t want)
{
    if (got == want) {
        printf("PASS %s\n", name);
    } else {
        ++failures;
        printf("FAIL %s: got %lu (%#lx), want %lu (%#lx)\n", name, (unsigned long)got, (unsigned long)got,
               (unsigned long)want, (unsigned long)want);
    }
}

/* lp.setup with a register count; a two-instruction body: i += 1, s += 3. */
static uint32_t loop_setup(uint32_t n, uint32_t *s_out)
{
    uint32_t i = 0, s = 0;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(0, "%[n]", "1f")
                     "addi %[i], %[i], 1\n"
                     "1: addi %[s], %[s], 3\n"
                     XP_HWLOOP_END
                     : [i] "+r"(i), [s] "+r"(s)
                     : [n] "r"(n));
    *s_out = s;
    return i;
}

/* lp.setupi with a constant count, loop 1, three-instruction body. */
#define LOOP_SETUPI(COUNT) \
    __extension__({ uint32_t i = 0, s = 0; \
        __asm__ volatile(XP_HWLOOP_BEGIN \
                         XP_LP_SETUPI(1, "%[c]", "1f") \
                         "addi %[i], %[i], 1\n" \
                         "xori %[s], %[s], 5\n" \
                         "1: addi %[s], %[s], 1\n" \
                         XP_HWLOOP_END \
                         : [i] "+r"(i), [s] "+r"(s) : [c] "i"(COUNT)); \
        i * 0x10000u + (s & 0xffff); })
static uint32_t model_setupi(uint32_t count)
{
    uint32_t i = 0, s = 0;
    for (uint32_t k = 0; k < count; ++k) { i += 1; s ^= 5; s += 1; }
    return i * 0x10000u + (s & 0xffff);
}

/* lp.counti + lp.starti + lp.endi, with one instruction between the setup and the body start. */
static uint32_t loop_counti(uint32_t *pre_out)
{
    uint32_t i = 0, pre = 0;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_STARTI(0, "2f")
                     XP_LP_ENDI(0, "3f")
                     XP_LP_COUNTI(0, "9")
                     "addi %[p], %[p], 1\n"     /* runs once: not in the body */
                     "2: addi %[i], %[i], 2\n"
                     "3: addi %[i], %[i], -1\n"
                     XP_HWLOOP_END
                     : [i] "+r"(i), [p] "+r"(pre));
    *pre_out = pre;
    return i;
}

/* lp.count (register) + lp.starti + lp.endi on loop 1. */
static uint32_t loop_count(uint32_t n)
{
    uint32_t i = 0;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_COUNT(1, "%[n]")
                     XP_LP_STARTI(1, "2f")
                     XP_LP_ENDI(1, "3f")
                     "2: addi %[i], %[i], 3\n"
                     "3: addi %[i], %[i], 4\n"
                     XP_HWLOOP_END
                     : [i] "+r"(i)
                     : [n] "r"(n));
    return i;
}

/* Nested: loop 1 (outer, count in a register) around loop 0 (inner, lp.setupi), with outer-body
 * instructions before and after the inner loop.  The outer loop ends after the inner one. */
static uint32_t loop_nested(uint32_t outer, uint32_t *inner_out, uint32_t *after_out)
{
    uint32_t before = 0, inner = 0, after = 0;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(1, "%[o]", "2f")
                     "addi %[b], %[b], 1\n"
                     XP_LP_SETUPI(0, "5", "1f")
                     "addi %[in], %[in], 1\n"
                     "1: addi %[in], %[in], 1\n"
                     "addi %[a], %[a], 1\n"
                     "2: addi %[a], %[a], 1\n"
                     XP_HWLOOP_END
                     : [b] "+r"(before), [in] "+r"(inner), [a] "+r"(after)
                     : [o] "r"(outer));
    *inner_out = inner;
    *after_out = after;
    return before;
}

/* A body of compressed instructions only (fixed registers so c.* forms exist), ending on one. */
static uint32_t loop_compressed(uint32_t n)
{
    register uint32_t x asm("a0") = 0;
    register uint32_t y asm("a1") = 1;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(0, "%[n]", "1f")
                     "c.addi a0, 3\n"
                     "c.add a0, a1\n"
                     "c.slli a1, 1\n"
                     "1: c.addi a0, -1\n"
                     XP_HWLOOP_END
                     : "+r"(x), "+r"(y)
                     : [n] "r"(n));
    return x ^ y;
}
static uint32_t model_compressed(uint32_t n)
{
    uint32_t x = 0, y = 1;
    for (uint32_t k = 0; k < n; ++k) { x += 3; x += y; y <<= 1; x -= 1; }
    return x ^ y;
}

/* Dot product of two int8 vectors, nwords words each: p.lw post-increment + pv.sdotsp.b. */
static int32_t dot_hwloop(const int8_t *a, const int8_t *b, uint32_t nwords)
{
    int32_t acc = 0;
    uint32_t t0, t1;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(0, "%[n]", "1f")
                     XP_I_LW_PI("%[t0]", "4", "%[a]")
                     XP_I_LW_PI("%[t1]", "4", "%[b]")
                     "1: " XP_I_SDOTSP_B("%[acc]", "%[t0]", "%[t1]")
                     XP_HWLOOP_END
                     : [acc] "+r"(acc), [a] "+r"(a), [b] "+r"(b), [t0] "=&r"(t0), [t1] "=&r"(t1)
                     : [n] "r"(nwords)
                     : "memory");
    return acc;
}

#define VLEN 64
static int8_t va[VLEN] __attribute__((aligned(4)));
static int8_t vb[VLEN] __attribute__((aligned(4)));

int main(void)
{
    char name[64];

    for (uint32_t n = 1; n <= 40; ++n) {
        uint32_t s, i = loop_setup(n, &s);
        snprintf(name, sizeof name, "lp.setup count %lu", (unsigned long)n);
        check(name, i * 1000 + s, n * 1000 + 3 * n);
    }
    check("lp.setupi count 1", LOOP_SETUPI(1), model_setupi(1));
    check("lp.setupi count 2", LOOP_SETUPI(2), model_setupi(2));
    check("lp.setupi count 3", LOOP_SETUPI(3), model_setupi(3));
    check("lp.setupi count 31", LOOP_SETUPI(31), model_setupi(31));
    check("lp.setupi count 4095", LOOP_SETUPI(4095), model_setupi(4095));
    {
        uint32_t pre, i = loop_counti(&pre);
        check("lp.counti/starti/endi body", i, 9);
        check("lp.counti/starti/endi pre-body once", pre, 1);
    }
    check("lp.count/starti/endi count 1", loop_count(1), 7);
    check("lp.count/starti/endi count 13", loop_count(13), 13 * 7);
    for (uint32_t o = 1; o <= 4; ++o) {
        uint32_t inner, after, before = loop_nested(o, &inner, &after);
        snprintf(name, sizeof name, "nested outer %lu x inner 5", (unsigned long)o);
        check(name, before * 10000 + inner * 100 + after, o * 10000 + o * 10 * 100 + 2 * o);
    }
    check("compressed body count 1", loop_compressed(1), model_compressed(1));
    check("compressed body count 7", loop_compressed(7), model_compressed(7));
    check("compressed body count 20", loop_compressed(20), model_compressed(20));

    /* int8 edge values: -128, 127, 0, -1 and a ramp */
    for (int k = 0; k < VLEN; ++k) {
        va[k] = (int8_t)(k % 5 == 0 ? -128 : k % 5 == 1 ? 127 : (k * 37) & 0xff);
        vb[k] = (int8_t)(k % 3 == 0 ? -128 : k % 3 == 1 ? -1 : 127 - k);
    }
    for (uint32_t nw = 1; nw <= VLEN / 4; nw += 5) {
        int32_t want = 0;
        for (uint32_t k = 0; k < 4 * nw; ++k) want += (int32_t)va[k] * (int32_t)vb[k];
        snprintf(name, sizeof name, "sdotsp4 dot product %lu bytes", (unsigned long)(4 * nw));
        check(name, (uint32_t)dot_hwloop(va, vb, nw), (uint32_t)want);
    }
    printf("%s: %d failure%s\n", failures ? "FAILED" : "ALL PASSED", failures, failures == 1 ? "" : "s");
    return failures ? 1 : 0;
}
