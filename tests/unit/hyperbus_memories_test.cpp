// The HyperBus memories (dma/hyperbus_memories.hpp): the HyperFlash command state machine (the
// SDK's sequences, bad sequences, programming that cannot set bits, erase, busy and status), the
// HyperRAM registers, and through the uDMA (dma/udma.hpp) the register space and UART RX.
#include <gtest/gtest.h>

#include <cstring>

#include "dma/hyperbus_memories.hpp"
#include "dma/udma.hpp"
#include "sim/error.hpp"

namespace gap8::dma {
namespace {

constexpr uint64_t kUs = 1'000'000;  // ps

struct Flash {
  FlashTiming timing;
  HyperFlash f{64u << 20, timing};
  uint64_t now = 0;
  std::string cmd(uint32_t word, uint16_t v) {
    uint8_t b[2] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8)};
    return f.write(word << 1, b, 2, now);
  }
  uint16_t status() {
    EXPECT_EQ(cmd(0x555, 0x70), "");
    uint8_t b[4];
    EXPECT_EQ(f.read(0, b, 4, now), "");
    EXPECT_EQ(b[0] | (b[1] << 8), b[2] | (b[3] << 8));  // every word is the status register
    return static_cast<uint16_t>(b[0] | (b[1] << 8));
  }
  std::string program(uint32_t off, const std::vector<uint8_t>& data) {
    for (auto [w, v] : {std::pair<uint32_t, uint16_t>{0x555, 0xAA}, {0x2AA, 0x55}, {0x555, 0xA0}})
      if (std::string e = cmd(w, v); !e.empty()) return e;
    return f.write(off, data.data(), static_cast<uint32_t>(data.size()), now);
  }
  std::string erase_header() {
    for (auto [w, v] : {std::pair<uint32_t, uint16_t>{0x555, 0xAA}, {0x2AA, 0x55}, {0x555, 0x80}, {0x555, 0xAA},
                        {0x2AA, 0x55}})
      if (std::string e = cmd(w, v); !e.empty()) return e;
    return "";
  }
};

TEST(HyperFlash, ProgramClearsBitsAndIsBusyForTheProgramTime) {
  Flash t;
  EXPECT_EQ(t.status(), HyperFlash::kReady);
  ASSERT_EQ(t.program(0x1000, {0xF0, 0x0F, 0x55}), "");
  EXPECT_EQ(t.f.byte(0x1000), 0xF0);
  EXPECT_EQ(t.status(), 0);  // DRB = 0: busy
  uint8_t b[4];
  EXPECT_NE(t.f.read(0x1000, b, 4, t.now), "");  // the array while busy
  EXPECT_NE(t.cmd(0x555, 0xAA), "");              // a command while busy
  t.now += t.timing.program_ps - 1;
  EXPECT_EQ(t.status() & HyperFlash::kReady, 0);
  t.now += 1;
  EXPECT_EQ(t.status(), HyperFlash::kReady);
  // 0 -> 1 is not possible: the bits stay 0, PSB reports the failure, 71 clears it.
  ASSERT_EQ(t.program(0x1000, {0xFF, 0xFF, 0x00}), "");
  t.now += t.timing.program_ps;
  EXPECT_EQ(t.f.byte(0x1000), 0xF0);
  EXPECT_EQ(t.f.byte(0x1000 + 1), 0x0F);
  EXPECT_EQ(t.f.byte(0x1000 + 2), 0x00);
  EXPECT_EQ(t.status(), HyperFlash::kReady | HyperFlash::kProgramError);
  EXPECT_EQ(t.cmd(0x555, 0x71), "");
  EXPECT_EQ(t.status(), HyperFlash::kReady);
  EXPECT_EQ(t.f.programs(), 2u);
}

TEST(HyperFlash, ProgramBurstMustStayInsideA512ByteLine) {
  Flash t;
  std::vector<uint8_t> d(512, 0x00);
  EXPECT_EQ(t.program(0x200, d), "");
  t.now += t.timing.program_ps;
  EXPECT_NE(t.program(0x401, d), "");  // crosses 0x600
  EXPECT_EQ(t.f.byte(0x401), 0xFF);  // nothing written
}

