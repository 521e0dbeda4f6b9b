// The micro-DMA alone (dma/udma.hpp): HyperRAM/HyperFlash transfers over the registers, their end
// times, SoC events, the queue of two, the L2 copy and the errors.
#include <gtest/gtest.h>

#include "dma/udma.hpp"
#include "sim/error.hpp"

namespace gap8::dma {
namespace {

constexpr uint32_t kL2 = 0x1C000000;
constexpr uint32_t kHyper = 3 * 0x80, kRx = kHyper, kTx = kHyper + 0x10;

struct Fixture {
  memory::Ram l2{"L2", 512 * 1024};
  UdmaConfig cfg;
  Udma u{cfg, l2, kL2, 50.0};  // 50 MHz: the HyperBus clock is the SoC clock (20 ns)
  memory::Initiator fc{0, 0x400};
  uint64_t now = 0;
  std::vector<std::pair<unsigned, uint64_t>> events;
  Fixture() {
    u.set_clock([this](const memory::Initiator&) { return now; });
    u.set_soc_event([this](unsigned id, uint64_t ps) { events.push_back({id, ps}); });
    u.write(0x780, 1u << 3 | 1u << 7, 4, fc);
  }
  void start(uint32_t ch, uint32_t saddr, uint32_t size, uint32_t ext) {
    u.write(kHyper + 0x20, ext, 4, fc);
    u.write(ch + 0x0, saddr, 4, fc);
    u.write(ch + 0x4, size, 4, fc);
    u.write(ch + 0x8, 1u << 4, 4, fc);
  }
};

TEST(Udma, HyperRamRoundTripAndDuration) {
  Fixture f;
  for (unsigned i = 0; i < 1000; ++i) f.l2.data()[i] = static_cast<uint8_t>(i);
  f.start(kTx, kL2, 1000, 0x1234);
  EXPECT_EQ(f.u.read(kTx + 0x8, 4, f.fc) & (1u << 4), 1u << 4);  // pending
  EXPECT_EQ(f.u.next_event_ps(), (12u + 500) * 20000);
  f.u.advance(f.u.next_event_ps());
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0].first, 7u);  // TX of peripheral 3: 2p + 1
  EXPECT_EQ(f.u.read(kTx + 0x8, 4, f.fc) & (1u << 4), 0u);
  EXPECT_EQ(f.u.hyperram()[0x1234 + 999], static_cast<uint8_t>(999));
  f.now = f.events[0].second;
  f.start(kRx, kL2 + 4096, 1000, 0x1234);
  f.u.advance(UINT64_MAX - 1);
  EXPECT_EQ(0, std::memcmp(f.l2.data(), f.l2.data() + 4096, 1000));
  EXPECT_EQ(f.events.at(1).first, 6u);
}

TEST(Udma, FlashAtMbr1AndTwoQueuedPerChannel) {
  Fixture f;
  const uint8_t ab = 0xAB;
  ASSERT_TRUE(f.u.flash().store(10, &ab, 1));
  f.start(kRx, kL2, 16, Udma::kFlashBase + 10);
  f.start(kRx, kL2 + 16, 16, Udma::kFlashBase + 10);
  EXPECT_EQ(f.u.read(kRx + 0x8, 4, f.fc) & (3u << 4), 3u << 4);  // pending + shadow
  EXPECT_THROW(f.start(kRx, kL2 + 32, 16, 0), GuestFault);
  f.u.advance(UINT64_MAX - 1);
  EXPECT_EQ(f.l2.data()[0], 0xAB);
  EXPECT_EQ(f.l2.data()[16], 0xAB);
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[1].second, 2 * (12u + 8) * 20000);  // the shadow starts when the first ends
}

TEST(Udma, L2Copy) {
  Fixture f;
  for (unsigned i = 0; i < 100; ++i) f.l2.data()[i] = static_cast<uint8_t>(i + 1);
  f.u.write(7 * 0x80 + 0x20, kL2 + 1000, 4, f.fc);  // DST_ADDR
  f.u.write(7 * 0x80 + 0x10, kL2, 4, f.fc);
  f.u.write(7 * 0x80 + 0x14, 100, 4, f.fc);
  f.u.write(7 * 0x80 + 0x18, 1u << 4, 4, f.fc);
  EXPECT_EQ(f.u.next_event_ps(), 25u * 20000);  // 4 B per SoC cycle
  f.u.advance(UINT64_MAX - 1);
  EXPECT_EQ(0, std::memcmp(f.l2.data(), f.l2.data() + 1000, 100));
}

TEST(Udma, Errors) {
  Fixture f;
  EXPECT_THROW(f.start(kRx, kL2, 64, 0x7FFFE0), GuestFault);  // beyond the 8 MB HyperRAM
  EXPECT_THROW(f.start(kRx, kL2, 0, 0), GuestFault);
  EXPECT_THROW(f.start(kRx, 0x10000000, 64, 0), GuestFault);  // not L2
  f.u.write(0x780, 0, 4, f.fc);
  try {
    f.start(kRx, kL2, 64, 0);
    FAIL();
  } catch (const GuestFault& e) {
    EXPECT_NE(std::string(e.what()).find("HyperBus RX channel: peripheral clock-gated"), std::string::npos);
  }
}

}  // namespace
}  // namespace gap8::dma
