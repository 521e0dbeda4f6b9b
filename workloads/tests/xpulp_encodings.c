/*
 * xpulp_encodings.c - checks every instruction macro of workloads/include/
 * xpulp.h word for word.  The macros are assembled below with fixed
 * operands (rd = a0 = x10, rs1 = a1 = x11, rs2 = a2 = x12, or the
 * immediates shown) into one block of code, which the program then reads
 * back from memory.  For each word: (word & mask) == match with the match
 * and mask of its row in gap8/xpulpv2_encodings.tsv, and the whole word
 * equals match | the operand fields placed where the TSV's operand column
 * says.  The block is never executed.
 *
 * Prints one PASS/FAIL line per instruction and a summary; exit status 0 if
 * all pass, 1 otherwise.  Expected stdout: xpulp_encodings.expected.
 */
#include <stdint.h>
#include <stdio.h>

#include "xpulp.h"

/* The assembled macros, 4 bytes each (norvc), in the order of the table below. */
__asm__(".pushsection .text.xp_enc, \"ax\", @progbits\n"
        ".globl xp_enc\n"
        "xp_enc:\n"
        ".option push\n.option norvc\n"
        XP_I_ABS("a0", "a1") XP_I_MIN("a0", "a1", "a2") XP_I_MINU("a0", "a1", "a2")
        XP_I_MAX("a0", "a1", "a2") XP_I_MAXU("a0", "a1", "a2")
        XP_I_FF1("a0", "a1") XP_I_FL1("a0", "a1") XP_I_CLB("a0", "a1") XP_I_CNT("a0", "a1")
        XP_I_CLIP("a0", "a1", "9") XP_I_CLIPU("a0", "a1", "31") XP_I_CLIPR("a0", "a1", "a2")
        XP_I_CLIPUR("a0", "a1", "a2")
        XP_I_EXTRACT("a0", "a1", "7", "4") XP_I_EXTRACTU("a0", "a1", "31", "0")
        XP_I_INSERT("a0", "a1", "0", "31") XP_I_MAC("a0", "a1", "a2") XP_I_MSU("a0", "a1", "a2")
        XP_I_ADD_B("a0", "a1", "a2") XP_I_SUB_B("a0", "a1", "a2") XP_I_AVG_B("a0", "a1", "a2")
        XP_I_AVGU_B("a0", "a1", "a2") XP_I_MIN_B("a0", "a1", "a2") XP_I_MINU_B("a0", "a1", "a2")
        XP_I_MAX_B("a0", "a1", "a2") XP_I_MAXU_B("a0", "a1", "a2") XP_I_ABS_B("a0", "a1")
        XP_I_DOTUP_B("a0", "a1", "a2") XP_I_DOTUSP_B("a0", "a1", "a2") XP_I_DOTSP_B("a0", "a1", "a2")
        XP_I_SDOTUP_B("a0", "a1", "a2") XP_I_SDOTUSP_B("a0", "a1", "a2") XP_I_SDOTSP_B("a0", "a1", "a2")
        XP_I_SHUFFLE_B("a0", "a1", "a2") XP_I_PACKHI_B("a0", "a1", "a2") XP_I_PACKLO_B("a0", "a1", "a2")
        XP_I_DOTSP_H("a0", "a1", "a2") XP_I_SDOTSP_H("a0", "a1", "a2")
        XP_I_LB_PI("a0", "-4", "a1") XP_I_LH_PI("a0", "2047", "a1") XP_I_LW_PI("a0", "4", "a1")
        XP_I_LBU_PI("a0", "-2048", "a1") XP_I_LHU_PI("a0", "0", "a1")
        XP_I_LB_PR("a0", "a2", "a1") XP_I_LH_PR("a0", "a2", "a1") XP_I_LW_PR("a0", "a2", "a1")
        XP_I_LBU_PR("a0", "a2", "a1") XP_I_LHU_PR("a0", "a2", "a1")
        XP_I_SB_PI("a2", "-3", "a1") XP_I_SH_PI("a2", "2047", "a1") XP_I_SW_PI("a2", "4", "a1")
        /* Hardware loops: each target is a few words ahead. */
        XP_HWLOOP_BEGIN
        XP_LP_SETUPI(1, "100", "1f") "nop\n" "1: nop\n"          /* end = setup + 8 */
        XP_LP_SETUPI(0, "4095", "1f") "1: nop\n"                 /* end = setup + 4 */
        XP_LP_SETUP(0, "a1", "1f") "nop\n" "nop\n" "1: nop\n"     /* end = setup + 12 */
        XP_LP_SETUP(1, "t6", "1f") "1: nop\n"                    /* end = setup + 4 */
        XP_LP_COUNTI(1, "4095") XP_LP_COUNTI(0, "0")
        XP_LP_COUNT(1, "a1") XP_LP_COUNT(0, "x31")
        XP_LP_STARTI(1, "1f") "nop\n" "1: nop\n"                 /* target = starti + 8 */
        XP_LP_ENDI(0, "1f") "1: nop\n"                           /* target = endi + 4 */
        XP_HWLOOP_END
        ".option pop\n"
        ".popsection\n");
