// The core's timing rules against sim/core/timing.hpp's defaults (each cites its source). Every
// program ends with ebreak, which costs 1 cycle; expected counts are written as sums so that each
// term can be traced to a rule.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "core_harness.hpp"
#include "sim/core/timing.hpp"

namespace gap8::test {
namespace {

constexpr uint32_t kB = CoreHarness::kBase;
constexpr uint32_t kD = CoreHarness::kData;
constexpr uint64_t kEbreak = 1;
using sim::TimingParams;

uint64_t cycles(std::initializer_list<uint32_t> words, TimingParams t = {}) {
  return CoreHarness::cycles_of(words, t);
}
template <typename Init>
uint64_t cycles(std::initializer_list<uint32_t> words, Init init, TimingParams t = {}) {
  return CoreHarness::cycles_of(words, init, t);
}
auto with_data(uint32_t reg = 10) {
  return [reg](CoreHarness& h) { h.set(reg, kD); };
}

TEST(Timing, DefaultsAreTheCitedValues) {
  TimingParams t;
  EXPECT_EQ(t.load_use_stall, 1u);
  EXPECT_EQ(t.branch_taken_penalty, 2u);
  EXPECT_EQ(t.jump_penalty, 1u);
  EXPECT_EQ(t.jalr_dependency_stall, 1u);
  EXPECT_EQ(t.unaligned_target_penalty, 1u);
  EXPECT_EQ(t.mul_result_latency, 1u);
  EXPECT_EQ(t.mulh_cycles, 5u);
  EXPECT_EQ(t.div_by_zero_cycles, 35u);
  EXPECT_EQ(t.misaligned_penalty, 1u);
  EXPECT_EQ(t.csr_cycles, 1u);
  EXPECT_EQ(t.mret_cycles, 5u);
  EXPECT_EQ(t.div_cycles(0), 35u);
  EXPECT_EQ(t.div_cycles(1), 34u);          // clz(1) = 31, + 3
  EXPECT_EQ(t.div_cycles(0x80000000), 3u);  // clz = 0: the fastest
  EXPECT_EQ(t.div_cycles(0xFFFF), 19u);
}

TEST(Timing, SimpleAluIsOneCycle) {
  EXPECT_EQ(cycles({}), kEbreak);
  EXPECT_EQ(cycles({rv::addi(1, 0, 1)}), 1 + kEbreak);
  EXPECT_EQ(cycles({rv::addi(1, 0, 1), rv::add(2, 1, 1), rv::sub(3, 2, 1), rv::lui(4, 1), rv::slli(5, 4, 3)}),
            5 + kEbreak);  // back-to-back dependencies forward without stalls
}

TEST(Timing, LoadUseStallsOnceAndIndependentLoadsDoNot) {
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::addi(6, 7, 1)}, with_data()), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::addi(6, 5, 1)}, with_data()), 2 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::sw(5, 10, 4)}, with_data()), 2 + 1 + kEbreak);   // store data
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::lw(6, 5, 0)}, [](CoreHarness& h) {
              h.set(10, kD);
              h.poke32(kD, kD + 8);
            }),
            2 + 1 + kEbreak);  // address
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::addi(5, 7, 1)}, with_data()), 2 + 1 + kEbreak);  // WAW, ALU port
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::kNop, rv::addi(6, 5, 1)}, with_data()), 3 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(0, 10, 0), rv::add(6, 0, 0)}, with_data()), 2 + kEbreak);  // x0 never stalls
  EXPECT_EQ(cycles({rv::lbu(5, 10, 0), rv::addi(6, 5, 1)}, with_data()), 2 + 1 + kEbreak);
}

