// Superblocks (sim/core/superblock.hpp): a program run by superblocks (Core::run) ends in the same
// state, cycle for cycle and count for count, as the same program stepped one instruction at a time
// (Core::step, which never uses them), through hazards inside superblocks (the load stall's
// write-after-write term under both of its rules), mul/mulh, jumps, compressed
// instructions, icache lines changing inside a superblock, hardware-loop ends, loops of one
// superblock, slices of the run's `until`, runs that stop in front of accesses as the cluster's
// scheduler runs a core; and a store into a superblock's code drops it.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "memory/device.hpp"
#include "memory/icache.hpp"
#include "sim/observer.hpp"
#include "tests/unit/core_harness.hpp"

namespace gap8::test {
namespace {

using namespace rv;
constexpr uint32_t B = CoreHarness::kBase;

constexpr uint32_t lp_setupi(uint32_t l, uint32_t n, uint32_t end_off) {
  return (n << 20) | ((end_off >> 1) << 15) | (5u << 12) | (l << 7) | 0x7b;
}
constexpr uint16_t c_addi(uint32_t rd, int32_t imm) {  // c.addi rd, imm (imm in -32..31, rd != 0)
  const uint32_t u = static_cast<uint32_t>(imm) & 0x3F;
  return static_cast<uint16_t>(((u >> 5) << 12) | (rd << 7) | ((u & 0x1F) << 2) | 0x1);
}

// One program on a harness, set up by `build` (code, registers, data), optionally with an icache.
struct Program {
  sim::TimingParams timing{};
  uint32_t latency = 1;  ///< cycles per data access to the RAM
  bool icache = false;
  std::function<void(CoreHarness&)> build;
};

struct Outcome {
  sim::CoreStats stats;
  uint64_t cycle = 0;
  uint32_t regs[32] = {};
  uint32_t pc = 0;
  uint64_t lookups = 0;
};

Outcome outcome(CoreHarness& h, const memory::ICache* ic) {
  Outcome o;
  o.stats = h.stats();
  o.cycle = h.core().cycle();
  for (unsigned r = 0; r < 32; ++r) o.regs[r] = h.x(r);
  o.pc = h.hart().pc;
  o.lookups = ic != nullptr ? ic->stats().lookups : 0;
  return o;
}

memory::ICacheConfig small_cache() {
  memory::ICacheConfig c;
  c.size_bytes = 1024;
  c.miss_penalty = 7;
  return c;
}

// A harness with p's timing, memory latency and (if p.icache) instruction cache, p built into it
// and the core reset at its start.
struct Setup {
  CoreHarness h;
  memory::ICache ic{"icache", small_cache()};
  explicit Setup(const Program& p) : h(p.timing, p.latency) {
    ic.add_cacheable(CoreHarness::kBase, CoreHarness::kSize);
    if (p.icache) h.core().set_icache(&ic);
    p.build(h);
    h.core().reset(B);
  }
};

// mode 0: one run(); 1: run() in slices of `slice` cycles; 2: step() one instruction at a time;
// 3: as the cluster's scheduler runs a core, up to each data access, then through it and on through
// the accesses that start less than `slice` cycles after it.
Outcome run_program(const Program& p, int mode, uint64_t slice = 3) {
  Setup run(p);
  CoreHarness& h = run.h;
  if (mode == 0) {
    h.core().run(200000);
  } else if (mode == 1) {
    for (uint64_t t = slice; h.core().state() == sim::CoreState::kRunning && t < 200000; t += slice) h.core().run(t);
  } else if (mode == 2) {
    for (int n = 0; h.core().state() == sim::CoreState::kRunning && n < 100000; ++n) h.core().step();
  } else {
    uint64_t at = h.core().run_to_access(200000, 0);
    for (int n = 0; at != sim::Core::kNotAtAccess && n < 100000; ++n) at = h.core().run_from_access(200000, at + slice);
  }
  EXPECT_EQ(h.core().state(), sim::CoreState::kHalted) << "mode " << mode;
  return outcome(h, p.icache ? &run.ic : nullptr);
}

void expect_same(const Outcome& a, const Outcome& b, const char* what) {
  EXPECT_EQ(a.cycle, b.cycle) << what;
  EXPECT_EQ(a.pc, b.pc) << what;
  for (unsigned r = 0; r < 32; ++r) EXPECT_EQ(a.regs[r], b.regs[r]) << what << " x" << r;
  const sim::CoreStats &s = a.stats, &t = b.stats;
  EXPECT_EQ(s.instructions, t.instructions) << what;
  EXPECT_EQ(s.load_use, t.load_use) << what;
  EXPECT_EQ(s.branch, t.branch) << what;
  EXPECT_EQ(s.jump, t.jump) << what;
  EXPECT_EQ(s.multicycle, t.multicycle) << what;
  EXPECT_EQ(s.misaligned, t.misaligned) << what;
  EXPECT_EQ(s.memory, t.memory) << what;
  EXPECT_EQ(s.imiss, t.imiss) << what;
  EXPECT_EQ(s.loads, t.loads) << what;
  EXPECT_EQ(s.stores, t.stores) << what;
  EXPECT_EQ(s.branches, t.branches) << what;
  EXPECT_EQ(s.taken_branches, t.taken_branches) << what;
  EXPECT_EQ(s.jumps, t.jumps) << what;
  EXPECT_EQ(s.compressed, t.compressed) << what;
  EXPECT_EQ(s.mac_insns, t.mac_insns) << what;
  EXPECT_EQ(s.ext_loads, t.ext_loads) << what;
  EXPECT_EQ(a.lookups, b.lookups) << what;
}

// The program run four ways (whole, in slices, stepped, stopping at accesses): the same end state
// each time.
void expect_runs_agree(const Program& p) {
  const Outcome stepped = run_program(p, 2);
  expect_same(run_program(p, 0), stepped, "run");
  for (uint64_t slice : {1u, 2u, 3u, 5u, 7u}) expect_same(run_program(p, 1, slice), stepped, "slices");
  for (uint64_t limit : {1u, 2u, 4u, 9u}) expect_same(run_program(p, 3, limit), stepped, "stops at accesses");
}

// The state after every slice of `until` (run() up to t, t + slice, ...) against the step's at the
// same instruction boundaries (stepped while its clock is before t): a loop run in place must stop
// where the core's loop stops, not only end in the same state.
void expect_trajectory_agrees(const Program& p, uint64_t max_slice = 64) {
  struct State {
    uint64_t cycle, instret, load_use, multicycle, jump, branch, memory, lookups;
    uint32_t pc;
    bool operator==(const State&) const = default;
  };
  auto state = [](CoreHarness& h, const memory::ICache& ic) {
    const sim::CoreStats st = h.stats();
    return State{h.core().cycle(), h.hart().instret, st.load_use, st.multicycle, st.jump, st.branch,
                 st.memory, ic.stats().lookups, h.hart().pc};
  };
  for (uint64_t slice = 1; slice < max_slice; ++slice) {
    std::vector<State> trajectory[2];
    for (int mode = 0; mode < 2; ++mode) {
      Setup run(p);
      CoreHarness& h = run.h;
      for (uint64_t t = slice; h.core().state() == sim::CoreState::kRunning && t < 100000; t += slice) {
        if (mode == 0) {
          h.core().run(t);
        } else {
          while (h.core().state() == sim::CoreState::kRunning && h.core().cycle() < t) h.core().step();
        }
        trajectory[mode].push_back(state(h, run.ic));
      }
    }
    ASSERT_EQ(trajectory[0].size(), trajectory[1].size()) << "slice " << slice;
    for (size_t n = 0; n < trajectory[0].size(); ++n)
      ASSERT_TRUE(trajectory[0][n] == trajectory[1][n]) << "slice " << slice << ", stop " << n;
  }
}

constexpr uint32_t kData = CoreHarness::kData;

// 16 data words (i * mul + add) for a loop over them: x10 points at them, x11 counts them.
void loop_data(CoreHarness& h, uint32_t mul, uint32_t add) {
  for (uint32_t i = 0; i < 16; ++i) h.poke32(kData + 4 * i, i * mul + add);
  h.set(10, kData);
  h.set(11, 16);
}

TEST(Superblock, LoadUseMulAndMulhInsideALoopAgreeWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    loop_data(h, 7, 3);
    h.program({lw(5, 10, 0),        // loop: an access starts the superblock
               addi(6, 5, 1),       // load-use stall inside it
               mul(7, 6, 6), add(8, 8, 7),
               mulh(9, 7, 5), add(12, 12, 9),
               addi(10, 10, 4), addi(11, 11, -1),
               bne(11, 0, -32),     // back to the load, taken 15 times
               kEbreak});
  };
  expect_runs_agree(p);
  p.timing.mul_result_latency = 2;  // mul -> add becomes a stall inside the superblock
  expect_runs_agree(p);
  p.timing.load_use_stall = 3;
  p.timing.mulh_cycles = 9;
  expect_runs_agree(p);
}

TEST(Superblock, JumpsAndACompressedRunAgreeWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    h.set(11, 5);
    h.at(B).emit(auipc(1, 0))                 // x1 = B (a PC-reading instruction starts a superblock)
        .emit(addi(1, 1, 24))                 // x1 = the function, written just before the jalr
        .emit(jalr(2, 1, 0))                  // a jalr right after its rs1 was written
        .emit(addi(11, 11, -1))               // back here from the function
        .emit(bne(11, 0, -16))                // to the auipc
        .emit(kEbreak);
    h.at(B + 24).emit16(c_addi(12, 3)).emit16(c_addi(13, -1)).emit(addi(14, 14, 2)).emit16(c_addi(12, 1))
        .emit16(0x0001)                       // c.nop
        .emit(jalr(0, 2, 0));                 // return
  };
  expect_runs_agree(p);
}

