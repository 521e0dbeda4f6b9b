// Gap8Soc end to end on hand-assembled programs: output through the virtual-platform stdout, exit
// through APB SoC control CORESTATUS, the cycle limit, a wfi deadlock, ebreak and bad accesses.
#include <gtest/gtest.h>

#include <string>

#include "core_harness.hpp"
#include "elf_writer.hpp"
#include "sim/error.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::test {
namespace {

using soc::Gap8Soc;
using soc::SocConfig;
using soc::StopReason;

constexpr uint32_t kL2 = 0x1C000000;

// x5 = FC stdout slot: 0x1A110000 + (core 0 << 3) + (cluster 32 << 7) = 0x1A111000.
// x7 = APB SoC control base 0x1A104000; CORESTATUS is at +0xA0.
std::vector<uint32_t> putc_words(const std::string& s) {
  std::vector<uint32_t> w;
  for (char c : s) {
    w.push_back(rv::addi(6, 0, c));
    w.push_back(rv::sw(6, 5, 0));
  }
  return w;
}

std::vector<uint32_t> exit_words(uint32_t status) {
  return {rv::lui(7, 0x1A104), rv::lui(8, 0x80000), rv::addi(8, 8, static_cast<int32_t>(status)),
          rv::sw(8, 7, 0xA0), rv::jal(0, 0)};
}

struct Program {
  TempDir dir;
  std::string path;
  explicit Program(const std::vector<uint32_t>& words, uint32_t base = kL2) {
    ElfWriter w;
    w.entry = base;
    std::vector<uint8_t> bytes;
    for (uint32_t x : words)
      for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<uint8_t>(x >> (8 * i)));
    w.segments.push_back({base, 0, bytes, 0});
    w.symbols = {{"_start", base, static_cast<uint32_t>(bytes.size()), STT_FUNC}};
    path = dir.write("prog.elf", w.bytes());
  }
};

std::vector<uint32_t> concat(std::initializer_list<std::vector<uint32_t>> parts) {
  std::vector<uint32_t> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

SocConfig capture(std::string& out) {
  SocConfig c;
  c.stdout_sink = [&out](std::string_view s) { out.append(s); };
  return c;
}

TEST(Gap8Soc, PrintsAndExitsWithTheStatus) {
  Program prog(concat({{rv::lui(5, 0x1A111)}, putc_words("hi\n"), exit_words(7)}));
  std::string out;
  Gap8Soc soc(capture(out));
  const sim::LoadedProgram& p = soc.load(prog.path);
  EXPECT_EQ(p.entry, kL2);
  EXPECT_EQ(p.symbols.describe(kL2 + 4), "_start+0x4");
  soc::RunResult r = soc.run(100000);
  EXPECT_EQ(out, "hi\n");
  EXPECT_EQ(r.reason, StopReason::kExit);
  EXPECT_EQ(r.exit_status, 7u);
  EXPECT_EQ(r.instructions, 1u + 6u + 4u);  // the program stops right after the CORESTATUS store
  EXPECT_EQ(r.fc_cycles, soc.fc().cycle());
  EXPECT_GE(r.fc_cycles, r.instructions);
  EXPECT_DOUBLE_EQ(r.simulated_us, static_cast<double>(r.fc_cycles) / 50.0);
}

TEST(Gap8Soc, OutputIsLineBufferedAndFlushedAtTheEnd) {
  Program prog(concat({{rv::lui(5, 0x1A111)}, putc_words("ab\ncd"), exit_words(0)}));
  std::vector<std::string> chunks;
  SocConfig c;
  c.stdout_sink = [&chunks](std::string_view s) { chunks.emplace_back(s); };
  Gap8Soc soc(c);
  soc.load(prog.path);
  soc::RunResult r = soc.run(100000);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0], "ab\n");
  EXPECT_EQ(chunks[1], "cd");
  EXPECT_EQ(r.exit_status, 0u);
  EXPECT_EQ(r.reason, StopReason::kExit);
}

TEST(Gap8Soc, ExitStatusKeepsItsLow31Bits) {
  // (1 << 31) | 0x123 via lui/addi.
  Program prog({rv::lui(7, 0x1A104), rv::lui(8, 0x80000), rv::addi(8, 8, 0x123), rv::sw(8, 7, 0xA0),
                rv::jal(0, 0)});
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  EXPECT_EQ(soc.run(1000).exit_status, 0x123u);
}