// The load stall's write-after-write term (sim::hazard_registers). RTL18 riscv_controller.sv
// load_stall_o compares the EX load's rd with the ID instruction's regfile_alu_waddr_id: its bits
// 11:7, or rs1 for the post-increment opcodes, whether it writes them or not.
constexpr uint32_t lw_pi(uint32_t rd, uint32_t rs1, int32_t imm) { return rv::i(imm, rs1, 2, rd, 0x0b); }  // p.lw rd,imm(rs1!)
constexpr uint32_t sw_pi(uint32_t rs2, uint32_t rs1, int32_t imm) { return rv::s(imm, rs2, rs1, 2, 0x2b); }  // p.sw rs2,imm(rs1!)
constexpr uint32_t elw(uint32_t rd, uint32_t rs1, int32_t imm) { return rv::i(imm, rs1, 6, rd, 0x03); }
auto data_in(std::initializer_list<unsigned> regs) {
  return [regs](CoreHarness& h) {
    for (unsigned r : regs) h.set(r, kD);
  };
}

TEST(Timing, Rtl18LoadWawComparesTheNextRdFieldWrittenOrNot) {
  // A load after a load to the same rd stalls (both have it in bits 11:7).
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::lw(5, 10, 4)}, with_data()), 2 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::lbu(5, 10, 1)}, with_data()), 2 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), elw(5, 10, 4)}, with_data()), 2 + 1 + kEbreak);
  // 16 back-to-back lw t1, 0(a0): 1 + 15 * 2.
  CoreHarness h;
  for (int k = 0; k < 16; ++k) h.emit(rv::lw(6, 10, 0));
  h.emit(rv::kEbreak);
  h.set(10, kD);
  EXPECT_EQ(h.run(), 31 + kEbreak);
  EXPECT_EQ(h.stats().load_use, 15u);
  // A store whose immediate bits 4:0 (in bits 11:7) equal the loaded rd: a false dependency.
  EXPECT_EQ(cycles({rv::lw(8, 10, 0), rv::sw(4, 11, 8)}, data_in({10, 11})), 2 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(8, 10, 0), rv::sw(4, 11, 12)}, data_in({10, 11})), 2 + kEbreak);
  // A branch whose offset bits put 8 in bits 11:7 (offset 8: imm[4:1] = 0100, imm[11] = 0), not taken.
  EXPECT_EQ(cycles({rv::lw(8, 10, 0), rv::bne(0, 0, 8), rv::kNop}, with_data()), 2 + 1 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(9, 10, 0), rv::bne(0, 0, 8), rv::kNop}, with_data()), 2 + 1 + kEbreak);
  // A compressed store is compared in its 32-bit form: c.sw x9, 8(x10) is sw with bits 11:7 = 8.
  CoreHarness c;
  c.emit(rv::lw(8, 10, 0)).emit16(0xC504).emit16(0x0001).emit(rv::kEbreak);  // c.sw x9,8(x10); c.nop
  c.set(10, kD);
  EXPECT_EQ(c.run(), 3 + 1 + kEbreak);
}

TEST(Timing, Rtl18LoadWawOfPostIncrementFormsComparesRs1) {
  // p.lw x5, 4(x11!) after lw x5: its ALU-port address is rs1 (x11), so no stall...
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), lw_pi(5, 11, 4)}, data_in({10, 11})), 2 + kEbreak);
  // ... but p.sw x4, 4(x5!) after lw x5 stalls (rs1 is read, and is the ALU-port address).
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), sw_pi(4, 5, 4)}, [](CoreHarness& h) {
              h.set(10, kD);
              h.poke32(kD, kD + 8);
            }),
            2 + 1 + kEbreak);
  // A post-increment load in EX: its rs1 update goes through the ALU port (forwarded); only its rd
  // is a load result.
  EXPECT_EQ(cycles({lw_pi(5, 10, 4), rv::addi(6, 10, 1)}, with_data()), 2 + kEbreak);
  EXPECT_EQ(cycles({lw_pi(5, 10, 4), rv::addi(6, 5, 1)}, with_data()), 2 + 1 + kEbreak);
}

