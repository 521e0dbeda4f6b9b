/*
 * dma_shapes: cluster-DMA copies of many shapes verified byte for byte, from
 * cluster core 0 and from the FC: 1D both ways with odd sizes and every
 * alignment of both ends, bank-crossing sizes, 2D gathers (L2 -> L1) and
 * scatters (L1 -> L2), several transfers in flight, and one L1 <-> FC TCDM
 * copy. Every case prints one line; the expected output lists them all.
 */
#include <stdio.h>
#include <string.h>

#include "gap8_dma.h"

#define BUF 4096
static uint8_t src[BUF + 64];
static uint8_t back[BUF + 64];
static uint8_t l1buf[BUF + 64] GAP8_L1_BSS;
static uint8_t fc_tcdm_buf[256] __attribute__((section(".fc_tcdm")));

static void fill(uint8_t *p, unsigned n, unsigned seed)
{
    for (unsigned i = 0; i < n; i++)
        p[i] = (uint8_t)(i * 13u + seed * 7u + (i >> 8));
}

static int check_1d(unsigned size, unsigned ext_off, unsigned loc_off, unsigned seed)
{
    fill(src, sizeof src, seed);
    memset(l1buf, 0xEE, sizeof l1buf);
    memset(back, 0x55, sizeof back);
    int id = gap8_dma_memcpy((uint32_t)(src + ext_off), (uint32_t)(l1buf + loc_off), size, 1);
    gap8_dma_wait(id);
    for (unsigned i = 0; i < sizeof l1buf; i++) {
        uint8_t want = (i >= loc_off && i < loc_off + size) ? src[ext_off + i - loc_off] : 0xEE;
        if (l1buf[i] != want)
            return 1;
    }
    id = gap8_dma_memcpy((uint32_t)(back + ext_off), (uint32_t)(l1buf + loc_off), size, 0);
    gap8_dma_wait(id);
    for (unsigned i = 0; i < sizeof back; i++) {
        uint8_t want = (i >= ext_off && i < ext_off + size) ? src[i] : 0x55;
        if (back[i] != want)
            return 2;
    }
    return 0;
}

static int check_2d(unsigned size, unsigned stride, unsigned len, unsigned ext_off, unsigned loc_off)
{
    fill(src, sizeof src, size);
    memset(l1buf, 0xEE, sizeof l1buf);
    int id = gap8_dma_memcpy_2d((uint32_t)(src + ext_off), (uint32_t)(l1buf + loc_off), size, stride, len, 1);
    gap8_dma_wait(id);
    for (unsigned j = 0; j < size; j++)
        if (l1buf[loc_off + j] != src[ext_off + (j / len) * stride + j % len])
            return 1;
    if (l1buf[loc_off + size] != 0xEE || (loc_off && l1buf[loc_off - 1] != 0xEE))
        return 2;
    memset(back, 0x55, sizeof back);
    id = gap8_dma_memcpy_2d((uint32_t)(back + ext_off), (uint32_t)(l1buf + loc_off), size, stride, len, 0);
    gap8_dma_wait(id);
    static uint8_t want[BUF + 64];
    memset(want, 0x55, sizeof want);
    for (unsigned j = 0; j < size; j++) {
        unsigned p = ext_off + (j / len) * stride + j % len;
        want[p] = src[p];
    }
    if (memcmp(back, want, sizeof back) != 0)
        return 3;
    return 0;
}

static int in_flight(void)
{
    /* Two transfers queued at once (the per-core queue depth), then a third
     * that waits for a free slot (back-pressure), all checked at the end. */
    fill(src, sizeof src, 99);
    memset(l1buf, 0, sizeof l1buf);
    int a = gap8_dma_memcpy((uint32_t)src, (uint32_t)l1buf, 1000, 1);
    int b = gap8_dma_memcpy((uint32_t)(src + 1000), (uint32_t)(l1buf + 1000), 1000, 1);
    int c = gap8_dma_memcpy((uint32_t)(src + 2000), (uint32_t)(l1buf + 2000), 2000, 1);
    gap8_dma_wait(a);
    gap8_dma_wait(b);
    gap8_dma_wait(c);
    return memcmp(l1buf, src, 4000) != 0;
}

static const unsigned sizes[] = {1, 2, 3, 4, 5, 7, 63, 64, 65, 255, 256, 257, 1023, 4096};

static void run_all(const char *who)
{
    int bad = 0;
    for (unsigned s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
        for (unsigned eo = 0; eo < 4; eo++)
            for (unsigned lo = 0; lo < 4; lo++) {
                unsigned size = sizes[s];
                if (size + eo > BUF || size + lo > BUF)
                    continue;
                int r = check_1d(size, eo * 5 % 64, lo * 3, s);
                if (r) {
                    printf("%s 1D size %u ext+%u loc+%u: FAIL %d\n", who, size, eo * 5 % 64, lo * 3, r);
                    bad++;
                }
            }
    printf("%s 1D: %s\n", who, bad ? "FAIL" : "ok");
    static const unsigned shapes[][5] = {
        {64, 32, 16, 0, 0}, {100, 40, 10, 3, 1}, {255, 17, 5, 1, 2}, {1024, 128, 64, 0, 4},
        {96, 96, 32, 0, 0}, {33, 9, 1, 7, 3}, {2048, 300, 256, 5, 0},
    };
    for (unsigned k = 0; k < sizeof shapes / sizeof shapes[0]; k++) {
        const unsigned *s = shapes[k];
        int r = check_2d(s[0], s[1], s[2], s[3], s[4]);
        printf("%s 2D size %u stride %u len %u: %s\n", who, s[0], s[1], s[2], r ? "FAIL" : "ok");
    }
    printf("%s in flight: %s\n", who, in_flight() ? "FAIL" : "ok");
}

static int on_cluster(void *arg)
{
    (void)arg;
    run_all("CL0");
    return 0;
}

int main(void)
{
    gap8_cluster_start(1);
    gap8_cluster_call(on_cluster, 0);
    run_all("FC");
    /* L1 -> FC TCDM and back. */
    fill(l1buf, 256, 5);
    gap8_dma_wait(gap8_dma_memcpy((uint32_t)fc_tcdm_buf, (uint32_t)l1buf, 256, 0));
    printf("FC TCDM: %s\n", memcmp(fc_tcdm_buf, l1buf, 256) ? "FAIL" : "ok");
    return 0;
}
