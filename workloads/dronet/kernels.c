/*
 * kernels.c - PULP-NN style kernels (pulp_nn_conv_Ho_parallel with the 4x2 matmul, maxpool with
 * pv.maxu.b, add, linear_out_32) for the Dronet program. See kernels.h.
 */
#include "kernels.h"

#include "gap8_cluster.h"
#include "xpulp.h"

/* Word copy with post-increment load/store in a hardware loop (2 instructions per word). */
static inline void copy_words(uint32_t *dst, const uint32_t *src, uint32_t nwords)
{
    if (!nwords) return;
    __asm__ volatile(XP_HWLOOP_BEGIN
                     XP_LP_SETUP(0, "%[n]", "1f")
                     XP_I_LW_PI("t0", "4", "%[s]")
                     "1: " XP_I_SW_PI("t0", "4", "%[d]")
                     XP_HWLOOP_END
                     : [s] "+r"(src), [d] "+r"(dst)
                     : [n] "r"(nwords)
                     : "t0", "memory");
}

static inline void copy_bytes(uint8_t *dst, const uint8_t *src, int n)
{
    for (int i = 0; i < n; ++i) dst[i] = src[i];
}

static inline void zero_words(uint32_t *dst, uint32_t nwords)
{
    for (uint32_t i = 0; i < nwords; ++i) dst[i] = 0;
}

/* One output channel quadruple x two pixels: 8 accumulators over k4/4 words. */
#define MATMUL_4X2(a0, a1, w0, w1, w2, w3, n, s)                                                         \
    __asm__ volatile(XP_HWLOOP_BEGIN XP_LP_SETUP(0, "%[nn]", "1f")                                       \
                     XP_I_LW_PI("t0", "4", "%[pa0]") XP_I_LW_PI("t1", "4", "%[pa1]")                      \
                     XP_I_LW_PI("t2", "4", "%[pw0]") XP_I_LW_PI("t3", "4", "%[pw1]")                      \
                     XP_I_LW_PI("t4", "4", "%[pw2]") XP_I_LW_PI("t5", "4", "%[pw3]")                      \
                     XP_I_SDOTUSP_B("%[s00]", "t0", "t2") XP_I_SDOTUSP_B("%[s01]", "t1", "t2")            \
                     XP_I_SDOTUSP_B("%[s10]", "t0", "t3") XP_I_SDOTUSP_B("%[s11]", "t1", "t3")            \
                     XP_I_SDOTUSP_B("%[s20]", "t0", "t4") XP_I_SDOTUSP_B("%[s21]", "t1", "t4")            \
                     XP_I_SDOTUSP_B("%[s30]", "t0", "t5") "1: " XP_I_SDOTUSP_B("%[s31]", "t1", "t5")      \
                     XP_HWLOOP_END                                                                       \
                     : [s00] "+r"(s[0]), [s01] "+r"(s[1]), [s10] "+r"(s[2]), [s11] "+r"(s[3]),           \
                       [s20] "+r"(s[4]), [s21] "+r"(s[5]), [s30] "+r"(s[6]), [s31] "+r"(s[7]),           \
                       [pw0] "+r"(w0), [pw1] "+r"(w1), [pw2] "+r"(w2), [pw3] "+r"(w3), [pa0] "+r"(a0),   \
                       [pa1] "+r"(a1)                                                                    \
                     : [nn] "r"(n)                                                                       \
                     : "t0", "t1", "t2", "t3", "t4", "t5", "memory")

static inline uint8_t bn_quant(int32_t acc, int64_t kappa, int64_t lambda, int shift)
{
    int32_t q = (int32_t)((kappa * acc + lambda) >> shift);
    return (uint8_t)__builtin_pulp_clipu_r(q, 255);
}