extern const uint32_t xp_enc[];

#define RD(r) ((uint32_t)(r) << 7)
#define RS1(r) ((uint32_t)(r) << 15)
#define RS2(r) ((uint32_t)(r) << 20)
#define R3 (RD(10) | RS1(11) | RS2(12))   /* rD, rs1, rs2 = a0, a1, a2 */
#define R2 (RD(10) | RS1(11))             /* rD, rs1 */
#define IMM12(i) (((uint32_t)(i) & 0xfff) << 20)
#define SIMM12(i) ((((uint32_t)(i) >> 5 & 0x7f) << 25) | (((uint32_t)(i) & 0x1f) << 7))
#define NOP 0x00000013u

struct row {
    const char *name;    /* the TSV row */
    uint32_t match, mask;  /* from the TSV */
    uint32_t fields;     /* operand fields for the operands used above */
    int skip;            /* words after this one that are not checked (loop bodies) */
};

static const struct row rows[] = {
    {"p.abs a0,a1", 0x04000033, 0xfff0707f, R2, 0},
    {"p.min", 0x04004033, 0xfe00707f, R3, 0},
    {"p.minu", 0x04005033, 0xfe00707f, R3, 0},
    {"p.max", 0x04006033, 0xfe00707f, R3, 0},
    {"p.maxu", 0x04007033, 0xfe00707f, R3, 0},
    {"p.ff1", 0x10000033, 0xfff0707f, R2, 0},
    {"p.fl1", 0x10001033, 0xfff0707f, R2, 0},
    {"p.clb", 0x10002033, 0xfff0707f, R2, 0},
    {"p.cnt", 0x10003033, 0xfff0707f, R2, 0},
    {"p.clip a0,a1,9", 0x14001033, 0xfe00707f, R2 | RS2(9), 0},
    {"p.clipu a0,a1,31", 0x14002033, 0xfe00707f, R2 | RS2(31), 0},
    {"p.clipr", 0x14005033, 0xfe00707f, R3, 0},
    {"p.clipur", 0x14006033, 0xfe00707f, R3, 0},
    {"p.extract a0,a1,7,4", 0xc0000033, 0xc000707f, R2 | 7u << 25 | RS2(4), 0},
    {"p.extractu a0,a1,31,0", 0xc0001033, 0xc000707f, R2 | 31u << 25, 0},
    {"p.insert a0,a1,0,31", 0xc0002033, 0xc000707f, R2 | RS2(31), 0},
    {"p.mac", 0x42000033, 0xfe00707f, R3, 0},
    {"p.msu", 0x42001033, 0xfe00707f, R3, 0},
    {"pv.add.b", 0x00001057, 0xfe00707f, R3, 0},
    {"pv.sub.b", 0x08001057, 0xfe00707f, R3, 0},
    {"pv.avg.b", 0x10001057, 0xfe00707f, R3, 0},
    {"pv.avgu.b", 0x18001057, 0xfe00707f, R3, 0},
    {"pv.min.b", 0x20001057, 0xfe00707f, R3, 0},
    {"pv.minu.b", 0x28001057, 0xfe00707f, R3, 0},
    {"pv.max.b", 0x30001057, 0xfe00707f, R3, 0},
    {"pv.maxu.b", 0x38001057, 0xfe00707f, R3, 0},
    {"pv.abs.b", 0x70001057, 0xfff0707f, R2, 0},
    {"pv.dotup.b", 0x80001057, 0xfe00707f, R3, 0},
    {"pv.dotusp.b", 0x88001057, 0xfe00707f, R3, 0},
    {"pv.dotsp.b", 0x98001057, 0xfe00707f, R3, 0},
    {"pv.sdotup.b", 0xa0001057, 0xfe00707f, R3, 0},
    {"pv.sdotusp.b", 0xa8001057, 0xfe00707f, R3, 0},
    {"pv.sdotsp.b", 0xb8001057, 0xfe00707f, R3, 0},
    {"pv.shuffle.b", 0xc0001057, 0xfe00707f, R3, 0},
    {"pv.packhi.b", 0xd8001057, 0xfe00707f, R3, 0},
    {"pv.packlo.b", 0xe0001057, 0xfe00707f, R3, 0},
    {"pv.dotsp.h", 0x98000057, 0xfe00707f, R3, 0},
    {"pv.sdotsp.h", 0xb8000057, 0xfe00707f, R3, 0},
    {"p.lb a0,-4(a1!)", 0x0000000b, 0x0000707f, R2 | IMM12(-4), 0},
    {"p.lh a0,2047(a1!)", 0x0000100b, 0x0000707f, R2 | IMM12(2047), 0},
    {"p.lw a0,4(a1!)", 0x0000200b, 0x0000707f, R2 | IMM12(4), 0},
    {"p.lbu a0,-2048(a1!)", 0x0000400b, 0x0000707f, R2 | IMM12(-2048), 0},
    {"p.lhu a0,0(a1!)", 0x0000500b, 0x0000707f, R2, 0},
    {"p.lb a0,a2(a1!)", 0x0000700b, 0xfe00707f, R3, 0},
    {"p.lh a0,a2(a1!)", 0x1000700b, 0xfe00707f, R3, 0},
    {"p.lw a0,a2(a1!)", 0x2000700b, 0xfe00707f, R3, 0},
    {"p.lbu a0,a2(a1!)", 0x4000700b, 0xfe00707f, R3, 0},
    {"p.lhu a0,a2(a1!)", 0x5000700b, 0xfe00707f, R3, 0},
    {"p.sb a2,-3(a1!)", 0x0000002b, 0x0000707f, RS1(11) | RS2(12) | SIMM12(-3), 0},
    {"p.sh a2,2047(a1!)", 0x0000102b, 0x0000707f, RS1(11) | RS2(12) | SIMM12(2047), 0},
    {"p.sw a2,4(a1!)", 0x0000202b, 0x0000707f, RS1(11) | RS2(12) | SIMM12(4), 0},
    /* lp.setupi: count in [31:20], (end - pc) >> 1 in [19:15]; L in bit 7. */
    {"lp.setupi 1,100,+8", 0x0000507b, 0x0000707f, RD(1) | IMM12(100) | RS1(4), 2},
    {"lp.setupi 0,4095,+4", 0x0000507b, 0x0000707f, IMM12(4095) | RS1(2), 1},
    /* lp.setup: (end - pc) >> 1 in [31:20], count register in rs1. */
    {"lp.setup 0,a1,+12", 0x0000407b, 0x0000707f, RS1(11) | IMM12(6), 3},
    {"lp.setup 1,t6,+4", 0x0000407b, 0x0000707f, RD(1) | RS1(31) | IMM12(2), 1},
    {"lp.counti 1,4095", 0x0000307b, 0x000ff07f, RD(1) | IMM12(4095), 0},
    {"lp.counti 0,0", 0x0000307b, 0x000ff07f, 0, 0},
    {"lp.count 1,a1", 0x0000207b, 0xfff0707f, RD(1) | RS1(11), 0},
    {"lp.count 0,x31", 0x0000207b, 0xfff0707f, RS1(31), 0},
    {"lp.starti 1,+8", 0x0000007b, 0x000ff07f, RD(1) | IMM12(4), 2},
    {"lp.endi 0,+4", 0x0000107b, 0x000ff07f, IMM12(2), 1},
};

int main(void)
{
    int failures = 0;
    const volatile uint32_t *w = xp_enc;
    for (unsigned i = 0; i < sizeof rows / sizeof rows[0]; ++i) {
        const struct row *r = &rows[i];
        uint32_t word = *w++;
        uint32_t want = r->match | r->fields;
        int ok = (word & r->mask) == r->match && word == want;
        for (int k = 0; k < r->skip; ++k) ok &= *w++ == NOP;  /* the loop bodies are nops */
        if (ok) {
            printf("PASS %-22s %08lx\n", r->name, (unsigned long)word);
        } else {
            ++failures;
            printf("FAIL %-22s %08lx, want %08lx (match %08lx mask %08lx)\n", r->name, (unsigned long)word,
                   (unsigned long)want, (unsigned long)r->match, (unsigned long)r->mask);
        }
    }
    printf("%s: %d failure%s\n", failures ? "FAILED" : "ALL PASSED", failures, failures == 1 ? "" : "s");
    return failures ? 1 : 0;
}
