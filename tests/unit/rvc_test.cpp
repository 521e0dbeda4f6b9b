// RV32C: every compressed form expands to the right base instruction, the reserved encodings are
// rejected, and compressed code runs mixed with 32-bit code at 2-byte-aligned addresses.
//
// The 16-bit words and their 32-bit equivalents below were produced with riscv64-unknown-elf-as
// (-march=rv32ic, and the base instruction with .option norvc) and objdump -M numeric.
#include <gtest/gtest.h>

#include <cstring>

#include "core_harness.hpp"
#include "isa/decoder.hpp"
#include "isa/rvc.hpp"
#include "sim/error.hpp"

namespace gap8::test {
namespace {

constexpr uint32_t kB = CoreHarness::kBase;
constexpr uint32_t kD = CoreHarness::kData;

struct Expansion {
  uint16_t c;
  uint32_t word;
  const char* name;
  const char* text;
};

// Every RV32C form (no FPU forms on GAP8), at the edges of its immediate and register ranges.
constexpr Expansion kForms[] = {
    {0x1fe0, 0x3fc10413, "c.addi4spn", "c.addi4spn x8, sp, 1020"},
    {0x005c, 0x00410793, "c.addi4spn", "c.addi4spn x15, sp, 4"},
    {0x5d64, 0x07c52483, "c.lw", "c.lw x9, 124(x10)"},
    {0x401c, 0x00042783, "c.lw", "c.lw x15, 0(x8)"},
    {0xc22c, 0x04b62023, "c.sw", "c.sw x11, 64(x12)"},
    {0xdfe0, 0x0687ae23, "c.sw", "c.sw x8, 124(x15)"},
    {0x0001, 0x00000013, "c.nop", "c.nop"},
    {0x1281, 0xfe028293, "c.addi", "c.addi x5, -32"},
    {0x0ffd, 0x01ff8f93, "c.addi", "c.addi x31, 31"},
    {0x3001, 0x801ff0ef, "c.jal", "c.jal .-2048"},
    {0x2ffd, 0x7fe000ef, "c.jal", "c.jal .+2046"},
    {0x5301, 0xfe000313, "c.li", "c.li x6, -32"},
    {0x437d, 0x01f00313, "c.li", "c.li x6, 31"},
    {0x7101, 0xe0010113, "c.addi16sp", "c.addi16sp sp, -512"},
    {0x617d, 0x1f010113, "c.addi16sp", "c.addi16sp sp, 496"},
    {0x6141, 0x01010113, "c.addi16sp", "c.addi16sp sp, 16"},
    {0x7381, 0xfffe03b7, "c.lui", "c.lui x7, 0xfffe0"},
    {0x63fd, 0x0001f3b7, "c.lui", "c.lui x7, 31"},
    {0x6185, 0x000011b7, "c.lui", "c.lui x3, 1"},
    {0x807d, 0x01f45413, "c.srli", "c.srli x8, 31"},
    {0x8385, 0x0017d793, "c.srli", "c.srli x15, 1"},
    {0x84fd, 0x41f4d493, "c.srai", "c.srai x9, 31"},
    {0x9901, 0xfe057513, "c.andi", "c.andi x10, -32"},
    {0x897d, 0x01f57513, "c.andi", "c.andi x10, 31"},
    {0x8c05, 0x40940433, "c.sub", "c.sub x8, x9"},
    {0x8d2d, 0x00b54533, "c.xor", "c.xor x10, x11"},
    {0x8e55, 0x00d66633, "c.or", "c.or x12, x13"},
    {0x8f7d, 0x00f77733, "c.and", "c.and x14, x15"},
    {0xb001, 0x801ff06f, "c.j", "c.j .-2048"},
    {0xaffd, 0x7fe0006f, "c.j", "c.j .+2046"},
    {0xd001, 0xf00400e3, "c.beqz", "c.beqz x8, .-256"},
    {0xccfd, 0x0e048f63, "c.beqz", "c.beqz x9, .+254"},
    {0xeffd, 0x0e079f63, "c.bnez", "c.bnez x15, .+254"},
    {0xfd7d, 0xfe051fe3, "c.bnez", "c.bnez x10, .-2"},
    {0x0ffe, 0x01ff9f93, "c.slli", "c.slli x31, 31"},
    {0x0086, 0x00109093, "c.slli", "c.slli x1, 1"},
    {0x50fe, 0x0fc12083, "c.lwsp", "c.lwsp x1, 252(sp)"},
    {0x4f82, 0x00012f83, "c.lwsp", "c.lwsp x31, 0(sp)"},
    {0x8282, 0x00028067, "c.jr", "c.jr x5"},
    {0x829a, 0x006002b3, "c.mv", "c.mv x5, x6"},
    {0x9002, 0x00100073, "c.ebreak", "c.ebreak"},
    {0x9382, 0x000380e7, "c.jalr", "c.jalr x7"},
    {0x929a, 0x006282b3, "c.add", "c.add x5, x6"},
    {0xdffe, 0x0ff12e23, "c.swsp", "c.swsp x31, 252(sp)"},
    {0xc206, 0x00112223, "c.swsp", "c.swsp x1, 4(sp)"},
};

TEST(Rvc, EveryFormExpandsToItsBaseInstruction) {
  for (const Expansion& e : kForms) {
    isa::RvcExpansion out;
    ASSERT_TRUE(isa::expand_rvc(e.c, out)) << e.text;
    EXPECT_EQ(out.word, e.word) << e.text << std::hex << ": got 0x" << out.word;
    ASSERT_NE(out.name, nullptr) << e.text;
    EXPECT_STREQ(out.name, e.name) << e.text;
  }
}

TEST(Rvc, CoversEveryRv32cMnemonic) {
  const char* const kAll[] = {"c.addi4spn", "c.lw",   "c.sw",    "c.nop",  "c.addi", "c.jal",  "c.li",
                              "c.addi16sp", "c.lui",  "c.srli",  "c.srai", "c.andi", "c.sub",  "c.xor",
                              "c.or",       "c.and",  "c.j",     "c.beqz", "c.bnez", "c.slli", "c.lwsp",
                              "c.jr",       "c.mv",   "c.ebreak", "c.jalr", "c.add", "c.swsp"};
  for (const char* m : kAll) {
    bool found = false;
    for (const Expansion& e : kForms) found |= std::strcmp(e.name, m) == 0;
    EXPECT_TRUE(found) << m;
  }
}

TEST(Rvc, DecodesToTheSameRowAndOperandsAsTheBaseWord) {
  const isa::Decoder& dec = isa::Decoder::gap8();
  for (const Expansion& e : kForms) {
    isa::DecodedInsn c, w;
    ASSERT_TRUE(dec.decode(e.c, c)) << e.text;
    ASSERT_TRUE(dec.decode(e.word, w)) << e.text;
    EXPECT_EQ(c.def, w.def) << e.text;
    EXPECT_EQ(c.exec, w.exec) << e.text;
    EXPECT_EQ(c.rd, w.rd) << e.text;
    EXPECT_EQ(c.rs1, w.rs1) << e.text;
    EXPECT_EQ(c.rs2, w.rs2) << e.text;
    EXPECT_EQ(c.imm, w.imm) << e.text;
    EXPECT_EQ(c.reads, w.reads) << e.text;
    EXPECT_EQ(c.writes, w.writes) << e.text;
    EXPECT_EQ(c.len, 2) << e.text;
    EXPECT_EQ(c.raw, e.c) << e.text;
    EXPECT_EQ(w.len, 4) << e.text;
  }
}

struct Reserved {
  uint16_t c;
  const char* why;
};
constexpr Reserved kReserved[] = {
    {0x0000, "all zeros (defined illegal)"},
    {0x0004, "c.addi4spn with nzuimm = 0"},
    {0x6281, "c.lui x5 with nzimm = 0"},
    {0x6101, "c.addi16sp with nzimm = 0"},
    {0x4002, "c.lwsp with rd = x0"},
    {0x8002, "c.jr with rs1 = x0"},
    {0x1086, "c.slli with shamt[5] = 1 (RV32)"},
    {0x9005, "c.srli with shamt[5] = 1 (RV32)"},
    {0x9405, "c.srai with shamt[5] = 1 (RV32)"},
    {0x9c05, "c.subw (RV64)"},
    {0x9c25, "c.addw (RV64)"},
    {0x9c45, "reserved (quadrant 1, funct6 100111, 10)"},
    {0x9c65, "reserved (quadrant 1, funct6 100111, 11)"},
    {0x8000, "reserved (quadrant 0, funct3 100)"},
    {0x2000, "c.fld"},
    {0x6000, "c.flw"},
    {0xa000, "c.fsd"},
    {0xe000, "c.fsw"},
    {0x2002, "c.fldsp"},
    {0x6002, "c.flwsp"},
    {0xa002, "c.fsdsp"},
    {0xe002, "c.fswsp"},
};

TEST(Rvc, ReservedAndFloatingPointEncodingsAreRejected) {
  const isa::Decoder& dec = isa::Decoder::gap8();
  for (const Reserved& r : kReserved) {
    isa::RvcExpansion out;
    EXPECT_FALSE(isa::expand_rvc(r.c, out)) << r.why;
    isa::DecodedInsn d;
    EXPECT_FALSE(dec.decode(r.c, d)) << r.why;
    EXPECT_EQ(d.def, isa::Decoder::kIllegalDef) << r.why;
    EXPECT_EQ(d.len, 2) << r.why;
  }
}

TEST(Rvc, ReservedEncodingFaultsWhenExecuted) {
  CoreHarness h;
  h.emit16(0x0001).emit16(0x4002);  // c.nop; c.lwsp x0 (reserved)
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "illegal instruction 0x4002");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000002");
  }
}

