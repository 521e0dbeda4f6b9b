/*
 * gap8_dma.c - cluster DMA and micro-DMA helpers (protocol: gap8_dma.h).
 */
#include "gap8_dma.h"

static int gap8_dma_push(uint32_t cmd, uint32_t ext, uint32_t loc, int two_d, uint32_t shape)
{
    uint32_t base = gap8_dma_base();
    int id = (int)gap8_read32(base + GAP8_DMA_QUEUE); /* allocates a counter */
    gap8_write32(base + GAP8_DMA_QUEUE, cmd);
    gap8_write32(base + GAP8_DMA_QUEUE, loc);
    gap8_write32(base + GAP8_DMA_QUEUE, ext);
    if (two_d)
        gap8_write32(base + GAP8_DMA_QUEUE, shape);
    return id;
}

int gap8_dma_memcpy(uint32_t ext, uint32_t loc, uint32_t size, int ext2loc)
{
    uint32_t cmd = (size & 0xFFFFu) | GAP8_DMA_CMD_INC | GAP8_DMA_CMD_ELE |
                   (ext2loc ? GAP8_DMA_CMD_EXT2LOC : 0u);
    return gap8_dma_push(cmd, ext, loc, 0, 0);
}

int gap8_dma_memcpy_2d(uint32_t ext, uint32_t loc, uint32_t size, uint32_t stride, uint32_t len,
                       int ext2loc)
{
    uint32_t cmd = (size & 0xFFFFu) | GAP8_DMA_CMD_INC | GAP8_DMA_CMD_ELE | GAP8_DMA_CMD_2D |
                   (ext2loc ? GAP8_DMA_CMD_EXT2LOC : 0u);
    return gap8_dma_push(cmd, ext, loc, 1, (stride << 16) | (len & 0x7FFFu));
}

void gap8_dma_wait(int id)
{
    uint32_t base = gap8_dma_base();
    if (gap8_is_fc()) {
        while (gap8_read32(base + GAP8_DMA_STATUS) & (1u << id))
            ;
    } else {
        /* eu_evt_maskWaitAndClr(1 << 8): event 8 only during the wait. */
        while (gap8_read32(base + GAP8_DMA_STATUS) & (1u << id))
            gap8_evt_wait_clear(1u << GAP8_EVT_DMA0);
    }
    gap8_write32(base + GAP8_DMA_STATUS, 1u << id); /* free the counter */
}

void gap8_udma_enable(unsigned p)
{
    gap8_write32(GAP8_UDMA_CG, gap8_read32(GAP8_UDMA_CG) | (1u << p));
}

static void gap8_udma_enqueue(uint32_t channel, uint32_t l2, uint32_t size)
{
    gap8_write32(channel + GAP8_UDMA_SADDR, l2);
    gap8_write32(channel + GAP8_UDMA_SIZE, size);
    gap8_write32(channel + GAP8_UDMA_CFG, GAP8_UDMA_CFG_EN);
}

static void gap8_udma_wait_idle(uint32_t channel)
{
    /* Sleep on the SoC event until neither a transfer nor a shadow one is left.  Event 27 stays
     * asserted while the FC's SoC-event FIFO holds ids, so the ids are popped (and dropped: the
     * channel's CFG tells what ended) before the event is cleared. */
    while (gap8_read32(channel + GAP8_UDMA_CFG) & (GAP8_UDMA_CFG_EN | GAP8_UDMA_CFG_CLEAR)) {
        uint32_t old = gap8_read32(GAP8_EU_MASK);
        gap8_write32(GAP8_EU_MASK, 1u << GAP8_EVT_SOC);
        gap8_elw(GAP8_EU_EVENT_WAIT);
        gap8_write32(GAP8_EU_MASK, old);
        while (gap8_read32(GAP8_FC_SOC_FIFO) & 0x80000000u)
            ;
        gap8_write32(GAP8_EU_BUFFER_CLEAR, 1u << GAP8_EVT_SOC);
    }
}

void gap8_hyper_read(uint32_t l3, void *l2, uint32_t size)
{
    gap8_write32(GAP8_HYPER_EXT_ADDR, l3);
    gap8_udma_enqueue(GAP8_UDMA_RX(GAP8_UDMA_ID_HYPER), (uint32_t)l2, size);
}

void gap8_hyper_write(uint32_t l3, const void *l2, uint32_t size)
{
    gap8_write32(GAP8_HYPER_EXT_ADDR, l3);
    gap8_udma_enqueue(GAP8_UDMA_TX(GAP8_UDMA_ID_HYPER), (uint32_t)l2, size);
}

void gap8_hyper_wait(void)
{
    gap8_udma_wait_idle(GAP8_UDMA_RX(GAP8_UDMA_ID_HYPER));
    gap8_udma_wait_idle(GAP8_UDMA_TX(GAP8_UDMA_ID_HYPER));
}

void gap8_uart_write(const void *l2, uint32_t size)
{
    gap8_udma_enqueue(GAP8_UDMA_TX(GAP8_UDMA_ID_UART), (uint32_t)l2, size);
    gap8_udma_wait_idle(GAP8_UDMA_TX(GAP8_UDMA_ID_UART));
}

void gap8_udma_memcpy(void *dst, const void *src, uint32_t size)
{
    gap8_write32(GAP8_UDMA_PERIPH(GAP8_UDMA_ID_MEMCPY) + 0x20u, (uint32_t)dst);
    gap8_udma_enqueue(GAP8_UDMA_TX(GAP8_UDMA_ID_MEMCPY), (uint32_t)src, size);
    gap8_udma_wait_idle(GAP8_UDMA_TX(GAP8_UDMA_ID_MEMCPY));
}
