// The decoder built from the instruction tables: no unintended overlaps in GAP8's tables, the
// overlap check itself (on toy tables, so that it can be seen to fail), decode priorities, operand
// masks, and the disassembly text (checked against riscv64-unknown-elf-objdump -M numeric,no-aliases
// when the test was written).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "core_harness.hpp"
#include "isa/decoder.hpp"
#include "isa/formats.hpp"

namespace gap8::test {
namespace {

using isa::Decoder;
using isa::DecodedInsn;
using isa::Format;
using isa::InsnDef;
using isa::InsnTable;
namespace tag = isa::tag;

void nothing(isa::Hart&, const DecodedInsn&) {}

std::string describe(const std::vector<isa::Overlap>& v) {
  std::string s;
  for (const auto& o : v) s += fmt::format("{} / {} (e.g. 0x{:08x})\n", o.a->mnemonic, o.b->mnemonic, o.example);
  return s;
}

TEST(Decoder, Gap8TablesHaveNoUnintendedOverlaps) {
  // Any overlap fails the test. Declared ones are not reported (isa/decoder.cpp
  // unintended_overlaps()): a kSubset row inside its own table, and a kAlias row that repeats
  // another row word for word, in an earlier table or in its own (p.clipi for p.clip, ...).
  std::vector<isa::Overlap> found = Decoder::gap8().unintended_overlaps();
  EXPECT_TRUE(found.empty()) << describe(found);
}

TEST(Decoder, BaseTableHasEveryRv32imInstructionOnce) {
  const Decoder& d = Decoder::gap8();
  ASSERT_GE(d.tables().size(), 1u);
  EXPECT_STREQ(d.tables()[0].name, "rv32im");
  const char* const kAll[] = {
      "lui",   "auipc", "jal",   "jalr",   "beq",    "bne",    "blt",   "bge",    "bltu",    "bgeu",
      "lb",    "lh",    "lw",    "lbu",    "lhu",    "sb",     "sh",    "sw",     "addi",    "slti",
      "sltiu", "xori",  "ori",   "andi",   "slli",   "srli",   "srai",  "add",    "sub",     "sll",
      "slt",   "sltu",  "xor",   "srl",    "sra",    "or",     "and",   "fence",  "fence.i", "ecall",
      "ebreak", "mret", "wfi",   "csrrw",  "csrrs",  "csrrc",  "csrrwi", "csrrsi", "csrrci", "mul",
      "mulh",  "mulhsu", "mulhu", "div",   "divu",   "rem",    "remu"};
  EXPECT_EQ(d.tables()[0].rows.size(), std::size(kAll));
  for (const char* m : kAll) {
    int n = 0;
    for (const InsnDef& r : d.tables()[0].rows) n += std::string(r.mnemonic) == m;
    EXPECT_EQ(n, 1) << m;
  }
}

// Two rows of one table: a general addi-like row and a more specific one that is not declared a
// subset. The check must report them, with a word that both match.
constexpr InsnDef kToyOverlap[] = {
    {"general", 0x00000013, 0x0000707f, Format::kI, 0, nothing},
    {"specific", 0x00000013, 0xfff0707f, Format::kI, 0, nothing},
    {"disjoint", 0x00001013, 0x0000707f, Format::kI, 0, nothing},
};

TEST(DecoderOverlap, UndeclaredOverlapIsReported) {
  Decoder d({InsnTable{"toy", kToyOverlap}});
  auto v = d.unintended_overlaps();
  ASSERT_EQ(v.size(), 1u) << describe(v);
  std::string names = std::string(v[0].a->mnemonic) + "/" + v[0].b->mnemonic;
  EXPECT_TRUE(names == "general/specific" || names == "specific/general") << names;
  for (const InsnDef* r : {v[0].a, v[0].b}) EXPECT_EQ(v[0].example & r->mask, r->match) << r->mnemonic;
}

constexpr InsnDef kToySubset[] = {
    {"general", 0x00000013, 0x0000707f, Format::kI, 0, nothing},
    {"special", 0x00000013, 0xfff0707f, Format::kI, tag::kSubset, nothing},
};

TEST(DecoderOverlap, DeclaredSubsetInItsOwnTableIsNotReportedAndWins) {
  Decoder d({InsnTable{"toy", kToySubset}});
  EXPECT_TRUE(d.unintended_overlaps().empty());
  DecodedInsn x;
  ASSERT_TRUE(d.decode(0x00000013, x));  // both match: the specific row is tried first
  EXPECT_STREQ(d.def(x.def).mnemonic, "special");
  ASSERT_TRUE(d.decode(0x00100013, x));
  EXPECT_STREQ(d.def(x.def).mnemonic, "general");
}

constexpr InsnDef kToyBase[] = {{"base", 0x00000033, 0xfe00707f, Format::kR, 0, nothing}};
constexpr InsnDef kToyExtSubset[] = {{"ext", 0x00000033, 0xffffffff, Format::kR, tag::kSubset, nothing}};
constexpr InsnDef kToyAlias[] = {{"p.alias", 0x00000033, 0xfe00707f, Format::kR, tag::kAlias, nothing}};
constexpr InsnDef kToyAliasWider[] = {{"p.wider", 0x00000033, 0x0000707f, Format::kR, tag::kAlias, nothing}};
constexpr InsnDef kToyPlainDup[] = {{"dup", 0x00000033, 0xfe00707f, Format::kR, 0, nothing}};

TEST(DecoderOverlap, SubsetAcrossTablesIsReported) {
  Decoder d({InsnTable{"base", kToyBase}, InsnTable{"ext", kToyExtSubset}});
  EXPECT_EQ(d.unintended_overlaps().size(), 1u);
}

TEST(DecoderOverlap, ExactAliasOfAnEarlierTableIsNotReportedAndNeverDecoded) {
  Decoder d({InsnTable{"base", kToyBase}, InsnTable{"ext", kToyAlias}});
  EXPECT_TRUE(d.unintended_overlaps().empty());
  DecodedInsn x;
  ASSERT_TRUE(d.decode(0x00000033, x));
  EXPECT_STREQ(d.def(x.def).mnemonic, "base");
}

TEST(DecoderOverlap, AliasThatIsNotExactOrDuplicateWithoutTagIsReported) {
  EXPECT_EQ(Decoder({InsnTable{"base", kToyBase}, InsnTable{"ext", kToyAliasWider}}).unintended_overlaps().size(), 1u);
  EXPECT_EQ(Decoder({InsnTable{"base", kToyBase}, InsnTable{"ext", kToyPlainDup}}).unintended_overlaps().size(), 1u);
  EXPECT_EQ(Decoder({InsnTable{"base", kToyBase}, InsnTable{"base2", kToyBase}}).unintended_overlaps().size(), 1u);
}

TEST(DecoderOverlap, EarlierTableWinsOverALaterOne) {
  Decoder d({InsnTable{"base", kToyBase}, InsnTable{"ext", kToyExtSubset}});
  DecodedInsn x;
  ASSERT_TRUE(d.decode(0x00000033, x));
  EXPECT_STREQ(d.def(x.def).mnemonic, "base");  // even though ext's row is more specific
}

constexpr InsnDef kBadMatch[] = {{"bad", 0x00001013, 0x0000007f, Format::kI, 0, nothing}};
constexpr InsnDef kNoOpcode[] = {{"bad", 0x00000000, 0x00007000, Format::kI, 0, nothing}};

TEST(DecoderOverlap, MalformedRowsAreRejected) {
  EXPECT_THROW(Decoder({InsnTable{"t", kBadMatch}}), std::logic_error);
  EXPECT_THROW(Decoder({InsnTable{"t", kNoOpcode}}), std::logic_error);
}

// ---- decode: operands and register masks ---------------------------------------------------------

DecodedInsn decode(uint32_t w) {
  DecodedInsn d;
  EXPECT_TRUE(Decoder::gap8().decode(w, d)) << std::hex << w;
  return d;
}
constexpr uint32_t bit(unsigned r) { return 1u << r; }

// Every load and store knows the bytes it moves from its decoded form (the trace and the watchpoints
// read it): the size its mnemonic names (b, h, w; p.elw a word), for every row of every table and for
// the compressed forms.
TEST(DecoderOperands, EveryLoadAndStoreHasTheSizeItsMnemonicNames) {
  auto named_size = [](std::string m) -> unsigned {
    for (const char* prefix : {"p.", "c."})
      if (m.rfind(prefix, 0) == 0) m = m.substr(2);
    if (m == "elw") return 4;
    switch (m.size() >= 2 ? m[1] : '?') {
      case 'b': return 1;
      case 'h': return 2;
      case 'w': return 4;
      default: return 0;
    }
  };
  int checked = 0;
  for (const InsnTable& t : Decoder::gap8().tables()) {
    for (const InsnDef& r : t.rows) {
      if ((r.tags & (tag::kLoad | tag::kStore)) == 0) continue;
      const DecodedInsn d = decode(r.match);
      EXPECT_EQ(d.access_size, named_size(r.mnemonic)) << r.mnemonic << " 0x" << std::hex << r.match;
      ++checked;
    }
  }
  EXPECT_GE(checked, 40);  // 8 RV32I, 32 Xpulpv2, p.elw
  for (uint32_t c : {0x4000u, 0xC000u, 0x4082u, 0xC002u})  // c.lw, c.sw, c.lwsp, c.swsp
    EXPECT_EQ(decode(c).access_size, 4u) << std::hex << c;
  EXPECT_EQ(decode(0x00000013).access_size, 0u);  // addi: no access
}

TEST(DecoderOperands, RegisterMasks) {
  DecodedInsn d = decode(rv::sw(5, 2, 8));
  EXPECT_EQ(d.reads, bit(5) | bit(2));
  EXPECT_EQ(d.writes, 0u);
  EXPECT_EQ(d.imm, 8);
  d = decode(rv::beq(1, 2, -16));
  EXPECT_EQ(d.reads, bit(1) | bit(2));
  EXPECT_EQ(d.writes, 0u);
  EXPECT_EQ(d.imm, -16);
  d = decode(rv::addi(0, 5, 1));
  EXPECT_EQ(d.reads, bit(5));
  EXPECT_EQ(d.writes, 0u);  // x0 is never a dependency
  d = decode(rv::lw(8, 15, -12));
  EXPECT_EQ(d.reads, bit(15));
  EXPECT_EQ(d.writes, bit(8));
  EXPECT_EQ(d.imm, -12);
  d = decode(rv::lui(5, 0xFFFFF));
  EXPECT_EQ(d.reads, 0u);
  EXPECT_EQ(d.writes, bit(5));
  EXPECT_EQ(static_cast<uint32_t>(d.imm), 0xFFFFF000u);
  d = decode(rv::jal(1, -2048));
  EXPECT_EQ(d.writes, bit(1));
  EXPECT_EQ(d.imm, -2048);
  d = decode(rv::csrrwi(3, 0x340, 17));
  EXPECT_EQ(d.reads, 0u);  // the uimm field is not a register
  EXPECT_EQ(d.imm, 0x340);
  EXPECT_EQ(d.imm2, 17);
  d = decode(rv::kEcall);
  EXPECT_EQ(d.reads | d.writes, 0u);
  EXPECT_TRUE(d.tags & tag::kEcall);
}

TEST(DecoderOperands, ImmediatesAtTheirLimits) {
  EXPECT_EQ(decode(rv::addi(1, 1, -2048)).imm, -2048);
  EXPECT_EQ(decode(rv::addi(1, 1, 2047)).imm, 2047);
  EXPECT_EQ(decode(rv::sw(1, 1, -2048)).imm, -2048);
  EXPECT_EQ(decode(rv::sw(1, 1, 2047)).imm, 2047);
  EXPECT_EQ(decode(rv::beq(1, 1, -4096)).imm, -4096);
  EXPECT_EQ(decode(rv::beq(1, 1, 4094)).imm, 4094);
  EXPECT_EQ(decode(rv::jal(0, -(1 << 20))).imm, -(1 << 20));
  EXPECT_EQ(decode(rv::jal(0, (1 << 20) - 2)).imm, (1 << 20) - 2);
  EXPECT_EQ(decode(rv::srai(1, 1, 31)).imm, 31);
}

TEST(DecoderOperands, TagsOfBaseRows) {
  EXPECT_TRUE(decode(rv::lw(1, 2, 0)).tags & tag::kLoad);
  EXPECT_TRUE(decode(rv::sb(1, 2, 0)).tags & tag::kStore);
  EXPECT_TRUE(decode(rv::bltu(1, 2, 8)).tags & tag::kBranch);
  EXPECT_TRUE(decode(rv::jal(1, 8)).tags & tag::kJal);
  EXPECT_TRUE(decode(rv::jalr(1, 2, 0)).tags & tag::kJalr);
  EXPECT_TRUE(decode(rv::mul(1, 2, 3)).tags & tag::kMul);
  EXPECT_TRUE(decode(rv::mulhsu(1, 2, 3)).tags & tag::kMulH);
  EXPECT_TRUE(decode(rv::remu(1, 2, 3)).tags & tag::kDiv);
  EXPECT_TRUE(decode(rv::csrrs(1, 0x300, 0)).tags & tag::kCsr);
  EXPECT_TRUE(decode(rv::kMret).tags & tag::kMret);
  EXPECT_TRUE(decode(rv::kWfi).tags & tag::kWfi);
  EXPECT_TRUE(decode(rv::kEbreak).tags & tag::kEbreak);
  EXPECT_EQ(decode(rv::add(1, 2, 3)).tags, 0u);
}

// ---- disassembly ---------------------------------------------------------------------------------

std::string dis(uint32_t w, uint32_t pc = 0x1C000000) {
  DecodedInsn d;
  Decoder::gap8().decode(w, d);
  return Decoder::gap8().disassemble(d, pc);
}

TEST(Disassembly, BaseInstructionsInNumericObjdumpSyntax) {
  EXPECT_EQ(dis(rv::addi(10, 11, -5)), "addi\tx10,x11,-5");
  EXPECT_EQ(dis(rv::lw(8, 15, -12)), "lw\tx8,-12(x15)");
  EXPECT_EQ(dis(rv::sw(5, 2, 8)), "sw\tx5,8(x2)");
  EXPECT_EQ(dis(rv::lui(5, 0x12345)), "lui\tx5,0x12345");
  EXPECT_EQ(dis(rv::auipc(6, 0xFFFFF)), "auipc\tx6,0xfffff");
  EXPECT_EQ(dis(rv::jalr(1, 5, 0)), "jalr\tx1,0(x5)");
  EXPECT_EQ(dis(rv::add(1, 2, 3)), "add\tx1,x2,x3");
  EXPECT_EQ(dis(rv::sub(31, 30, 29)), "sub\tx31,x30,x29");
  EXPECT_EQ(dis(rv::sltiu(5, 6, -1)), "sltiu\tx5,x6,-1");
  EXPECT_EQ(dis(rv::mul(1, 2, 3)), "mul\tx1,x2,x3");
  EXPECT_EQ(dis(rv::divu(4, 5, 6)), "divu\tx4,x5,x6");
  EXPECT_EQ(dis(rv::kEcall), "ecall");
  EXPECT_EQ(dis(rv::kEbreak), "ebreak");
  EXPECT_EQ(dis(rv::kMret), "mret");
  EXPECT_EQ(dis(rv::kWfi), "wfi");
  EXPECT_EQ(dis(rv::kFence), "fence\tiorw,iorw");
  EXPECT_EQ(dis(rv::kFenceI), "fence.i");
}

TEST(Disassembly, BranchAndJumpTargetsAreAbsoluteHex) {
  EXPECT_EQ(dis(rv::beq(1, 2, -16), 0x1C000014), "beq\tx1,x2,1c000004");
  EXPECT_EQ(dis(rv::bgeu(11, 12, 2048), 0x1C000018), "bgeu\tx11,x12,1c000818");
  EXPECT_EQ(dis(rv::jal(1, 8), 0x1C00001C), "jal\tx1,1c000024");
  EXPECT_EQ(dis(rv::jal(0, -4), 0x1C000020), "jal\tx0,1c00001c");
  EXPECT_EQ(dis(rv::jal(0, -4), 0), "jal\tx0,fffffffc");  // wraps like the hardware
}

TEST(Disassembly, CsrNames) {
  EXPECT_EQ(dis(rv::csrrs(5, 0x300, 0)), "csrrs\tx5,mstatus,x0");
  EXPECT_EQ(dis(rv::csrrw(0, 0x305, 6)), "csrrw\tx0,mtvec,x6");
  EXPECT_EQ(dis(rv::csrrs(7, 0xF14, 0)), "csrrs\tx7,mhartid,x0");
  EXPECT_EQ(dis(rv::csrrwi(0, 0x340, 5)), "csrrwi\tx0,mscratch,5");
  EXPECT_EQ(dis(rv::csrrs(5, 0x341, 0)), "csrrs\tx5,mepc,x0");
  EXPECT_EQ(dis(rv::csrrs(5, 0x342, 0)), "csrrs\tx5,mcause,x0");
  EXPECT_EQ(dis(rv::csrrs(5, 0xB00, 0)), "csrrs\tx5,mcycle,x0");
  EXPECT_EQ(dis(rv::csrrs(5, 0x014, 0)), "csrrs\tx5,uhartid,x0");
  EXPECT_EQ(dis(rv::csrrs(5, 0x7C0, 0)), "csrrs\tx5,0x7c0,x0");  // no name: hex number
}

TEST(Disassembly, ShiftAmountsAsObjdumpPrintsThem) {
  // binutils prints the shift amount of slli/srli/srai in hex ("slli x5,x6,0x1f"), unlike the
  // immediate of addi (isa/formats.cpp print_operands(), Format::kIShift).
  EXPECT_EQ(dis(rv::slli(5, 6, 31)), "slli\tx5,x6,0x1f");
  EXPECT_EQ(dis(rv::srli(5, 6, 0)), "srli\tx5,x6,0x0");
  EXPECT_EQ(dis(rv::srai(5, 6, 3)), "srai\tx5,x6,0x3");
}

TEST(Disassembly, CompressedInstructionsPrintAsTheirBaseForm) {
  EXPECT_EQ(dis(0x1281), "addi\tx5,x5,-32");             // c.addi x5,-32
  EXPECT_EQ(dis(0x2019, 0x1C000012), "jal\tx1,1c000018");  // c.jal .+6
  EXPECT_EQ(dis(0x8082), "jalr\tx0,0(x1)");               // c.jr x1 (ret)
  EXPECT_EQ(dis(0x4322), "lw\tx6,8(x2)");                 // c.lwsp x6,8(sp)
  EXPECT_EQ(dis(0x9002), "ebreak");                       // c.ebreak
}

TEST(Disassembly, VectorLaneIndexIsMaskedToTheLaneBits) {
  // pv.extract(u)/pv.insert print their Imm6 masked to the lane: 1 bit for .h, 2 for .b (GAP8's
  // binutils, opcodes/riscv-dis.c operands "bf"/"bF"), not the whole field.
  auto vi = [](uint32_t match, uint32_t imm6) {  // rd = x3, rs1 = x1; Imm6[0] = bit 25, [5:1] = 24:20
    return match | (3u << 7) | (1u << 15) | ((imm6 & 1u) << 25) | ((imm6 >> 1) << 20);
  };
  EXPECT_EQ(dis(vi(0x78006057, 63)), "pv.extract.h\tx3,x1,1");
  EXPECT_EQ(dis(vi(0x78006057, 62)), "pv.extract.h\tx3,x1,0");
  EXPECT_EQ(dis(vi(0x78007057, 63)), "pv.extract.b\tx3,x1,3");
  EXPECT_EQ(dis(vi(0x78007057, 62)), "pv.extract.b\tx3,x1,2");
  EXPECT_EQ(dis(vi(0x90006057, 7)), "pv.extractu.h\tx3,x1,1");
  EXPECT_EQ(dis(vi(0x90007057, 5)), "pv.extractu.b\tx3,x1,1");
  EXPECT_EQ(dis(vi(0xb0006057, 2)), "pv.insert.h\tx3,x1,0");
  EXPECT_EQ(dis(vi(0xb0007057, 46)), "pv.insert.b\tx3,x1,2");
}

TEST(Disassembly, IllegalWordsPrintAsHex) {
  EXPECT_EQ(dis(0xFFFFFFFF), "0xffffffff");
  EXPECT_EQ(dis(0x0000), "0x0000");
  EXPECT_EQ(dis(0x4002), "0x4002");  // c.lwsp x0
}

}  // namespace
}  // namespace gap8::test