TEST(Superblock, IcacheLinesInsideASuperblockAgreeWithTheStep) {
  Program p;
  p.icache = true;
  p.build = [](CoreHarness& h) {
    h.set(11, 6);
    // A 14-instruction loop body: 56 bytes, four 16-byte lines; the first pass misses each line.
    h.at(B + 8).emit(addi(5, 5, 1));
    for (int i = 0; i < 12; ++i) h.emit(addi(6 + i % 4, 6 + i % 4, i));
    h.emit(addi(11, 11, -1)).emit(bne(11, 0, -56)).emit(kEbreak);
    h.at(B).emit(jal(0, 8));  // into the loop at a line's middle
  };
  expect_runs_agree(p);
}

TEST(Superblock, HardwareLoopEndsAgreeWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    h.program({lp_setupi(0, 5, 16),  // body of four, end at +16: summed with the loop armed
               addi(5, 5, 1), addi(6, 6, 2), addi(7, 7, 3), addi(8, 8, 4),
               addi(9, 9, 1),        // after the loop
               kEbreak});
  };
  expect_runs_agree(p);
  // Code summed before a loop is set up over it, whose end then falls inside the superblock.
  p.build = [](CoreHarness& h) {
    h.program({jal(0, 8),            // first through the body with no loop
               lp_setupi(0, 3, 8),   // then as a loop: start +8, end +12
               addi(5, 5, 1),
               addi(6, 6, 1),        // the loop's end
               addi(7, 7, 1),
               bne(9, 0, 12),        // the second time here: done
               addi(9, 9, 1),
               jal(0, -24),          // to the setup
               kEbreak});
  };
  expect_runs_agree(p);
}

