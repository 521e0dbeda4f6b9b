/*
 * kernels.h - the PULP-NN style kernels of the Dronet program (HWC, uint8 activations, int8
 * weights). Every kernel is called by all cores of the team and works on L1 tiles; it splits its
 * work by core_id and ends with a team barrier, as PULP-NN's do.
 */
#ifndef DRONET_KERNELS_H
#define DRONET_KERNELS_H

#include <stdint.h>

#define NCORES 8

/* A convolution tile: x (xh x xw x cin, in L1) with zero padding pt/pb/pl/pr around it, weights
 * (cout rows of k4 bytes: [ky][kx][cin] then zeros up to k4), requantization
 * y = clip_u8((kappa * acc + lambda) >> shift), y (yh x yw x cout, in L1). im2col: NCORES x 2 x k4 B. */
typedef struct {
    const uint8_t *x;
    int xh, xw, cin, pt, pb, pl, pr;
    const int8_t *w;
    int k, stride, k4, cout;
    const int64_t *kappa, *lambda;
    int shift;
    uint8_t *y;
    int yh, yw;
    uint8_t *im2col;
} conv_tile_t;

void conv_ho_parallel(const conv_tile_t *t);
/* 2x2/2 max pool of an L1 tile (h x w x c) into out (h/2 x w/2 x c), as pulp_nn_maxpool: a pass
 * along x in place in `in` (overwritten), a barrier, a pass along y into out; pv.maxu.b on words
 * (misaligned when c % 4 != 0) plus a byte tail. */
void maxpool2_parallel(uint8_t *in, int h, int w, int c, uint8_t *out);
/* out = clip_u8((a * m1 + b * m2) >> shift), n bytes. */
void add_parallel(const uint8_t *a, const uint8_t *b, uint8_t *out, int n, int m1, int m2, int shift);
/* out[o] = sum_i x[i] * w[o][i] (int32), n % 4 == 0; output neurons split across cores. */
void linear_out32_parallel(const uint8_t *x, const int8_t *w, int n, int nout, int32_t *out);


/* Order-independent checksum, summed per core: sum of v * ((idx * 2654435761) | 1). */
uint32_t checksum_rows(const uint8_t *p, int nrows, int row_bytes, int src_stride, uint32_t idx0, uint32_t idx_stride);
#endif
