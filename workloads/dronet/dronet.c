/*
 * dronet.c - PULP-Dronet V2 (NEMO/DORY integer network, 15 DORY layers) on GAP8.
 *
 * The FC parses the input PGM, starts the cluster and offloads the network; all 8 cluster cores run
 * the layer loop (as DORY's network_run does), core 0 reads the performance counters around each
 * layer (as DORY's --perf_layer does). Weights and activations live in L2; every layer moves tiles
 * to L1 (TOPOLOGY.md tile sizes), runs the PULP-NN style kernels of kernels.c on the tile and moves
 * the output tile back. The moves are done by the cores (copy_rows_parallel/copy_words_parallel),
 * one tile at a time; a DMA version replaces them with double-buffered cluster-DMA transfers.
 *
 * Deviations from DORY, forced by the memory map (no L3 in gap8sim, 512 KB L2 holding the whole
 * 331 KB weight image): layer 0 (conv 5x5) and layer 1 (max pool) are fused per tile, the conv
 * output tile is pooled in L1, so the 320 KB layer-0 output never exists in L2; layer 4 (RB1
 * bypass) runs before layer 3 so that the layer-1 buffer can be reused. Layer 0's weight rows are
 * padded from 25 to 28 bytes (convert.py) so its inner loop runs 7 full iterations instead of
 * 6 plus a scalar tail.
 *
 * Output: per layer "layer N checksum 0x........" (the checksum of dronet_ref, order-independent
 * so that layer 0 can be summed tile by tile; any single wrong value changes it), the two output
 * neurons, then the cycle table.
 */
#include <stdint.h>
#include <stdio.h>

#include "dronet_model.h"
#include "gap8_cluster.h"
#include "kernels.h"
#ifndef GAP8_PROFILE
#define GAP8_PROFILE 0
#endif
#if GAP8_PROFILE
#include "gap8_profile.h"
#endif

extern const uint8_t dronet_weights[];
extern const uint8_t dronet_input_pgm[], dronet_input_pgm_end[];

#define NLAYERS 15
static const char *const layer_names[NLAYERS] = {
    "ConvBNRelu0", "MaxPool1", "ConvBNRelu2", "ConvBNRelu3", "ConvBNRelu4", "AddRelu5", "ConvBNRelu6", "ConvBNRelu7",
    "ConvBNRelu8", "AddRelu9", "ConvBNRelu10", "ConvBNRelu11", "ConvBNRelu12", "AddRelu13", "MatMul14_last"};
static const uint32_t layer_macs[NLAYERS] = {8000000, 0, 5760000, 5760000, 640000, 0, 3115008, 6230016,
                                             346112, 0, 3612672, 7225344, 401408, 0, 12544};

/* Results, written by cluster core 0, read by the FC. */
static uint32_t cycles[NLAYERS], instrs[NLAYERS], tcdm_cont[NLAYERS], checks[NLAYERS];
static int32_t fc_out[2];

/* L2 activation arena: offsets chosen so that every live tensor fits (see the comment above). */
static uint8_t l2_act[120000] __attribute__((aligned(8)));
static const uint8_t *input_pixels;

/* L1: the tile arena and the per-core checksum partials. */
#define L1_ARENA 44000
static uint8_t l1[L1_ARENA] __attribute__((aligned(8))) GAP8_L1_BSS;
static volatile uint32_t partial[NCORES] GAP8_L1_BSS;

static inline void perf_begin(int layer)
{
    if (gap8_core_id() == 0) {
#if GAP8_PROFILE
        gap8_region_begin(layer_names[layer], layer_macs[layer]);
#else
        (void)layer;
#endif
        gap8_perf_reset();
        gap8_perf_start();
    }
}

static inline void perf_end(int layer)
{
    if (gap8_core_id() == 0) {
        gap8_perf_stop();
        cycles[layer] += gap8_perf_read(GAP8_PERF_CYCLES);
        instrs[layer] += gap8_perf_read(GAP8_PERF_INSTR);
        tcdm_cont[layer] += gap8_perf_read(GAP8_PERF_TCDM_CONT);
#if GAP8_PROFILE
        gap8_region_end(layer_names[layer]);
#endif
    }
}

/* Adds this core's checksum partial of a region to checks[layer] (ends with a barrier). */
static void checksum_add(int layer, const uint8_t *p, int nrows, int row_bytes, int stride, uint32_t idx0,
                         uint32_t idx_stride)
{
    partial[gap8_core_id()] = checksum_rows(p, nrows, row_bytes, stride, idx0, idx_stride);
    gap8_team_barrier();
    if (gap8_core_id() == 0) {
        uint32_t s = 0;
        for (int c = 0; c < NCORES; ++c) s += partial[c];
        checks[layer] += s;
    }
    gap8_team_barrier();
}

