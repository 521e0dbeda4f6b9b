/*
 * fc_compute.c - compute-bound fabric-controller kernel for MIPS measurements.
 *
 * Each repetition:
 *   1. C = A * B for 32x32 int32 matrices (wrapping arithmetic),
 *   2. CRC-32 (reflected, poly 0xEDB88320, bit-serial) over the 4 KB of C,
 *   3. feeds the CRC back into A so no repetition can be skipped or hoisted.
 * At the end it prints a checksum and exits 0.  Everything is deterministic.
 *
 * REPS (default 256, override with -DREPS=n or the CMake cache variable
 * GAP8_FC_COMPUTE_REPS) sets the length.  With the toolchain flags (-O2) one
 * repetition retires about 486,600 instructions plus ~41,000 for start-up and
 * printing, so the default is about 124.6 M instructions (a throw-away
 * Python RV32IMC interpreter counted 124,614,723 for the default build).
 * bench/fc_compute.expected is the output for the default REPS.
 *
 * Pure RV32IM C: no Xpulpv2, no floating point; data lives in L2 .bss and
 * the stack in the FC TCDM.
 */
#include <stdio.h>
#include <stdint.h>

#ifndef REPS
#define REPS 256
#endif

#define N 32

static uint32_t A[N][N], B[N][N], C[N][N];

static void init(void)
{
    uint32_t x = 0x12345678u; /* xorshift32 */
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < N; j++) {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            A[i][j] = x;
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            B[i][j] = x & 0xFFFFu;
        }
    }
}

static void matmul(void)
{
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < N; j++) {
            uint32_t acc = 0;
            for (int k = 0; k < N; k++)
                acc += A[i][k] * B[k][j];
            C[i][j] = acc;
        }
    }
}

static uint32_t crc32(uint32_t crc, const uint8_t *p, uint32_t len)
{
    crc = ~crc;
    while (len--) {
        crc ^= *p++;
        for (int b = 0; b < 8; b++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

int main(void)
{
    uint32_t crc = 0;

    init();
    for (uint32_t r = 0; r < REPS; r++) {
        matmul();
        crc = crc32(crc, (const uint8_t *)C, sizeof C);
        A[r % N][(r / N) % N] ^= crc;
        A[(crc >> 5) % N][crc % N] += r;
    }

    uint32_t sum = 0;
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++)
            sum = sum * 31u + C[i][j];

    printf("fc_compute: reps %u crc 0x%08x sum 0x%08x\n",
           (unsigned)REPS, (unsigned)crc, (unsigned)sum);
    return 0;
}
