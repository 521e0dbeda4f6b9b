# Debugging tests: the GDB server driven by the real gdb-multiarch, the protocol with
# malformed input, and the instruction trace (golden listing, filters, no change of cycles).
# Included from tests/CMakeLists.txt when the workloads are built.
find_program(GDB_MULTIARCH gdb-multiarch)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(GDB_SESSION ${CMAKE_CURRENT_SOURCE_DIR}/debug/gdb_session.py)
set(DBG_ELF ${GAP8SIM_WORKLOADS_DIR}/debug/dbg_cluster.elf)

set(GAP8_TEST_DIR debug)
include(${CMAKE_SOURCE_DIR}/workloads/debug/debug_tests.cmake)

# Each wait of a session (gap8sim's port, GDB's end, gap8sim's end, the run without GDB) gets
# GDB_WAIT seconds; under the sanitizers gap8sim runs 10-20 times slower.
if(GAP8SIM_SANITIZE)
  set(GDB_WAIT 600)
else()
  set(GDB_WAIT 60)
endif()
math(EXPR GDB_TEST_TIMEOUT "${GDB_WAIT} * 2")
function(gap8sim_debug_test name)
  add_test(NAME debug.${name}
    COMMAND ${Python3_EXECUTABLE} ${GDB_SESSION} --sim $<TARGET_FILE:gap8sim> --timeout ${GDB_WAIT} ${ARGN})
  set_tests_properties(debug.${name} PROPERTIES TIMEOUT ${GDB_TEST_TIMEOUT})
endfunction()

if(GDB_MULTIARCH)
  gap8sim_debug_test(gdb_cluster --gdb ${GDB_MULTIARCH} --elf ${DBG_ELF}
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/cluster.gdb --exit 35)
  gap8sim_debug_test(cycles_unchanged --gdb ${GDB_MULTIARCH} --elf ${DBG_ELF}
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/cycles.gdb --same-cycles --exit 0)
  gap8sim_debug_test(breaks_cluster --gdb ${GDB_MULTIARCH} --elf ${DBG_ELF}
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/breaks_cluster.gdb --same-cycles --exit 0)
  gap8sim_debug_test(interrupt --gdb ${GDB_MULTIARCH} --elf ${GAP8SIM_WORKLOADS_DIR}/tests/runaway.elf
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/interrupt.gdb --interrupt-after 0.5
    --sim-arg=--max-cycles --sim-arg=2000000000 --exit 76)
  gap8sim_debug_test(interrupt_cluster --gdb ${GDB_MULTIARCH}
    --elf ${GAP8SIM_WORKLOADS_DIR}/debug/dbg_long_cluster.elf
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/interrupt_cluster.gdb --interrupt-after 0.5 --same-cycles --exit 0)
  # GDB dies while the program runs: gap8sim notices, and the program runs on (here to its limit).
  # The kill is timed, so the run must outlast it: the limit is generous (the host-independent form
  # of this test is debug.connection_lost, below).
  gap8sim_debug_test(gdb_killed --gdb ${GDB_MULTIARCH} --elf ${GAP8SIM_WORKLOADS_DIR}/tests/runaway.elf
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/connection_lost.gdb --kill-gdb-after 0.01
    --sim-arg=--max-cycles --sim-arg=100000000 --exit 124)
  gap8sim_debug_test(ebreak --gdb ${GDB_MULTIARCH} --elf ${GAP8SIM_WORKLOADS_DIR}/debug/dbg_ebreak.elf
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/ebreak.gdb --exit 7)
  gap8sim_debug_test(fault --gdb ${GDB_MULTIARCH} --elf ${GAP8SIM_WORKLOADS_DIR}/tests/illegal_insn.elf
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/fault.gdb --exit 70)
  gap8sim_debug_test(disconnect --gdb ${GDB_MULTIARCH} --elf ${DBG_ELF}
    --gdb-script ${CMAKE_CURRENT_SOURCE_DIR}/debug/disconnect.gdb --exit 0)
else()
  # No silent pass: without GDB the GDB tests are one failing test that says why.
  message(WARNING "gdb-multiarch not found: the GDB tests cannot run (tools/setup.sh installs it)")
  add_test(NAME debug.gdb_multiarch_missing
    COMMAND sh -c "echo 'gdb-multiarch not found: run tools/setup.sh' >&2; exit 1")
endif()
gap8sim_debug_test(malformed_packets --elf ${DBG_ELF} --raw --exit 76)
# The connection breaks while the program runs, at the same simulated point on any host: the client
# sends `continue` and closes at once; gap8sim runs on without it to the limit (exit 124).
gap8sim_debug_test(connection_lost --elf ${GAP8SIM_WORKLOADS_DIR}/tests/runaway.elf --lose-connection
  --sim-arg=--max-cycles --sim-arg=1000000 --exit 124
  --expect-stderr "the debugger disconnected. the program continues without it")
gap8sim_debug_test(port_in_use --elf ${DBG_ELF} --port-in-use)
gap8sim_cli_test(gdb_bad_port ELF ${DBG_ELF} ARGS --gdb;70000 EXIT 64 STDERR "--gdb expects a port number")

# ---- Trace ----------------------------------------------------------------------------------------
set(TRACE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/debug/trace_check.cmake)
# The golden listing, a regression check: trace_demo's lines equal traces/trace_demo.trace, a
# recording of gap8sim's own trace.
add_test(NAME regression.trace_demo
  COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:gap8sim> -DELF=${GAP8SIM_WORKLOADS_DIR}/debug/trace_demo.elf
          -DMODE=golden -DEXPECTED=${CMAKE_SOURCE_DIR}/traces/trace_demo.trace
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace_demo.trace -P ${TRACE_CHECK})
# Tracing every core of the 8-core program changes no simulated cycle or count.
add_test(NAME trace.cycles_unchanged
  COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:gap8sim> -DELF=${DBG_ELF} -DMODE=cycles
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dbg_cluster.trace -P ${TRACE_CHECK})
# Filters: core, symbol and cycle window together.
add_test(NAME trace.filters
  COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:gap8sim> -DELF=${DBG_ELF} -DMODE=filters
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dbg_cluster_filtered.trace -P ${TRACE_CHECK})
gap8sim_cli_test(trace_bad_symbol ELF ${DBG_ELF} ARGS --trace;-;--trace-symbol;no_such_fn EXIT 64
  STDERR "no symbol 'no_such_fn'")
gap8sim_cli_test(trace_bad_range ELF ${DBG_ELF} ARGS --trace;-;--trace-pc;0x20:0x10 EXIT 64
  STDERR "is not a range")
gap8sim_cli_test(trace_filter_without_trace ELF ${DBG_ELF} ARGS --trace-core;CL1 EXIT 64
  STDERR "need --trace FILE")

# The unit tests of Gap8Soc::debug_break run real GAP8 programs (tests/unit/debug_test.cpp).
target_compile_definitions(gap8sim_unit_tests PRIVATE GAP8SIM_WORKLOADS_DIR="${GAP8SIM_WORKLOADS_DIR}")
