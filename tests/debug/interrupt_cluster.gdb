# Ctrl-C while the eight cluster cores run (gdb_session.py sends GDB SIGINT, GDB sends 0x03): a
# continue without breakpoints runs unwatched and stops at a sample time. Then steps and a
# breakpoint (the watched loop), and a continue to the end without them again: the simulated counts
# equal a run without GDB (--same-cycles).
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
echo @@CONTINUE\n
continue
# expect: received signal SIGINT, Interrupt
thread 5
# expect: Switching to thread 5
p $pc >= worker && $pc < offloaded
# expect: ^\$1 = 1$
stepi
stepi
break dbg_long_cluster.c:26
continue
# expect: hit Breakpoint 1, worker
delete
continue
# expect: \[Inferior 1 \(Remote target\) exited normally\]
# reject: Remote connection closed