TEST(Timing, LoadWawAluWritesOnlyIsAParameter) {
  // RI5CY from March 2019 (load_waw_alu_writes_only = 1): only an ALU-port write of the rd stalls.
  TimingParams t;
  t.load_waw_alu_writes_only = 1;
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::lw(5, 10, 4)}, with_data(), t), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), elw(5, 10, 4)}, with_data(), t), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::addi(5, 7, 1)}, with_data(), t), 2 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(8, 10, 0), rv::sw(4, 11, 8)}, data_in({10, 11}), t), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), lw_pi(5, 11, 4)}, data_in({10, 11}), t), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), lw_pi(6, 5, 4)}, [](CoreHarness& h) {
              h.set(10, kD);
              h.poke32(kD, kD + 8);
            }, t),
            2 + 1 + kEbreak);  // rs1: read, and written back through the ALU port
  CoreHarness h(t);
  for (int k = 0; k < 16; ++k) h.emit(rv::lw(6, 10, 0));
  h.emit(rv::kEbreak);
  h.set(10, kD);
  EXPECT_EQ(h.run(), 16 + kEbreak);
  EXPECT_EQ(h.stats().load_use, 0u);
}

TEST(Timing, GvsocMulLatencyIgnoresTheRdFieldOfANonWriter) {
  // The mul-latency rule (a non-default parameter) stalls on a read or overwrite of the mul's rd,
  // not on the load stall's rd-field term: sw x4, 8(x11) after mul x8 does not stall.
  TimingParams t;
  t.mul_result_latency = 2;
  EXPECT_EQ(cycles({rv::mul(8, 1, 2), rv::sw(4, 11, 8)}, data_in({11}), t), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::mul(3, 1, 2), rv::addi(3, 0, 1)}, t), 2 + 1 + kEbreak);
}

TEST(Timing, LoadUseIsCountedInItsBucket) {
  CoreHarness h;
  h.program({rv::lw(5, 10, 0), rv::addi(6, 5, 1), rv::kEbreak});
  h.set(10, kD);
  h.run();
  EXPECT_EQ(h.stats().load_use, 1u);
  EXPECT_EQ(h.stats().loads, 1u);
  EXPECT_EQ(h.stats().cycles(), h.core().cycle());
}

TEST(Timing, TakenBranchCostsThreeNotTakenOne) {
  // beq x0,x0,+8 skips a nop.
  EXPECT_EQ(cycles({rv::beq(0, 0, 8), rv::kNop}), 3 + kEbreak);
  EXPECT_EQ(cycles({rv::bne(0, 0, 8), rv::kNop}), 1 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::blt(0, 1, 8), rv::kNop}, [](CoreHarness& h) { h.set(1, 1); }), 3 + kEbreak);
  EXPECT_EQ(cycles({rv::bgeu(0, 1, 8), rv::kNop}, [](CoreHarness& h) { h.set(1, 1); }), 1 + 1 + kEbreak);
}

TEST(Timing, JalCostsTwo) {
  EXPECT_EQ(cycles({rv::jal(0, 8), rv::kNop}), 2 + kEbreak);
  EXPECT_EQ(cycles({rv::jal(1, 4)}), 2 + kEbreak);
}

TEST(Timing, JalrCostsTwoAndOneMoreWhenRs1WasJustWritten) {
  // 0: addi x6/x5 ; 4: jalr x0,0(x5) ; 8: nop (skipped) ; 12: ebreak
  auto set5 = [](CoreHarness& h) { h.set(5, kB + 8); };
  EXPECT_EQ(cycles({rv::addi(6, 6, 4), rv::jalr(0, 5, 4), rv::kNop}, set5), 1 + 2 + kEbreak);
  EXPECT_EQ(cycles({rv::addi(5, 5, 4), rv::jalr(0, 5, 0), rv::kNop}, set5), 1 + 2 + 1 + kEbreak);
  // Two instructions back: no stall.
  EXPECT_EQ(cycles({rv::addi(5, 5, 8), rv::kNop, rv::jalr(0, 5, 0), rv::kNop}, [](CoreHarness& h) { h.set(5, kB + 8); }),
            1 + 1 + 2 + kEbreak);
}