typedef struct {
    int layer;
    const uint8_t *in;
    int h, w, cin;
    uint8_t *out;
    int cout, k, stride, pad;
    uint32_t w_off, kappa_off, lambda_off;
    int th, tw, tc; /* output tile */
    int fuse_pool;  /* layer 0: pool each tile into out (layer 1) */
} conv_layer_t;

static inline int min_i(int a, int b) { return a < b ? a : b; }
static inline int max_i(int a, int b) { return a > b ? a : b; }

static void run_conv(const conv_layer_t *L)
{
    const int ho = (L->h + 2 * L->pad - L->k) / L->stride + 1, wo = (L->w + 2 * L->pad - L->k) / L->stride + 1;
    const int k4 = (L->k * L->k * L->cin + 3) & ~3;
    /* L1 layout: x | w | kappa | lambda | y | pool | im2col. */
    const int x_max = (((L->th - 1) * L->stride + L->k) * ((L->tw - 1) * L->stride + L->k) * L->cin + 7) & ~7;
    uint8_t *x = l1;
    int8_t *w = (int8_t *)(x + x_max);
    int64_t *kappa = (int64_t *)(w + L->tc * k4), *lambda = kappa + L->tc;
    uint8_t *y = (uint8_t *)(lambda + L->tc);
    uint8_t *pool = y + ((L->th * L->tw * L->tc + 7) & ~7);
    uint8_t *im2col = pool + (L->fuse_pool ? ((L->th / 2) * (L->tw / 2) * L->tc + 7) & ~7 : 0);
    if (im2col + NCORES * 2 * k4 > l1 + L1_ARENA) {
        if (gap8_core_id() == 0) printf("layer %d: L1 tiles do not fit\n", L->layer);
        return;
    }
    /* The K padding of the im2col columns stays zero. */
    for (int i = (int)gap8_core_id(); i < NCORES * 2 * k4 / 4; i += NCORES) ((uint32_t *)im2col)[i] = 0;
    gap8_team_barrier();

    perf_begin(L->layer);
    for (int ct = 0; ct < L->cout; ct += L->tc) {
        copy_words_parallel(w, dronet_weights + L->w_off + ct * k4, L->tc * k4);
        copy_words_parallel(kappa, dronet_weights + L->kappa_off + ct * 8, L->tc * 8);
        copy_words_parallel(lambda, dronet_weights + L->lambda_off + ct * 8, L->tc * 8);
        for (int oy0 = 0; oy0 < ho; oy0 += L->th) {
            for (int ox0 = 0; ox0 < wo; ox0 += L->tw) {
                const int h = min_i(L->th, ho - oy0), wd = min_i(L->tw, wo - ox0);
                const int iy0 = oy0 * L->stride - L->pad, iy1 = (oy0 + h - 1) * L->stride - L->pad + L->k;
                const int ix0 = ox0 * L->stride - L->pad, ix1 = (ox0 + wd - 1) * L->stride - L->pad + L->k;
                const int ry0 = max_i(0, iy0), ry1 = min_i(L->h, iy1), rx0 = max_i(0, ix0), rx1 = min_i(L->w, ix1);
                copy_rows_parallel(x, (rx1 - rx0) * L->cin, L->in + (ry0 * L->w + rx0) * L->cin, L->w * L->cin,
                                   ry1 - ry0, (rx1 - rx0) * L->cin);
                gap8_team_barrier();
                conv_tile_t t = {x, ry1 - ry0, rx1 - rx0, L->cin, ry0 - iy0, iy1 - ry1, rx0 - ix0, ix1 - rx1,
                                 w, L->k, L->stride, k4, L->tc, kappa, lambda, DRONET_REQ_SHIFT, y, h, wd, im2col};
                conv_ho_parallel(&t);
                if (L->fuse_pool) {
                    perf_end(L->layer);
                    checksum_add(L->layer, y, h, wd * L->tc, wd * L->tc, (uint32_t)((oy0 * wo + ox0) * L->cout),
                                 (uint32_t)(wo * L->cout));
                    perf_begin(1);
                    maxpool2_parallel(y, h, wd, L->tc, pool);
                    const int pw = wo / 2;
                    copy_rows_parallel(L->out + ((oy0 / 2) * pw + ox0 / 2) * L->cout, pw * L->cout, pool,
                                       (wd / 2) * L->tc, h / 2, (wd / 2) * L->tc);
                    gap8_team_barrier();
                    perf_end(1);
                    perf_begin(L->layer);
                } else {
                    for (int r = 0; r < h; ++r)
                        copy_rows_parallel(L->out + ((oy0 + r) * wo + ox0) * L->cout + ct, L->cout,
                                           y + r * wd * L->tc, L->tc, wd, L->tc);
                    gap8_team_barrier();
                }
            }
        }
    }
    perf_end(L->layer);
    if (L->fuse_pool)
        checksum_add(1, L->out, ho / 2, wo / 2 * L->cout, wo / 2 * L->cout, 0, (uint32_t)(wo / 2 * L->cout));
    else
        checksum_add(L->layer, L->out, ho, wo * L->cout, wo * L->cout, 0, (uint32_t)(wo * L->cout));
}

