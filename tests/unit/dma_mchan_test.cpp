// The cluster DMA alone (dma/mchan.hpp): data, duration, back-to-back transfers, contention with a
// scripted core requester, and the errors.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "cluster/tcdm_interconnect.hpp"
#include "dma/mchan.hpp"
#include "sim/error.hpp"

namespace gap8::dma {
namespace {

constexpr uint32_t kL2 = 0x1C000000, kL1 = 0x10000000;

struct Fixture {
  memory::Ram l2{"L2", 64 * 1024};
  memory::Ram l1{"L1", 64 * 1024};
  memory::AddressSpace ext{"dma"};
  MchanConfig cfg;
  std::unique_ptr<Mchan> m;
  std::vector<std::pair<uint32_t, uint64_t>> events;
  Fixture() {
    ext.map_ram(kL2, l2.size(), l2, 0, 1, "L2");
    for (uint32_t i = 0; i < l2.size(); ++i) l2.data()[i] = static_cast<uint8_t>(i * 7 + 1);
    m = std::make_unique<Mchan>(cfg, ext, l1, kL1);
    m->set_notify([this](unsigned, uint32_t mask, uint64_t c, unsigned e) {
      if (e == 8) events.push_back({mask, c});
    });
  }
  MchanCommand cmd(uint32_t size, bool ext2loc, uint32_t loc = kL1, uint32_t e = kL2) {
    MchanCommand c;
    c.size = size;
    c.ext2loc = ext2loc;
    c.event = true;
    c.loc = loc;
    c.ext = e;
    return c;
  }
};

TEST(Mchan, Ext2LocDurationIsLatencyPlusBytesOverBandwidth) {
  Fixture f;
  f.m->push(2, 0, f.cmd(4096, true), 100);
  EXPECT_TRUE(f.m->busy());
  f.m->run_alone(100, 1'000'000);
  EXPECT_FALSE(f.m->busy());
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0].first, 1u << 2);
  EXPECT_EQ(f.events[0].second, 100u + 19 + 4096 / 8);
  EXPECT_EQ(0, std::memcmp(f.l1.data(), f.l2.data(), 4096));
}

TEST(Mchan, Loc2ExtAnd2dScatter) {
  Fixture f;
  for (uint32_t i = 0; i < 64; ++i) f.l1.data()[i + 3] = static_cast<uint8_t>(200 + i);
  MchanCommand c = f.cmd(64, false, kL1 + 3, kL2 + 1000);
  c.two_d = true;
  c.stride = 20;
  c.len = 8;
  f.m->push(0, 0, c, 0);
  f.m->run_alone(0, 1'000'000);
  for (uint32_t j = 0; j < 64; ++j) EXPECT_EQ(f.l2.data()[1000 + (j / 8) * 20 + j % 8], static_cast<uint8_t>(200 + j)) << j;
  EXPECT_EQ(f.l2.data()[1008], static_cast<uint8_t>(1008 * 7 + 1));  // the gap is untouched
  // 8 lines of 8 bytes: one L2 cycle each, then the write response.
  EXPECT_EQ(f.events.at(0).second, 8u + 19);
}

TEST(Mchan, TransfersInFlightShareTheL2Side) {
  Fixture f;
  f.m->push(0, 0, f.cmd(1024, true), 0);
  f.m->push(0, 1, f.cmd(1024, true, kL1 + 2048, kL2 + 2048), 0);
  f.m->run_alone(0, 1'000'000);
  f.m->run_alone(f.events.at(0).second, 1'000'000);
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0].second, 19u + 128);
  EXPECT_EQ(f.events[1].second, 19u + 256);  // its bursts follow the first's on the L2 side
}

TEST(Mchan, BankConflictWithACoreCostsTheDmaOrTheCoreByRoundRobin) {
  Fixture f;
  cluster::TcdmInterconnect xbar(8 + f.cfg.tcdm_ports);
  f.m->push(0, 0, f.cmd(256, true), 0);
  uint64_t core_lost = 0;
  for (uint64_t now = 0; f.m->busy(); ++now) {
    xbar.post(0, 0);  // core 0 requests bank 0 every cycle
    uint32_t posted = f.m->post(now, xbar, 8);
    uint32_t losers = xbar.arbitrate();
    if (losers & 1u) ++core_lost;
    f.m->commit(now, posted, losers >> 8);
  }
  // 256 bytes = 64 beats, 4 of them in bank 0; the pointer was last moved by the core: the DMA wins.
  EXPECT_EQ(core_lost, 4u);
  EXPECT_EQ(f.m->stats().beat_conflicts, 0u);
}