TEST(Timing, MulIsOneCycleAndMulhFive) {
  EXPECT_EQ(cycles({rv::mul(3, 1, 2), rv::add(4, 3, 3)}), 1 + 1 + kEbreak);  // RTL: no mul stall
  EXPECT_EQ(cycles({rv::mulh(3, 1, 2)}), 5 + kEbreak);
  EXPECT_EQ(cycles({rv::mulhsu(3, 1, 2)}), 5 + kEbreak);
  EXPECT_EQ(cycles({rv::mulhu(3, 1, 2)}), 5 + kEbreak);
}

TEST(Timing, GvsocMulLatencyIsAParameter) {
  TimingParams t;
  t.mul_result_latency = 2;
  EXPECT_EQ(cycles({rv::mul(3, 1, 2), rv::add(4, 3, 3)}, t), 1 + 1 + 1 + kEbreak);
  EXPECT_EQ(cycles({rv::mul(3, 1, 2), rv::add(4, 5, 5)}, t), 1 + 1 + kEbreak);
  CoreHarness h(t);
  h.program({rv::mul(3, 1, 2), rv::add(4, 3, 3), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.stats().multicycle, 1u);
}

TEST(Timing, DivisionCyclesFollowTheDivisor) {
  auto div_cycles = [](uint32_t word, uint32_t divisor) {
    return cycles({word}, [divisor](CoreHarness& h) {
      h.set(1, 1000);
      h.set(2, divisor);
    }) - kEbreak;
  };
  EXPECT_EQ(div_cycles(rv::divu(3, 1, 2), 1), 34u);           // clz(1) + 3
  EXPECT_EQ(div_cycles(rv::divu(3, 1, 2), 0), 35u);           // divisor 0: the worst case
  EXPECT_EQ(div_cycles(rv::divu(3, 1, 2), 0x80000000), 3u);
  EXPECT_EQ(div_cycles(rv::remu(3, 1, 2), 16), 30u);          // clz(16) = 27
  EXPECT_EQ(div_cycles(rv::divu(3, 1, 2), 0xFFFFFFFF), 3u);   // unsigned: as is
  EXPECT_EQ(div_cycles(rv::div(3, 1, 2), 0xFFFFFFFF), 34u);   // signed: |-1| = 1
  EXPECT_EQ(div_cycles(rv::rem(3, 1, 2), 0xFFFFFFF0), 30u);   // |-16| = 16
  EXPECT_EQ(div_cycles(rv::div(3, 1, 2), 0x80000000), 3u);    // |INT_MIN| = 2^31
  EXPECT_EQ(div_cycles(rv::div(3, 1, 2), 0), 35u);
  EXPECT_EQ(div_cycles(rv::rem(3, 1, 2), 7), 32u);            // clz(7) = 29
}

TEST(Timing, MisalignedAccessCostsOneMore) {
  auto one = [](uint32_t word) { return cycles({word}, with_data()) - kEbreak; };
  EXPECT_EQ(one(rv::lw(5, 10, 0)), 1u);
  EXPECT_EQ(one(rv::lw(5, 10, 1)), 2u);
  EXPECT_EQ(one(rv::lw(5, 10, 2)), 2u);
  EXPECT_EQ(one(rv::lh(5, 10, 1)), 1u);   // stays inside one word
  EXPECT_EQ(one(rv::lhu(5, 10, 2)), 1u);
  EXPECT_EQ(one(rv::lh(5, 10, 3)), 2u);   // crosses into the next word
  EXPECT_EQ(one(rv::lb(5, 10, 3)), 1u);
  EXPECT_EQ(one(rv::sw(5, 10, 2)), 2u);
  EXPECT_EQ(one(rv::sh(5, 10, 3)), 2u);
  EXPECT_EQ(one(rv::sh(5, 10, 1)), 1u);
  CoreHarness h;
  h.program({rv::lw(5, 10, 1), rv::kEbreak});
  h.set(10, kD);
  h.run();
  EXPECT_EQ(h.stats().misaligned, 1u);
}

TEST(Timing, SlowMemoryLatencyIsCharged) {
  CoreHarness h({}, 8);  // an L2-like RAM: 8 cycles per data access
  h.program({rv::lw(5, 10, 0), rv::sw(5, 10, 4), rv::kEbreak});
  h.set(10, kD);
  uint64_t c = h.run();
  EXPECT_EQ(c, (1 + 7) + (1 + 1 /* load-use */ + 7) + kEbreak);
  EXPECT_EQ(h.stats().memory, 14u);
  EXPECT_EQ(h.stats().cycles(), h.core().cycle());
}

TEST(Timing, ControlTransferToAnUnaligned32BitInstructionCostsOneMore) {
  // Target at kB+6 (bit 1 set) holds a 32-bit addi; kB+4 holds a c.nop.
  auto run = [](uint32_t transfer, bool target_is_compressed) {
    CoreHarness h;
    h.emit(transfer);       // 0
    h.emit16(0x0001);       // 4: c.nop (skipped)
    if (target_is_compressed) {
      h.emit16(0x0001);     // 6: c.nop
      h.emit16(0x9002);     // 8: c.ebreak
    } else {
      h.emit(rv::addi(3, 0, 1));  // 6: 32-bit at an address with bit 1 set
      h.emit(rv::kEbreak);        // 10
    }
    return h.run();
  };
  EXPECT_EQ(run(rv::jal(0, 6), false), 2 + 1 + 1 + kEbreak);
  EXPECT_EQ(run(rv::jal(0, 6), true), 2 + 1 + kEbreak);
  EXPECT_EQ(run(rv::beq(0, 0, 6), false), 3 + 1 + 1 + kEbreak);
  EXPECT_EQ(run(rv::beq(0, 0, 6), true), 3 + 1 + kEbreak);
  // Aligned 32-bit target: no penalty.
  EXPECT_EQ(cycles({rv::jal(0, 8), rv::kNop, rv::addi(3, 0, 1)}), 2 + 1 + kEbreak);
}

TEST(Timing, SequentialFlowIntoAnUnaligned32BitInstructionIsFree) {
  CoreHarness h;
  h.emit16(0x0001);            // 0: c.nop
  h.emit(rv::addi(3, 0, 1));   // 2
  h.emit(rv::kEbreak);         // 6
  EXPECT_EQ(h.run(), 1 + 1 + kEbreak);
}

TEST(Timing, UnalignedTargetAfterJalrAndMret) {
  CoreHarness h;
  h.program({rv::jalr(0, 5, 0)});  // 0 -> 6
  h.emit16(0x0001);                // 4
  h.emit(rv::addi(3, 0, 1));       // 6
  h.emit(rv::kEbreak);             // 10
  h.set(5, kB + 6);
  EXPECT_EQ(h.run(), 2 + 1 + 1 + kEbreak);

  CoreHarness m;
  m.hart().mepc = kB + 6;
  m.program({rv::kMret});
  m.emit16(0x0001);
  m.emit(rv::addi(3, 0, 1));
  m.emit(rv::kEbreak);
  EXPECT_EQ(m.run(), 5 + 1 + 1 + kEbreak);
}

TEST(Timing, CsrEcallAndMret) {
  EXPECT_EQ(cycles({rv::csrrs(5, 0x300, 0), rv::csrrw(0, 0x340, 5)}), 2 + kEbreak);
  CoreHarness e;
  e.hart().mtvec = kB + 0x100;
  e.program({rv::kEcall});
  e.at(kB + 0x188).emit(rv::kEbreak);
  EXPECT_EQ(e.run(), TimingParams{}.trap_entry_cycles + kEbreak);
  EXPECT_EQ(cycles({rv::kMret, rv::kNop}, [](CoreHarness& h) { h.hart().mepc = kB + 8; }), 5 + kEbreak);
}

TEST(Timing, ChangingAParameterChangesTheCount) {
  TimingParams t;
  t.branch_taken_penalty = 5;
  EXPECT_EQ(cycles({rv::beq(0, 0, 8), rv::kNop}, t), 6 + kEbreak);
  t = {};
  t.load_use_stall = 3;
  EXPECT_EQ(cycles({rv::lw(5, 10, 0), rv::addi(6, 5, 1)}, with_data(), t), 2 + 3 + kEbreak);
  t = {};
  t.mulh_cycles = 2;
  EXPECT_EQ(cycles({rv::mulhu(3, 1, 2)}, t), 2 + kEbreak);
  t = {};
  t.jump_penalty = 4;
  EXPECT_EQ(cycles({rv::jal(0, 4)}, t), 5 + kEbreak);
  t = {};
  t.jalr_dependency_stall = 0;
  EXPECT_EQ(cycles({rv::addi(5, 5, 4), rv::jalr(0, 5, 0), rv::kNop}, [](CoreHarness& h) { h.set(5, kB + 8); }, t),
            1 + 2 + kEbreak);
  t = {};
  t.div_base = 10;
  t.div_by_zero_cycles = 40;
  EXPECT_EQ(cycles({rv::divu(3, 1, 2)}, [](CoreHarness& h) { h.set(2, 1); }, t), 41 + kEbreak);
  EXPECT_EQ(cycles({rv::divu(3, 1, 2)}, [](CoreHarness& h) { h.set(2, 0); }, t), 40 + kEbreak);
  t = {};
  t.misaligned_penalty = 4;
  EXPECT_EQ(cycles({rv::lw(5, 10, 1)}, with_data(), t), 5 + kEbreak);
  t = {};
  t.unaligned_target_penalty = 3;
  {
    CoreHarness h(t);
    h.emit(rv::jal(0, 6)).emit16(0x0001).emit(rv::addi(3, 0, 1)).emit(rv::kEbreak);
    EXPECT_EQ(h.run(), 2 + 1 + 3 + kEbreak);
  }
  t = {};
  t.csr_cycles = 4;
  EXPECT_EQ(cycles({rv::csrrs(5, 0x300, 0)}, t), 4 + kEbreak);
  t = {};
  t.mret_cycles = 9;
  EXPECT_EQ(cycles({rv::kMret, rv::kNop}, [](CoreHarness& h) { h.hart().mepc = kB + 8; }, t), 9 + kEbreak);
}

TEST(Timing, ParametersAreSetByName) {
  TimingParams t;
  EXPECT_TRUE(t.set("mulh_cycles", 7));
  EXPECT_EQ(t.mulh_cycles, 7u);
  EXPECT_TRUE(t.set("branch_taken_penalty", 0));
  EXPECT_EQ(t.branch_taken_penalty, 0u);
  EXPECT_FALSE(t.set("no_such_parameter", 1));
  EXPECT_EQ(TimingParams::entries().size(), 16u);
  for (const auto& e : TimingParams::entries()) {
    TimingParams u;
    EXPECT_TRUE(u.set(e.name, 12345)) << e.name;
    EXPECT_EQ(u.*(e.field), 12345u) << e.name;
    EXPECT_NE(std::string(e.source), "") << e.name;
  }
}

TEST(Timing, StatsBucketsAddUpToTheCycleCount) {
  CoreHarness h;
  h.set(10, kD);
  h.set(1, 100);
  h.set(2, 7);
  h.set(5, kB + 0x40);
  h.program({
      rv::lw(6, 10, 0),         // 1
      rv::addi(7, 6, 1),        // 1 + 1 load-use
      rv::lw(8, 10, 1),         // 1 + 1 misaligned
      rv::mulh(3, 1, 2),        // 5
      rv::divu(4, 1, 2),        // clz(7) + 3 = 32
      rv::beq(0, 0, 8),         // 3 (taken)
      rv::kNop,                 //   skipped
      rv::bne(0, 0, 8),         // 1 (not taken)
      rv::jalr(0, 5, 0),        // 2 -> kB + 0x40
  });
  h.at(kB + 0x40).program({rv::jal(0, 4), rv::kEbreak});  // 2, then 1
  uint64_t c = h.run();
  const sim::CoreStats& s = h.stats();
  EXPECT_EQ(c, 1u + 2 + 2 + 5 + 32 + 3 + 1 + 2 + 2 + 1);
  EXPECT_EQ(s.cycles(), h.core().cycle());
  EXPECT_EQ(s.instructions, 10u);
  EXPECT_EQ(s.load_use, 1u);
  EXPECT_EQ(s.misaligned, 1u);
  EXPECT_EQ(s.branch, 2u);
  EXPECT_EQ(s.jump, 2u);
  EXPECT_EQ(s.multicycle, 4u + 31u);
  EXPECT_EQ(s.memory, 0u);
  EXPECT_EQ(s.sleep, 0u);
  EXPECT_EQ(s.loads, 2u);
  EXPECT_EQ(s.branches, 2u);
  EXPECT_EQ(s.taken_branches, 1u);
  EXPECT_EQ(h.hart().instret, 10u);
  EXPECT_EQ(h.hart().cycle, c);
}

TEST(Timing, RunStopsAtTheCycleBound) {
  CoreHarness h;
  h.program({rv::jal(0, 0)});  // spins: 2 cycles per iteration
  h.core().reset(kB);
  EXPECT_EQ(h.core().run(100), 100u);
  EXPECT_EQ(h.core().state(), sim::CoreState::kRunning);
  EXPECT_EQ(h.stats().instructions, 50u);
  EXPECT_EQ(h.core().run(101), 102u);  // an instruction is never split
}

TEST(Timing, SleepUntilCountsSleepCycles) {
  CoreHarness h;
  h.program({rv::kWfi, rv::kEbreak});
  h.core().reset(kB);
  h.core().run(1000);
  ASSERT_EQ(h.core().state(), sim::CoreState::kSleeping);
  h.core().sleep_until(50);
  EXPECT_EQ(h.core().cycle(), 50u);
  EXPECT_EQ(h.stats().sleep, 49u);
  EXPECT_EQ(h.stats().cycles(), 50u);
}

// The timeline's sleep periods: the hook sees each jump of the clock over a sleep, from where the
// core stood to where it wakes, in the bucket the sleep is counted in; nothing else calls it.
TEST(Timing, TheSleepHookSeesEachSleepWhereItLies) {
  CoreHarness h;
  h.program({rv::kWfi, rv::kWfi, rv::kEbreak});
  h.core().reset(kB);
  std::vector<std::pair<uint64_t, uint64_t>> seen;
  std::vector<uint64_t> dma_wait_then;
  h.core().set_sleep_hook([&](uint64_t from, uint64_t to) {
    seen.emplace_back(from, to);
    dma_wait_then.push_back(h.stats().dma_wait);
  });
  h.core().run(1000);
  ASSERT_EQ(h.core().state(), sim::CoreState::kSleeping);
  const uint64_t slept_at = h.core().cycle();
  h.core().wake(40);
  h.core().run(1000);
  ASSERT_EQ(h.core().state(), sim::CoreState::kSleeping);
  const uint64_t second = h.core().cycle();
  h.core().block(&sim::CoreStats::dma_wait);  // the next sleep counted as a DMA wait
  h.core().sleep_until(second + 25);
  h.core().sleep_until(second + 25);  // no jump: no call
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], std::make_pair(slept_at, uint64_t{40}));
  EXPECT_EQ(seen[1], std::make_pair(second, second + 25));
  EXPECT_EQ(dma_wait_then[1], 25u);  // counted before the hook is called
  EXPECT_EQ(h.stats().sleep + h.stats().dma_wait, (40 - slept_at) + 25);
}

}  // namespace
}  // namespace gap8::test