// A loop of one superblock, whose final branch goes back to its own first instruction, iterates in
// place (Core::iterate_one_superblock): the same as the step when it crosses a line (looked up every pass
// through the shortcut table), stays in one, crosses two (then the core's loop runs it), has a stall
// inside each pass, is entered at an unaligned 32-bit instruction (a stall after every taken
// branch), ends by its branch (inside an outer loop) or by `until` (the slices).
TEST(Superblock, ALoopOfOneSuperblockAgreesWithTheStep) {
  Program p;
  p.icache = true;
  p.build = [](CoreHarness& h) {
    h.set(11, 9);                // outer passes
    h.program({addi(12, 0, 7),   // outer: 7 inner passes
               addi(5, 5, 3),    // inner (B + 4), crossing into the next line at B + 16
               srli(6, 5, 1), xor_(7, 7, 6), mul(8, 7, 5), add(9, 9, 8),
               addi(12, 12, -1),
               bne(12, 0, -24),  // back to the inner's first instruction
               addi(11, 11, -1),
               bne(11, 0, -36),  // back to the outer's
               kEbreak});
  };
  expect_runs_agree(p);
  p.timing.mul_result_latency = 2;  // mul -> add: a stall inside every pass
  expect_runs_agree(p);
  p.icache = false;
  expect_runs_agree(p);

  p.icache = true;
  p.build = [](CoreHarness& h) {  // in one line: no lookups after the first pass
    h.at(B).emit(addi(12, 0, 5)).emit(jal(0, 12));
    h.at(B + 16).emit(addi(5, 5, 1)).emit(add(7, 7, 5)).emit(addi(12, 12, -1)).emit(bne(12, 0, -12)).emit(kEbreak);
  };
  expect_runs_agree(p);
  p.build = [](CoreHarness& h) {  // across two lines: B + 4 to B + 36
    h.set(12, 4);
    h.program({addi(0, 0, 0)});
    h.at(B + 4);
    for (int i = 0; i < 7; ++i) h.emit(addi(5 + i % 3, 5 + i % 3, i + 1));
    h.emit(addi(12, 12, -1)).emit(bne(12, 0, -32)).emit(kEbreak);
  };
  expect_runs_agree(p);
  p.build = [](CoreHarness& h) {  // entered at B + 2, an unaligned 32-bit instruction
    h.at(B).emit16(c_addi(12, 6)).emit(addi(5, 5, 1)).emit(add(7, 7, 5)).emit16(c_addi(12, -1))
        .emit(bne(12, 0, -10)).emit(kEbreak);
  };
  expect_runs_agree(p);
  const Outcome unaligned = run_program(p, 0);
  EXPECT_EQ(unaligned.regs[7], 21u);  // 1 + 2 + ... + 6
  EXPECT_GT(unaligned.stats.jump, 0u);  // the stall in front of the entry after each taken branch
}