TEST(Rvc, HintsExecuteAsNoOps) {
  CoreHarness h;
  // c.li x0,5 ; c.mv x0,x5 (0x8016) ; c.add x0,x5 (0x9016) ; c.ebreak
  h.emit16(0x4015).emit16(0x8016).emit16(0x9016).emit16(0x9002);
  h.set(5, 77);
  h.run();
  EXPECT_EQ(h.x(0), 0u);
  EXPECT_EQ(h.x(5), 77u);
  EXPECT_EQ(h.hart().pc, kB + 6);
}

TEST(Rvc, MixedWithBaseInstructionsAtHalfwordAddresses) {
  CoreHarness h;
  h.emit16(0x4415);                     // 0:  c.li x8,5
  h.emit(rv::addi(9, 8, 10));           // 2:  addi x9,x8,10  (32-bit at an address with bit 1 set)
  h.emit16(0x94a2);                     // 6:  c.add x9,x8
  h.emit16(0x8526);                     // 8:  c.mv x10,x9
  h.emit(rv::lui(11, 1));               // 10: lui x11,1
  h.emit16(0x9002);                     // 14: c.ebreak
  h.run();
  EXPECT_EQ(h.x(8), 5u);
  EXPECT_EQ(h.x(9), 20u);
  EXPECT_EQ(h.x(10), 20u);
  EXPECT_EQ(h.x(11), 0x1000u);
  EXPECT_EQ(h.hart().pc, kB + 14);
  EXPECT_EQ(h.stats().instructions, 6u);
}

