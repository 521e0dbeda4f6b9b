# Programs for the power model's tests (tests/power.cmake): one phase per power domain.
gap8_program(power_phases power_phases.c)