// A loop whose body is several pieces (superblocks, and accesses that are superblocks of one
// instruction) runs in place on a core that does not stop at accesses (Core::iterate_loop): the same
// as the step with a load-use stall between two pieces, stores, three pieces, a memory latency (the
// slices then end passes inside an access's superblock), a misaligned access on some passes (the
// memory's slow path: the loop ends there and the core's loop goes on), and with icache lines.
TEST(Superblock, ALoopOfSeveralPiecesAgreesWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {  // the matrix product's inner loop, with a dependent second load
    for (uint32_t i = 0; i < 16; ++i) h.poke32(kData + 4 * i, kData + 64 + 4 * i);
    for (uint32_t i = 0; i < 16; ++i) h.poke32(kData + 64 + 4 * i, 3 * i + 1);
    h.set(10, kData);
    h.set(11, 16);
    h.program({lw(5, 10, 0),            // a load alone (an access follows)
               lw(6, 5, 0),             // a load-use stall in front of it, every pass
               addi(10, 10, 4), mul(7, 6, 6), add(8, 8, 7),
               addi(11, 11, -1),
               bne(11, 0, -24),         // back to the first load
               kEbreak});
  };
  for (bool icache : {false, true}) {
    p.icache = icache;
    for (uint32_t latency : {1u, 3u}) {
      p.latency = latency;
      expect_runs_agree(p);
      // Slices long enough for passes in place, ending inside them (in front of a piece, or after
      // an access whose latency leaves no room for the rest of its superblock).
      const Outcome stepped = run_program(p, 2);
      for (uint64_t slice = 11; slice < 60; slice += 2) expect_same(run_program(p, 1, slice), stepped, "long slices");
    }
  }
  p.icache = false;
  p.latency = 1;
  p.build = [](CoreHarness& h) {  // three pieces: ALU, a store alone, a store with the branch
    h.set(10, kData);
    h.set(11, 12);
    h.program({addi(5, 5, 7), slli(6, 5, 2), xor_(7, 7, 6),
               sw(5, 10, 0),            // a store alone (a store follows)
               sw(7, 10, 4),
               addi(10, 10, 8), addi(11, 11, -1),
               bne(11, 0, -28),
               kEbreak});
  };
  expect_runs_agree(p);
  const Outcome stored = run_program(p, 0);
  EXPECT_EQ(stored.stats.stores, 24u);
  p.latency = 2;
  expect_runs_agree(p);
  p.latency = 1;
  p.build = [](CoreHarness& h) {  // every other pass misaligned: the slow path inside the loop
    loop_data(h, 9, 2);
    h.program({lw(5, 10, 0),
               lw(6, 10, 4),
               add(8, 8, 5), add(9, 9, 6),
               addi(10, 10, 2), addi(11, 11, -1),
               bne(11, 0, -24),
               kEbreak});
  };
  expect_runs_agree(p);
  EXPECT_GT(run_program(p, 0).stats.misaligned, 0u);
}

// A loop run in place is described once and kept (sim/core/loop_trace.hpp): entered again after a
// store into its code it runs the new code with its new timing (a mulh of 4 cycles where an addi
// was), and after code 1 KB further on took its line's entry in the core's icache shortcut table
// (the core's loop files the line again on the first pass, before the kept body is used).
TEST(Superblock, ALoopKeptForItsNextEntryFollowsItsCodeAndLines) {
  Program p;
  p.timing.mulh_cycles = 4;
  p.build = [](CoreHarness& h) {
    loop_data(h, 3, 1);
    h.set(9, 1);
    h.set(12, 3);                     // outer passes
    h.set(13, mulh(9, 9, 9));
    h.set(14, B + 16);
    h.program({addi(11, 0, 5),        // outer
               lw(5, 10, 0),          // inner (B + 4): a load alone,
               lw(6, 10, 4),          // then a superblock to the branch
               add(8, 8, 5),
               addi(9, 9, 1),         // (B + 16) replaced by "mulh x9, x9, x9" after the first inner loop
               addi(11, 11, -1),
               bne(11, 0, -20),       // to the inner's first load
               sw(13, 14, 0),
               addi(12, 12, -1),
               bne(12, 0, -36),       // to the outer's first instruction
               kEbreak});
  };
  expect_runs_agree(p);
  const Outcome patched = run_program(p, 0);
  EXPECT_EQ(patched.regs[9], 0u);  // 6, then mulh: (6 * 6) >> 32 = 0
  EXPECT_EQ(patched.stats.multicycle, 2u * 5u * 3u);  // ten mulh, 3 cycles each beyond the issue

  p.icache = true;
  p.build = [](CoreHarness& h) {
    loop_data(h, 3, 1);
    h.set(12, 4);
    h.program({addi(11, 0, 6),        // outer
               lw(5, 10, 0),          // inner (B + 4), in the lines of B and B + 16
               lw(6, 10, 4), add(8, 8, 5), add(9, 9, 6),
               addi(11, 11, -1),
               bne(11, 0, -20),
               jal(1, 1024 - 28),     // to B + 1024: the same shortcut-table entry as B's line
               addi(12, 12, -1),
               bne(12, 0, -36),
               kEbreak});
    h.at(B + 1024).emit(addi(15, 15, 1)).emit(jalr(0, 1, 0));
  };
  expect_runs_agree(p);

  // A loop entered at its condition, whose body's line four functions of its cache set evict
  // between entries: on the next entry the body has not run yet when its branch goes back to it,
  // so the kept body's line is checked against the shortcut table (emptied by the refills), and the
  // body's line is refilled as the step refills it.
  p.build = [](CoreHarness& h) {
    loop_data(h, 3, 1);
    h.set(12, 4);                     // outer passes
    h.set(13, kData);
    h.program({addi(11, 0, 5),        // outer
               jal(0, 76)});          // to the condition, B + 80
    h.at(B + 64).emit(lw(6, 10, 0)).emit(add(9, 9, 6)).emit(addi(10, 10, 4)).emit(addi(11, 11, -1));  // body
    h.emit(lw(5, 13, 0)).emit(bne(11, 0, -20));  // the condition (B + 80): back to the body
    for (uint32_t k = 1; k <= 4; ++k) h.emit(jal(1, static_cast<int32_t>(B + 64 + 256 * k - h.cursor())));
    h.emit(addi(12, 12, -1)).emit(bne(12, 0, -108)).emit(kEbreak);
    for (uint32_t k = 1; k <= 4; ++k) h.at(B + 64 + 256 * k).emit(addi(15, 15, 1)).emit(jalr(0, 1, 0));
  };
  expect_runs_agree(p);
  expect_trajectory_agrees(p, 24);
  EXPECT_GT(run_program(p, 0).stats.imiss, 4u * 7u);  // the body's line missed on every entry
}

