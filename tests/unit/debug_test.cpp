// The debugger's building blocks: the remote-protocol codec on good, split and malformed input, the
// target description, and Gap8Soc::debug_break, whose stops must leave every simulated cycle as
// it is (real GAP8 programs stopped thousands of times give the same counts as one plain run).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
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

// The SoC's cores, FC first.
std::vector<sim::Core*> cores_of(soc::Gap8Soc& soc) {
  std::vector<sim::Core*> v{&soc.fc()};
  for (unsigned i = 0; i < soc.cluster().cores(); ++i) v.push_back(&soc.cluster().core(i));
  return v;
}

size_t index_of(const std::vector<sim::Core*>& cores, const sim::Core& c) {
  return static_cast<size_t>(std::find(cores.begin(), cores.end(), &c) - cores.begin());
}

// Per core, the instruction counts at which it stopped at a breakpoint, and the run's counts.
struct Hits {
  std::vector<std::vector<uint64_t>> at;
  Counts counts;
};

// The checked loop's breakpoints: the check after each retired instruction of the next PC (as the
// GDB server's observer makes it).
class CheckedBreaks final : public sim::RetireObserver {
 public:
  CheckedBreaks(soc::Gap8Soc& soc, const std::vector<uint32_t>& pcs, Hits& hits)
      : soc_(soc), cores_(cores_of(soc)), pcs_(pcs), hits_(hits) {}
  void retire(const sim::Core& core, const isa::DecodedInsn&, uint32_t, uint32_t) override {
    if (std::find(pcs_.begin(), pcs_.end(), core.hart().npc) == pcs_.end()) return;
    const size_t i = index_of(cores_, core);
    hits_.at[i].push_back(core.hart().instret);
    soc_.debug_break(*cores_[i]);
  }

 private:
  soc::Gap8Soc& soc_;
  std::vector<sim::Core*> cores_;
  const std::vector<uint32_t>& pcs_;
  Hits& hits_;
};

// The program with breakpoints at `pcs`, run to its end through every stop: in the checked loop
// (an observer), or in the fast loop with the breakpoints in the decode caches. In the fast loop a
// core that goes on from its stop at a breakpoint does not stop there again before it has retired
// an instruction, as the GDB server rules it.
Hits run_with_breaks(const std::string& elf, const std::vector<uint32_t>& pcs, bool fast) {
  soc::SocConfig cfg;
  cfg.stdout_sink = [](std::string_view) {};
  soc::Gap8Soc soc(cfg);
  soc.load(elf);
  std::vector<sim::Core*> cores = cores_of(soc);
  Hits hits;
  hits.at.resize(cores.size());
  CheckedBreaks checked(soc, pcs, hits);
  std::vector<std::pair<uint32_t, uint64_t>> last_hit(cores.size(), {1, 0});
  if (fast) {
    for (sim::Core* c : cores) {
      c->set_break_hook([&](sim::Core& core, uint32_t pc) {
        const size_t i = index_of(cores, core);
        if (std::find(pcs.begin(), pcs.end(), pc) == pcs.end() || last_hit[i] == std::pair{pc, core.hart().instret})
          return false;
        last_hit[i] = {pc, core.hart().instret};
        hits.at[i].push_back(core.hart().instret);
        soc.debug_break(core);
        return true;
      });
    }
    for (auto& [cache, slots] : sim::Core::code_slots_of(cores, pcs)) cache->set_breaks(slots);
  } else {
    soc.set_observer(&checked);
  }
  do {
    hits.counts.r = soc.run(100'000'000);
    hits.counts.breaks += hits.counts.r.reason == soc::StopReason::kBreak;
  } while (hits.counts.r.reason == soc::StopReason::kBreak);
  for (sim::Core* c : cores) hits.counts.stats.push_back(c->stats());
  return hits;
}

// Breakpoints in the fast loop (sim::DecodeCache::set_breaks) stop each core at the same
// instructions as the checked loop's, at PCs inside superblocks, at their starts, at accesses and
// in loops, and the runs end with the counts of a plain run.
TEST_P(DebugBreakResumes, FastLoopBreakpointsStopWhereTheCheckedLoopStops) {
  std::string elf = std::string(GAP8SIM_WORKLOADS_DIR) + "/" + GetParam();
  ASSERT_TRUE(std::filesystem::exists(elf)) << elf << " not built";
  // The PCs the cores run, by how often: breakpoints at the most frequent (inner loops), at the
  // median and at rare ones.
  std::map<uint32_t, uint64_t> runs;
  {
    class Pcs final : public sim::RetireObserver {
     public:
      explicit Pcs(std::map<uint32_t, uint64_t>& m) : m_(m) {}
      void retire(const sim::Core&, const isa::DecodedInsn&, uint32_t pc, uint32_t) override { ++m_[pc]; }
      std::map<uint32_t, uint64_t>& m_;
    };
    soc::SocConfig cfg;
    cfg.stdout_sink = [](std::string_view) {};
    soc::Gap8Soc soc(cfg);
    soc.load(elf);
    Pcs pcs(runs);
    soc.set_observer(&pcs);
    soc.run(100'000'000);
  }
  std::vector<std::pair<uint64_t, uint32_t>> by_count;
  for (const auto& [pc, n] : runs) by_count.emplace_back(n, pc);
  std::sort(by_count.rbegin(), by_count.rend());
  ASSERT_GT(by_count.size(), 8u);
  std::vector<uint32_t> pcs;
  for (size_t k : {size_t{0}, size_t{1}, size_t{3}, by_count.size() / 2, by_count.size() * 3 / 4, by_count.size() - 1})
    pcs.push_back(by_count[k].second);
  const Counts plain = run_program(elf, 0);
  const Hits checked = run_with_breaks(elf, pcs, false);
  const Hits fast = run_with_breaks(elf, pcs, true);
  EXPECT_GT(fast.counts.breaks, 2u);
  for (size_t i = 0; i < checked.at.size(); ++i) {
    SCOPED_TRACE("core " + std::to_string(i));
    // The fast loop also stops at a core's first instruction (a cluster core's entry), which the
    // checked loop, looking at the next PC after each retired instruction, does not see.
    std::vector<uint64_t> fast_hits = fast.at[i];
    if (!fast_hits.empty() && fast_hits[0] == 0 && (checked.at[i].empty() || checked.at[i][0] != 0))
      fast_hits.erase(fast_hits.begin());
    EXPECT_EQ(checked.at[i], fast_hits);
  }
  expect_same(plain, checked.counts);
  expect_same(plain, fast.counts);
}

INSTANTIATE_TEST_SUITE_P(Programs, DebugBreakResumes,
                         ::testing::Values("debug/dbg_cluster.elf", "cluster/cl_contention.elf",
                                           "cluster/cl_barrier.elf", "cluster/cl_events.elf",
                                           "cluster/cl_mutex.elf", "dma/dma_double_buffer.elf",
                                           "dma/dma_timing.elf"));

}  // namespace
}  // namespace gap8::test
