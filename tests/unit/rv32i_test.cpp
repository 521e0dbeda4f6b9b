// RV32I, Zicsr, Zifencei and the machine-mode system instructions, executed on one core
// (tests/unit/core_harness.hpp). Conventions: rd = x3, rs1 = x1, rs2 = x2 for single instructions.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core_harness.hpp"
#include "sim/error.hpp"

namespace gap8::test {
namespace {

constexpr uint32_t kB = CoreHarness::kBase;
constexpr uint32_t kD = CoreHarness::kData;

// ---- upper immediates and jumps --------------------------------------------------------------

TEST(Rv32iUpper, LuiPlacesImmediateInUpperBits) {
  CoreHarness h;
  h.program({rv::lui(5, 0x12345), rv::lui(6, 0x80000), rv::lui(7, 0xFFFFF), rv::kEbreak});
  h.set(5, 0xFFF);  // the low 12 bits are cleared, not kept
  h.run();
  EXPECT_EQ(h.x(5), 0x12345000u);
  EXPECT_EQ(h.x(6), 0x80000000u);
  EXPECT_EQ(h.x(7), 0xFFFFF000u);
}

TEST(Rv32iUpper, AuipcAddsToItsOwnPc) {
  CoreHarness h;
  h.program({rv::kNop, rv::kNop, rv::auipc(5, 0x1), rv::auipc(6, 0xFFFFF), rv::auipc(7, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), kB + 8 + 0x1000);
  EXPECT_EQ(h.x(6), kB + 12 - 0x1000);
  EXPECT_EQ(h.x(7), kB + 16);
}

TEST(Rv32iJump, JalLinksAndJumpsForward) {
  CoreHarness h;
  h.program({rv::jal(1, 12), rv::addi(3, 0, 1), rv::kEbreak, rv::addi(4, 0, 2), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(1), kB + 4);
  EXPECT_EQ(h.x(3), 0u);  // skipped
  EXPECT_EQ(h.x(4), 2u);
  EXPECT_EQ(h.hart().pc, kB + 16);
}

TEST(Rv32iJump, JalBackwardAndJalX0DoesNotLink) {
  CoreHarness h;
  // 0: j +12 ; 4: addi x4,x0,7 ; 8: ebreak ; 12: jal x0,-8
  h.program({rv::jal(0, 12), rv::addi(4, 0, 7), rv::kEbreak, rv::jal(0, -8), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(4), 7u);
  EXPECT_EQ(h.x(0), 0u);
  EXPECT_EQ(h.hart().pc, kB + 8);
}

TEST(Rv32iJump, JalrClearsBitZeroOfTheTarget) {
  CoreHarness h;
  h.program({rv::jalr(1, 5, 3), rv::kEbreak, rv::kEbreak, rv::addi(3, 0, 9), rv::kEbreak});
  h.set(5, kB + 9);  // 9 + 3 = 12; bit 0 of (kB + 12) is already 0
  h.run();
  EXPECT_EQ(h.x(3), 9u);
  EXPECT_EQ(h.x(1), kB + 4);

  CoreHarness odd;
  odd.program({rv::jalr(1, 5, 0), rv::kEbreak, rv::kEbreak, rv::addi(3, 0, 9), rv::kEbreak});
  odd.set(5, kB + 13);  // odd: bit 0 is cleared -> kB + 12
  odd.run();
  EXPECT_EQ(odd.x(3), 9u);
}

TEST(Rv32iJump, JalrWithRdEqualRs1UsesTheOldValue) {
  CoreHarness h;
  h.program({rv::jalr(5, 5, -4), rv::kEbreak, rv::kEbreak, rv::addi(3, 0, 1), rv::kEbreak});
  h.set(5, kB + 16);  // target kB + 12
  h.run();
  EXPECT_EQ(h.x(3), 1u);
  EXPECT_EQ(h.x(5), kB + 4);
}

// ---- branches ------------------------------------------------------------------------------------

// Returns true if the branch (rs1 = x1, rs2 = x2, offset +12) was taken.
bool taken(uint32_t branch, uint32_t a, uint32_t b) {
  CoreHarness h;
  h.program({branch, rv::addi(3, 0, 1), rv::kEbreak, rv::addi(3, 0, 2), rv::kEbreak});
  h.set(1, a);
  h.set(2, b);
  h.run();
  EXPECT_TRUE(h.x(3) == 1 || h.x(3) == 2);
  return h.x(3) == 2;
}

TEST(Rv32iBranch, BeqBne) {
  EXPECT_TRUE(taken(rv::beq(1, 2, 12), 5, 5));
  EXPECT_FALSE(taken(rv::beq(1, 2, 12), 5, 6));
  EXPECT_TRUE(taken(rv::bne(1, 2, 12), 5, 6));
  EXPECT_FALSE(taken(rv::bne(1, 2, 12), 0xFFFFFFFF, 0xFFFFFFFF));
}

TEST(Rv32iBranch, BltBgeAreSigned) {
  EXPECT_TRUE(taken(rv::blt(1, 2, 12), 0x80000000, 0x7FFFFFFF));   // INT_MIN < INT_MAX
  EXPECT_FALSE(taken(rv::blt(1, 2, 12), 0x7FFFFFFF, 0x80000000));
  EXPECT_TRUE(taken(rv::blt(1, 2, 12), 0xFFFFFFFF, 0));            // -1 < 0
  EXPECT_FALSE(taken(rv::blt(1, 2, 12), 7, 7));
  EXPECT_TRUE(taken(rv::bge(1, 2, 12), 7, 7));                     // equal
  EXPECT_TRUE(taken(rv::bge(1, 2, 12), 0, 0xFFFFFFFF));            // 0 >= -1
  EXPECT_FALSE(taken(rv::bge(1, 2, 12), 0x80000000, 0x7FFFFFFF));
}

TEST(Rv32iBranch, BltuBgeuAreUnsigned) {
  EXPECT_FALSE(taken(rv::bltu(1, 2, 12), 0x80000000, 0x7FFFFFFF));
  EXPECT_TRUE(taken(rv::bltu(1, 2, 12), 0, 0xFFFFFFFF));
  EXPECT_FALSE(taken(rv::bltu(1, 2, 12), 0xFFFFFFFF, 0xFFFFFFFF));
  EXPECT_TRUE(taken(rv::bgeu(1, 2, 12), 0xFFFFFFFF, 0));
  EXPECT_TRUE(taken(rv::bgeu(1, 2, 12), 3, 3));
  EXPECT_FALSE(taken(rv::bgeu(1, 2, 12), 0x7FFFFFFF, 0x80000000));
}

TEST(Rv32iBranch, BackwardBranchLoops) {
  CoreHarness h;
  // x1 = 5; loop: x3 += 1; x1 -= 1; bne x1,x0,loop
  h.program({rv::addi(1, 0, 5), rv::addi(3, 3, 1), rv::addi(1, 1, -1), rv::bne(1, 0, -8), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(3), 5u);
  EXPECT_EQ(h.stats().branches, 5u);
  EXPECT_EQ(h.stats().taken_branches, 4u);
}

// ---- loads and stores ---------------------------------------------------------------------------

TEST(Rv32iLoad, SignAndZeroExtension) {
  CoreHarness h;
  h.poke32(kD, 0x7F01FF80);  // bytes 80 FF 01 7F
  h.set(10, kD);
  h.program({rv::lb(11, 10, 0), rv::lbu(12, 10, 0), rv::lb(13, 10, 3), rv::lh(14, 10, 0),
             rv::lhu(15, 10, 0), rv::lh(16, 10, 2), rv::lw(17, 10, 0), rv::lbu(18, 10, 1), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(11), 0xFFFFFF80u);
  EXPECT_EQ(h.x(12), 0x00000080u);
  EXPECT_EQ(h.x(13), 0x0000007Fu);
  EXPECT_EQ(h.x(14), 0xFFFFFF80u);
  EXPECT_EQ(h.x(15), 0x0000FF80u);
  EXPECT_EQ(h.x(16), 0x00007F01u);
  EXPECT_EQ(h.x(17), 0x7F01FF80u);
  EXPECT_EQ(h.x(18), 0x000000FFu);
}

TEST(Rv32iLoad, NegativeAndMaximalOffsets) {
  CoreHarness h;
  h.poke32(kD - 2048, 0xA1A2A3A4);
  h.poke32(kD + 2044, 0xB1B2B3B4);
  h.set(10, kD);
  h.program({rv::lw(11, 10, -2048), rv::lw(12, 10, 2044), rv::lhu(13, 10, 2046), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(11), 0xA1A2A3A4u);
  EXPECT_EQ(h.x(12), 0xB1B2B3B4u);
  EXPECT_EQ(h.x(13), 0xB1B2u);
}

TEST(Rv32iStore, StoresWriteOnlyTheirWidth) {
  CoreHarness h;
  h.poke32(kD, 0x11111111);
  h.poke32(kD + 4, 0x22222222);
  h.poke32(kD + 8, 0x33333333);
  h.set(10, kD);
  h.set(5, 0xDEADBEEF);
  h.program({rv::sb(5, 10, 0), rv::sh(5, 10, 6), rv::sw(5, 10, 8), rv::sb(5, 10, -1), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.peek32(kD), 0x111111EFu);
  EXPECT_EQ(h.peek32(kD + 4), 0xBEEF2222u);
  EXPECT_EQ(h.peek32(kD + 8), 0xDEADBEEFu);
  EXPECT_EQ(h.peek8(kD - 1), 0xEFu);
  EXPECT_EQ(h.stats().stores, 4u);
}

TEST(Rv32iLoad, MisalignedAccessesWork) {
  CoreHarness h;
  h.poke32(kD, 0x44332211);
  h.poke32(kD + 4, 0x88776655);
  h.set(10, kD);
  h.set(5, 0xCAFEF00D);
  h.program({rv::lw(11, 10, 1), rv::lw(12, 10, 3), rv::lh(13, 10, 3), rv::lhu(14, 10, 1),
             rv::sw(5, 10, 10), rv::sh(5, 10, 15), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(11), 0x55443322u);
  EXPECT_EQ(h.x(12), 0x77665544u);
  EXPECT_EQ(h.x(13), 0x00005544u);
  EXPECT_EQ(h.x(14), 0x00003322u);
  EXPECT_EQ(h.peek32(kD + 8), 0xF00D0000u);
  EXPECT_EQ(h.peek32(kD + 12), 0x0D00CAFEu);
  EXPECT_EQ(h.peek8(kD + 16), 0xF0u);
}

TEST(Rv32iLoad, LoadIntoX0IsDiscarded) {
  CoreHarness h;
  h.poke32(kD, 0x12345678);
  h.set(10, kD);
  h.program({rv::lw(0, 10, 0), rv::add(3, 0, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(0), 0u);
  EXPECT_EQ(h.x(3), 0u);
  EXPECT_EQ(h.stats().loads, 1u);
}

TEST(Rv32iLoad, UnmappedLoadIsAGuestFaultNamingAddressPcAndCore) {
  CoreHarness h;
  h.set(10, 0x30000000);
  h.program({rv::kNop, rv::lw(11, 10, 4), rv::kEbreak});
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "load of 4 bytes at unmapped address 0x30000004");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000004");
    EXPECT_CONTAINS(e.what(), "core FC");
    EXPECT_EQ(e.code(), ExitCode::kGuestFault);
  }
}

TEST(Rv32iStore, UnmappedStoreIsAGuestFault) {
  CoreHarness h;
  h.set(10, 0x00001000);
  h.program({rv::sb(5, 10, 0), rv::kEbreak});
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "store of 1 byte at unmapped address 0x00001000");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000000");
  }
}

// ---- ALU ----------------------------------------------------------------------------------------

TEST(Rv32iAlu, AddiAndOverflowWraps) {
  EXPECT_EQ(CoreHarness::exec1(rv::addi(3, 1, -5), 3), 0xFFFFFFFEu);
  EXPECT_EQ(CoreHarness::exec1(rv::addi(3, 1, 2047), 1), 2048u);
  EXPECT_EQ(CoreHarness::exec1(rv::addi(3, 1, -2048), 0), 0xFFFFF800u);
  EXPECT_EQ(CoreHarness::exec1(rv::addi(3, 1, 1), 0x7FFFFFFF), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::addi(3, 1, 1), 0xFFFFFFFF), 0u);
}

TEST(Rv32iAlu, SltiSltiuCompareWithSignExtendedImmediate) {
  EXPECT_EQ(CoreHarness::exec1(rv::slti(3, 1, -1), 0x80000000), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::slti(3, 1, -1), 0xFFFFFFFF), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::slti(3, 1, 0), 0xFFFFFFFF), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::slti(3, 1, 5), 5), 0u);
  // sltiu: the immediate is sign-extended, then compared unsigned: -1 is 0xFFFFFFFF.
  EXPECT_EQ(CoreHarness::exec1(rv::sltiu(3, 1, -1), 0xFFFFFFFE), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltiu(3, 1, -1), 0xFFFFFFFF), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltiu(3, 1, 1), 0), 1u);  // seqz
  EXPECT_EQ(CoreHarness::exec1(rv::sltiu(3, 1, 1), 7), 0u);
}

TEST(Rv32iAlu, LogicImmediatesSignExtend) {
  EXPECT_EQ(CoreHarness::exec1(rv::xori(3, 1, -1), 0x12345678), 0xEDCBA987u);  // not
  EXPECT_EQ(CoreHarness::exec1(rv::xori(3, 1, 0x7FF), 0x0000F0F0), 0x0000F70Fu);
  EXPECT_EQ(CoreHarness::exec1(rv::ori(3, 1, -2048), 0x00000001), 0xFFFFF801u);
  EXPECT_EQ(CoreHarness::exec1(rv::andi(3, 1, -16), 0xFFFFFFFF), 0xFFFFFFF0u);
  EXPECT_EQ(CoreHarness::exec1(rv::andi(3, 1, 0x0F0), 0x12345678), 0x00000070u);
}

TEST(Rv32iAlu, ImmediateShiftsBy0And31) {
  EXPECT_EQ(CoreHarness::exec1(rv::slli(3, 1, 0), 0x80000001), 0x80000001u);
  EXPECT_EQ(CoreHarness::exec1(rv::slli(3, 1, 31), 0x00000003), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::srli(3, 1, 0), 0x80000001), 0x80000001u);
  EXPECT_EQ(CoreHarness::exec1(rv::srli(3, 1, 31), 0x80000000), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::srli(3, 1, 4), 0xF0000000), 0x0F000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::srai(3, 1, 0), 0x80000001), 0x80000001u);
  EXPECT_EQ(CoreHarness::exec1(rv::srai(3, 1, 31), 0x80000000), 0xFFFFFFFFu);
  EXPECT_EQ(CoreHarness::exec1(rv::srai(3, 1, 31), 0x7FFFFFFF), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::srai(3, 1, 4), 0xF0000000), 0xFF000000u);
}