// Loops run in place, slice by slice against the step: one superblock (with a stall inside, with
// icache lines), several pieces (latencies 1, 3 and 7, with icache lines), an unaligned entry with
// compressed instructions and two pieces.
TEST(Superblock, LoopsRunInPlaceStopWhereTheStepStops) {
  Program one;
  one.icache = true;
  one.build = [](CoreHarness& h) {
    h.set(11, 9);
    h.program({addi(12, 0, 7), addi(5, 5, 3), srli(6, 5, 1), xor_(7, 7, 6), mul(8, 7, 5), add(9, 9, 8),
               addi(12, 12, -1), bne(12, 0, -24), addi(11, 11, -1), bne(11, 0, -36), kEbreak});
  };
  expect_trajectory_agrees(one);
  one.timing.mul_result_latency = 2;
  expect_trajectory_agrees(one);
  Program pieces;
  pieces.build = [](CoreHarness& h) {
    for (uint32_t i = 0; i < 16; ++i) h.poke32(kData + 4 * i, kData + 64 + 4 * i);
    for (uint32_t i = 0; i < 16; ++i) h.poke32(kData + 64 + 4 * i, 3 * i + 1);
    h.set(10, kData);
    h.set(11, 16);
    h.program({lw(5, 10, 0), lw(6, 5, 0), addi(10, 10, 4), mul(7, 6, 6), add(8, 8, 7), addi(11, 11, -1),
               bne(11, 0, -24), kEbreak});
  };
  for (bool icache : {false, true})
    for (uint32_t latency : {1u, 3u, 7u}) {
      pieces.icache = icache;
      pieces.latency = latency;
      expect_trajectory_agrees(pieces);
    }
  Program unaligned;
  unaligned.build = [](CoreHarness& h) {
    loop_data(h, 5, 1);
    h.at(B).emit16(c_addi(12, 6)).emit(lw(5, 10, 0)).emit(lw(6, 10, 4)).emit(add(8, 8, 5)).emit(addi(10, 10, 4))
        .emit16(c_addi(12, -1)).emit(bne(12, 0, -18)).emit(addi(9, 9, 1)).emit(kEbreak);
  };
  expect_trajectory_agrees(unaligned);
  EXPECT_GT(run_program(unaligned, 0).stats.jump, 0u);
}

// An auipc at the head of a loop of one superblock reads its own PC every pass.
TEST(Superblock, ALoopHeadedByAPcReadingInstructionAgreesWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    h.set(11, 5);
    h.program({auipc(5, 0), add(6, 6, 5), addi(11, 11, -1), bne(11, 0, -12), kEbreak});
  };
  expect_runs_agree(p);
  EXPECT_EQ(run_program(p, 0).regs[6], 5u * B);
}

// Loops whose accesses reach a device: the device sees the core's counts as the step leaves them
// (a region marker of the profiler reads them), and an access it retries at the head of a
// superblock that ends with the loop's branch is replayed as the step replays it.
struct CountingDevice : memory::Device {
  sim::Core* core = nullptr;
  int retries = 0;  ///< reads to retry after the first three
  int reads = 0;
  std::vector<uint64_t> seen;  ///< instret and cycles at each write
  const char* name() const override { return "counting"; }
  uint32_t read(uint32_t, unsigned, const memory::Initiator&) override {
    ++reads;
    if (reads > 3 && reads <= 3 + retries) core->retry();
    return reads > 3 + retries ? 1 : 0;
  }
  void write(uint32_t, uint32_t, unsigned, const memory::Initiator&) override {
    seen.push_back(core->hart().instret);
    seen.push_back(core->stats().cycles());
  }
};