// The engine keeps each transfer's next ready beat, the earliest one from it to the end of the
// queue, and the queue's: a transfer queued while another waits for its data must bring
// next_cycle() forward and be served before the older one, and both keep their own beats.
TEST(Mchan, ATransferQueuedWhileAnotherWaitsForItsDataGoesFirst) {
  Fixture f;
  cluster::TcdmInterconnect xbar(8 + f.cfg.tcdm_ports);
  f.m->push(0, 0, f.cmd(64, true), 0);  // one burst: L2 side until 8, beat b ready at 19 + (4b + 3) / 8
  EXPECT_EQ(f.m->next_cycle(0), 19u);
  std::vector<std::pair<uint64_t, unsigned>> posts;  // (cycle, beats posted)
  bool pushed = false;
  for (uint64_t now = 0; f.m->busy();) {
    uint64_t c = f.m->next_cycle(now);
    if (!pushed && c >= 2) {
      // LOC2EXT, 8 beats, all ready at its start: the end of the first one's bursts.
      f.m->push(1, 1, f.cmd(32, false, kL1 + 1024, kL2 + 4096), 2);
      pushed = true;
      c = f.m->next_cycle(2);
      EXPECT_EQ(c, 8u);
    }
    const uint32_t posted = f.m->post(c, xbar, 8);
    xbar.arbitrate();
    f.m->commit(c, posted, 0);
    posts.push_back({c, static_cast<unsigned>(std::popcount(posted))});
    now = c + 1;
  }
  std::vector<std::pair<uint64_t, unsigned>> expected = {{8, 4}, {9, 4}};
  for (uint64_t c = 19; c <= 26; ++c) expected.push_back({c, 2});
  expected.push_back({31, 0});  // the LOC2EXT write response: max(10, 8 + 4) + 19
  EXPECT_EQ(posts, expected);
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0], (std::pair<uint32_t, uint64_t>{1u << 0, 27}));
  EXPECT_EQ(f.events[1], (std::pair<uint32_t, uint64_t>{1u << 1, 31}));
  EXPECT_EQ(0, std::memcmp(f.l1.data(), f.l2.data(), 64));
  EXPECT_EQ(0, std::memcmp(f.l2.data() + 4096, f.l1.data() + 1024, 32));
}

// post() remembers how far a transfer's beats were ready; asked about an earlier cycle, it offers
// only the beats ready then.
TEST(Mchan, APostAtAnEarlierCycleOffersOnlyTheBeatsReadyThen) {
  Fixture f;
  cluster::TcdmInterconnect xbar(8 + f.cfg.tcdm_ports);
  f.m->push(0, 0, f.cmd(64, true), 0);
  uint32_t posted = f.m->post(26, xbar, 8);  // every beat is ready: one per port
  xbar.clear();
  EXPECT_EQ(posted, 0xFu);
  f.m->commit(26, posted, posted);  // all lost
  posted = f.m->post(19, xbar, 8);  // beats 0 and 1 alone are there at 19
  xbar.clear();
  EXPECT_EQ(posted, 0x3u);
  f.m->commit(19, posted, 0);
  EXPECT_EQ(f.m->next_cycle(20), 20u);
  EXPECT_EQ(f.m->stats().beats, 2u);
  EXPECT_EQ(f.m->stats().beat_conflicts, 4u);
}

