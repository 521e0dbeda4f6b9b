if(GAP8_FC_COMPUTE_REPS)
  # fc_compute.expected holds the checksum for the default REPS only, so an
  # overridden build is not listed in the test manifest.
  gap8_program(fc_compute fc_compute.c)
  target_compile_definitions(fc_compute PRIVATE REPS=${GAP8_FC_COMPUTE_REPS})
else()
  gap8_test(fc_compute EXIT 0 SOURCES fc_compute.c)
endif()
# The 8-core benchmark kernel (tools/bench: gap8sim-bench).
gap8_program(cl_compute cl_compute.c)
# 8 cores computing while the cluster DMA streams tiles in and results out (gap8sim-bench).
gap8_program(cl_dma cl_dma.c)
