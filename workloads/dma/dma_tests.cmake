# DMA test programs: name, expected exit status, sources. The expected stdout
# of each is dma/<name>.expected (exact bytes). Same format as
# cluster/cluster_tests.cmake (EXIT: 70 guest fault; STDERR: a regular
# expression gap8sim's diagnostics must match; ARGS: gap8sim options).
gap8_test(dma_shapes  EXIT 0 SOURCES dma_shapes.c)
gap8_test(dma_timing  EXIT 0 SOURCES dma_timing.c)
gap8_test(dma_double_buffer EXIT 0 SOURCES dma_double_buffer.c)
gap8_test(dma_l3      EXIT 0 SOURCES dma_l3.c
          ARGS --flash "${CMAKE_CURRENT_LIST_DIR}/flash.bin")
gap8_test(dma_l3_beyond EXIT 70 SOURCES dma_l3_beyond.c
          STDERR "uDMA HyperBus RX channel: beyond the 8 MB HyperRAM: SADDR 0x1c[0-9a-f]+, SIZE 64, CFG 0x0, EXT_ADDR 0x007fffe0")
gap8_test(dma_bad_size EXIT 70 SOURCES dma_bad_size.c
          STDERR "cluster DMA: size 0: EXT2LOC of 0 bytes, L1 0x1000[0-9a-f]+, external 0x1c[0-9a-f]+ \\(queued by core CL0 at cluster cycle [0-9]+\\)")