/* The im2col column of output pixel (oy, ox) of the tile, k4 bytes (tail zeros stay zero). */
static void im2col_pixel(const conv_tile_t *t, int oy, int ox, uint8_t *col)
{
    const int k = t->k, cin = t->cin, run = k * cin;
    const int words = (cin & 3) == 0;
    for (int ky = 0; ky < k; ++ky, col += run) {
        int iy = oy * t->stride + ky - t->pt;
        if (iy < 0 || iy >= t->xh) {
            if (words) zero_words((uint32_t *)col, (uint32_t)run / 4);
            else for (int i = 0; i < run; ++i) col[i] = 0;
            continue;
        }
        int ix0 = ox * t->stride - t->pl;
        const uint8_t *src = t->x + (iy * t->xw + ix0) * cin;
        if (ix0 >= 0 && ix0 + k <= t->xw) {
            if (words) copy_words((uint32_t *)col, (const uint32_t *)src, (uint32_t)run / 4);
            else copy_bytes(col, src, run);
        } else {
            for (int kx = 0; kx < k; ++kx) {
                int ix = ix0 + kx;
                uint8_t *d = col + kx * cin;
                if (ix < 0 || ix >= t->xw) {
                    if (words) zero_words((uint32_t *)d, (uint32_t)cin / 4);
                    else for (int i = 0; i < cin; ++i) d[i] = 0;
                } else if (words) {
                    copy_words((uint32_t *)d, (const uint32_t *)(src + kx * cin), (uint32_t)cin / 4);
                } else {
                    copy_bytes(d, src + kx * cin, cin);
                }
            }
        }
    }
}

void conv_ho_parallel(const conv_tile_t *t)
{
    const int core = (int)gap8_core_id();
    const int chunk = (t->yh >> 3) + ((t->yh & 7) != 0);
    const int r0 = core * chunk, r1 = r0 + chunk > t->yh ? t->yh : r0 + chunk;
    const int k4 = t->k4, cout = t->cout, nw = k4 / 4;
    uint8_t *colA = t->im2col + core * 2 * k4, *colB = colA + k4;
    const int npix = (r1 > r0 ? r1 - r0 : 0) * t->yw;
    uint8_t *yp = t->y + r0 * t->yw * cout;
    for (int p = 0; p < npix; p += 2) {
        const int oy = r0 + p / t->yw, ox = p % t->yw;
        im2col_pixel(t, oy, ox, colA);
        if (p + 1 < npix) {
            const int oy1 = r0 + (p + 1) / t->yw, ox1 = (p + 1) % t->yw;
            im2col_pixel(t, oy1, ox1, colB);
            const int8_t *w = t->w;
            for (int co = 0; co < cout; co += 4, w += 4 * k4) {
                int32_t s[8] = {0, 0, 0, 0, 0, 0, 0, 0};
                const uint8_t *a0 = colA, *a1 = colB;
                const int8_t *w0 = w, *w1 = w + k4, *w2 = w + 2 * k4, *w3 = w + 3 * k4;
                MATMUL_4X2(a0, a1, w0, w1, w2, w3, nw, s);
                for (int i = 0; i < 4; ++i) {
                    yp[co + i] = bn_quant(s[2 * i], t->kappa[co + i], t->lambda[co + i], t->shift);
                    yp[cout + co + i] = bn_quant(s[2 * i + 1], t->kappa[co + i], t->lambda[co + i], t->shift);
                }
            }
            yp += 2 * cout;
        } else {
            /* Odd pixel: 4x1. */
            const int8_t *w = t->w;
            for (int co = 0; co < cout; co += 4, w += 4 * k4) {
                int32_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
                const uint32_t *a = (const uint32_t *)colA;
                const uint32_t *q0 = (const uint32_t *)w, *q1 = (const uint32_t *)(w + k4),
                               *q2 = (const uint32_t *)(w + 2 * k4), *q3 = (const uint32_t *)(w + 3 * k4);
                for (int i = 0; i < nw; ++i) {
                    uint32_t av = a[i];
                    s0 = __builtin_pulp_sdotusp4(av, q0[i], s0);
                    s1 = __builtin_pulp_sdotusp4(av, q1[i], s1);
                    s2 = __builtin_pulp_sdotusp4(av, q2[i], s2);
                    s3 = __builtin_pulp_sdotusp4(av, q3[i], s3);
                }
                yp[co + 0] = bn_quant(s0, t->kappa[co + 0], t->lambda[co + 0], t->shift);
                yp[co + 1] = bn_quant(s1, t->kappa[co + 1], t->lambda[co + 1], t->shift);
                yp[co + 2] = bn_quant(s2, t->kappa[co + 2], t->lambda[co + 2], t->shift);
                yp[co + 3] = bn_quant(s3, t->kappa[co + 3], t->lambda[co + 3], t->shift);
            }
            yp += cout;
        }
    }
    gap8_team_barrier();
}

