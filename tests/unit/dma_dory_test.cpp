// What the DORY deployment of PULP-Dronet relies on in the DMA models: one mchan counter shared
// by several transfers (busy until the last ends, idle when nothing was queued), and ELF segments
// placed in HyperRAM / HyperFlash through the load-only L3 window (dma/udma.hpp).
#include <gtest/gtest.h>

#include "dma/mchan.hpp"
#include "dma/udma.hpp"

namespace gap8::dma {
namespace {

constexpr uint32_t kL2 = 0x1C000000, kL1 = 0x10000000;

TEST(MchanCounter, SharedByTransfersBusyUntilTheLastEnds) {
  memory::Ram l2{"L2", 64 * 1024}, l1{"L1", 64 * 1024};
  memory::AddressSpace ext{"dma"};
  ext.map_ram(kL2, l2.size(), l2, 0, 1, "L2");
  Mchan m(MchanConfig{}, ext, l1, kL1);
  memory::Initiator core0{1, 0};
  std::vector<uint64_t> ends;
  m.set_notify([&](unsigned, uint32_t, uint64_t c, unsigned) { ends.push_back(c); });
  // Allocation alone leaves the counter idle: a core with nothing to move does not wait forever.
  uint32_t id = m.core_window().read(0x0, 4, core0);
  EXPECT_EQ(m.status() & (1u << id), 0u);
  MchanCommand a;
  a.size = 64;
  a.ext2loc = true;
  a.event = true;
  a.loc = kL1;
  a.ext = kL2;
  MchanCommand b = a;
  b.size = 1024;
  b.loc = kL1 + 1024;
  m.push(0, id, a, 0);
  m.push(0, id, b, 0);
  EXPECT_NE(m.status() & (1u << id), 0u);
  m.run_alone(0, 19 + 64 / 8 + 1);  // the short one has ended, the long one has not
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NE(m.status() & (1u << id), 0u);
  m.run_alone(ends[0], 1'000'000);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(m.status() & (1u << id), 0u);
}

TEST(UdmaL3Window, SegmentsLandInHyperRamAndHyperFlash) {
  memory::Ram l2{"L2", 4096};
  Udma u(UdmaConfig{}, l2, kL2, 50.0);
  const uint8_t data[4] = {1, 2, 3, 4};
  EXPECT_TRUE(u.load_segment(Udma::kL3LoadBase + 0x100, data, 4, 8));
  EXPECT_EQ(u.hyperram()[0x100], 1);
  EXPECT_EQ(u.hyperram()[0x103], 4);
  EXPECT_EQ(u.hyperram()[0x104], 0);  // memsz past filesz is zero
  EXPECT_TRUE(u.load_segment(Udma::kL3LoadBase + Udma::kFlashBase + 16, data, 4, 4));
  EXPECT_EQ(u.flash().byte(16), 1);
  EXPECT_EQ(u.flash().byte(20), 0xFF);  // the rest stays erased
  // Outside both memories (below the window, the gap after the 8 MB HyperRAM, past the flash).
  EXPECT_FALSE(u.load_segment(0x1C000000, data, 4, 4));
  EXPECT_FALSE(u.load_segment(Udma::kL3LoadBase + (8u << 20) - 2, data, 4, 4));
  EXPECT_FALSE(u.load_segment(Udma::kL3LoadBase + Udma::kFlashBase + (64u << 20) - 2, data, 4, 4));
}

TEST(UdmaL3Window, AUdmaOnReusedPagesHoldsNothingOfTheLastOne) {
  memory::Ram l2{"L2", 4096};
  const uint8_t data[4] = {1, 2, 3, 4};
  const uint32_t ram_end = (8u << 20) - 4, flash_end = (64u << 20) - 4;
  {
    Udma u(UdmaConfig{}, l2, kL2, 50.0);
    ASSERT_TRUE(u.load_segment(Udma::kL3LoadBase + ram_end, data, 4, 4));
    ASSERT_TRUE(u.load_segment(Udma::kL3LoadBase + Udma::kFlashBase + flash_end, data, 4, 4));
    ASSERT_TRUE(u.load_segment(Udma::kL3LoadBase + Udma::kFlashBase + 64, data, 2, 4));
    EXPECT_EQ(u.hyperram()[ram_end + 3], 4);
    EXPECT_EQ(u.flash().byte(flash_end + 3), 4);
    EXPECT_EQ(u.flash().byte(64 + 3), 0);  // memsz past filesz is zero in the flash too
  }  // the memories' pages go back to the pool (memory/zeroed_array.hpp)
  Udma u(UdmaConfig{}, l2, kL2, 50.0);
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(u.hyperram()[ram_end + i], 0) << i;
    EXPECT_EQ(u.flash().byte(flash_end + i), 0xFF) << i;
    EXPECT_EQ(u.flash().byte(64 + i), 0xFF) << i;
  }
}

}  // namespace
}  // namespace gap8::dma
