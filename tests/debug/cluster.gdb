# A session on the 8-core program: break at a function on a cluster core, read and change a
# register and memory (L1 and L2), step, switch threads, continue to the exit status.
set pagination off
set confirm off
set architecture riscv:rv32
file @ELF@
target remote 127.0.0.1:@PORT@
info threads
# expect: \* 1 +Thread 1 \(FC running, cycle 0\) _start
# expect: 9 +Thread 9 \(CL7 off
break dbg_kernel
continue
# expect: Thread [2-9] hit Breakpoint 1, dbg_kernel \(core=core@entry=[0-7], bias=bias@entry=0\)
p $_thread - 2 == $a0
# expect: ^\$1 = 1$
p/x $lpcount0
# expect: ^\$2 = 0x0$
set $a1 = 5
p $a1
# expect: ^\$3 = 5$
p/x $pc
stepi
p $pc != $4
# expect: ^\$5 = 1$
p data[5]
# expect: ^\$6 = 5$
set var data[63] = 63
set var dbg_bias = 30
p dbg_bias
# expect: ^\$7 = 30$
thread 1
# expect: Switching to thread 1 \(Thread 1\)
p/x $mhartid
# expect: ^\$8 = 0x400$
# The FC's view: its TCDM at 0x1b000000 and at 0x0; a peripheral register (APB SoC control).
p *(unsigned *)0x1b000000 == *(unsigned *)0x0
# expect: ^\$9 = 1$
set *(unsigned *)0x1a104010 = 0x1234
p/x *(unsigned *)0x1a104010
# expect: ^\$10 = 0x1234$
thread 3
p/x $mhartid
# expect: ^\$11 = 0x1$
# A cluster core's view: L1 also at 0x0 (data[5] = 5 at its L1 offset); 0x0 of the FC is its TCDM.
p *(unsigned *)((unsigned)&data[5] - 0x10000000)
# expect: ^\$12 = 5$
info registers lpstart0 lpend0 lpcount0
# expect: lpcount0 +0x0
delete
continue
# 30 + 5 = 35 = octal 043
# expect: \[Inferior 1 \(Remote target\) exited with code 043\]
# reject: Remote connection closed|Error in sourced command file