TEST(Rv32iAlu, AddSubWrap) {
  EXPECT_EQ(CoreHarness::exec1(rv::add(3, 1, 2), 0x7FFFFFFF, 1), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::add(3, 1, 2), 0xFFFFFFFF, 2), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::sub(3, 1, 2), 0, 1), 0xFFFFFFFFu);
  EXPECT_EQ(CoreHarness::exec1(rv::sub(3, 1, 2), 0x80000000, 1), 0x7FFFFFFFu);
  EXPECT_EQ(CoreHarness::exec1(rv::sub(3, 1, 2), 10, 3), 7u);
}

TEST(Rv32iAlu, RegisterShiftsUseLowFiveBits) {
  EXPECT_EQ(CoreHarness::exec1(rv::sll(3, 1, 2), 1, 31), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::sll(3, 1, 2), 1, 32), 1u);      // 32 & 31 = 0
  EXPECT_EQ(CoreHarness::exec1(rv::sll(3, 1, 2), 1, 0xFFFFFFE1), 2u);
  EXPECT_EQ(CoreHarness::exec1(rv::srl(3, 1, 2), 0x80000000, 31), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::srl(3, 1, 2), 0x80000000, 0), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::srl(3, 1, 2), 0x80000000, 33), 0x40000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::sra(3, 1, 2), 0x80000000, 31), 0xFFFFFFFFu);
  EXPECT_EQ(CoreHarness::exec1(rv::sra(3, 1, 2), 0x80000000, 0), 0x80000000u);
  EXPECT_EQ(CoreHarness::exec1(rv::sra(3, 1, 2), 0x40000000, 63), 0u);
}

