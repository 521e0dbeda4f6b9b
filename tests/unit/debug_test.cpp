// The debugger's building blocks: the remote-protocol codec on good, split and malformed input, the
// target description, and Gap8Soc::debug_break, whose stops must leave every simulated cycle as
// it is (real GAP8 programs stopped thousands of times give the same counts as one plain run).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/debug/rsp.hpp"
#include "sim/debug/target_description.hpp"
#include "sim/observer.hpp"
#include "sim/soc/gap8_soc.hpp"

#ifndef GAP8SIM_WORKLOADS_DIR  // set by tests/debug.cmake when the GAP8 programs are built
#define GAP8SIM_WORKLOADS_DIR ""
#endif

namespace gap8::test {
namespace {

using debug::RspDecoder;
using debug::RspEvent;

std::vector<RspEvent> decode(RspDecoder& d, std::string_view bytes) {
  d.feed(bytes);
  std::vector<RspEvent> out;
  while (auto e = d.next()) out.push_back(std::move(*e));
  return out;
}

TEST(RspCodec, FramesAndDecodesAPacket) {
  EXPECT_EQ(debug::rsp_frame("OK"), "$OK#9a");
  RspDecoder d;
  auto ev = decode(d, debug::rsp_frame("qSupported:swbreak+"));
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, RspEvent::kPacket);
  EXPECT_EQ(ev[0].payload, "qSupported:swbreak+");
}

TEST(RspCodec, PacketSplitAcrossReadsAndAcksAndInterrupt) {
  RspDecoder d;
  std::string f = debug::rsp_frame("m1c000000,4");
  std::vector<RspEvent> all;
  for (char c : "+" + f + "-\x03") {
    auto ev = decode(d, std::string_view(&c, 1));
    for (auto& e : ev) all.push_back(std::move(e));
  }
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].kind, RspEvent::kAck);
  EXPECT_EQ(all[1].kind, RspEvent::kPacket);
  EXPECT_EQ(all[1].payload, "m1c000000,4");
  EXPECT_EQ(all[2].kind, RspEvent::kNack);
  EXPECT_EQ(all[3].kind, RspEvent::kInterrupt);
}

TEST(RspCodec, EscapesRoundTrip) {
  std::string payload = std::string("a$b#c}d*e") + '\0' + "\xff";
  std::string f = debug::rsp_frame(payload);
  EXPECT_EQ(f.find_first_of("$#", 1), f.size() - 3);  // only the framing's own $ and #
  RspDecoder d;
  auto ev = decode(d, f);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, RspEvent::kPacket);
  EXPECT_EQ(ev[0].payload, payload);
}

TEST(RspCodec, MalformedInputIsReportedNotFatal) {
  RspDecoder d;
  // Wrong checksum, non-hex checksum, a packet cut short by the next one, noise between packets.
  auto ev = decode(d, "$g#00$g#zz$m0,4$g#67noise$?#3f");
  ASSERT_EQ(ev.size(), 5u);
  EXPECT_EQ(ev[0].kind, RspEvent::kBad);
  EXPECT_EQ(ev[1].kind, RspEvent::kBad);
  EXPECT_EQ(ev[2].kind, RspEvent::kBad);
  EXPECT_EQ(ev[3].kind, RspEvent::kPacket);
  EXPECT_EQ(ev[3].payload, "g");
  EXPECT_EQ(ev[4].kind, RspEvent::kPacket);
  EXPECT_EQ(ev[4].payload, "?");
  // A packet longer than the limit is dropped, and the decoder keeps working after it.
  std::string huge = "$" + std::string(RspDecoder::kMaxPacket + 10, 'x') + "#00";
  ev = decode(d, huge + debug::rsp_frame("c"));
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, RspEvent::kBad);
  EXPECT_EQ(ev[1].payload, "c");
  // Every byte value, in every position, never throws.
  for (int b = 0; b < 256; ++b) {
    std::string junk(6, static_cast<char>(b));
    junk[0] = '$';
    junk[4] = '#';
    EXPECT_NO_THROW(decode(d, junk));
  }
}

