# GDB is killed (gdb_session.py --kill-gdb-after) while the program runs: gap8sim goes on without
# it and ends as the program does (here: the cycle limit, exit 124).
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
break gap8_exit
echo @@CONTINUE\n
continue