// Each transfer keeps the RAM of its external range: two transfers in flight at once, each in
// another RAM window, and a 2D pattern whose lines would run into the next window is refused.
TEST(Mchan, EachTransferMovesItsDataInItsOwnWindow) {
  Fixture f;
  constexpr uint32_t kOther = kL2 + 64 * 1024;  // right after L2
  memory::Ram other{"other", 4096};
  f.ext.map_ram(kOther, other.size(), other, 0, 1, "other");
  for (uint32_t i = 0; i < other.size(); ++i) other.data()[i] = static_cast<uint8_t>(i * 11 + 3);
  for (uint32_t i = 0; i < 256; ++i) f.l1.data()[8192 + i] = static_cast<uint8_t>(i ^ 0x5A);
  // EXT2LOC from the other window, 2D with 6-byte lines (words across lines), to an odd L1 address.
  MchanCommand in = f.cmd(60, true, kL1 + 1, kOther + 2);
  in.two_d = true;
  in.stride = 10;
  in.len = 6;
  f.m->push(0, 0, in, 0);
  f.m->push(1, 1, f.cmd(256, false, kL1 + 8192, kL2 + 512), 0);  // LOC2EXT to L2
  f.m->run_alone(0, 1'000'000);
  f.m->run_alone(f.events.at(0).second, 1'000'000);
  ASSERT_EQ(f.events.size(), 2u);
  for (uint32_t j = 0; j < 60; ++j) EXPECT_EQ(f.l1.data()[1 + j], other.data()[2 + (j / 6) * 10 + j % 6]) << j;
  EXPECT_EQ(0, std::memcmp(f.l2.data() + 512, f.l1.data() + 8192, 256));
  EXPECT_EQ(f.m->stats().bytes_moved, 316u);
  // Lines from the end of L2 into the other window: not one RAM window.
  MchanCommand across = f.cmd(32, true, kL1, kOther - 40);
  across.two_d = true;
  across.stride = 32;
  across.len = 8;
  EXPECT_THROW(f.m->push(2, 2, across, 0), GuestFault);
}

TEST(Mchan, Errors) {
  Fixture f;
  EXPECT_THROW(f.m->push(0, 0, f.cmd(0, true), 5), GuestFault);
  EXPECT_THROW(f.m->push(0, 0, f.cmd(16, true, kL1 + 0xFFF8), 5), GuestFault);
  EXPECT_THROW(f.m->push(0, 0, f.cmd(16, true, kL1, 0x20000000), 5), GuestFault);
  try {
    f.m->push(3, 0, f.cmd(0, false), 42);
    FAIL();
  } catch (const GuestFault& e) {
    EXPECT_STREQ(e.what(),
                 "cluster DMA: size 0: LOC2EXT of 0 bytes, L1 0x10000000, external 0x1c000000 (queued by core "
                 "CL3 at cluster cycle 42)");
  }
  f.m->push(0, 0, f.cmd(8, true), 0);
  f.m->push(0, 1, f.cmd(8, true), 0);
  EXPECT_THROW(f.m->push(0, 2, f.cmd(8, true), 0), GuestFault);  // per-core depth 2
}

// The functional mode (cluster/functional.cpp): the data of the timed model's transfers, moved when
// the command is queued, and the end (event, counter) in that cycle.
TEST(Mchan, FunctionalTransfersMoveTheTimedDataAtOnce) {
  for (bool ext2loc : {true, false}) {
    Fixture timed, functional;
    functional.m->set_functional(true);
    for (Fixture* f : {&timed, &functional}) {
      for (uint32_t i = 0; i < 4096; ++i) f->l1.data()[i] = static_cast<uint8_t>(i * 13 + 5);
      MchanCommand c = f->cmd(300, ext2loc, kL1 + 3, kL2 + 1001);
      c.two_d = true;
      c.stride = 70;
      c.len = 25;
      f->m->push(1, 4, c, 500);
      f->m->push(1, 4, f->cmd(1000, ext2loc, kL1 + 2000, kL2 + 9000), 500);  // 1-D, same counter
    }
    EXPECT_FALSE(functional.m->busy());
    EXPECT_EQ(functional.m->status(), 0u);  // both ended: the counter is idle
    ASSERT_EQ(functional.events.size(), 2u);
    EXPECT_EQ(functional.events[0], (std::pair<uint32_t, uint64_t>{1u << 1, 500}));
    EXPECT_EQ(functional.events[1], (std::pair<uint32_t, uint64_t>{1u << 1, 500}));
    EXPECT_EQ(timed.m->status(), 1u << 4);
    timed.m->run_alone(500, 1'000'000);
    timed.m->run_alone(timed.events.at(0).second, 1'000'000);
    ASSERT_EQ(timed.events.size(), 2u);
    EXPECT_EQ(0, std::memcmp(functional.l1.data(), timed.l1.data(), functional.l1.size())) << ext2loc;
    EXPECT_EQ(0, std::memcmp(functional.l2.data(), timed.l2.data(), functional.l2.size())) << ext2loc;
    EXPECT_EQ(functional.m->stats().bytes_moved, 1300u);
  }
}

}  // namespace
}  // namespace gap8::dma
