/*
 * xpulp_matmul.c - a PULP-NN style 4x2 int8 matmul kernel on gap8sim: per
 * hardware-loop iteration (14 instructions, temporaries t0-t5), 4 weight
 * words (signed int8 x4, one per output channel) and 2 activation words
 * (unsigned uint8 x4, one per im2col column) are read with post-increment loads (p.lw rd, 4(rs1!)), and 8
 * pv.sdotusp.b accumulate activation x weight into 8 int32 sums.  The
 * outputs are requantised as PULP-NN does (shift, then
 * __builtin_pulp_clipu_r(x, 255)).  Sums and outputs are checked against
 * plain C.
 *
 * Prints one PASS/FAIL line per check and a summary; exit status 0 if all
 * pass, 1 otherwise.  Expected stdout: xpulp_matmul.expected.
 */
#include <stdint.h>
#include <stdio.h>

#include "xpulp.h"

#define CH_OUT 8   /* output channels: weight rows */
#define PIXELS 6   /* im2col columns */
#define KMAX 96    /* reduction length in bytes (multiple of 4) */

static int8_t weights[CH_OUT][KMAX] __attribute__((aligned(4)));
static uint8_t im2col[PIXELS][KMAX] __attribute__((aligned(4)));

/* sum[r][c] += im2col[c] . weights[r] over k bytes, for rows r0..r0+3 and columns c0, c0+1. */
static void matmul_4x2(const int8_t *w0, const int8_t *w1, const int8_t *w2, const int8_t *w3,
                       const uint8_t *x0, const uint8_t *x1, uint32_t kwords, int32_t sum[4][2])
{
    int32_t s00 = 0, s01 = 0, s10 = 0, s11 = 0, s20 = 0, s21 = 0, s30 = 0, s31 = 0;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(0, "%[n]", "1f")
                     XP_I_LW_PI("t0", "4", "%[x0]")
                     XP_I_LW_PI("t1", "4", "%[x1]")
                     XP_I_LW_PI("t2", "4", "%[w0]")
                     XP_I_LW_PI("t3", "4", "%[w1]")
                     XP_I_LW_PI("t4", "4", "%[w2]")
                     XP_I_LW_PI("t5", "4", "%[w3]")
                     XP_I_SDOTUSP_B("%[s00]", "t0", "t2")
                     XP_I_SDOTUSP_B("%[s01]", "t1", "t2")
                     XP_I_SDOTUSP_B("%[s10]", "t0", "t3")
                     XP_I_SDOTUSP_B("%[s11]", "t1", "t3")
                     XP_I_SDOTUSP_B("%[s20]", "t0", "t4")
                     XP_I_SDOTUSP_B("%[s21]", "t1", "t4")
                     XP_I_SDOTUSP_B("%[s30]", "t0", "t5")
                     "1: " XP_I_SDOTUSP_B("%[s31]", "t1", "t5")
                     XP_HWLOOP_END
                     : [s00] "+r"(s00), [s01] "+r"(s01), [s10] "+r"(s10), [s11] "+r"(s11),
                       [s20] "+r"(s20), [s21] "+r"(s21), [s30] "+r"(s30), [s31] "+r"(s31),
                       [w0] "+r"(w0), [w1] "+r"(w1), [w2] "+r"(w2), [w3] "+r"(w3),
                       [x0] "+r"(x0), [x1] "+r"(x1)
                     : [n] "r"(kwords)
                     : "t0", "t1", "t2", "t3", "t4", "t5", "memory");
    sum[0][0] = s00; sum[0][1] = s01; sum[1][0] = s10; sum[1][1] = s11;
    sum[2][0] = s20; sum[2][1] = s21; sum[3][0] = s30; sum[3][1] = s31;
}

static int failures;

static void check(const char *name, int bad, int cases)
{
    if (bad) {
        ++failures;
        printf("FAIL %s: %d of %d values differ\n", name, bad, cases);
    } else {
        printf("PASS %s (%d values)\n", name, cases);
    }
}

static void run(uint32_t k, uint32_t shift)
{
    int bad_sum = 0, bad_out = 0, cases = 0;
    for (int r0 = 0; r0 < CH_OUT; r0 += 4) {
        for (int c0 = 0; c0 < PIXELS; c0 += 2) {
            int32_t sum[4][2];
            matmul_4x2(weights[r0], weights[r0 + 1], weights[r0 + 2], weights[r0 + 3], im2col[c0], im2col[c0 + 1],
                       k / 4, sum);
            for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < 2; ++c) {
                    int32_t want = 0;
                    for (uint32_t i = 0; i < k; ++i) want += (int32_t)im2col[c0 + c][i] * (int32_t)weights[r0 + r][i];
                    int32_t q = want >> shift;
                    uint32_t want_out = q < 0 ? 0u : q > 255 ? 255u : (uint32_t)q;
                    uint32_t got_out = __builtin_pulp_clipu_r(sum[r][c] >> shift, 255);
                    bad_sum += sum[r][c] != want;
                    bad_out += got_out != want_out;
                    ++cases;
                }
            }
        }
    }
    char name[64];
    snprintf(name, sizeof name, "4x2 sums, K=%lu", (unsigned long)k);
    check(name, bad_sum, cases);
    snprintf(name, sizeof name, "4x2 outputs, K=%lu, shift %lu", (unsigned long)k, (unsigned long)shift);
    check(name, bad_out, cases);
}

int main(void)
{
    /* Weights cover -128..127 (with runs of -128 and 127); activations 0..255 (with runs of 255). */
    uint32_t seed = 12345;
    for (int r = 0; r < CH_OUT; ++r)
        for (int i = 0; i < KMAX; ++i) {
            seed = seed * 1103515245u + 12345u;
            weights[r][i] = (int8_t)(r == 1 ? -128 : r == 2 ? 127 : (int)(seed >> 16 & 0xff) - 128);
        }
    for (int c = 0; c < PIXELS; ++c)
        for (int i = 0; i < KMAX; ++i) {
            seed = seed * 1103515245u + 12345u;
            im2col[c][i] = (uint8_t)(c == 3 ? 255 : c == 4 ? (i & 1 ? 255 : 0) : seed >> 16 & 0xff);
        }
    run(4, 0);
    run(32, 8);
    run(KMAX, 10);
    run(64, 14);

    printf("%s: %d failure%s\n", failures ? "FAILED" : "ALL PASSED", failures, failures == 1 ? "" : "s");
    return failures ? 1 : 0;
}
