/*
 * xpulp.h - the single place where GAP8 Xpulpv2 instructions are emitted.
 *
 * The Debian riscv64-unknown-elf toolchain knows only standard RISC-V, so
 * every Xpulpv2 instruction is written as a raw `.insn r` encoding:
 *
 *     .insn r OPCODE, FUNCT3, FUNCT7, rd, rs1, rs2
 *       = funct7[31:25] rs2[24:20] rs1[19:15] funct3[14:12] rd[11:7] opcode[6:0]
 *
 * Each macro below was checked against /work/shared/gap8/xpulpv2_encodings.tsv
 * (GreenWaves binutils "Xgap8" table): (word & mask) == match for the row named
 * in the comment.  Add new instructions only after the same check.
 *
 * Programs that include this header only run on a core with Xpulpv2; they
 * are not plain RV32IMC any more.
 */
#ifndef XPULP_H
#define XPULP_H

#include <stdint.h>

/* p.mac rD, rs1, rs2 : rD += rs1 * rs2      TSV match 0x42000033 mask 0xfe00707f */
static inline int32_t xp_mac(int32_t acc, int32_t a, int32_t b)
{
    __asm__ volatile(".insn r 0x33, 0, 0x21, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
    return acc;
}

/* p.msu rD, rs1, rs2 : rD -= rs1 * rs2      TSV match 0x42001033 mask 0xfe00707f */
static inline int32_t xp_msu(int32_t acc, int32_t a, int32_t b)
{
    __asm__ volatile(".insn r 0x33, 1, 0x21, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
    return acc;
}

/* p.abs rD, rs1 (rs2 = x0)                  TSV match 0x04000033 mask 0xfff0707f */
static inline int32_t xp_abs(int32_t a)
{
    int32_t r;
    __asm__ volatile(".insn r 0x33, 0, 0x02, %0, %1, x0" : "=r"(r) : "r"(a));
    return r;
}

/* p.min / p.max (signed)                    TSV match 0x04004033 / 0x04006033 */
static inline int32_t xp_min(int32_t a, int32_t b)
{
    int32_t r;
    __asm__ volatile(".insn r 0x33, 4, 0x02, %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}

static inline int32_t xp_max(int32_t a, int32_t b)
{
    int32_t r;
    __asm__ volatile(".insn r 0x33, 6, 0x02, %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}

/* p.minu / p.maxu (unsigned)                TSV match 0x04005033 / 0x04007033 */
static inline uint32_t xp_minu(uint32_t a, uint32_t b)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 5, 0x02, %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}

static inline uint32_t xp_maxu(uint32_t a, uint32_t b)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 7, 0x02, %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}

/* p.cnt rD, rs1 : popcount (rs2 = x0)       TSV match 0x10003033 mask 0xfff0707f */
static inline uint32_t xp_cnt(uint32_t a)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 3, 0x08, %0, %1, x0" : "=r"(r) : "r"(a));
    return r;
}

/* p.ff1 rD, rs1 : index of lowest set bit, 32 if zero
 *                                           TSV match 0x10000033 mask 0xfff0707f */
static inline uint32_t xp_ff1(uint32_t a)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 0, 0x08, %0, %1, x0" : "=r"(r) : "r"(a));
    return r;
}

/* p.fl1 rD, rs1 : index of highest set bit, 32 if zero
 *                                           TSV match 0x10001033 mask 0xfff0707f */
static inline uint32_t xp_fl1(uint32_t a)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 1, 0x08, %0, %1, x0" : "=r"(r) : "r"(a));
    return r;
}

/* p.ror rD, rs1, rs2 : rotate right by rs2[4:0]
 *                                           TSV match 0x08005033 mask 0xfe00707f */
static inline uint32_t xp_ror(uint32_t a, uint32_t sh)
{
    uint32_t r;
    __asm__ volatile(".insn r 0x33, 5, 0x04, %0, %1, %2" : "=r"(r) : "r"(a), "r"(sh));
    return r;
}

/* pv.dotsp.h rD, rs1, rs2 : rD = a.h0*b.h0 + a.h1*b.h1 (signed 16-bit lanes)
 *                                           TSV match 0x98000057 mask 0xfe00707f */
static inline int32_t xp_dotsp_h(uint32_t a, uint32_t b)
{
    int32_t r;
    __asm__ volatile(".insn r 0x57, 0, 0x4c, %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
    return r;
}

/* pv.sdotsp.h rD, rs1, rs2 : rD += a.h0*b.h0 + a.h1*b.h1 (signed 16-bit lanes)
 *                                           TSV match 0xb8000057 mask 0xfe00707f */
static inline int32_t xp_sdotsp_h(int32_t acc, uint32_t a, uint32_t b)
{
    __asm__ volatile(".insn r 0x57, 0, 0x5c, %0, %1, %2" : "+r"(acc) : "r"(a), "r"(b));
    return acc;
}

#endif /* XPULP_H */
