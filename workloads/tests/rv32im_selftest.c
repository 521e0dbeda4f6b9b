/*
 * rv32im_selftest.c - checks RV32M results (and a few RV32I shift/load/compare
 * corner cases) against values fixed by the RISC-V unprivileged spec:
 *   - mul/mulh/mulhu/mulhsu: low/high words of the 64-bit product,
 *   - div/divu by zero = all ones, rem/remu by zero = dividend,
 *   - INT_MIN / -1 = INT_MIN, INT_MIN % -1 = 0 (no trap),
 *   - register shifts use only rs2[4:0], sra/srai replicate the sign bit,
 *   - lb/lh sign-extend, lbu/lhu zero-extend.
 * Every operation is one inline-asm instruction and every operand is loaded
 * from a volatile table, so the compiler can neither fold nor replace them.
 * Prints one PASS/FAIL line per case and a summary; exits 0 if all pass,
 * 1 otherwise.  Expected stdout: rv32im_selftest.expected.  Expected exit: 0.
 */
#include <stdio.h>
#include <stdint.h>

enum op {
    MUL, MULH, MULHU, MULHSU, DIV, DIVU, REM, REMU,
    SLL, SRL, SRA, SLT, SLTU,
    SLLI31, SRLI31, SRAI31, SRAI4,
    LB, LBU, LH, LHU,
};

struct vec {
    const char *name;
    enum op op;
    uint32_t a, b;
    uint32_t expect;
};

/* For loads, a is the byte offset into mem[] and b is unused. */
static volatile const uint8_t mem[8] __attribute__((aligned(4))) = {
    0x80, 0x7f, 0xff, 0x01, /* halfwords (LE): 0x7f80, 0x01ff */
    0x01, 0x80, 0xfe, 0x7f, /* halfwords (LE): 0x8001, 0x7ffe */
};

static volatile const struct vec vecs[] = {
    /* name                   op      a           b           expect */
    {"mul 6*7",               MUL,    6,          7,          42},
    {"mul -3*5",              MUL,    0xfffffffd, 5,          0xfffffff1},
    {"mul max*max",           MUL,    0x7fffffff, 0x7fffffff, 0x00000001},
    {"mul min*-1",            MUL,    0x80000000, 0xffffffff, 0x80000000},
    {"mul mixed",             MUL,    0x12345678, 0x9abcdef0, 0x242d2080},
    {"mulh max*max",          MULH,   0x7fffffff, 0x7fffffff, 0x3fffffff},
    {"mulh min*min",          MULH,   0x80000000, 0x80000000, 0x40000000},
    {"mulh min*max",          MULH,   0x80000000, 0x7fffffff, 0xc0000000},
    {"mulh -1*-1",            MULH,   0xffffffff, 0xffffffff, 0x00000000},
    {"mulh -1*1",             MULH,   0xffffffff, 0x00000001, 0xffffffff},
    {"mulh mixed",            MULH,   0x12345678, 0x9abcdef0, 0xf8cc93d6},
    {"mulhu -1*-1",           MULHU,  0xffffffff, 0xffffffff, 0xfffffffe},
    {"mulhu min*min",         MULHU,  0x80000000, 0x80000000, 0x40000000},
    {"mulhu -1*1",            MULHU,  0xffffffff, 0x00000001, 0x00000000},
    {"mulhu mixed",           MULHU,  0x12345678, 0x9abcdef0, 0x0b00ea4e},
    {"mulhsu -1*umax",        MULHSU, 0xffffffff, 0xffffffff, 0xffffffff},
    {"mulhsu min*umax",       MULHSU, 0x80000000, 0xffffffff, 0x80000000},
    {"mulhsu max*umax",       MULHSU, 0x7fffffff, 0xffffffff, 0x7ffffffe},
    {"mulhsu -1*1",           MULHSU, 0xffffffff, 0x00000001, 0xffffffff},
    {"mulhsu mixed",          MULHSU, 0x12345678, 0x9abcdef0, 0x0b00ea4e},
    {"mulhsu neg mixed",      MULHSU, 0x9abcdef0, 0x12345678, 0xf8cc93d6},
    {"div 20/6",              DIV,    20,         6,          3},
    {"div -20/6",             DIV,    0xffffffec, 6,          0xfffffffd},
    {"div 20/-6",             DIV,    20,         0xfffffffa, 0xfffffffd},
    {"div -20/-6",            DIV,    0xffffffec, 0xfffffffa, 3},
    {"div x/0",               DIV,    12345,      0,          0xffffffff},
    {"div -x/0",              DIV,    0xfffffff9, 0,          0xffffffff},
    {"div 0/0",               DIV,    0,          0,          0xffffffff},
    {"div min/-1",            DIV,    0x80000000, 0xffffffff, 0x80000000},
    {"div min/1",             DIV,    0x80000000, 1,          0x80000000},
    {"divu 20/6",             DIVU,   20,         6,          3},
    {"divu umax/1",           DIVU,   0xffffffff, 1,          0xffffffff},
    {"divu big/umax",         DIVU,   0xfffffffe, 0xffffffff, 0},
    {"divu min/2",            DIVU,   0x80000000, 2,          0x40000000},
    {"divu -20/6",            DIVU,   0xffffffec, 6,          0x2aaaaaa7},
    {"divu x/0",              DIVU,   12345,      0,          0xffffffff},
    {"rem 20%6",              REM,    20,         6,          2},
    {"rem -20%6",             REM,    0xffffffec, 6,          0xfffffffe},
    {"rem 20%-6",             REM,    20,         0xfffffffa, 2},
    {"rem -20%-6",            REM,    0xffffffec, 0xfffffffa, 0xfffffffe},
    {"rem x%0",               REM,    12345,      0,          12345},
    {"rem -7%0",              REM,    0xfffffff9, 0,          0xfffffff9},
    {"rem min%-1",            REM,    0x80000000, 0xffffffff, 0},
    {"remu 20%6",             REMU,   20,         6,          2},
    {"remu umax%10",          REMU,   0xffffffff, 10,         5},
    {"remu -20%6",            REMU,   0xffffffec, 6,          2},
    {"remu x%0",              REMU,   0xfffffff9, 0,          0xfffffff9},
    {"sll 1<<31",             SLL,    1,          31,         0x80000000},
    {"sll 1<<32 (shamt 0)",   SLL,    1,          32,         1},
    {"sll 1<<33 (shamt 1)",   SLL,    1,          33,         2},
    {"sll -1<<31",            SLL,    0xffffffff, 31,         0x80000000},
    {"srl min>>31",           SRL,    0x80000000, 31,         1},
    {"srl -1>>31",            SRL,    0xffffffff, 31,         1},
    {"srl min>>63 (shamt 31)",SRL,    0x80000000, 63,         1},
    {"sra min>>31",           SRA,    0x80000000, 31,         0xffffffff},
    {"sra max>>31",           SRA,    0x7fffffff, 31,         0},
    {"sra min>>4",            SRA,    0x80000000, 4,          0xf8000000},
    {"sra min>>-1 (shamt 31)",SRA,    0x80000000, 0xffffffff, 0xffffffff},
    {"slt -1<0",              SLT,    0xffffffff, 0,          1},
    {"slt 0<-1",              SLT,    0,          0xffffffff, 0},
    {"sltu -1<0",             SLTU,   0xffffffff, 0,          0},
    {"sltu 0<-1",             SLTU,   0,          0xffffffff, 1},
    {"slli 3<<31",            SLLI31, 3,          0,          0x80000000},
    {"srli min>>31",          SRLI31, 0x80000000, 0,          1},
    {"srai min>>31",          SRAI31, 0x80000000, 0,          0xffffffff},
    {"srai max>>31",          SRAI31, 0x7fffffff, 0,          0},
    {"srai 0x8765abcd>>4",    SRAI4,  0x8765abcd, 0,          0xf8765abc},
    {"lb 0x80",               LB,     0,          0,          0xffffff80},
    {"lb 0x7f",               LB,     1,          0,          0x0000007f},
    {"lb 0xff",               LB,     2,          0,          0xffffffff},
    {"lbu 0x80",              LBU,    0,          0,          0x00000080},
    {"lbu 0xff",              LBU,    2,          0,          0x000000ff},
    {"lh 0x7f80",             LH,     0,          0,          0x00007f80},
    {"lh 0x8001",             LH,     4,          0,          0xffff8001},
    {"lh 0x7ffe",             LH,     6,          0,          0x00007ffe},
    {"lh 0x01ff",             LH,     2,          0,          0x000001ff},
    {"lhu 0x8001",            LHU,    4,          0,          0x00008001},
    {"lhu 0x7f80",            LHU,    0,          0,          0x00007f80},
};