TEST(Rv32iAlu, SltSltuEdges) {
  EXPECT_EQ(CoreHarness::exec1(rv::slt(3, 1, 2), 0x80000000, 0x7FFFFFFF), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::slt(3, 1, 2), 0x7FFFFFFF, 0x80000000), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::slt(3, 1, 2), 0xFFFFFFFF, 0), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::slt(3, 1, 2), 4, 4), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltu(3, 1, 2), 0x80000000, 0x7FFFFFFF), 0u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltu(3, 1, 2), 0, 0xFFFFFFFF), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltu(3, 1, 2), 4, 4), 0u);
  // sltu rd, x0, rs2 is snez.
  EXPECT_EQ(CoreHarness::exec1(rv::sltu(3, 0, 2), 0, 9), 1u);
  EXPECT_EQ(CoreHarness::exec1(rv::sltu(3, 0, 2), 0, 0), 0u);
}

TEST(Rv32iAlu, LogicRegisterOps) {
  EXPECT_EQ(CoreHarness::exec1(rv::xor_(3, 1, 2), 0xFF00FF00, 0x0FF00FF0), 0xF0F0F0F0u);
  EXPECT_EQ(CoreHarness::exec1(rv::or_(3, 1, 2), 0xFF00FF00, 0x0FF00FF0), 0xFFF0FFF0u);
  EXPECT_EQ(CoreHarness::exec1(rv::and_(3, 1, 2), 0xFF00FF00, 0x0FF00FF0), 0x0F000F00u);
}

