// ZeroedArray and the pages it reuses (memory/zeroed_array.hpp): an array built on pages another
// array gave back is all zero, and so is everything built on them: an address space's chunk table,
// a RAM, a memory's decode slots. A SoC built after another has run is the same as the first was
// when built: its memories hold nothing of the other's data or decoded code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core_harness.hpp"
#include "elf_writer.hpp"
#include "memory/address_space.hpp"
#include "memory/ram.hpp"
#include "memory/zeroed_array.hpp"
#include "sim/soc/gap8_soc.hpp"
#include "sim/soc/memory_map.hpp"

namespace gap8::test {
namespace {

using memory::ZeroedArray;

template <typename T>
bool all_zero(const T* p, size_t n) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::all_of(b, b + n * sizeof(T), [](unsigned char c) { return c == 0; });
}

TEST(ZeroedArray, PagesGivenBackComeBackAllZero) {
  constexpr size_t kN = 3 * 4096 + 17;  // not a whole number of pages
  const uint32_t* first = nullptr;
  {
    ZeroedArray<uint32_t> a(kN);
    ASSERT_TRUE(all_zero(a.data(), kN));
    for (size_t i = 0; i < kN; ++i) a[i] = static_cast<uint32_t>(i * 2654435761u) | 1u;
    first = a.data();
  }
  ZeroedArray<uint32_t> b(kN);
  EXPECT_EQ(b.data(), first);  // the same pages, from the pool
  EXPECT_TRUE(all_zero(b.data(), kN));
}

TEST(ZeroedArray, OnlyTheRangeTheOwnerNamesIsCleared) {
  constexpr size_t kN = 8192;
  const uint64_t* first = nullptr;
  {
    ZeroedArray<uint64_t> a(kN);
    for (size_t i = 100; i < 200; ++i) a[i] = ~uint64_t{0};
    a.only_written(100, 200);
    first = a.data();
  }
  ZeroedArray<uint64_t> b(kN);
  EXPECT_EQ(b.data(), first);
  EXPECT_TRUE(all_zero(b.data(), kN));
}

TEST(ZeroedArray, EmptyArrayHoldsNoPages) {
  ZeroedArray<uint8_t> a(0);
  EXPECT_EQ(a.data(), nullptr);
  EXPECT_EQ(a.size(), 0u);
}

class NullDevice final : public memory::Device {
 public:
  const char* name() const override { return "null"; }
  uint32_t read(uint32_t, unsigned, const memory::Initiator&) override { return 0; }
  void write(uint32_t, uint32_t, unsigned, const memory::Initiator&) override {}
};

TEST(ZeroedArray, AnAddressSpaceOnReusedPagesSeesNoneOfTheOldWindows) {
  NullDevice dev;
  memory::Ram ram("r", 4096);
  {
    memory::AddressSpace old("old");
    old.map_device(0x10000000, 0x300000, dev, 1, "dev");  // chunks 0x100..0x102
    old.map_ram(0x80000000, 4096, ram, 0, 1, "ram");
    ASSERT_NE(old.find(0x10200000), nullptr);
  }
  memory::AddressSpace fresh("fresh");
  for (uint32_t a : {0x10000000u, 0x10100000u, 0x102FFFFFu, 0x80000000u}) EXPECT_EQ(fresh.find(a), nullptr) << a;
  EXPECT_THROW(fresh.debug_read(0x80000000, 4), UnmappedAccess);
}

// An FC program that writes a pattern into L2, the FC TCDM and the cluster TCDM, then exits with
// `status`; the first instruction differs between statuses so that a stale decoding would show.
std::vector<uint8_t> dirtying_program(uint32_t status) {
  std::vector<uint8_t> code;
  auto add = [&code](std::initializer_list<uint32_t> words) {
    std::vector<uint8_t> b = words_le(words);
    code.insert(code.end(), b.begin(), b.end());
  };
  add({rv::addi(11, 0, 0x5A + static_cast<int32_t>(status))});
  for (uint32_t base : {0x1C040u, 0x1B000u, 0x10000u})
    add({rv::lui(10, base), rv::sw(11, 10, 0x100), rv::sw(11, 10, 0x7FC)});
  add({rv::lui(7, 0x1A104), rv::lui(8, 0x80000), rv::addi(8, 8, static_cast<int32_t>(status)), rv::sw(8, 7, 0xA0),
       rv::jal(0, 0)});
  return code;
}

// The L3 load window (dma/udma.hpp): a HyperRAM page near its end and a HyperFlash page high in it.
constexpr uint32_t kRamOffset = (8u << 20) - 4096, kFlashOffset = 60u << 20;

std::string elf_image(std::vector<uint8_t> code, uint32_t base, bool with_l3 = false) {
  ElfWriter w;
  w.entry = base;
  w.segments.push_back({base, 0, std::move(code), 0});
  if (with_l3) {
    w.segments.push_back({dma::Udma::kL3LoadBase + kRamOffset, 0, std::vector<uint8_t>(4096, 0xA5), 0});
    w.segments.push_back(
        {dma::Udma::kL3LoadBase + dma::Udma::kFlashBase + kFlashOffset, 0, std::vector<uint8_t>(4096, 0x00), 0});
  }
  std::vector<uint8_t> image = w.bytes();
  return std::string(image.begin(), image.end());
}

soc::SocConfig quiet() {
  soc::SocConfig c;
  c.stdout_sink = [](std::string_view) {};
  c.diagnostic_sink = [](const std::string&) {};
  return c;
}

struct Outcome {
  soc::RunResult result;
  uint32_t l2_word, fc_tcdm_word, cl_tcdm_word;
};

Outcome run(soc::Gap8Soc& s, uint32_t status, bool with_l3 = false) {
  s.load_image("p.elf", elf_image(dirtying_program(status), 0x1C000000, with_l3));
  Outcome o{s.run(100000), s.fc_view().debug_read(0x1C040100, 4), s.fc_view().debug_read(0x1B000100, 4),
            s.fc_view().debug_read(0x10000100, 4)};
  return o;
}

TEST(ZeroedArray, ASocBuiltAfterAnotherRanIsAsFresh) {
  // The reference: a SoC's first program, as it runs on the first SoC.
  const uint8_t* first_l2 = nullptr;
  Outcome ref;
  {
    soc::Gap8Soc a(quiet());
    first_l2 = a.l2().data();
    ref = run(a, 2);
  }
  // A SoC that ran another program (other data, other code at the same addresses) and is gone.
  {
    soc::Gap8Soc b(quiet());
    EXPECT_EQ(b.l2().data(), first_l2);  // the pages are reused (else the test proves nothing)
    Outcome other = run(b, 1, true);
    EXPECT_EQ(other.result.exit_status, 1u);  // its own code, not the first SoC's decodings
    EXPECT_EQ(other.l2_word, 0x5Au + 1u);
    EXPECT_EQ(b.udma().hyperram()[kRamOffset], 0xA5);       // its L3 data: loaded
    EXPECT_EQ(b.udma().flash().byte(kFlashOffset), 0x00);
  }
  soc::Gap8Soc c(quiet());
  ASSERT_EQ(c.l2().data(), first_l2);
  EXPECT_TRUE(all_zero(c.l2().data(), c.l2().size()));
  EXPECT_TRUE(all_zero(c.cluster().tcdm().data(), c.cluster().tcdm().size()));
  for (uint32_t a = soc::kFcTcdmBase; a < soc::kFcTcdmBase + soc::kFcTcdmSize; a += 4) ASSERT_EQ(c.fc_view().debug_read(a, 4), 0u) << a;
  for (uint32_t i = 0; i < 4096; ++i) {  // nothing of the other program's L3 data
    ASSERT_EQ(c.udma().hyperram()[kRamOffset + i], 0) << i;
    ASSERT_EQ(c.udma().flash().byte(kFlashOffset + i), 0xFF) << i;
  }
  Outcome o = run(c, 2);
  EXPECT_EQ(o.result.exit_status, 2u);  // not the other program's decoded first instruction
  EXPECT_EQ(o.result.instructions, ref.result.instructions);
  EXPECT_EQ(o.result.fc_cycles, ref.result.fc_cycles);
  EXPECT_EQ(o.result.cluster_cycles, ref.result.cluster_cycles);
  EXPECT_EQ(o.l2_word, ref.l2_word);
  EXPECT_EQ(o.fc_tcdm_word, ref.fc_tcdm_word);
  EXPECT_EQ(o.cl_tcdm_word, ref.cl_tcdm_word);
  EXPECT_EQ(o.l2_word, 0x5Au + 2u);
}

}  // namespace
}  // namespace gap8::test