struct DeviceRun {
  Outcome end;
  std::vector<uint64_t> seen;
};

DeviceRun run_with_device(bool step, int retries, const std::vector<uint32_t>& code) {
  CountingDevice dev;
  dev.retries = retries;
  Program p;
  p.icache = true;
  p.build = [&](CoreHarness& h) {
    h.view().map_device(0x1A000000, 0x100, dev, 1, "counting");
    h.set(10, 0x1A000000);
    h.set(11, 6);
    h.set(13, kData);
    h.at(B);
    for (uint32_t word : code) h.emit(word);
  };
  Setup run(p);
  CoreHarness& h = run.h;
  dev.core = &h.core();
  for (int n = 0; h.core().state() == sim::CoreState::kRunning && n < 1000; ++n) {
    if (step)
      h.core().step();
    else
      h.core().run(200000);
  }
  EXPECT_EQ(h.core().state(), sim::CoreState::kHalted);
  return {outcome(h, &run.ic), dev.seen};
}

TEST(Superblock, ALoopReachingADeviceAgreesWithTheStep) {
  const std::vector<uint32_t> marker = {addi(5, 5, 1), addi(6, 6, 1),
                                        sw(5, 10, 0),  // a device store alone (a store follows)
                                        sw(5, 13, 0),  // a store to RAM starts the branch's superblock
                                        addi(11, 11, -1), bne(11, 0, -20), kEbreak};
  const DeviceRun run = run_with_device(false, 0, marker), stepped = run_with_device(true, 0, marker);
  EXPECT_EQ(run.seen.size(), 2u * 6u);  // the marker reached the device on each of the six passes
  EXPECT_EQ(run.seen, stepped.seen);
  expect_same(run.end, stepped.end, "marker");
  const std::vector<uint32_t> polled = {addi(12, 0, 0), addi(0, 0, 0),
                                        lw(5, 10, 0),  // B + 8: the superblock starts with the access
                                        addi(6, 6, 1),
                                        addi(7, 7, 1),  // B + 16: a new line
                                        beq(5, 0, -12), kEbreak};
  for (int retries : {0, 3})
    expect_same(run_with_device(false, retries, polled).end, run_with_device(true, retries, polled).end, "polled");
}

// A loop entered at its condition (a jump to it first, as -Os compiles a while loop), and the
// memory's slow path on the first access of a superblock piece, with a stall in front.
TEST(Superblock, LoopsEnteredAtTheirConditionAndSlowSuperblockPiecesAgreeWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    loop_data(h, 0, 1);
    h.poke32(kData + 4 * 12, 0);  // the 13th word ends it
    h.program({lw(7, 10, 0),
               jal(0, 20),                    // to the condition
               lw(6, 10, 0), add(9, 9, 6), addi(8, 8, 1), addi(10, 10, 4),  // body (B + 8)
               lw(5, 10, 0), bne(5, 0, -20),  // the condition: a load starts the branch's superblock
               kEbreak});
  };
  expect_runs_agree(p);
  expect_trajectory_agrees(p, 24);
  p.build = [](CoreHarness& h) {  // the second load (a superblock's first, after a load-use stall)
    for (uint32_t i = 0; i < 16; ++i) {  // misaligned every other pass
      h.poke32(kData + 4 * i, kData + 128 + 2 * i);
      h.poke32(kData + 128 + 4 * i, 7 * i + 1);
    }
    h.set(12, kData);
    h.set(11, 16);
    h.program({lw(5, 12, 0), lw(6, 5, 0), add(8, 8, 5), add(9, 9, 6), addi(12, 12, 4), addi(11, 11, -1),
               bne(11, 0, -24), kEbreak});
  };
  for (uint32_t latency : {1u, 3u}) {
    p.latency = latency;
    expect_runs_agree(p);
  }
  EXPECT_GT(run_program(p, 0).stats.misaligned, 0u);
  // The same loop starting at B + 12, so that its superblock piece starts a line (looked up at its
  // entry, where the slow path then leaves the core), with the icache.
  p.icache = true;
  p.latency = 1;
  const auto misaligned = p.build;
  p.build = [misaligned](CoreHarness& h) {
    misaligned(h);
    h.program({addi(0, 0, 0), addi(0, 0, 0), addi(0, 0, 0), lw(5, 12, 0), lw(6, 5, 0), add(8, 8, 5),
               add(9, 9, 6), addi(12, 12, 4), addi(11, 11, -1), bne(11, 0, -24), kEbreak});
  };
  expect_runs_agree(p);
  expect_trajectory_agrees(p, 24);
}

// Runs p (mode 0: one run(); 2: stepped) up to the fault it must meet: the state it faults in.
Outcome run_to_fault(const Program& p, int mode) {
  Setup run(p);
  CoreHarness& h = run.h;
  bool faulted = false;
  try {
    if (mode == 0)
      h.core().run(200000);
    else
      for (int n = 0; n < 1000; ++n) h.core().step();
  } catch (const std::exception&) {
    faulted = true;
  }
  EXPECT_TRUE(faulted) << "mode " << mode;
  return outcome(h, p.icache ? &run.ic : nullptr);
}