TEST(RspCodec, HexHelpers) {
  EXPECT_EQ(debug::to_hex(std::string("\x01\xab", 2)), "01ab");
  EXPECT_EQ(debug::from_hex("01ab"), std::string("\x01\xab", 2));
  EXPECT_FALSE(debug::from_hex("0"));
  EXPECT_FALSE(debug::from_hex("zz"));
  EXPECT_EQ(debug::parse_hex("1c000000"), 0x1c000000u);
  EXPECT_FALSE(debug::parse_hex(""));
  EXPECT_FALSE(debug::parse_hex("12345678901234567"));  // more than 64 bits
  EXPECT_FALSE(debug::parse_hex("-1"));
  EXPECT_EQ(debug::le32_hex(0x12345678), "78563412");
  EXPECT_EQ(debug::parse_le32_hex("78563412"), 0x12345678u);
  EXPECT_FALSE(debug::parse_le32_hex("785634"));
}

TEST(TargetDescription, NamesEveryRegisterInOrder) {
  const std::string& x = debug::target_xml();
  EXPECT_NE(x.find("<architecture>riscv:rv32</architecture>"), std::string::npos);
  EXPECT_NE(x.find("org.gnu.gdb.riscv.cpu"), std::string::npos);
  EXPECT_NE(x.find("<reg name=\"pc\" bitsize=\"32\" type=\"code_ptr\" regnum=\"32\"/>"), std::string::npos);
  unsigned n = debug::kFirstCsrRegnum;
  for (const debug::CsrReg& c : debug::debug_csrs())
    EXPECT_NE(x.find(std::string("name=\"") + c.name + "\" bitsize=\"32\" type=\"int\" regnum=\"" +
                     std::to_string(n++) + "\""),
              std::string::npos)
        << c.name;
  EXPECT_EQ(n, debug::debug_register_count());
  for (const char* hw : {"lpstart0", "lpend0", "lpcount0", "lpstart1", "lpend1", "lpcount1"})
    EXPECT_NE(x.find(hw), std::string::npos) << hw;
}

// An observer that stops the SoC every `every`-th retired instruction, on whichever core retires it.
class Breaker final : public sim::RetireObserver {
 public:
  Breaker(soc::Gap8Soc& soc, uint64_t every) : soc_(soc), every_(every) {}
  void retire(const sim::Core& core, const isa::DecodedInsn&, uint32_t, uint32_t) override {
    if (++n_ % every_ == 0) {
      sim::Core* c = &soc_.fc();
      for (unsigned i = 0; i < soc_.cluster().cores(); ++i)
        if (&soc_.cluster().core(i) == &core) c = &soc_.cluster().core(i);
      soc_.debug_break(*c);
    }
  }

 private:
  soc::Gap8Soc& soc_;
  uint64_t every_;
  uint64_t n_ = 0;
};

struct Counts {
  soc::RunResult r;
  std::vector<sim::CoreStats> stats;
  unsigned breaks = 0;
};

// break_every: a debug stop every that many retired instructions; pause_ps: a pause at every
// sample time of that period instead (the debugger's unwatched run, polled at sample times).
Counts run_program(const std::string& elf, uint64_t break_every, uint64_t pause_ps = 0) {
  soc::SocConfig cfg;
  std::string out;
  cfg.stdout_sink = [&out](std::string_view s) { out.append(s); };
  soc::Gap8Soc soc(cfg);
  soc.load(elf);
  std::unique_ptr<Breaker> b;
  if (break_every != 0) {
    b = std::make_unique<Breaker>(soc, break_every);
    soc.set_observer(b.get());
  }
  if (pause_ps != 0) soc.set_sampler_from_now(pause_ps, [&soc](uint64_t, soc::Gap8Soc::SamplePart) { soc.pause_at_sample(); });
  Counts c;
  do {
    c.r = soc.run(100'000'000);
    c.breaks += c.r.reason == soc::StopReason::kBreak;
  } while (c.r.reason == soc::StopReason::kBreak);
  c.stats.push_back(soc.fc().stats());
  for (unsigned i = 0; i < soc.cluster().cores(); ++i) c.stats.push_back(soc.cluster().core(i).stats());
  return c;
}

