# An ebreak in the program stops with SIGTRAP at the ebreak; stepping the PC over it continues.
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
continue
# expect: Thread 1 received signal SIGTRAP
p $pc == main
# expect: ^\$1 = 1$
set $pc = $pc + 4
continue
# expect: exited with code 07\]