// A fault on an access inside a loop run in place leaves the core as the step leaves it: the same
// PC, clock and counts of the passes before it; on a load alone, and on a superblock piece's load
// after a load-use stall, in a new line.
TEST(Superblock, AFaultInsideALoopRunInPlaceAgreesWithTheStep) {
  Program p;
  p.build = [](CoreHarness& h) {
    h.set(10, B + CoreHarness::kSize - 16);  // the fifth pass reads past the RAM
    h.set(11, 100);
    h.program({lw(5, 10, 0), lw(6, 10, 0), add(8, 8, 5), addi(10, 10, 4), addi(11, 11, -1), bne(11, 0, -20), kEbreak});
  };
  Outcome alone = run_to_fault(p, 0);
  expect_same(alone, run_to_fault(p, 2), "fault");
  EXPECT_EQ(alone.pc, B);  // the first load of the fifth pass
  p.icache = true;
  p.build = [](CoreHarness& h) {
    for (uint32_t i = 0; i < 8; ++i) h.poke32(kData + 4 * i, i < 5 ? kData + 64 : B + CoreHarness::kSize + 64);
    h.set(12, kData);
    h.set(11, 8);
    h.program({addi(0, 0, 0), addi(0, 0, 0), addi(0, 0, 0), lw(5, 12, 0), lw(6, 5, 0), add(8, 8, 6),
               addi(12, 12, 4), addi(11, 11, -1), bne(11, 0, -20), kEbreak});
  };
  const Outcome piece = run_to_fault(p, 0);
  expect_same(piece, run_to_fault(p, 2), "fault on a superblock piece");
  EXPECT_EQ(piece.pc, B + 16);  // the sixth pass's second load
}

// The load stall's write-after-write term inside a superblock (sim/core/timing.hpp
// hazard_registers): a never-taken branch whose bits 11:7 (the rd field, an offset there) equal the
// load's rd stalls after the load with the RTL18 rule and not with the 2019 one; the sums agree with
// the step under both.
TEST(Superblock, TheLoadStallsWriteAfterWriteTermAgreesWithTheStep) {
  constexpr int32_t kRdField5 = 2052;  // B-type offset: imm[11] = 1 (bit 7), imm[4:1] = 2 (bits 11:8)
  static_assert(((bne(0, 0, kRdField5) >> 7) & 31) == 5);
  Program p;
  p.build = [](CoreHarness& h) {
    loop_data(h, 5, 1);
    h.program({lw(5, 10, 0),            // loop: an access starts the superblock
               bne(0, 0, kRdField5),    // never taken; ends the superblock
               add(8, 8, 5),
               addi(10, 10, 4), addi(11, 11, -1),
               bne(11, 0, -20),         // back to the load, taken 15 times
               kEbreak});
  };
  expect_runs_agree(p);
  const Outcome rtl18 = run_program(p, 0);
  p.timing.load_waw_alu_writes_only = 1;
  expect_runs_agree(p);
  const Outcome later = run_program(p, 0);
  EXPECT_EQ(rtl18.stats.load_use, later.stats.load_use + 16);
  EXPECT_EQ(rtl18.cycle, later.cycle + 16);
  EXPECT_EQ(rtl18.regs[8], later.regs[8]);
}

// A store into code while it runs: the store is the first instruction of the superblock it
// changes, and a later superblock summed before the store is dropped by it.
TEST(Superblock, AStoreIntoItsCodeDropsIt) {
  Program p;
  p.build = [](CoreHarness& h) {
    const uint32_t target = B + 8;   // the addi after the store
    const uint32_t later = B + 28;   // the addi of the second loop
    h.set(7, addi(10, 10, 2));
    h.set(8, target);
    h.set(11, 3);
    h.set(12, 4);
    h.set(13, addi(20, 20, 5));
    h.set(14, later);
    h.program({addi(0, 0, 0),
               sw(7, 8, 0),          // loop 1: stores "addi x10,x10,2" over the next instruction
               addi(10, 10, 1),      // runs as +2 from the first pass on
               addi(11, 11, -1),
               bne(11, 0, -12),
               addi(15, 15, 1),
               addi(12, 12, -1),     // loop 2, four passes as written
               addi(20, 20, 1),      // (later) the instruction the tail changes
               bne(12, 0, -8),
               bne(16, 0, 20),       // the second time here: done
               addi(16, 0, 1),
               sw(13, 14, 0),        // replaces "later" with "addi x20,x20,5"
               addi(12, 0, 1),
               jal(0, -28),          // loop 2 again, one pass
               kEbreak});
  };
  const Outcome stepped = run_program(p, 2);
  EXPECT_EQ(stepped.regs[10], 6u);       // 3 passes of +2
  EXPECT_EQ(stepped.regs[20], 4u + 5u);  // 4 passes of +1, then one of +5
  expect_runs_agree(p);
}