TEST(Gap8Soc, WritingCorestatusWithoutBit31DoesNotExit) {
  Program prog(concat({{rv::lui(7, 0x1A104), rv::addi(8, 0, 5), rv::sw(8, 7, 0xA0)}, exit_words(3)}));
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  soc::RunResult r = soc.run(1000);
  EXPECT_EQ(r.reason, StopReason::kExit);
  EXPECT_EQ(r.exit_status, 3u);
}

TEST(Gap8Soc, RunawayProgramStopsAtTheCycleLimit) {
  Program prog({rv::addi(1, 1, 1), rv::jal(0, -4)});
  std::string out;
  SocConfig cfg = capture(out);
  cfg.fc_icache.miss_penalty = 10;
  Gap8Soc soc(cfg);
  soc.load(prog.path);
  soc::RunResult r = soc.run(3010);
  EXPECT_EQ(r.reason, StopReason::kCycleLimit);
  EXPECT_GE(r.fc_cycles, 3010u);
  EXPECT_LT(r.fc_cycles, 3013u);
  // One icache miss on the loop's line (10 cycles), then 1 + 2 cycles per iteration.
  EXPECT_EQ(r.instructions, 2000u);
  EXPECT_EQ(soc.fc().stats().imiss, 10u);
  EXPECT_EQ(soc.fc().hart().x[1], 1000u);
}

// Every core asleep and the next event (an FC timer match 30 ms away) beyond the limit: the run
// has simulated up to the limit, and its figures say so (the FC's clock was at its wfi).
TEST(Gap8Soc, ARunAsleepAtTheLimitEndsAtTheLimit) {
  Program prog({rv::lui(7, 0x1B200), rv::addi(7, 7, 0x400),  // the FC timer
                rv::addi(8, 0, 1000), rv::sw(8, 7, 0x14),    // CMP_HI: 1000 ticks of 32 kHz
                rv::addi(8, 0, 0x85), rv::sw(8, 7, 0x04),    // CFG_HI: enable, IRQ, reference clock
                rv::kWfi, rv::jal(0, 0)});
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  soc::RunResult r = soc.run(100000);
  EXPECT_EQ(r.reason, StopReason::kCycleLimit);
  EXPECT_EQ(r.fc_cycles, 100000u);
  EXPECT_DOUBLE_EQ(r.simulated_us, 2000.0);  // 100,000 cycles at 50 MHz
  EXPECT_EQ(soc.fc().state(), sim::CoreState::kSleeping);
  EXPECT_GT(soc.fc().stats().sleep, 99000u);
}

TEST(Gap8Soc, WfiWithNothingPendingIsADeadlock) {
  Program prog({rv::kNop, rv::kWfi, rv::kEbreak});
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  try {
    soc.run(1000);
    FAIL() << "no deadlock";
  } catch (const SimError& e) {
    EXPECT_EQ(e.code(), ExitCode::kDeadlock);
    std::string msg = e.what();
    EXPECT_CONTAINS(msg, "deadlock");
    EXPECT_CONTAINS(msg, "wfi");
    // The PC of the wfi (0x1c000004) or the one the FC resumes at (0x1c000008); nothing else.
    EXPECT_TRUE(msg.find("PC 0x1c000004") != std::string::npos || msg.find("PC 0x1c000008") != std::string::npos)
        << msg;
  }
}

TEST(Gap8Soc, EbreakIsAGuestFault) {
  Program prog({rv::kNop, rv::kNop, rv::kEbreak});
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  try {
    soc.run(1000);
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    EXPECT_EQ(e.code(), ExitCode::kGuestFault);
    EXPECT_CONTAINS(e.what(), "ebreak at PC 0x1c000008");
    EXPECT_CONTAINS(e.what(), "FC");
  }
}

TEST(Gap8Soc, UnmappedLoadAndIllegalInstructionAreGuestFaults) {
  {
    Program prog({rv::lui(10, 0x30000), rv::lw(11, 10, 0), rv::kEbreak});
    std::string out;
    Gap8Soc soc(capture(out));
    soc.load(prog.path);
    try {
      soc.run(1000);
      FAIL() << "no fault";
    } catch (const GuestFault& e) {
      EXPECT_CONTAINS(e.what(), "load of 4 bytes at unmapped address 0x30000000");
      EXPECT_CONTAINS(e.what(), "PC 0x1c000004");
      EXPECT_CONTAINS(e.what(), "core FC");
    }
  }
  {
    Program prog({rv::kNop, 0xFFFFFFFF});
    std::string out;
    Gap8Soc soc(capture(out));
    soc.load(prog.path);
    try {
      soc.run(1000);
      FAIL() << "no fault";
    } catch (const GuestFault& e) {
      EXPECT_CONTAINS(e.what(), "illegal instruction 0xffffffff");
      EXPECT_CONTAINS(e.what(), "PC 0x1c000004");
      EXPECT_CONTAINS(e.what(), "core FC");
    }
  }
}