#define RR(insn, a, b)                                                        \
    ({                                                                        \
        uint32_t r_;                                                          \
        __asm__ volatile(insn " %0, %1, %2" : "=r"(r_) : "r"(a), "r"(b));     \
        r_;                                                                   \
    })
#define RI(insn, a, imm)                                                      \
    ({                                                                        \
        uint32_t r_;                                                          \
        __asm__ volatile(insn " %0, %1, " #imm : "=r"(r_) : "r"(a));          \
        r_;                                                                   \
    })
#define LD(insn, addr)                                                        \
    ({                                                                        \
        uint32_t r_;                                                          \
        __asm__ volatile(insn " %0, 0(%1)" : "=r"(r_) : "r"(addr) : "memory"); \
        r_;                                                                   \
    })

static uint32_t run(enum op op, uint32_t a, uint32_t b)
{
    switch (op) {
    case MUL:    return RR("mul", a, b);
    case MULH:   return RR("mulh", a, b);
    case MULHU:  return RR("mulhu", a, b);
    case MULHSU: return RR("mulhsu", a, b);
    case DIV:    return RR("div", a, b);
    case DIVU:   return RR("divu", a, b);
    case REM:    return RR("rem", a, b);
    case REMU:   return RR("remu", a, b);
    case SLL:    return RR("sll", a, b);
    case SRL:    return RR("srl", a, b);
    case SRA:    return RR("sra", a, b);
    case SLT:    return RR("slt", a, b);
    case SLTU:   return RR("sltu", a, b);
    case SLLI31: return RI("slli", a, 31);
    case SRLI31: return RI("srli", a, 31);
    case SRAI31: return RI("srai", a, 31);
    case SRAI4:  return RI("srai", a, 4);
    case LB:     return LD("lb", &mem[a]);
    case LBU:    return LD("lbu", &mem[a]);
    case LH:     return LD("lh", &mem[a]);
    case LHU:    return LD("lhu", &mem[a]);
    }
    return 0xdeadbeef;
}

int main(void)
{
    unsigned n = sizeof vecs / sizeof vecs[0];
    unsigned failed = 0;

    for (unsigned i = 0; i < n; i++) {
        const char *name = vecs[i].name;
        uint32_t got = run(vecs[i].op, vecs[i].a, vecs[i].b);
        uint32_t expect = vecs[i].expect;
        if (got == expect) {
            printf("PASS %s\n", name);
        } else {
            printf("FAIL %s: got 0x%08x expected 0x%08x\n", name, (unsigned)got, (unsigned)expect);
            failed++;
        }
    }
    printf("rv32im_selftest: %u passed, %u failed\n", n - failed, failed);
    return failed ? 1 : 0;
}
