# Profiler ctests (included from tests/CMakeLists.txt with the workloads): the JSON report checked
# against its schema and the known cycle counts of workloads/profile/prof_regions, the timeline,
# budgets that hold, are exceeded (exit 75), name a region never entered or are malformed (65).
set(PROF_ELF ${GAP8SIM_WORKLOADS_DIR}/profile/prof_regions.elf)
set(PROF_DIR ${CMAKE_SOURCE_DIR}/workloads/profile)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME profile.report_schema
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile_check.py $<TARGET_FILE:gap8sim> ${PROF_ELF}
          ${CMAKE_CURRENT_BINARY_DIR}/profile_check)
gap8sim_cli_test(budget_ok ELF ${PROF_ELF} ARGS --budget;${PROF_DIR}/budget_ok.json;--junit;${CMAKE_CURRENT_BINARY_DIR}/budget_ok.xml EXIT 0)
gap8sim_cli_test(budget_exceeded ELF ${PROF_ELF} ARGS --budget;${PROF_DIR}/budget_tight.json EXIT 75
  STDERR "budget exceeded: OVER region 'warm': measured 100 cycles, budget 90, excess \\+10 \\(\\+11.11%\\)")
gap8sim_cli_test(budget_missing ELF ${PROF_ELF} ARGS --budget;${PROF_DIR}/budget_missing.json EXIT 65
  STDERR "MISSING region 'conv9': the program never entered this region")
gap8sim_cli_test(budget_malformed ELF ${PROF_ELF} ARGS --budget;${PROF_DIR}/budget_malformed.json EXIT 65
  STDERR "budget_malformed.json:3:27: syntax error while parsing object key - unexpected '}'")
# Interrupt handlers in the function profile: trap entries and mret (workloads/tests/sdk_irq).
add_test(NAME profile.trap_frames
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile_traps_check.py $<TARGET_FILE:gap8sim>
          ${GAP8SIM_WORKLOADS_DIR}/tests/sdk_irq.elf ${CMAKE_CURRENT_BINARY_DIR}/profile_traps_check)
# The DMA engines' tracks in the timeline (cluster DMA and micro-DMA transfers).
add_test(NAME profile.dma_timeline
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile_dma_check.py $<TARGET_FILE:gap8sim>
          ${GAP8SIM_WORKLOADS_DIR}/dma/dma_double_buffer.elf ${GAP8SIM_WORKLOADS_DIR}/dma/dma_l3.elf
          ${CMAKE_SOURCE_DIR}/workloads/dma/flash.bin ${CMAKE_CURRENT_BINARY_DIR}/profile_dma_check)
# The timeline's sleep periods, from the cores' sleep hooks: eight cores on a mutex, cluster cores
# waiting for the DMA, the FC woken by interrupts.
add_test(NAME profile.sleep_timeline
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile_sleep_check.py $<TARGET_FILE:gap8sim>
          ${CMAKE_CURRENT_BINARY_DIR}/profile_sleep_check ${GAP8SIM_WORKLOADS_DIR}/cluster/cl_mutex.elf
          ${GAP8SIM_WORKLOADS_DIR}/dma/dma_double_buffer.elf ${GAP8SIM_WORKLOADS_DIR}/tests/sdk_irq.elf)
# The function profile from the fast loop's superblocks (the profiler alone) and from the traced
# loop (beside a tracer) is the same, where code falls through from one function into the next
# (workloads/profile/prof_fallthrough), with interrupt handlers, on eight cores, on the FC's loops
# and on PULP-Dronet (the FC's kernel and the frame cut at a few layers, so that the sanitizers'
# build runs it in time).
add_test(NAME profile.functions_both_loops
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/profile_paths_check.py $<TARGET_FILE:gap8sim>
          ${CMAKE_CURRENT_BINARY_DIR}/profile_paths_check
          --expect prof_fall_a:10:20 --expect prof_fall_b:0:20 ${GAP8SIM_WORKLOADS_DIR}/profile/prof_fallthrough.elf
          ${GAP8SIM_WORKLOADS_DIR}/tests/sdk_irq.elf ${GAP8SIM_WORKLOADS_DIR}/cluster/cl_mutex.elf
          --cycles 2000000 ${GAP8SIM_WORKLOADS_DIR}/bench/fc_compute.elf ${GAP8SIM_WORKLOADS_DIR}/dronet/dronet.elf)
set_tests_properties(profile.functions_both_loops PROPERTIES TIMEOUT 300)