void maxpool2_parallel(const uint8_t *in, int h, int w, int c, uint8_t *out)
{
    const int oh = h / 2, ow = w / 2, cw = c / 4;
    const int chunk = (oh + NCORES - 1) / NCORES, core = (int)gap8_core_id();
    const int r0 = core * chunk, r1 = r0 + chunk > oh ? oh : r0 + chunk;
    if ((c & 3) == 0) {
        for (int y = r0; y < r1; ++y) {
            const uint32_t *a = (const uint32_t *)(in + (2 * y) * w * c);
            const uint32_t *b = (const uint32_t *)(in + (2 * y + 1) * w * c);
            uint32_t *o = (uint32_t *)(out + y * ow * c);
            for (int x = 0; x < ow; ++x, a += 2 * cw, b += 2 * cw, o += cw)
                for (int i = 0; i < cw; ++i) {
                    v4u m = __builtin_pulp_maxu4(a[i], a[cw + i]);
                    m = __builtin_pulp_maxu4(m, b[i]);
                    o[i] = (uint32_t)__builtin_pulp_maxu4(m, b[cw + i]);
                }
        }
    } else {
        /* Channel tiles that are not a multiple of 4 (layer 1's 31 + 1): byte compares. */
        for (int y = r0; y < r1; ++y) {
            const uint8_t *a = in + (2 * y) * w * c, *b = a + w * c;
            uint8_t *o = out + y * ow * c;
            for (int x = 0; x < ow; ++x, a += 2 * c, b += 2 * c, o += c)
                for (int i = 0; i < c; ++i) {
                    uint8_t m = a[i] > a[c + i] ? a[i] : a[c + i];
                    m = m > b[i] ? m : b[i];
                    o[i] = m > b[c + i] ? m : b[c + i];
                }
        }
    }
    gap8_team_barrier();
}

void add_parallel(const uint8_t *a, const uint8_t *b, uint8_t *out, int n, int m1, int m2, int shift)
{
    const int chunk = ((n + NCORES - 1) / NCORES + 3) & ~3, core = (int)gap8_core_id();
    const int s = core * chunk, e = s + chunk > n ? n : s + chunk;
    for (int i = s; i < e; ++i) out[i] = (uint8_t)__builtin_pulp_clipu_r((a[i] * m1 + b[i] * m2) >> shift, 255);
    gap8_team_barrier();
}

void linear_out32_parallel(const uint8_t *x, const int8_t *w, int n, int nout, int32_t *out)
{
    const int core = (int)gap8_core_id();
    if (core < nout) {
        const uint8_t *pa = x;
        const int8_t *pw = w + core * n;
        int32_t s = 0;
        __asm__ volatile(XP_HWLOOP_BEGIN XP_LP_SETUP(0, "%[nn]", "1f")
                         XP_I_LW_PI("t0", "4", "%[pa]") XP_I_LW_PI("t1", "4", "%[pw]")
                         "1: " XP_I_SDOTUSP_B("%[s]", "t0", "t1")
                         XP_HWLOOP_END
                         : [s] "+r"(s), [pa] "+r"(pa), [pw] "+r"(pw)
                         : [nn] "r"(n / 4)
                         : "t0", "t1", "memory");
        out[core] = s;
    }
    gap8_team_barrier();
}

uint32_t checksum_rows(const uint8_t *p, int nrows, int row_bytes, int src_stride, uint32_t idx0, uint32_t idx_stride)
{
    uint32_t sum = 0;
    for (int r = (int)gap8_core_id(); r < nrows; r += NCORES) {
        const uint8_t *q = p + r * src_stride;
        uint32_t m = (idx0 + (uint32_t)r * idx_stride) * 2654435761u;
        for (int i = 0; i < row_bytes; ++i, m += 2654435761u) sum += q[i] * (m | 1u);
    }
    return sum;
}
