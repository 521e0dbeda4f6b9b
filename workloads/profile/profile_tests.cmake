# Profiler test programs: name, expected exit status, sources (same format as
# cluster/cluster_tests.cmake). The expected stdout of each is profile/<name>.expected.
gap8_test(prof_regions EXIT 0 SOURCES prof_regions.c prof_nops.S)
gap8_test(prof_fallthrough EXIT 0 SOURCES prof_fallthrough.c prof_fall.S)
