# PULP-Dronet V2 on the 8-core cluster. The input frame is linked into the ELF at build time:
#   -DDRONET_INPUT=/path/to/frame.pgm (a binary 200x200 8-bit PGM; default: the golden input.txt
#   converted to generated/input.pgm by tools/dronet/convert.py).
# Also built: dronet_frame1.elf and dronet_frame5.elf (frames/frame_1.pgm, frame_5.pgm) for the tests.
set(DRONET_INPUT "${CMAKE_CURRENT_SOURCE_DIR}/generated/input.pgm" CACHE FILEPATH "Input PGM linked into dronet.elf")
option(DRONET_PROFILE "Mark layers with gap8_profile.h region markers (needs the simulator's profiling window)" OFF)

function(dronet_elf name input)
  gap8_program(${name} dronet.c kernels.c data.S)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/generated")
  target_compile_definitions(${name} PRIVATE
    DRONET_WEIGHTS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/generated/dronet_weights.bin"
    DRONET_INPUT_FILE="${input}"
    GAP8_PROFILE=$<BOOL:${DRONET_PROFILE}>)
  set_source_files_properties(data.S TARGET_DIRECTORY ${name} PROPERTIES
    OBJECT_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/generated/dronet_weights.bin;${input}")
endfunction()

dronet_elf(dronet "${DRONET_INPUT}")
dronet_elf(dronet_frame1 "${CMAKE_CURRENT_SOURCE_DIR}/frames/frame_1.pgm")
dronet_elf(dronet_frame5 "${CMAKE_CURRENT_SOURCE_DIR}/frames/frame_5.pgm")