/* out = a + b as the graph's adds, in row tiles of th rows (L1: a | b | out). */
static void run_add(int layer, const uint8_t *a, const uint8_t *b, uint8_t *out, int h, int w, int c, int th)
{
    const int rb = w * c, tile = ((th * rb) + 7) & ~7;
    uint8_t *la = l1, *lb = l1 + tile, *lo = l1 + 2 * tile;
    perf_begin(layer);
    for (int y0 = 0; y0 < h; y0 += th) {
        const int n = min_i(th, h - y0) * rb;
        copy_words_parallel(la, a + y0 * rb, n);
        copy_words_parallel(lb, b + y0 * rb, n);
        gap8_team_barrier();
        add_parallel(la, lb, lo, n, DRONET_ADD_MUL1, DRONET_ADD_MUL2, DRONET_ADD_SHIFT);
        copy_words_parallel(out + y0 * rb, lo, n);
        gap8_team_barrier();
    }
    perf_end(layer);
    checksum_add(layer, out, h, rb, rb, 0, (uint32_t)rb);
}

static void run_linear(const uint8_t *in)
{
    uint8_t *x = l1;
    int8_t *w = (int8_t *)(l1 + 6272);
    static int32_t out_l1[2] GAP8_L1_BSS;
    perf_begin(14);
    copy_words_parallel(x, in, 6272);
    copy_words_parallel(w, dronet_weights + DRONET_L14_W, 2 * 6272);
    gap8_team_barrier();
    linear_out32_parallel(x, w, 6272, 2, out_l1);
    perf_end(14);
    if (gap8_core_id() == 0) {
        fc_out[0] = out_l1[0];
        fc_out[1] = out_l1[1];
        uint32_t s = 0;
        for (uint32_t i = 0; i < 2; ++i) s += (uint32_t)out_l1[i] * ((i * 2654435761u) | 1u);
        checks[14] = s;
    }
    gap8_team_barrier();
}

/* Activation buffers in l2_act (byte offsets). */
#define A_L1 0
#define A_L2 80000
#define A_L4 100000
#define A_L3 0
#define A_L5 20000
#define A_L6 40000
#define A_L8 50816
#define A_L7 61632
#define A_L9 72448
#define A_L10 0
#define A_L12 6272
#define A_L11 12544
#define A_L13 18816

static void network(void *arg)
{
    (void)arg;
    uint8_t *m = l2_act;
    const conv_layer_t convs[] = {
        {0, input_pixels, 200, 200, 1, m + A_L1, 32, 5, 2, 2, DRONET_L0_W, DRONET_L0_KAPPA, DRONET_L0_LAMBDA, 16, 28, 32, 1},
        {2, m + A_L1, 50, 50, 32, m + A_L2, 32, 3, 2, 1, DRONET_L2_W, DRONET_L2_KAPPA, DRONET_L2_LAMBDA, 8, 4, 32, 0},
        {4, m + A_L1, 50, 50, 32, m + A_L4, 32, 1, 2, 0, DRONET_L4_W, DRONET_L4_KAPPA, DRONET_L4_LAMBDA, 8, 14, 32, 0},
        {3, m + A_L2, 25, 25, 32, m + A_L3, 32, 3, 1, 1, DRONET_L3_W, DRONET_L3_KAPPA, DRONET_L3_LAMBDA, 8, 10, 32, 0},
        {6, m + A_L5, 25, 25, 32, m + A_L6, 64, 3, 2, 1, DRONET_L6_W, DRONET_L6_KAPPA, DRONET_L6_LAMBDA, 8, 4, 32, 0},
        {8, m + A_L5, 25, 25, 32, m + A_L8, 64, 1, 2, 0, DRONET_L8_W, DRONET_L8_KAPPA, DRONET_L8_LAMBDA, 13, 13, 64, 0},
        {7, m + A_L6, 13, 13, 64, m + A_L7, 64, 3, 1, 1, DRONET_L7_W, DRONET_L7_KAPPA, DRONET_L7_LAMBDA, 8, 4, 16, 0},
        {10, m + A_L9, 13, 13, 64, m + A_L10, 128, 3, 2, 1, DRONET_L10_W, DRONET_L10_KAPPA, DRONET_L10_LAMBDA, 7, 4, 8, 0},
        {12, m + A_L9, 13, 13, 64, m + A_L12, 128, 1, 2, 0, DRONET_L12_W, DRONET_L12_KAPPA, DRONET_L12_LAMBDA, 7, 7, 128, 0},
        {11, m + A_L10, 7, 7, 128, m + A_L11, 128, 3, 1, 1, DRONET_L11_W, DRONET_L11_KAPPA, DRONET_L11_LAMBDA, 7, 2, 4, 0},
    };
    run_conv(&convs[0]);                                          /* layers 0 + 1 */
    run_conv(&convs[1]);                                          /* 2 */
    run_conv(&convs[2]);                                          /* 4 */
    run_conv(&convs[3]);                                          /* 3 */
    run_add(5, m + A_L3, m + A_L4, m + A_L5, 25, 25, 32, 13);     /* 5 */
    run_conv(&convs[4]);                                          /* 6 */
    run_conv(&convs[5]);                                          /* 8 */
    run_conv(&convs[6]);                                          /* 7 */
    run_add(9, m + A_L7, m + A_L8, m + A_L9, 13, 13, 64, 13);     /* 9 */
    run_conv(&convs[7]);                                          /* 10 */
    run_conv(&convs[8]);                                          /* 12 */
    run_conv(&convs[9]);                                          /* 11 */
    run_add(13, m + A_L11, m + A_L12, m + A_L13, 7, 7, 128, 7);   /* 13 */
    run_linear(m + A_L13);                                        /* 14 */
}