TEST(HyperFlash, SectorAndChipErase) {
  Flash t;
  ASSERT_TRUE(t.f.fill(0, 0x11, 3 * t.timing.sector_bytes));
  ASSERT_EQ(t.erase_header(), "");
  ASSERT_EQ(t.cmd((t.timing.sector_bytes + 1234) >> 1, 0x30), "");  // any address in sector 1
  EXPECT_EQ(t.status(), 0);
  t.now += t.timing.sector_erase_ps;
  EXPECT_EQ(t.status(), HyperFlash::kReady);
  EXPECT_EQ(t.f.byte(t.timing.sector_bytes - 1), 0x11);
  EXPECT_EQ(t.f.byte(t.timing.sector_bytes), 0xFF);
  EXPECT_EQ(t.f.byte(2 * t.timing.sector_bytes - 1), 0xFF);
  EXPECT_EQ(t.f.byte(2 * t.timing.sector_bytes), 0x11);
  ASSERT_EQ(t.erase_header(), "");
  ASSERT_EQ(t.cmd(0x555, 0x10), "");
  EXPECT_EQ(t.f.busy_until(), t.now + t.timing.chip_erase_ps);
  t.now = t.f.busy_until();
  EXPECT_EQ(t.f.byte(0), 0xFF);
  EXPECT_EQ(t.f.byte(2 * t.timing.sector_bytes), 0xFF);
  EXPECT_EQ(t.f.byte(3 * t.timing.sector_bytes - 1), 0xFF);
  EXPECT_EQ(t.f.erases(), 2u);
}

TEST(HyperFlash, StoreCopyOutAndTheBoundsOfTheArray) {
  Flash t;
  const uint64_t end = 64u << 20;
  EXPECT_EQ(t.f.byte(0), 0xFF);
  EXPECT_EQ(t.f.byte(end - 1), 0xFF);  // the last byte: erased without being touched
  const uint8_t d[3] = {0x00, 0x5A, 0xFF};
  ASSERT_TRUE(t.f.store(end - 3, d, 3));
  uint8_t b[4] = {1, 1, 1, 1};
  ASSERT_TRUE(t.f.copy_out(end - 3, b, 3));
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x5A);
  EXPECT_EQ(b[2], 0xFF);
  EXPECT_FALSE(t.f.copy_out(end - 3, b, 4));  // one byte past the end: nothing copied
  EXPECT_EQ(b[3], 1);
  EXPECT_FALSE(t.f.store(end - 2, d, 3));
  EXPECT_FALSE(t.f.fill(end, 0, 1));
  EXPECT_FALSE(t.f.contains(UINT64_MAX, 2));  // no wrap-around
  EXPECT_EQ(t.f.byte(end - 2), 0x5A);         // unchanged by the refused store
  // Programming through the commands clears bits of stored data (new = old AND data).
  ASSERT_EQ(t.program(0x2000, {0x0F}), "");
  t.now += t.timing.program_ps;
  EXPECT_EQ(t.f.byte(0x2000), 0x0F);
}

TEST(HyperFlash, AFlashOnReusedPagesReadsErasedEverywhere) {
  const uint64_t far = (64u << 20) - 4096;
  {
    Flash t;
    ASSERT_TRUE(t.f.fill(far, 0x00, 4096));
    ASSERT_EQ(t.program(0x1000, {0x12, 0x34}), "");
    ASSERT_TRUE(t.f.fill(0x10, 0x00, 1));
    EXPECT_EQ(t.f.byte(far), 0x00);
  }  // its pages go back to the pool (memory/zeroed_array.hpp)
  Flash u;
  EXPECT_EQ(u.f.byte(far), 0xFF);
  EXPECT_EQ(u.f.byte(far + 4095), 0xFF);
  EXPECT_EQ(u.f.byte(0x1000), 0xFF);
  EXPECT_EQ(u.f.byte(0x10), 0xFF);
  std::vector<uint8_t> all(8192);
  ASSERT_TRUE(u.f.copy_out(0, all.data(), all.size()));
  for (size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], 0xFF) << i;
}

TEST(HyperFlash, BadSequencesAreReportedAndChangeNothing) {
  Flash t;
  ASSERT_TRUE(t.f.fill(0, 0x00, 4096));
  // A write burst outside a program command (what a raw uDMA write to the flash is).
  std::vector<uint8_t> d(16, 0xAB);
  std::string e = t.f.write(0x100, d.data(), 16, t.now);
  EXPECT_NE(e.find("outside a program command"), std::string::npos) << e;
  EXPECT_EQ(t.f.byte(0x100), 0x00);
  // A 2-byte write that is not a command.
  e = t.cmd(0x123, 0x4242);
  EXPECT_NE(e.find("not a valid HyperFlash command"), std::string::npos) << e;
  // The second unlock cycle at the wrong address.
  ASSERT_EQ(t.cmd(0x555, 0xAA), "");
  e = t.cmd(0x2AB, 0x55);
  EXPECT_NE(e.find("state: after AA@555"), std::string::npos) << e;
  // F0 resets from any point of a sequence; then a correct one works.
  ASSERT_EQ(t.cmd(0x0, 0xF0), "");
  ASSERT_EQ(t.erase_header(), "");
  e = t.cmd(0x555, 0x20);  // neither 10 nor 30
  EXPECT_NE(e, "");
  EXPECT_EQ(t.f.byte(0), 0x00);  // not erased
  EXPECT_EQ(t.f.erases(), 0u);
  // Not modelled commands are errors too (ID entry 90, write buffer 25).
  ASSERT_EQ(t.cmd(0x0, 0xF0), "");
  ASSERT_EQ(t.cmd(0x555, 0xAA), "");
  ASSERT_EQ(t.cmd(0x2AA, 0x55), "");
  EXPECT_NE(t.cmd(0x555, 0x90), "");
}

