# Ctrl-C while the eight cluster cores run (gdb_session.py sends GDB SIGINT, GDB sends 0x03), then
# continue to the end: the program runs without per-instruction checks, stops where the run can go
# on unchanged, and its simulated counts equal a run without GDB (--same-cycles).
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
continue
# expect: \[Inferior 1 \(Remote target\) exited normally\]
# reject: Remote connection closed