static int cluster_main(void *arg)
{
    gap8_team_fork(NCORES, network, arg);
    return 0;
}

/* The pixels of a binary 200x200 PGM (P5, maxval 255, '#' comments allowed), or 0. */
static const uint8_t *pgm_pixels(const uint8_t *p, const uint8_t *end)
{
    int field = 0, vals[3] = {0, 0, 0};
    if (end - p < 2 || p[0] != 'P' || p[1] != '5') return 0;
    p += 2;
    while (field < 3 && p < end) {
        if (*p == '#') {
            while (p < end && *p != '\n') ++p;
        } else if (*p >= '0' && *p <= '9') {
            while (p < end && *p >= '0' && *p <= '9') vals[field] = vals[field] * 10 + (*p++ - '0');
            ++field;
            continue;
        }
        ++p;
    }
    ++p; /* the single whitespace after maxval */
    if (field != 3 || vals[0] != 200 || vals[1] != 200 || vals[2] != 255 || end - p < 40000) return 0;
    return p;
}

static void fixed2(char *buf, uint64_t num, uint64_t den)
{
    uint64_t v = den ? (num * 100 + den / 2) / den : 0;
    sprintf(buf, "%lu.%02lu", (unsigned long)(v / 100), (unsigned long)(v % 100));
}

int main(void)
{
    input_pixels = pgm_pixels(dronet_input_pgm, dronet_input_pgm_end);
    if (!input_pixels) {
        printf("dronet: the input is not a 200x200 8-bit binary PGM\n");
        return 2;
    }
    gap8_cluster_start(NCORES);
    gap8_cluster_call(cluster_main, 0);

    for (int i = 0; i < NLAYERS; ++i) printf("layer %2d checksum 0x%08lx\n", i, (unsigned long)checks[i]);
    printf("output steering %ld collision %ld\n", (long)fc_out[0], (long)fc_out[1]);

    uint64_t total = 0, macs = 0;
    for (int i = 0; i < NLAYERS; ++i) total += cycles[i], macs += layer_macs[i];
    char a[24], b[24];
    printf("\n%-3s %-14s %10s %10s %9s %7s %10s %9s\n", "#", "layer", "MACs", "cycles", "MAC/cyc", "share%", "instr(c0)",
           "TCDMcont");
    for (int i = 0; i < NLAYERS; ++i) {
        fixed2(a, layer_macs[i], cycles[i]);
        fixed2(b, (uint64_t)cycles[i] * 100, total);
        printf("%-3d %-14s %10lu %10lu %9s %7s %10lu %9lu\n", i, layer_names[i], (unsigned long)layer_macs[i],
               (unsigned long)cycles[i], a, b, (unsigned long)instrs[i], (unsigned long)tcdm_cont[i]);
    }
    fixed2(a, macs, total);
    printf("total: %lu MACs, %lu cluster cycles, %s MAC/cycle\n", (unsigned long)macs, (unsigned long)total, a);
    fixed2(a, 100000000ull, total);
    fixed2(b, 175000000ull, total);
    printf("frames/s (cluster only): %s at CL 100 MHz, %s at CL 175 MHz\n", a, b);
    return 0;
}
