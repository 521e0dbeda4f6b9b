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

/* pulp_nn_im2col_u8_to_u8 / pulp_nn_zero_mem: n bytes as n/4 word moves (misaligned when the
 * addresses are) in a hardware loop, then the n % 4 leftover bytes. */
static inline void copy_any(uint8_t *dst, const uint8_t *src, int n)
{
    copy_words((uint32_t *)dst, (const uint32_t *)src, (uint32_t)n >> 2);
    for (int i = n & ~3; i < n; ++i) dst[i] = src[i];
}

static inline void zero_any(uint8_t *dst, int n)
{
    const int nw = n >> 2;
    if (nw) {
        uint8_t *d = dst;
        __asm__ volatile(XP_HWLOOP_BEGIN
                         XP_LP_SETUP(0, "%[n]", "1f")
                         "1: " XP_I_SW_PI("zero", "4", "%[d]")
                         XP_HWLOOP_END
                         : [d] "+r"(d)
                         : [n] "r"(nw)
                         : "memory");
    }
    for (int i = n & ~3; i < n; ++i) dst[i] = 0;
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
    for (int ky = 0; ky < k; ++ky, col += run) {
        int iy = oy * t->stride + ky - t->pt;
        if (iy < 0 || iy >= t->xh) {
            zero_any(col, run);
            continue;
        }
        int ix0 = ox * t->stride - t->pl;
        const uint8_t *src = t->x + (iy * t->xw + ix0) * cin;
        if (ix0 >= 0 && ix0 + k <= t->xw) {
            copy_any(col, src, run); /* the interior: one contiguous run per kernel row */
        } else {
            for (int kx = 0; kx < k; ++kx) {
                int ix = ix0 + kx;
                if (ix < 0 || ix >= t->xw) zero_any(col + kx * cin, cin);
                else copy_any(col + kx * cin, src + kx * cin, cin);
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

/* pulp_nn_compare_and_replace_if_larger: base[i] = max(base[i], cmp[i]) over n bytes, four at a
 * time with pv.maxu.b (word accesses, misaligned when the channel count is not a multiple of 4),
 * then the n % 4 leftover bytes. */
static inline void max_in_place(uint8_t *base, const uint8_t *cmp, int n)
{
    const int nw = n >> 2;
    if (nw) {
        uint8_t *b = base;
        const uint8_t *c = cmp;
        __asm__ volatile(XP_HWLOOP_BEGIN
                         XP_LP_SETUP(0, "%[n]", "1f")
                         XP_I_LW_PI("t0", "4", "%[c]")
                         "lw t1, 0(%[b])\n"
                         XP_I_MAXU_B("t1", "t1", "t0")
                         "1: " XP_I_SW_PI("t1", "4", "%[b]")
                         XP_HWLOOP_END
                         : [b] "+r"(b), [c] "+r"(c)
                         : [n] "r"(nw)
                         : "t0", "t1", "memory");
    }
    for (int i = n & ~3; i < n; ++i)
        if (base[i] < cmp[i]) base[i] = cmp[i];
}

void maxpool2_parallel(uint8_t *in, int h, int w, int c, uint8_t *out)
{
    const int core = (int)gap8_core_id(), ow = w / 2, oh = h / 2;
    /* Pass 1, along x, in place: input rows split across the cores; pixel x of row y becomes the
     * max of input pixels 2x and 2x+1. */
    int chunk = (h + NCORES - 1) / NCORES, r0 = core * chunk, r1 = r0 + chunk > h ? h : r0 + chunk;
    for (int y = r0; y < r1; ++y)
        for (int x = 0; x < ow; ++x) {
            uint8_t *target = in + (y * w + x) * c;
            const uint8_t *win = in + (y * w + 2 * x) * c;
            copy_any(target, win, c);
            max_in_place(target, win + c, c);
        }
    gap8_team_barrier();
    /* Pass 2, along y: output rows split across the cores. */
    chunk = (oh + NCORES - 1) / NCORES, r0 = core * chunk, r1 = r0 + chunk > oh ? oh : r0 + chunk;
    for (int y = r0; y < r1; ++y) {
        uint8_t *target = out + y * ow * c;
        const uint8_t *row = in + (2 * y) * w * c;
        copy_any(target, row, ow * c);
        max_in_place(target, row + w * c, ow * c);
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
