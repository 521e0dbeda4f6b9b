# Debugging programs: name, expected exit status, sources (same format as
# cluster/cluster_tests.cmake). The GDB and trace tests that use them are in
# tests/debug.cmake.
gap8_test(dbg_cluster EXIT 0 SOURCES dbg_cluster.c)
gap8_test(dbg_long_cluster EXIT 0 SOURCES dbg_long_cluster.c)
gap8_test(trace_demo  EXIT 0 SOURCES trace_demo_main.c trace_demo.S)
gap8_test(dbg_ebreak  EXIT 70 SOURCES dbg_ebreak.S
          STDERR "ebreak at PC 0x1c[0-9a-f]+ on core FC and no debugger is attached")