TEST(Superblock, AStoreIntoCodeClearsTheEntriesThatCoverIt) {
  CoreHarness h;
  h.program({addi(5, 5, 1), addi(6, 6, 1), addi(7, 7, 1), addi(8, 8, 1), kEbreak});
  h.run();
  const sim::Superblock* sums = h.cache().sums();
  ASSERT_EQ(sums[0].state, sim::Superblock::kLine);
  EXPECT_EQ(sums[0].insns, 4u);  // up to the ebreak, which is stepped
  EXPECT_EQ(sums[4].insns, 2u);  // an entry point in the middle: the sums from it to the end
  h.poke32(B + 8, addi(7, 7, 5));  // (a debugger's write: the same code_written as a store)
  EXPECT_EQ(sums[0].state, sim::Superblock::kUnknown);
  EXPECT_EQ(sums[4].state, sim::Superblock::kUnknown);
  EXPECT_EQ(sums[6].state, sim::Superblock::kUnknown);  // the one after: its stall after the new one
  h.run();
  EXPECT_EQ(h.x(7), 1u + 5u);
  EXPECT_EQ(sums[0].state, sim::Superblock::kLine);
}

// The runs of instructions the superblock loop reports to a block observer.
struct Blocks final : sim::BlockObserver {
  std::vector<std::pair<uint32_t, uint64_t>> seen;  // first PC, instructions
  void retire_block(const sim::Core&, uint32_t first_pc, const isa::DecodedInsn&, uint32_t, uint64_t count) override {
    seen.emplace_back(first_pc, count);
  }
};

// A block observer's boundary (DecodeCache::set_boundaries) ends the superblocks that would run
// into it, and the observer sees the runs on each side of it; without it, one run.
TEST(Superblock, ABoundaryEndsSuperblocksAndTheBlockObserverSeesEachSide) {
  for (const bool bounded : {false, true}) {
    SCOPED_TRACE(bounded ? "a boundary at the third instruction" : "no boundary");
    CoreHarness h;
    h.program({addi(5, 5, 1), addi(6, 6, 1), addi(7, 7, 1), addi(8, 8, 1), kEbreak});
    if (bounded) h.cache().set_boundaries({4});  // (slot = RAM offset / 2: the instruction at B + 8)
    Blocks blocks;
    h.core().set_block_observer(&blocks);
    h.run();
    const sim::Superblock* sums = h.cache().sums();
    EXPECT_EQ(sums[0].insns, bounded ? 2u : 4u);
    EXPECT_EQ(sums[4].insns, 2u);
    ASSERT_GE(blocks.seen.size(), bounded ? 2u : 1u);
    EXPECT_EQ(blocks.seen[0], std::make_pair(B, uint64_t{bounded ? 2u : 4u}));
    if (bounded) {
      EXPECT_EQ(blocks.seen[1], std::make_pair(B + 8, uint64_t{2}));
    }
    EXPECT_EQ(h.x(8), 1u);
  }
}

// A breakpoint's entry (DecodeCache::set_breaks): the core stops in front of it with nothing of it
// done, goes on past it when the hook says no, and runs as before once it is removed.
TEST(Superblock, ABreakpointStopsTheCoreInFrontOfItsInstruction) {
  CoreHarness plain;
  plain.program({addi(5, 5, 1), addi(6, 6, 1), addi(7, 7, 1), addi(8, 8, 1), kEbreak});
  plain.run();
  CoreHarness h;
  h.program({addi(5, 5, 1), addi(6, 6, 1), addi(7, 7, 1), addi(8, 8, 1), kEbreak});
  h.run();  // (summed first: the breakpoint must clear the superblock that covers it)
  h.core().reset(B);
  for (unsigned r = 5; r <= 8; ++r) h.hart().x[r] = 0;
  const sim::CoreStats before = h.stats();
  const uint64_t cycle0 = h.core().cycle();
  int asked = 0;
  h.core().set_break_hook([&](sim::Core& core, uint32_t pc) {
    ++asked;
    if (asked > 1) return false;  // the second time: go on through it
    EXPECT_EQ(pc, B + 8);
    core.request_stop();
    return true;
  });
  h.cache().set_breaks({4});
  h.core().run(cycle0 + 1000);
  EXPECT_EQ(h.hart().pc, B + 8);
  EXPECT_EQ(h.x(6), 1u);
  EXPECT_EQ(h.x(7), 0u);
  EXPECT_EQ(h.stats().instructions - before.instructions, 2u);
  h.core().run(cycle0 + 1000);
  EXPECT_EQ(asked, 2);
  EXPECT_EQ(h.x(8), 1u);
  EXPECT_EQ(h.core().cycle() - cycle0, plain.core().cycle());
  h.cache().set_breaks({});
  h.core().set_break_hook(nullptr);
  EXPECT_EQ(h.cache().sums()[0].state, sim::Superblock::kUnknown);
}

}  // namespace
}  // namespace gap8::test