TEST(Rvc, CJalLinksPcPlus2AndCJrReturns) {
  CoreHarness h;
  h.emit16(0x0001);  // 0: c.nop
  h.emit16(0x2019);  // 2: c.jal .+6 -> 8
  h.emit16(0x9002);  // 4: c.ebreak  (return lands here)
  h.emit16(0x9002);  // 6: c.ebreak  (skipped)
  h.emit16(0x8082);  // 8: c.jr x1
  h.run();
  EXPECT_EQ(h.x(1), kB + 4);
  EXPECT_EQ(h.hart().pc, kB + 4);
}

TEST(Rvc, CJalrLinksPcPlus2) {
  CoreHarness h;
  h.emit16(0x9382);  // 0: c.jalr x7
  h.emit16(0x9002);  // 2: c.ebreak (skipped)
  h.emit(rv::kEbreak);  // 4
  h.set(7, kB + 4);
  h.run();
  EXPECT_EQ(h.x(1), kB + 2);
  EXPECT_EQ(h.hart().pc, kB + 4);
}

TEST(Rvc, StackPointerLoadsAndStores) {
  CoreHarness h;
  h.set(2, kD);
  h.set(5, 0x5A5A1234);
  h.emit16(0xc416);  // c.swsp x5,8(sp)
  h.emit16(0x4322);  // c.lwsp x6,8(sp)
  h.emit16(0x713d);  // c.addi16sp sp,-32
  h.emit16(0x0800);  // c.addi4spn x8,sp,16
  h.emit16(0xc044);  // c.sw x9,4(x8)
  h.emit16(0x4048);  // c.lw x10,4(x8)
  h.emit16(0x9002);
  h.set(9, 0xC0FFEE);
  h.run();
  EXPECT_EQ(h.peek32(kD + 8), 0x5A5A1234u);
  EXPECT_EQ(h.x(6), 0x5A5A1234u);
  EXPECT_EQ(h.x(2), kD - 32);
  EXPECT_EQ(h.x(8), kD - 16);
  EXPECT_EQ(h.peek32(kD - 12), 0xC0FFEEu);
  EXPECT_EQ(h.x(10), 0xC0FFEEu);
}

