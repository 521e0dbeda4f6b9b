# GDB disconnects while the program is stopped at a breakpoint on a cluster core: the program
# runs on to its end without the debugger and gap8sim exits with its status.
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
break dbg_kernel
continue
# expect: hit Breakpoint 1, dbg_kernel
disconnect