TEST(Rv32iAlu, WritesToX0AreDiscarded) {
  CoreHarness h;
  h.set(1, 0x1234);
  h.program({rv::addi(0, 1, 5), rv::lui(0, 0x12345), rv::add(0, 1, 1), rv::auipc(0, 1), rv::jal(0, 4),
             rv::add(3, 0, 0), rv::addi(4, 0, 0), rv::kEbreak});
  h.set(3, 0xFFFF);
  h.set(4, 0xFFFF);
  h.run();
  EXPECT_EQ(h.x(0), 0u);
  EXPECT_EQ(h.x(3), 0u);  // x0 read as zero after each write attempt
  EXPECT_EQ(h.x(4), 0u);
}

TEST(Rv32iFence, FenceAndFenceIAreNoOps) {
  CoreHarness h;
  h.set(1, 5);
  h.program({rv::kFence, rv::kFenceI, rv::addi(3, 1, 1), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(3), 6u);
  EXPECT_EQ(h.stats().instructions, 4u);
}

// ---- Zicsr and machine CSRs ---------------------------------------------------------------------

constexpr uint32_t kMstatus = 0x300, kMisa = 0x301, kMie = 0x304, kMtvec = 0x305, kMscratch = 0x340,
                   kMepc = 0x341, kMcause = 0x342, kMtval = 0x343, kMcycle = 0xB00, kMinstret = 0xB02,
                   kMhartid = 0xF14, kUhartid = 0x014, kCycle = 0xC00;

TEST(Rv32iCsr, CsrrwSwapsAndCsrrsCsrrcSetAndClear) {
  CoreHarness h;
  h.set(1, 0xF0F0F0F0);
  h.set(2, 0x0000FFFF);
  h.set(4, 0x00FF00FF);
  h.program({rv::csrrw(0, kMscratch, 1),   // mscratch = F0F0F0F0
             rv::csrrs(5, kMscratch, 2),   // x5 = F0F0F0F0, mscratch |= FFFF
             rv::csrrc(6, kMscratch, 4),   // x6 = F0F0FFFF, mscratch &= ~00FF00FF
             rv::csrrw(7, kMscratch, 0),   // x7 = F000FF00, mscratch = 0
             rv::csrrs(8, kMscratch, 0),   // read only
             rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), 0xF0F0F0F0u);
  EXPECT_EQ(h.x(6), 0xF0F0FFFFu);
  EXPECT_EQ(h.x(7), 0xF000FF00u);
  EXPECT_EQ(h.x(8), 0u);
  EXPECT_EQ(h.hart().mscratch, 0u);
}

TEST(Rv32iCsr, ImmediateForms) {
  CoreHarness h;
  h.program({rv::csrrwi(5, kMscratch, 31),  // x5 = 0, mscratch = 31
             rv::csrrci(6, kMscratch, 5),   // x6 = 31, mscratch = 26
             rv::csrrsi(7, kMscratch, 1),   // x7 = 26, mscratch = 27
             rv::csrrsi(8, kMscratch, 0),   // read, no write
             rv::kEbreak});
  h.hart().mscratch = 0;
  h.run();
  EXPECT_EQ(h.x(5), 0u);
  EXPECT_EQ(h.x(6), 31u);
  EXPECT_EQ(h.x(7), 26u);
  EXPECT_EQ(h.x(8), 27u);
  EXPECT_EQ(h.hart().mscratch, 27u);
}

TEST(Rv32iCsr, MhartidIsTheFcIdAndUhartidMirrorsIt) {
  CoreHarness h;
  h.program({rv::csrrs(5, kMhartid, 0), rv::csrrs(6, kUhartid, 0), rv::csrrsi(7, kMhartid, 0),
             rv::csrrci(8, kMhartid, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), 0x400u);
  EXPECT_EQ(h.x(6), 0x400u);
  EXPECT_EQ(h.x(7), 0x400u);
  EXPECT_EQ(h.x(8), 0x400u);
}

// A write to a read-only CSR, even of the value it holds and even with a zero in a register other than
// x0, is an illegal instruction (privileged spec 2.1; csrrs/csrrc only skip the write for rs1 = x0).
void expect_illegal_csr_write(uint32_t word) {
  CoreHarness h;
  h.program({rv::kNop, word, rv::kEbreak});
  h.set(6, 0);
  try {
    h.run();
    ADD_FAILURE() << "no fault for 0x" << std::hex << word;
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "illegal instruction");
    EXPECT_CONTAINS(e.what(), fmt::format("0x{:08x}", word));
    EXPECT_CONTAINS(e.what(), "PC 0x1c000004");
    EXPECT_CONTAINS(e.what(), "core FC");
  }
}

TEST(Rv32iCsr, WritingReadOnlyCsrsIsIllegal) {
  expect_illegal_csr_write(rv::csrrw(5, kMhartid, 6));
  expect_illegal_csr_write(rv::csrrw(0, kMhartid, 6));
  expect_illegal_csr_write(rv::csrrs(5, kMhartid, 6));
  expect_illegal_csr_write(rv::csrrwi(5, kMhartid, 0));
  expect_illegal_csr_write(rv::csrrw(5, kUhartid, 6));
  expect_illegal_csr_write(rv::csrrw(5, kCycle, 6));
}

TEST(Rv32iCsr, UnknownCsrIsIllegal) {
  CoreHarness h;
  h.program({rv::csrrs(5, 0x7C0, 0), rv::kEbreak});
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "CSR 0x7c0");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000000");
  }
}

