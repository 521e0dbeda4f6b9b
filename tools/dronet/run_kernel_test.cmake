# Runs dronet_kernel_tests.elf on gap8sim and `dronet_ref --kernel-tests`: their 14 checksum lines
# (one per kernel case, see workloads/dronet/kernel_tests.c) must be equal.
#   cmake -DSIM=gap8sim -DELF=dronet_kernel_tests.elf -DREF=dronet_ref -P run_kernel_test.cmake
execute_process(COMMAND ${REF} --kernel-tests OUTPUT_VARIABLE ref_out RESULT_VARIABLE ref_rc)
execute_process(COMMAND ${SIM} ${ELF} OUTPUT_VARIABLE sim_out ERROR_VARIABLE sim_err RESULT_VARIABLE sim_rc TIMEOUT 60)
if(NOT ref_rc EQUAL 0 OR NOT sim_rc EQUAL 0)
  message(FATAL_ERROR "dronet_ref exited ${ref_rc}, gap8sim exited ${sim_rc}:\n${sim_out}\n${sim_err}")
endif()
string(REGEX MATCHALL "kernel [a-z0-9_]+ checksum 0x[0-9a-f]+" want "${ref_out}")
string(REGEX MATCHALL "kernel [a-z0-9_]+ checksum 0x[0-9a-f]+" got "${sim_out}")
list(LENGTH want n)
if(NOT n EQUAL 14 OR NOT "${got}" STREQUAL "${want}")
  message(FATAL_ERROR "kernels differ from dronet_ref\n--- gap8sim ---\n${sim_out}\n--- dronet_ref ---\n${ref_out}")
endif()
message(STATUS "${sim_out}")