TEST(HyperFlash, VolatileConfigurationRegister) {
  Flash t;
  for (auto [w, v] : {std::pair<uint32_t, uint16_t>{0x555, 0xAA}, {0x2AA, 0x55}, {0x555, 0x38}, {0x0, 0x8E0B}})
    ASSERT_EQ(t.cmd(w, v), "");  // the GAP8 boot ROM's sequence
  EXPECT_EQ(t.f.vcr(), 0x8E0B);
  for (auto [w, v] : {std::pair<uint32_t, uint16_t>{0x555, 0xAA}, {0x2AA, 0x55}, {0x555, 0xC7}})
    ASSERT_EQ(t.cmd(w, v), "");
  uint8_t b[2];
  ASSERT_EQ(t.f.read(0, b, 2, t.now), "");
  EXPECT_EQ(b[0] | (b[1] << 8), 0x8E0B);
  ASSERT_EQ(t.f.read(0, b, 2, t.now), "");  // then the array again
  EXPECT_EQ(b[0], 0xFF);
}

TEST(HyperRamRegisters, ResetValuesWritesAndLatency) {
  HyperRamRegisters r(0x0C81, 0x0000, 0x8F1F, 0xFF02);
  EXPECT_EQ(r.read(HyperRamRegisters::kId0), 0x0C81);
  EXPECT_EQ(r.read(HyperRamRegisters::kCr0), 0x8F1F);
  EXPECT_FALSE(r.read(0x2).has_value());
  EXPECT_EQ(r.latency_clk(), 12u);  // 6 clocks, fixed: doubled
  EXPECT_NE(r.write(HyperRamRegisters::kId0, 0), "");
  EXPECT_NE(r.write(HyperRamRegisters::kCr0, 0x8F5F), "");  // reserved latency code 5
  EXPECT_EQ(r.cr0(), 0x8F1F);
  EXPECT_EQ(r.write(HyperRamRegisters::kCr0, 0x8FE7), "");  // 3 clocks, variable
  EXPECT_EQ(r.latency_clk(), 3u);
  EXPECT_EQ(r.write(HyperRamRegisters::kCr1, 0xFF01), "");
  EXPECT_EQ(r.cr1(), 0xFF01);
}

// Through the uDMA: the register-space bit, the latency, the flash's command faults, UART RX.
constexpr uint32_t kL2 = 0x1C000000;
constexpr uint32_t kHyper = 3 * 0x80, kRx = kHyper, kTx = kHyper + 0x10, kMemCfg3 = kHyper + 0x34,
                   kMemCfg7 = kHyper + 0x44;
constexpr uint32_t kUart = 4 * 0x80, kUartRx = kUart, kUartSetup = kUart + 0x24;

struct Soc {
  memory::Ram l2{"L2", 64 * 1024};
  UdmaConfig cfg;
  Udma u{cfg, l2, kL2, 50.0};
  memory::Initiator fc{0, 0x400};
  std::vector<std::pair<unsigned, uint64_t>> events;
  Soc() {
    u.set_clock([](const memory::Initiator&) { return uint64_t{0}; });
    u.set_soc_event([this](unsigned id, uint64_t ps) { events.push_back({id, ps}); });
    u.write(0x780, 1u << 3 | 1u << 4, 4, fc);
  }
  void start(uint32_t ch, uint32_t saddr, uint32_t size, uint32_t ext) {
    u.write(kHyper + 0x20, ext, 4, fc);
    u.write(ch + 0x0, saddr, 4, fc);
    u.write(ch + 0x4, size, 4, fc);
    u.write(ch + 0x8, 1u << 4, 4, fc);
  }
};