TEST(Gap8Soc, IllegalInstructionTrapsWhenConfigured) {
  // mtvec = L2 base + 0x100; the handler at +0x84 exits with mcause.
  std::vector<uint32_t> words = {rv::lui(1, 0x1C000), rv::addi(1, 1, 0x100), rv::csrrw(0, 0x305, 1), 0xFFFFFFFF};
  words.resize(0x184 / 4, rv::kNop);
  for (uint32_t w : std::vector<uint32_t>{rv::lui(7, 0x1A104), rv::csrrs(8, 0x342, 0), rv::lui(9, 0x80000),
                                          rv::or_(8, 8, 9), rv::sw(8, 7, 0xA0), rv::jal(0, 0)})
    words.push_back(w);
  Program prog(words);
  std::string out;
  SocConfig c = capture(out);
  c.illegal_traps = true;
  Gap8Soc soc(c);
  soc.load(prog.path);
  soc::RunResult r = soc.run(10000);
  EXPECT_EQ(r.reason, StopReason::kExit);
  EXPECT_EQ(r.exit_status, 2u);  // mcause: illegal instruction
  EXPECT_EQ(soc.fc().hart().mepc, kL2 + 12);
}

TEST(Gap8Soc, ClipOrderReachesEveryCore) {
  // p.clipr x11, x9, x10 with x9 = 0, x10 = -3 (bounds that cross) on the FC: the upper bound first
  // gives -3, the lower bound first gives -(-3+1) = 2.
  auto clipr_on_fc = [](bool lower_first) {
    const uint32_t clipr = rv::r(0x0A, 10, 9, 5, 11, 0x33);
    Program prog(concat({{rv::addi(9, 0, 0), rv::addi(10, 0, -3), clipr}, exit_words(0)}));
    std::string out;
    SocConfig c = capture(out);
    c.clip_lower_first = lower_first;
    Gap8Soc soc(c);
    for (unsigned k = 0; k < soc.cluster().cores(); ++k)
      EXPECT_EQ(soc.cluster().core(k).hart().clip_lower_first, lower_first);
    soc.load(prog.path);
    soc.run(1000);
    return soc.fc().hart().x[11];
  };
  EXPECT_EQ(clipr_on_fc(false), static_cast<uint32_t>(-3));
  EXPECT_EQ(clipr_on_fc(true), 2u);
}

TEST(Gap8Soc, FcSeesItsHartIdAndTheTcdmAlias) {
  Program prog(concat({{rv::csrrs(20, 0xF14, 0), rv::addi(21, 0, 0x55), rv::sw(21, 0, 0x10), rv::lui(22, 0x1B000),
                        rv::lw(23, 22, 0x10)},
                       exit_words(0)}));
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  soc.run(1000);
  EXPECT_EQ(soc.fc().hart().x[20], 0x400u);
  EXPECT_EQ(soc.fc().hart().x[23], 0x55u);
}

TEST(Gap8Soc, L2DataAccessesCostTheirLatency) {
  // lw from L2 (latency 8) vs from the FC TCDM (latency 1): 7 cycles apart.
  auto cycles_of_load = [](uint32_t base_hi20) {
    Program prog(concat({{rv::lui(10, base_hi20), rv::lw(11, 10, 0x400), rv::kNop}, exit_words(0)}));
    std::string out;
    Gap8Soc soc(capture(out));
    soc.load(prog.path);
    soc.run(1000);
    return soc.fc().stats().memory;
  };
  EXPECT_EQ(cycles_of_load(0x1C000), 7u);
  EXPECT_EQ(cycles_of_load(0x1B000), 0u);
}

TEST(Gap8Soc, ProgramInTheFcTcdm) {
  Program prog(concat({{rv::lui(5, 0x1A111)}, putc_words("t\n"), exit_words(9)}), 0x1B000000);
  std::string out;
  Gap8Soc soc(capture(out));
  soc.load(prog.path);
  soc::RunResult r = soc.run(1000);
  EXPECT_EQ(out, "t\n");
  EXPECT_EQ(r.exit_status, 9u);
}

TEST(Gap8Soc, BadElfIsReportedByLoad) {
  TempDir dir;
  std::string out;
  Gap8Soc soc(capture(out));
  EXPECT_THROW(soc.load((dir.path() / "missing.elf").string()), NoInputError);
  EXPECT_THROW(soc.load(dir.write("bad.elf", std::string("not an elf"))), BadInputError);
}

}  // namespace
}  // namespace gap8::test
