/* dma_bad_size: a cluster-DMA transfer of 0 bytes: a guest fault. */
#include "gap8_dma.h"

static uint8_t src[16];
static uint8_t dst[16] GAP8_L1_BSS;

static int on_cluster(void *arg)
{
    (void)arg;
    gap8_dma_wait(gap8_dma_memcpy((uint32_t)src, (uint32_t)dst, 0, 1));
    return 0;
}

int main(void)
{
    gap8_cluster_start(1);
    return gap8_cluster_call(on_cluster, 0);
}
