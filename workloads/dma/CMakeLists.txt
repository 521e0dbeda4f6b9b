# DMA programs: the cluster DMA (mchan) and the micro-DMA through the runtime's gap8_dma.h.
include("${CMAKE_CURRENT_SOURCE_DIR}/dma_tests.cmake")
