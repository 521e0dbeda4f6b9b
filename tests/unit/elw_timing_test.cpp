// The p.elw timing parameter (sim/core/timing.hpp elw_cycles): every p.elw that completes costs
// elw_cycles, the cycles beyond the first in the elw bucket; the minimum-value rule of --timing.
#include <gtest/gtest.h>

#include <string>

#include "core_harness.hpp"
#include "isa/insn.hpp"
#include "sim/core/timing.hpp"
#include "sim/observer.hpp"
#include "sim/soc/gap8_soc.hpp"

#ifndef GAP8SIM_WORKLOADS_DIR  // set by tests/debug.cmake when the GAP8 programs are built
#define GAP8SIM_WORKLOADS_DIR ""
#endif

namespace gap8 {
namespace {

/// Counts retired p.elw per core (a completed elw retires once; a blocked one does not retire).
class ElwCounter final : public sim::RetireObserver {
 public:
  void retire(const sim::Core&, const isa::DecodedInsn& d, uint32_t, uint32_t) override {
    if (d.tags & isa::tag::kElw) ++count;
  }
  uint64_t count = 0;
};

struct ElwRun {
  uint64_t elw_bucket = 0, elw_retired = 0, instructions = 0;
};

ElwRun run_with(const std::string& elf, uint32_t elw_cycles) {
  soc::SocConfig cfg;
  cfg.stdout_sink = [](std::string_view) {};
  EXPECT_TRUE(cfg.timing.set("elw_cycles", elw_cycles));
  soc::Gap8Soc soc(cfg);
  soc.load(elf);
  ElwCounter counter;
  for (unsigned c = 0; c < soc.cluster().cores(); ++c) soc.cluster().core(c).set_observer(&counter);
  soc::RunResult r = soc.run(UINT64_MAX);
  EXPECT_EQ(r.exit_status, 0u);
  ElwRun out;
  for (unsigned c = 0; c < soc.cluster().cores(); ++c) out.elw_bucket += soc.cluster().core(c).stats().elw;
  out.elw_retired = counter.count;
  out.instructions = r.cluster_instructions;
  return out;
}

TEST(ElwTiming, EachCompletedElwCostsTheParameter) {
  ASSERT_FALSE(std::string(GAP8SIM_WORKLOADS_DIR).empty()) << "GAP8 programs not built";
  // cl_fork_join: the cores wait in the dispatcher and at the team barrier, all through p.elw, and
  // the program's result does not depend on how long a wait takes.
  const std::string elf = std::string(GAP8SIM_WORKLOADS_DIR) + "/cluster/cl_fork_join.elf";
  ElwRun a = run_with(elf, 1), b = run_with(elf, 4);
  ASSERT_GT(a.elw_retired, 8u);
  EXPECT_EQ(a.instructions, b.instructions);
  EXPECT_EQ(a.elw_retired, b.elw_retired);
  EXPECT_EQ(b.elw_bucket - a.elw_bucket, 3 * a.elw_retired);
}

// p.elw reads a memory (the event unit's, here a RAM) slower than one cycle: its latency beyond the
// first cycle is p.elw's, as for any load (memory bucket, an external load), not left for the next
// access to pay.
TEST(ElwTiming, MemoryLatencyIsTheElwsOwn) {
  constexpr uint32_t kLatency = 3;
  test::CoreHarness h({}, kLatency);
  const uint32_t elw = test::rv::i(8, 1, 6, 3, 0x03);  // p.elw x3, 8(x1)
  h.poke32(test::CoreHarness::kData + 8, 0x12345678);
  h.set(1, test::CoreHarness::kData);
  h.program({elw, test::rv::kEbreak});
  const uint64_t cycles = h.run();
  EXPECT_EQ(h.x(3), 0x12345678u);
  EXPECT_EQ(h.stats().memory, kLatency - 1);
  EXPECT_EQ(h.stats().ext_loads, 1u);
  EXPECT_EQ(h.stats().ext_load_cycles, kLatency - 1);
  EXPECT_EQ(h.stats().elw, sim::TimingParams{}.elw_cycles - 1);
  EXPECT_EQ(cycles, h.stats().cycles());
  // The same as a lw followed by the elw's own extra cycles.
  test::CoreHarness g({}, kLatency);
  g.set(1, test::CoreHarness::kData);
  g.program({test::rv::lw(3, 1, 8), test::rv::kEbreak});
  EXPECT_EQ(cycles, g.run() + (sim::TimingParams{}.elw_cycles - 1));
}

// Every cycle of a cluster core's clock is in one bucket of its statistics, waits included: a load
// from the event unit that puts the core to sleep counts its issue cycle as elw, and the stalls
// before its issue (an icache refill, a load-use) only in their own buckets.
TEST(ElwTiming, WaitsCountEachCycleOnce) {
  ASSERT_FALSE(std::string(GAP8SIM_WORKLOADS_DIR).empty()) << "GAP8 programs not built";
  for (const char* program : {"/cluster/cl_fork_join.elf", "/debug/dbg_cluster.elf"}) {
    soc::SocConfig cfg;
    cfg.stdout_sink = [](std::string_view) {};
    soc::Gap8Soc soc(cfg);
    soc.load(std::string(GAP8SIM_WORKLOADS_DIR) + program);
    EXPECT_EQ(soc.run(UINT64_MAX).exit_status, 0u);
    uint64_t waited = 0;
    for (unsigned c = 0; c < soc.cluster().cores(); ++c) {
      const sim::Core& core = soc.cluster().core(c);
      EXPECT_EQ(core.stats().cycles(), core.cycle()) << program << " " << core.name();
      waited += core.stats().elw;
    }
    EXPECT_GT(waited, 0u) << program;
  }
}

TEST(ElwTiming, CyclesBelowOneAreRefused) {
  sim::TimingParams t;
  EXPECT_FALSE(t.set("elw_cycles", 0));
  EXPECT_FALSE(t.set("mulh_cycles", 0));
  EXPECT_FALSE(t.set("mul_result_latency", 0));
  EXPECT_TRUE(t.set("load_use_stall", 0));  // a stall may be zero
  EXPECT_TRUE(t.set("elw_cycles", 4));
  EXPECT_EQ(t.elw_cycles, 4u);
}

}  // namespace
}  // namespace gap8
