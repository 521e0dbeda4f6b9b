# Breakpoints (software and hardware), single steps, a watchpoint and thread switches, without
# changing the program: gap8sim's simulated time and every count must equal a run without GDB
# (gdb_session.py --same-cycles).
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
break gap8_cluster_start
continue
# expect: Breakpoint 1, gap8_cluster_start \(ncores=ncores@entry=8\)
next
next
break dbg_kernel
continue
# expect: hit Breakpoint 2, dbg_kernel
continue
# expect: hit Breakpoint 2, dbg_kernel
stepi
stepi
thread 1
stepi
delete
watch partial[3]
continue
# expect: hit Hardware watchpoint [0-9]+: partial\[3\]
# expect: Old value = 0
# expect: New value = 248
delete
hbreak printf
continue
# expect: hit Breakpoint [0-9]+, printf
p $_thread
# expect: ^\$1 = 1$
delete
continue
# expect: \[Inferior 1 \(Remote target\) exited normally\]
# reject: Error in sourced command file
