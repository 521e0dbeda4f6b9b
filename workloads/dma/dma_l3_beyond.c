/* dma_l3_beyond: a HyperRAM read that runs past the 8 MB: a guest fault. */
#include "gap8_dma.h"

static uint8_t buf[64];

int main(void)
{
    gap8_udma_enable(GAP8_UDMA_ID_HYPER);
    gap8_hyper_read(0x7FFFE0u, buf, 64);
    gap8_hyper_wait();
    return 0;
}
