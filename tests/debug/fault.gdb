# A guest fault (illegal instruction): GDB shows the message and SIGILL on the FC; continuing ends
# the session (gap8sim exits 70).
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
continue
# expect: gap8sim: illegal instruction 0x0000 \(PC 0x1c[0-9a-f]+, core FC\)
# expect: Thread 1 received signal SIGILL
continue
# expect: Program terminated with signal SIGILL
