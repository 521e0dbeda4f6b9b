// The clock domains with frequency changes (sim/soc/domain_clock.hpp) and the FLLs that make them
// (sim/soc/fll.hpp): cycles keep their times, time is the sum of segments, the timer follows.
#include <gtest/gtest.h>

#include <vector>

#include "sim/soc/domain_clock.hpp"
#include "sim/soc/fc_timer.hpp"
#include "sim/soc/fll.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::soc {
namespace {

const memory::Initiator kFc{0, 0x400};

TEST(DomainClock, OneSegmentIsAFixedPeriod) {
  DomainClock c(50.0);
  EXPECT_EQ(c.period_ps(), 20000u);
  EXPECT_EQ(c.ps(7), 140000u);
  EXPECT_EQ(c.cycles_floor(139999), 6u);
  EXPECT_EQ(c.cycles_ceil(139999), 7u);
  EXPECT_EQ(c.cycles_ceil(140000), 7u);
  EXPECT_FALSE(c.changed());
  EXPECT_EQ(c.ps(UINT64_MAX), UINT64_MAX);  // saturates (an unlimited run's limit)
  EXPECT_DOUBLE_EQ(c.energy_cycles(1'000'000'000), 50000.0);  // 1 ms at 50 MHz
  EXPECT_THROW(DomainClock(0.0), std::invalid_argument);
}

TEST(DomainClock, AChangeKeepsEarlierCyclesAndTimeIsTheSumOfSegments) {
  DomainClock c(50.0);
  ASSERT_TRUE(c.change(1000, 100.0));  // from cycle 1000 (20 us) on: 10 ns per cycle
  EXPECT_EQ(c.ps(1000), 20'000'000u);
  EXPECT_EQ(c.ps(999), 19'980'000u);
  EXPECT_EQ(c.ps(1500), 25'000'000u);
  EXPECT_EQ(c.cycles_floor(25'000'000), 1500u);
  EXPECT_EQ(c.cycles_floor(19'999'999), 999u);
  EXPECT_EQ(c.cycles_ceil(20'000'001), 1001u);
  EXPECT_EQ(c.mhz(), 100.0);
  EXPECT_EQ(c.reset_mhz(), 50.0);
  // Clocked cycles for the power model: 1000 at 50 MHz, then 500 at 100 MHz.
  EXPECT_NEAR(c.energy_cycles(25'000'000), 1500.0, 1e-9);
  EXPECT_NEAR(c.energy_cycles(10'000'000), 500.0, 1e-9);
  // Same frequency: nothing; a change before the last segment's start moves to it.
  EXPECT_FALSE(c.change(2000, 100.0));
  ASSERT_TRUE(c.change(10, 25.0));
  EXPECT_EQ(c.segments().size(), 2u);  // replaced: no cycle of the 100 MHz segment had elapsed
  EXPECT_EQ(c.ps(1001), 20'040'000u);
  ASSERT_TRUE(c.change(1000, 50.0));  // back to the reset frequency at the same cycle: merged
  EXPECT_FALSE(c.changed());
  EXPECT_EQ(c.ps(2000), 40'000'000u);
  ASSERT_TRUE(c.change(2000, 100.0));
  EXPECT_EQ(c.describe(), "50 MHz at reset, 100 MHz from 40.000 us");
}

TEST(Fll, FollowModeSetsTheClockAndSnapsToTheResetFrequencyWithinOnePercent) {
  std::vector<std::pair<unsigned, double>> set;
  Fll fll(50.0, 100.0, FllMode::kFollow,
          [&](unsigned i, double mhz, const memory::Initiator&) { set.push_back({i, mhz}); });
  fll.write(0x04, 0x84000BECu, 4, kFc);  // SoC: mult 3052 -> 100.007936 MHz
  fll.write(0x04, 0x840005F5u, 4, kFc);  // SoC: 49.97 MHz -> the reset 50 MHz
  fll.write(0x14, 0x840005F5u, 4, kFc);  // cluster: 49.97 MHz, 50% off its reset 100 MHz
  fll.write(0x14, 0x04000BECu, 4, kFc);  // open loop (bit 31 clear): no change
  fll.write(0x04, 0x84000000u, 4, kFc);  // multiplier 0: no change
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set[0].first, 0u);
  EXPECT_NEAR(set[0].second, 32768.0 * 3052 / 1e6, 1e-9);
  EXPECT_EQ(set[1].second, 50.0);
  EXPECT_EQ(set[2].first, 1u);
  EXPECT_NEAR(set[2].second, 49.971200, 1e-6);
  EXPECT_EQ(fll.read(0x10, 4, kFc), 0xBECu);  // STATUS answers the multiplier, in both modes
}

TEST(Fll, FixedModeNeverSetsTheClock) {
  bool called = false;
  Fll fll(50.0, 100.0, FllMode::kFixed, [&](unsigned, double, const memory::Initiator&) { called = true; });
  fll.write(0x04, 0x84000BECu, 4, kFc);
  EXPECT_FALSE(called);
}

TEST(FcTimer, ASocClockChangeMovesAScheduledMatchOfTheSocClockMode) {
  DomainClock clk(50.0);
  uint64_t now = 0;
  std::vector<uint64_t> at;
  FcTimer t(clk, [&](unsigned, uint64_t ps) { at.push_back(ps); });
  t.set_clock([&](const memory::Initiator&) { return now; });
  t.write(0x10, 1000, 4, kFc);  // CMP_LO
  t.write(0x00, 0x07, 4, kFc);  // enable | reset | IRQ, SoC clock
  t.write(0x04, 0x87, 4, kFc);  // HI on the 32 kHz clock: not moved
  t.write(0x14, 100, 4, kFc);
  EXPECT_EQ(t.next_event_ps(), 20'000'000u);
  clk.change(500, 100.0);  // at 10 us: the remaining 500 cycles take 5 us
  t.soc_clock_changed();
  EXPECT_EQ(t.next_event_ps(), 15'000'000u);
  now = 12'000'000;  // 500 + 200 cycles
  EXPECT_EQ(t.counter(0, now), 700u);
  t.advance(15'000'000);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(at[0], 15'000'000u);
  EXPECT_EQ(t.counter(1, 100'000'000'000), 3276u);  // 100 ms at 32768 Hz, whatever the SoC clock
}

TEST(Gap8SocClocks, SetClockChangesADomainFromTheGivenTime) {
  SocConfig cfg;
  Gap8Soc soc(cfg);
  soc.set_clock(1, 200.0, 1'000'000);  // the cluster at 200 MHz from 1 us
  EXPECT_EQ(soc.cl_clock().ps(100), 1'000'000u);
  EXPECT_EQ(soc.cl_clock().ps(300), 2'000'000u);
  EXPECT_FALSE(soc.fc_clock().changed());
  soc.set_clock(0, 100.0, 40'000);  // the FC at cycle 2
  EXPECT_EQ(soc.fc_clock().ps(4), 60'000u);
}

}  // namespace
}  // namespace gap8::soc