void expect_same(const Counts& a, const Counts& b) {
  EXPECT_EQ(a.r.reason, b.r.reason);
  EXPECT_EQ(a.r.exit_status, b.r.exit_status);
  EXPECT_EQ(a.r.fc_cycles, b.r.fc_cycles);
  EXPECT_EQ(a.r.cluster_cycles, b.r.cluster_cycles);
  EXPECT_EQ(a.r.instructions, b.r.instructions);
  ASSERT_EQ(a.stats.size(), b.stats.size());
  for (size_t i = 0; i < a.stats.size(); ++i) {
    SCOPED_TRACE("core " + std::to_string(i));
    EXPECT_EQ(a.stats[i].cycles(), b.stats[i].cycles());
    EXPECT_EQ(a.stats[i].instructions, b.stats[i].instructions);
    EXPECT_EQ(a.stats[i].tcdm_conflict, b.stats[i].tcdm_conflict);
    EXPECT_EQ(a.stats[i].sleep, b.stats[i].sleep);
    EXPECT_EQ(a.stats[i].imiss, b.stats[i].imiss);
    EXPECT_EQ(a.stats[i].memory, b.stats[i].memory);
  }
}

// Programs with cross-core interaction: same-cycle TCDM groups (cl_contention), barriers and
// events, the FC waiting for the cluster (dbg_cluster), DMA transfers with timed events.
class DebugBreakResumes : public ::testing::TestWithParam<const char*> {};

TEST_P(DebugBreakResumes, SameCyclesAsAPlainRun) {
  std::string elf = std::string(GAP8SIM_WORKLOADS_DIR) + "/" + GetParam();
  ASSERT_TRUE(std::filesystem::exists(elf)) << elf << " not built";
  Counts plain = run_program(elf, 0);
  for (uint64_t every : {1ull, 7ull, 613ull}) {
    SCOPED_TRACE("a stop every " + std::to_string(every) + " instructions");
    Counts stopped = run_program(elf, every);
    EXPECT_GT(stopped.breaks, plain.r.instructions / every / 16);  // cores stopped together count once
    expect_same(plain, stopped);
  }
}

// The pauses of an unwatched run (Gap8Soc::pause_at_sample): at the FC's sample times, the
// cluster's pauses between rounds and the SoC's loop, each run() going on from where the last one
// returned.
TEST_P(DebugBreakResumes, SamplePausesLeaveTheCyclesOfAPlainRun) {
  std::string elf = std::string(GAP8SIM_WORKLOADS_DIR) + "/" + GetParam();
  ASSERT_TRUE(std::filesystem::exists(elf)) << elf << " not built";
  Counts plain = run_program(elf, 0);
  for (uint64_t period_ps : {1'000'000ull, 7'300'000ull}) {
    SCOPED_TRACE("a pause every " + std::to_string(period_ps) + " ps");
    Counts paused = run_program(elf, 0, period_ps);
    EXPECT_GT(paused.breaks, static_cast<unsigned>(plain.r.simulated_us * 1e6 / static_cast<double>(period_ps) / 2));
    expect_same(plain, paused);
  }
}

INSTANTIATE_TEST_SUITE_P(Programs, DebugBreakResumes,
                         ::testing::Values("debug/dbg_cluster.elf", "cluster/cl_contention.elf",
                                           "cluster/cl_barrier.elf", "cluster/cl_events.elf",
                                           "cluster/cl_mutex.elf", "dma/dma_double_buffer.elf",
                                           "dma/dma_timing.elf"));

}  // namespace
}  // namespace gap8::test
