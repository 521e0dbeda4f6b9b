/* data.S - links the weight image (tools/dronet/convert.py) and the input frame (a binary 200x200
 * PGM, chosen at build time with -DDRONET_INPUT=path) into L2 (.rodata). */
    .section .rodata.dronet_weights, "a"
    .balign 8
    .global dronet_weights
dronet_weights:
    .incbin DRONET_WEIGHTS_FILE
    .section .rodata.dronet_input, "a"
    .balign 4
    .global dronet_input_pgm
dronet_input_pgm:
    .incbin DRONET_INPUT_FILE
    .global dronet_input_pgm_end
dronet_input_pgm_end:
    .byte 0