TEST(UdmaHyperRegisters, Crt0SelectsTheHyperRamRegistersAndCr0SetsTheLatency) {
  Soc s;
  s.u.write(kMemCfg3, 1u << 3, 4, s.fc);
  s.start(kRx, kL2, 4, 0x0);
  s.u.advance(UINT64_MAX - 1);
  EXPECT_EQ(s.l2.data()[0] | (s.l2.data()[1] << 8), 0x0C81);
  EXPECT_EQ(s.l2.data()[2] | (s.l2.data()[3] << 8), 0x0000);
  s.l2.data()[8] = 0xE7;  // CR0 = 0x8FE7: 3 clocks, variable latency
  s.l2.data()[9] = 0x8F;
  s.start(kTx, kL2 + 8, 2, 0x800 << 1);
  s.u.advance(UINT64_MAX - 1);
  EXPECT_EQ(s.u.hyperram_registers().cr0(), 0x8FE7);
  s.u.write(kMemCfg3, 0, 4, s.fc);
  uint64_t t0 = s.events.back().second;
  s.start(kRx, kL2, 1000, 0x100);
  // 12 clocks at the reset CR0 (6, fixed); 3 clocks now: 12 x 3 / 12.
  EXPECT_EQ(s.u.next_event_ps() - t0, (3u + 500) * 20000);
  s.u.advance(UINT64_MAX - 1);
  // A missing register and a bad CR0 value are faults.
  s.u.write(kMemCfg3, 1u << 3, 4, s.fc);
  s.start(kRx, kL2, 2, 0x4);
  EXPECT_THROW(s.u.advance(UINT64_MAX - 1), GuestFault);
}

TEST(UdmaHyperRegisters, FlashRegisterSpaceAndRawFlashWritesAreFaults) {
  Soc s;
  s.u.write(kMemCfg7, 1u << 3, 4, s.fc);
  EXPECT_THROW(s.start(kRx, kL2, 4, Udma::kFlashBase), GuestFault);
  Soc s2;
  s2.start(kTx, kL2, 64, Udma::kFlashBase + 0x100);  // data without the program command
  try {
    s2.u.advance(UINT64_MAX - 1);
    FAIL() << "no fault";
  } catch (const GuestFault& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("uDMA HyperBus TX channel: HyperFlash: write burst of 64 bytes"), std::string::npos) << m;
    EXPECT_NE(m.find("EXT_ADDR 0x01000100"), std::string::npos) << m;
  }
  EXPECT_EQ(s2.u.flash().byte(0x100), 0xFF);
}

TEST(UdmaUartRx, BytesFromTheInputAtTheBaudRateThenStuck) {
  Soc s;
  s.u.set_uart_input({'a', 'b', 'c'}, "in.txt");
  s.u.write(kUartSetup, 9u << 16, 4, s.fc);  // bit time 10 SoC cycles
  s.u.write(kUartRx + 0x0, kL2, 4, s.fc);
  s.u.write(kUartRx + 0x4, 2, 4, s.fc);
  s.u.write(kUartRx + 0x8, 1u << 4, 4, s.fc);
  EXPECT_EQ(s.u.next_event_ps(), 2u * 10 * 10 * 20000);  // 2 bytes x 10 bits x 10 cycles of 20 ns
  s.u.advance(UINT64_MAX - 1);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].first, 8u);  // UART RX: 2 x 4
  EXPECT_EQ(s.l2.data()[0], 'a');
  EXPECT_EQ(s.l2.data()[1], 'b');
  EXPECT_EQ(s.u.stalled_transfers(), "");
  s.u.write(kUartRx + 0x0, kL2 + 8, 4, s.fc);  // 2 more bytes: only 1 left
  s.u.write(kUartRx + 0x8, 1u << 4, 4, s.fc);
  EXPECT_EQ(s.u.next_event_ps(), UINT64_MAX);
  std::string why = s.u.stalled_transfers();
  EXPECT_NE(why.find("uDMA UART RX channel"), std::string::npos) << why;
  EXPECT_NE(why.find("in.txt has 1 left of its 3"), std::string::npos) << why;
}

TEST(UdmaUartRx, NoInputNeverCompletes) {
  Soc s;
  s.u.write(kUartRx + 0x0, kL2, 4, s.fc);
  s.u.write(kUartRx + 0x4, 1, 4, s.fc);
  s.u.write(kUartRx + 0x8, 1u << 4, 4, s.fc);
  EXPECT_EQ(s.u.next_event_ps(), UINT64_MAX);
  EXPECT_NE(s.u.stalled_transfers().find("--uart-in"), std::string::npos);
  EXPECT_THROW(s.u.load_uart_input("/nonexistent/uart.in"), NoInputError);
}

}  // namespace
}  // namespace gap8::dma
