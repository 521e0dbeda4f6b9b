# A breakpoint in the inner loop of the eight cluster cores, crossed many times: with nothing else
# watched the program runs in the fast loop between the stops, and every crossing is reported
# (several cores at the breakpoint in one stop are reported one by one), up to the end: the
# simulated counts equal a run without GDB (--same-cycles).
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
break dbg_cluster.c:22
continue
# expect: hit Breakpoint 1, dbg_kernel
p i < 64 && (i & 7) == $_thread - 2
# expect: ^\$1 = 1$
continue 30
p i < 64 && (i & 7) == $_thread - 2
# expect: ^\$2 = 1$
info breakpoints
# expect: breakpoint already hit 31 times
continue 100
# expect: \[Inferior 1 \(Remote target\) exited normally\]
info breakpoints
# The eight cores cross it eight times each.
# expect: breakpoint already hit 64 times
# reject: Remote connection closed|Error in sourced command file