TEST(Rv32iCsr, IllegalCsrWriteTrapsWhenEnabled) {
  CoreHarness h;
  h.hart().illegal_traps = true;
  h.hart().mtvec = kB + 0x100;
  h.program({rv::kNop, rv::csrrw(5, kMhartid, 6), rv::kEbreak});
  h.at(kB + 0x184).emit(rv::kEbreak);
  h.run();
  EXPECT_EQ(h.hart().pc, kB + 0x184);
  EXPECT_EQ(h.hart().mcause, 2u);
  EXPECT_EQ(h.hart().mepc, kB + 4);
  EXPECT_EQ(h.hart().mtval, rv::csrrw(5, kMhartid, 6));
  EXPECT_EQ(h.x(5), 0u);  // not written
  EXPECT_EQ(h.stats().cycles(), h.core().cycle());
}

TEST(Rv32iCsr, McycleAndMinstretCount) {
  CoreHarness h;
  h.program({rv::csrrs(5, kMcycle, 0), rv::kNop, rv::kNop, rv::csrrs(6, kMcycle, 0),
             rv::csrrs(7, kMinstret, 0), rv::kNop, rv::csrrs(8, kMinstret, 0), rv::csrrs(9, 0xB80, 0),
             rv::csrrs(10, kCycle, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(6) - h.x(5), 3u);  // three one-cycle instructions between the reads
  EXPECT_EQ(h.x(8) - h.x(7), 2u);
  EXPECT_EQ(h.x(7), 4u);           // four instructions retired before it
  EXPECT_EQ(h.x(9), 0u);           // mcycleh
  EXPECT_EQ(h.x(10), 8u);          // cycle mirrors mcycle
}

TEST(Rv32iCsr, McycleIsWritable) {
  CoreHarness h;
  h.set(1, 1000);
  h.program({rv::csrrw(0, kMcycle, 1), rv::csrrs(5, kMcycle, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), 1001u);
}

TEST(Rv32iCsr, WritingTheCountersMovesNeitherTheClockNorTheCounts) {
  // mcycle/minstret are views of the core's clock and count: a program that zeroes them must not
  // send its core back in time (the scheduler orders cores by their clocks) or undo its statistics.
  CoreHarness h;
  h.set(1, 0);
  h.set(2, 7);
  h.program({rv::kNop, rv::kNop, rv::csrrw(0, kMcycle, 1), rv::csrrw(0, 0xB80, 2), rv::csrrw(0, kMinstret, 1),
             rv::csrrs(5, kMcycle, 0), rv::csrrs(6, 0xB80, 0), rv::csrrs(7, kMinstret, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), 3u);  // written 0 three one-cycle instructions before
  EXPECT_EQ(h.x(6), 7u);
  EXPECT_EQ(h.x(7), 3u);  // written 0, then the write itself and two reads retired
  EXPECT_EQ(h.stats().instructions, 9u);
  EXPECT_EQ(h.stats().cycles(), h.core().cycle());
  EXPECT_GE(h.core().cycle(), 9u);
}

TEST(Rv32iCsr, MisaIsRv32ImcxAndIgnoresWrites) {
  CoreHarness h;
  h.set(1, 0);
  h.program({rv::csrrw(5, kMisa, 1), rv::csrrs(6, kMisa, 0), rv::kEbreak});
  h.run();
  constexpr uint32_t kExpected = (1u << 30) | (1u << ('C' - 'A')) | (1u << ('I' - 'A')) |
                                 (1u << ('M' - 'A')) | (1u << ('X' - 'A'));
  EXPECT_EQ(h.x(5), kExpected);
  EXPECT_EQ(h.x(6), kExpected);
}

TEST(Rv32iCsr, MstatusKeepsOnlyMieMpieAndReadsMppAsMachine) {
  CoreHarness h;
  h.set(1, 0xFFFFFFFF);
  h.program({rv::csrrw(0, kMstatus, 1), rv::csrrs(5, kMstatus, 0), rv::csrrci(0, kMstatus, 8),
             rv::csrrs(6, kMstatus, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), 0x1888u);  // MPP = 3, MPIE, MIE
  EXPECT_EQ(h.x(6), 0x1880u);
}

TEST(Rv32iCsr, MtvecIs256ByteAlignedAndMepcHalfwordAligned) {
  CoreHarness h;
  h.set(1, kB + 0x2FF);
  h.set(2, kB + 0x123);
  h.program({rv::csrrw(0, kMtvec, 1), rv::csrrs(5, kMtvec, 0), rv::csrrw(0, kMepc, 2),
             rv::csrrs(6, kMepc, 0), rv::csrrw(0, kMie, 2), rv::csrrs(7, kMie, 0), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(5), kB + 0x200);
  EXPECT_EQ(h.x(6), kB + 0x122);
  EXPECT_EQ(h.x(7), kB + 0x123);
}

// ---- ecall, mret, traps ------------------------------------------------------------------------

TEST(Rv32iTrap, EcallVectorsToMtvecPlus0x88AndMretReturns) {
  CoreHarness h;
  h.set(1, kB + 0x2C0);  // low bits of mtvec are ignored
  h.program({rv::csrrw(0, kMtvec, 1), rv::csrrsi(0, kMstatus, 8),  // MIE = 1
             rv::kEcall, rv::addi(20, 0, 42), rv::kEbreak});
  // Handler: record the trap CSRs, step mepc over the ecall, return.
  h.at(kB + 0x200 + 0x88)
      .program({rv::csrrs(10, kMepc, 0), rv::csrrs(11, kMcause, 0), rv::csrrs(12, kMstatus, 0),
                rv::csrrs(13, kMtval, 0), rv::addi(14, 10, 4), rv::csrrw(0, kMepc, 14), rv::kMret});
  h.run();
  EXPECT_EQ(h.x(10), kB + 8);        // mepc = the ecall
  EXPECT_EQ(h.x(11), 11u);           // environment call from M-mode
  EXPECT_EQ(h.x(12), 0x1880u);       // MIE cleared, MPIE = old MIE, MPP = M
  EXPECT_EQ(h.x(13), 0u);
  EXPECT_EQ(h.x(20), 42u);           // came back after the ecall
  EXPECT_EQ(h.hart().mstatus & 0x88u, 0x88u);  // mret: MIE = MPIE (1), MPIE = 1
}

TEST(Rv32iTrap, MretRestoresMieFromMpie) {
  CoreHarness h;
  h.hart().mstatus = 0x80;  // MPIE = 1, MIE = 0
  h.hart().mepc = kB + 8;
  h.program({rv::kMret, rv::kEbreak, rv::kEbreak});
  h.run();
  EXPECT_EQ(h.hart().pc, kB + 8);
  EXPECT_EQ(h.hart().mstatus & 0x88u, 0x88u);

  CoreHarness off;
  off.hart().mstatus = 0x08;  // MPIE = 0, MIE = 1
  off.hart().mepc = kB + 8;
  off.program({rv::kMret, rv::kEbreak, rv::kEbreak});
  off.run();
  EXPECT_EQ(off.hart().mstatus & 0x88u, 0x80u);  // MIE = 0, MPIE = 1
}

TEST(Rv32iIllegal, IllegalInstructionIsAGuestFaultWithPcWordAndCore) {
  CoreHarness h;
  h.program({rv::kNop, rv::kNop, 0xFFFFFFFF, rv::kEbreak});
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "illegal instruction 0xffffffff");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000008");
    EXPECT_CONTAINS(e.what(), "core FC");
    EXPECT_EQ(e.code(), ExitCode::kGuestFault);
  }
}

TEST(Rv32iIllegal, CompressedIllegalReportsSixteenBits) {
  CoreHarness h;
  h.program({rv::kNop});
  h.emit16(0x0000);
  try {
    h.run();
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_CONTAINS(e.what(), "illegal instruction 0x0000 ");
    EXPECT_CONTAINS(e.what(), "PC 0x1c000004");
  }
}

// Words that are neither RV32IMC nor Xpulpv2 (branch funct3 2/3 are p.beqimm/p.bneimm on GAP8).
TEST(Rv32iIllegal, Rv64ShiftAmountsAndUnknownFunctsAreIllegal) {
  for (uint32_t word : {0x02005013u,  // srli with shamt[5] = 1 (RV64 only)
                        0x02001013u,  // slli with shamt[5] = 1
                        0x42005013u,  // srai with shamt[5] = 1
                        0x40001033u,  // sll with funct7 0x20
                        0x00003067u,  // jalr with funct3 3
                        0x00003003u,  // ld (RV64)
                        0x00004073u,  // system funct3 4
                        0x00200073u,  // uret-like word, not GAP8
                        0x0000003Bu}) {  // OP-32 (addw)
    CoreHarness h;
    h.program({word, rv::kEbreak});
    EXPECT_THROW(h.run(), GuestFault) << std::hex << word;
  }
}

TEST(Rv32iIllegal, TrapsToMtvecPlus0x84WhenEnabled) {
  CoreHarness h;
  h.hart().illegal_traps = true;
  h.hart().mtvec = kB + 0x100;
  h.program({rv::kNop, 0xFFFFFFFF, rv::kEbreak});
  h.at(kB + 0x184).emit(rv::kEbreak);
  h.run();
  EXPECT_EQ(h.hart().pc, kB + 0x184);
  EXPECT_EQ(h.hart().mcause, 2u);
  EXPECT_EQ(h.hart().mepc, kB + 4);
  EXPECT_EQ(h.hart().mtval, 0xFFFFFFFFu);
}

TEST(Rv32iEbreak, HaltsAtItsOwnPc) {
  CoreHarness h;
  h.program({rv::kNop, rv::kEbreak, rv::addi(3, 0, 1)});
  h.run();
  EXPECT_EQ(h.core().state(), sim::CoreState::kHalted);
  EXPECT_EQ(h.hart().pc, kB + 4);
  EXPECT_EQ(h.x(3), 0u);
  EXPECT_EQ(h.stats().instructions, 2u);
}

TEST(Rv32iWfi, PutsTheCoreToSleep) {
  CoreHarness h;
  h.program({rv::kWfi, rv::kEbreak});
  h.core().reset(kB);
  h.core().run(1000);
  EXPECT_EQ(h.core().state(), sim::CoreState::kSleeping);
  EXPECT_EQ(h.hart().pc, kB + 4);
}

}  // namespace
}  // namespace gap8::test