TEST(Rvc, CompressedBranches) {
  // 0: c.beqz x8,+6 ; 2: c.bnez x8,+6 ; 4: c.j -4 ; 6: c.ebreak ; 8: c.ebreak
  auto end_pc = [](uint32_t x8) {
    CoreHarness h;
    h.emit16(0xc019).emit16(0xe019).emit16(0xbff5).emit16(0x9002).emit16(0x9002);
    h.set(8, x8);
    h.run(kB, 1000);
    return h.hart().pc - kB;
  };
  EXPECT_EQ(end_pc(0), 6u);  // beqz taken
  EXPECT_EQ(end_pc(1), 8u);  // beqz not taken, bnez taken
}

TEST(Rvc, CJumpsBackward) {
  CoreHarness h;
  h.emit16(0x0001).emit16(0x9002).emit16(0xbff5);  // 0: c.nop ; 2: c.ebreak ; 4: c.j .-4
  h.run(kB + 4);                                     // 4 -> 0 -> 2
  EXPECT_EQ(h.hart().pc, kB + 2);
  EXPECT_EQ(h.stats().instructions, 3u);
}

TEST(Rvc, ArithmeticForms) {
  CoreHarness h;
  h.set(9, 0x80000000);
  h.set(10, 0x80000000);
  h.set(11, 0x0000FFFF);
  h.set(12, 10);
  h.set(13, 3);
  h.set(14, 3);
  h.emit16(0x8491);  // c.srai x9,4   -> F8000000
  h.emit16(0x8111);  // c.srli x10,4  -> 08000000
  h.emit16(0x99e1);  // c.andi x11,-8 -> FFF8
  h.emit16(0x8e15);  // c.sub x12,x13 -> 7
  h.emit16(0x8e35);  // c.xor x12,x13 -> 4
  h.emit16(0x8e55);  // c.or x12,x13  -> 7
  h.emit16(0x8e75);  // c.and x12,x13 -> 3
  h.emit16(0x077e);  // c.slli x14,31 -> 80000000
  h.emit16(0x7781);  // c.lui x15,0xfffe0 -> FFFE0000
  h.emit16(0x17fd);  // c.addi x15,-1 -> FFFDFFFF
  h.emit16(0x577d);  // c.li x14,-1 -> FFFFFFFF (after c.slli: see SlliBy31)
  h.emit16(0x9002);
  h.run();
  EXPECT_EQ(h.x(9), 0xF8000000u);
  EXPECT_EQ(h.x(10), 0x08000000u);
  EXPECT_EQ(h.x(11), 0x0000FFF8u);
  EXPECT_EQ(h.x(12), 3u);
  EXPECT_EQ(h.x(15), 0xFFFDFFFFu);
  EXPECT_EQ(h.x(14), 0xFFFFFFFFu);
}

TEST(Rvc, SlliBy31) {
  CoreHarness h;
  h.set(14, 3);
  h.emit16(0x077e).emit16(0x9002);  // c.slli x14,31
  h.run();
  EXPECT_EQ(h.x(14), 0x80000000u);
}

TEST(Rvc, CEbreakHalts) {
  CoreHarness h;
  h.emit16(0x9002);
  h.run();
  EXPECT_EQ(h.core().state(), sim::CoreState::kHalted);
  EXPECT_EQ(h.hart().pc, kB);
}

}  // namespace
}  // namespace gap8::test
