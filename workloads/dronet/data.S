/* data.S - the weight image (tools/dronet/convert.py) and the built-in input frame (a binary
 * 200x200 PGM) in L3 HyperRAM: the .l3_hyperram section is linked to gap8sim's load-only L3
 * window (gap8.ld, dma/udma.hpp), so the ELF loader places it in the HyperRAM; the program reads
 * it with the micro-DMA. */
    .section .l3_hyperram, "a"
    .balign 8
    .global dronet_weights_l3
dronet_weights_l3:
    .incbin DRONET_WEIGHTS_FILE
    .balign 8
    .global dronet_input_l3
dronet_input_l3:
    .incbin DRONET_INPUT_FILE
    .global dronet_input_l3_end
dronet_input_l3_end:
    .byte 0
