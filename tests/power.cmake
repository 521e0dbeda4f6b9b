# Power-model ctests (included from tests/CMakeLists.txt with the workloads): energy conservation,
# scaling with V and f, the VCD through GTKWave's vcd2fst, the HTML page in headless Chromium (all on
# workloads/power/power_phases, tests/power_check.py), PULP-Dronet's power object, and the error paths.
set(POWER_ELF ${GAP8SIM_WORKLOADS_DIR}/power/power_phases.elf)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(check conservation scaling vcd html)
  add_test(NAME power.${check}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/power_check.py $<TARGET_FILE:gap8sim> ${POWER_ELF}
            ${CMAKE_CURRENT_BINARY_DIR}/power_check/${check} ${check})
endforeach()

# The operating points' warnings and the report.
gap8sim_cli_test(power_op_50_100 ELF ${POWER_ELF} ARGS --op;50/100;--power EXIT 0
  STDERR "warning: cluster clock 100 MHz is above the published maximum 87.0 MHz at 1 V")
gap8sim_cli_test(power_op_250_175 ELF ${POWER_ELF} ARGS --op;250/175;--power;--power-window;cluster_mac EXIT 0
  STDERR "^$")
# Errors: one clear message and the exit code of sim/error.hpp.
gap8sim_cli_test(power_unknown_op ELF ${POWER_ELF} ARGS --op;300/200 EXIT 64
  STDERR "unknown operating point '300/200' \\(known: 250/175, 50/100")
gap8sim_cli_test(power_op_and_clock ELF ${POWER_ELF} ARGS --op;250/175;--cl-mhz;100 EXIT 64 STDERR "do not combine")
gap8sim_cli_test(power_vdd_range ELF ${POWER_ELF} ARGS --vdd;1.5 EXIT 64 STDERR "VDD 1.5 V out of range \\[0.8, 1.2\\] V")
gap8sim_cli_test(power_mhz_range ELF ${POWER_ELF} ARGS --power;--cl-mhz;900 EXIT 64
  STDERR "cluster clock 900 MHz out of range \\[1, 350\\] MHz")
gap8sim_cli_test(power_bad_bin ELF ${POWER_ELF} ARGS --power-csv;x.csv;--power-bin;3parsecs EXIT 64
  STDERR "--power-bin '3parsecs': expected a duration")
gap8sim_cli_test(power_params_malformed ELF ${POWER_ELF} ARGS --power;--power-params;${CMAKE_CURRENT_SOURCE_DIR}/power/bad_syntax.json
  EXIT 65 STDERR "bad power parameter file: .*bad_syntax.json:3:16: ")
gap8sim_cli_test(power_params_missing ELF ${POWER_ELF} ARGS --power;--power-params;/nonexistent/p.json EXIT 66
  STDERR "cannot read power parameter file /nonexistent/p.json")

# PULP-Dronet at the calibration point: the power object of the JSON report (one run).
add_test(NAME power.dronet_report
  COMMAND ${Python3_EXECUTABLE} -c "
import json, subprocess, sys
sim, elf, rep = sys.argv[1:4]
subprocess.run([sim, '--op', '50/100', '--report-json', rep, elf], check=True, stdout=subprocess.DEVNULL)
p = json.load(open(rep))['power']
assert all(k in p for k in ('soc_mw', 'cluster_mw', 'dram_mw', 'total_mw', 'energy_per_frame_mj')), p.keys()
assert p['operating_point']['vdd'] == 1 and p['operating_point']['warnings'], p['operating_point']
# Whole run (the FC's table printing included): the GAP8 chip between 20 and 40 mW, the cluster most of it.
assert 20 < p['soc_mw'] < 40 and p['cluster_mw'] > 0.7 * p['soc_mw'], p
assert abs(p['total_mw'] * p['time_s'] - p['energy_mj']['total']) < 1e-9 * p['total_mw'], p
print('dronet power', p['soc_mw'], 'mW')
" $<TARGET_FILE:gap8sim> ${GAP8SIM_WORKLOADS_DIR}/dronet/dronet.elf ${CMAKE_CURRENT_BINARY_DIR}/power_dronet.json)
# A waveform changes no simulated result: the summaries with 1 us and 100 ns bins equal the one
# without (programs whose cycles the sample times once moved: the FC's L1 accesses, mutexes, DMA).
add_test(NAME power.same_cycles
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/power_same_cycles.py $<TARGET_FILE:gap8sim>
          ${CMAKE_CURRENT_BINARY_DIR}/power_same_cycles ${GAP8SIM_WORKLOADS_DIR}/cluster/cl_contention.elf
          ${GAP8SIM_WORKLOADS_DIR}/cluster/cl_mutex.elf ${GAP8SIM_WORKLOADS_DIR}/tests/sdk_boot.elf
          ${GAP8SIM_WORKLOADS_DIR}/dma/dma_double_buffer.elf ${GAP8SIM_WORKLOADS_DIR}/bench/cl_dma.elf
          ${GAP8SIM_WORKLOADS_DIR}/dronet/dronet.elf)
