# SoC reports (sim/soc): a program that programs an FLL gets the final frequencies and the list of
# changes in the summary, the JSON report and the power report (sim/soc/fll.hpp).
set(_fll_elf ${GAP8SIM_WORKLOADS_DIR}/tests/sdk_fll.elf)
add_test(NAME soc.fll_summary COMMAND gap8sim --summary ${_fll_elf})
set_tests_properties(soc.fll_summary PROPERTIES PASS_REGULAR_EXPRESSION
  "simulated time +[0-9.]+ us \\(FC 50 MHz: [0-9]+ cycles; cluster 100 MHz: [0-9]+ cycles\\)\nclock changes +FC 50 MHz at reset, 100\\.007[0-9]* MHz from [0-9.]+ us, 50 MHz from [0-9.]+ us; cluster 100 MHz at reset")
add_test(NAME soc.fll_power COMMAND gap8sim --power ${_fll_elf})
set_tests_properties(soc.fll_power PROPERTIES PASS_REGULAR_EXPRESSION
  "clocks +changed by the program: FC 50 MHz at reset, 100\\.007[0-9]* MHz from")
gap8sim_cli_test(fll_bad_mode ELF ${_fll_elf} ARGS --fll;sometimes EXIT 64 STDERR "--fll expects follow or fixed, not 'sometimes'")
