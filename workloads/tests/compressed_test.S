/*
 * compressed_test.S - executes every RV32C instruction form (except c.ebreak,
 * which would stop the core, and the F/D load/stores GAP8 does not have):
 *   c.addi4spn c.lw c.sw c.nop c.addi c.jal c.li c.addi16sp c.lui c.srli
 *   c.srai c.andi c.sub c.xor c.or c.and c.j c.beqz c.bnez c.slli c.lwsp
 *   c.jr c.mv c.jalr c.add c.swsp
 * Each result is compared with its spec value; main returns 0 if all match,
 * otherwise the number (1..38) of the first failing check.
 * No output.  Expected exit status: 0.
 */

/* CHECK reg, value, code: if reg != value, return code from main. */
.macro CHECK reg, val, code
    li      t0, \val
    beq     \reg, t0, .Lok\@
    li      a0, \code
    j       .Ldone
.Lok\@:
.endm

/* CHECKR reg, reg2, code: if reg != reg2, return code from main. */
.macro CHECKR reg, reg2, code
    beq     \reg, \reg2, .Lok\@
    li      a0, \code
    j       .Ldone
.Lok\@:
.endm

    .text
    .option push
    .option rvc
    .option norelax

    .globl main
    .type main, @function
    .balign 4
main:
    /* prologue: c.addi16sp (negative), c.swsp */
    c.addi16sp sp, -64
    c.swsp  ra, 60(sp)
    c.swsp  s0, 56(sp)
    c.swsp  s1, 52(sp)

    /* c.li, c.addi, c.nop */
    c.li    a0, 5
    c.addi  a0, 3
    CHECK   a0, 8, 1
    c.li    a1, -32
    CHECK   a1, 0xffffffe0, 2
    c.addi  a1, 31
    CHECK   a1, 0xffffffff, 3
    c.nop
    c.addi  a1, -32
    CHECK   a1, 0xffffffdf, 4

    /* c.lui: positive and sign-extended immediates */
    c.lui   a2, 0x1f
    CHECK   a2, 0x0001f000, 5
    c.lui   a3, 0xfffff
    CHECK   a3, 0xfffff000, 6
    c.lui   t3, 0xfffe0
    CHECK   t3, 0xfffe0000, 7

    /* c.addi4spn, c.sw, c.lw */
    c.addi4spn a4, sp, 8
    addi    t1, sp, 8
    CHECKR  a4, t1, 8
    li      a0, 0x12345678
    c.li    a1, -1
    c.sw    a0, 0(a4)
    c.sw    a1, 4(a4)
    c.lw    a5, 0(a4)
    CHECK   a5, 0x12345678, 9
    c.lw    s0, 4(a4)
    CHECK   s0, 0xffffffff, 10

    /* c.swsp, c.lwsp (also see the c.sw stores through sp) */
    c.swsp  a0, 0(sp)
    c.lwsp  t2, 0(sp)
    CHECK   t2, 0x12345678, 11
    c.lwsp  t3, 8(sp)
    CHECK   t3, 0x12345678, 12
    c.lwsp  t4, 12(sp)
    CHECK   t4, 0xffffffff, 13

    /* c.srli, c.srai, c.andi, c.slli */
    li      s1, 0x80000010
    c.srli  s1, 4
    CHECK   s1, 0x08000001, 14
    li      s1, 0x80000010
    c.srai  s1, 4
    CHECK   s1, 0xf8000001, 15
    li      s1, 0x80000000
    c.srai  s1, 31
    CHECK   s1, 0xffffffff, 16
    li      a0, 0x12345678
    c.andi  a0, 0x0f
    CHECK   a0, 0x00000008, 17
    li      a0, 0x12345678
    c.andi  a0, -16
    CHECK   a0, 0x12345670, 18
    c.li    a2, 3
    c.slli  a2, 31
    CHECK   a2, 0x80000000, 19
    li      t4, 0x1234
    c.slli  t4, 4
    CHECK   t4, 0x00012340, 20

    /* c.mv, c.sub, c.xor, c.or, c.and, c.add */
    li      a0, 0xff00ff00
    li      a1, 0x0ff00ff0
    c.mv    a2, a0
    CHECK   a2, 0xff00ff00, 21
    c.sub   a2, a1
    CHECK   a2, 0xef10ef10, 22
    c.mv    a3, a0
    c.xor   a3, a1
    CHECK   a3, 0xf0f0f0f0, 23
    c.mv    a4, a0
    c.or    a4, a1
    CHECK   a4, 0xfff0fff0, 24
    c.mv    a5, a0
    c.and   a5, a1
    CHECK   a5, 0x0f000f00, 25
    c.mv    s0, a0
    c.add   s0, a1
    CHECK   s0, 0x0ef10ef0, 26
    c.mv    t5, a1
    c.add   t5, t5
    CHECK   t5, 0x1fe01fe0, 27

    /* c.j forward */
    c.li    a0, 0
    c.j     1f
    c.li    a0, 1
1:  CHECK   a0, 0, 28

    /* c.beqz / c.bnez, taken and not taken, and a backward loop */
    c.li    s1, 0
    c.beqz  s1, 2f
    li      a0, 29
    j       .Ldone
2:  c.li    s1, 1
    c.beqz  s1, 3f
    c.j     4f
3:  li      a0, 30
    j       .Ldone
4:  c.bnez  s1, 5f
    li      a0, 31
    j       .Ldone
5:  c.li    s1, 0
    c.bnez  s1, 6f
    c.j     7f
6:  li      a0, 32
    j       .Ldone
7:  c.li    s1, 5
    c.li    a0, 0
8:  c.addi  a0, 2
    c.addi  s1, -1
    c.bnez  s1, 8b
    CHECK   a0, 10, 33

    /* c.jal, c.jalr (call and link value), c.jr */
    c.li    a0, 0
    c.jal   helper_add7
    CHECK   a0, 7, 34
    la      t1, helper_add7
    c.jalr  t1
    CHECK   a0, 14, 35
    c.jal   helper_get_ra
.Lafter_jal:
    la      t1, .Lafter_jal
    CHECKR  a0, t1, 36
    la      t1, helper_get_ra
    c.jalr  t1
.Lafter_jalr:
    la      t2, .Lafter_jalr
    CHECKR  a0, t2, 37
    la      t1, 9f
    c.jr    t1
    li      a0, 38
    j       .Ldone
9:
    c.li    a0, 0               /* all checks passed */

.Ldone:
    /* epilogue: c.lwsp, c.addi16sp (positive), c.jr ra */
    c.lwsp  ra, 60(sp)
    c.lwsp  s0, 56(sp)
    c.lwsp  s1, 52(sp)
    c.addi16sp sp, 64
    c.jr    ra
    .size main, . - main

    .type helper_add7, @function
helper_add7:
    c.addi  a0, 7
    c.jr    ra
    .size helper_add7, . - helper_add7

    .type helper_get_ra, @function
helper_get_ra:
    c.mv    a0, ra
    c.jr    ra
    .size helper_get_ra, . - helper_get_ra

    .option pop
