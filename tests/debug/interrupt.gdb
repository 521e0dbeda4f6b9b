# Ctrl-C while the program runs (gdb_session.py sends GDB SIGINT, GDB sends 0x03), then kill.
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
echo @@CONTINUE\n
continue
# expect: Thread 1 received signal SIGINT, Interrupt
p $pc == main
# expect: ^\$1 = 1$
kill
# expect: \[Inferior 1 \(Remote target\) killed\]
# reject: Remote connection closed
