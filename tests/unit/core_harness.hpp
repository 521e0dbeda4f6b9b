// Test fixture that runs hand-encoded instructions on one sim::Core without the SoC, and an
// encoder so that test programs read like assembly.
//
// The fixture owns a 64 KB RAM at 0x1C000000 ("code+data", latency 1) with its decode cache, an
// address space mapping it, and a core named "FC" with hart id 0x400. Programs end with `ebreak`,
// which halts the core; run() fails the test if the program did not halt within its cycle bound.
// Encoders follow the RISC-V unprivileged spec's base formats; they were checked against
// riscv64-unknown-elf-as when the tests were written.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "isa/decoder.hpp"
#include "memory/address_space.hpp"
#include "memory/ram.hpp"
#include "sim/core/core.hpp"
#include "sim/core/decode_cache.hpp"
#include "sim/core/timing.hpp"

namespace gap8::test {

/// EXPECT_CONTAINS(text, part): text (an exception message) contains part.
inline ::testing::AssertionResult contains(const char* text_expr, const char* part_expr,
                                          const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << text_expr << " = \"" << text << "\" does not contain "
                                       << part_expr << " = \"" << part << "\"";
}
#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(::gap8::test::contains, text, part)

namespace rv {

constexpr uint32_t r(uint32_t f7, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return (f7 << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t i(int32_t imm, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return ((static_cast<uint32_t>(imm) & 0xFFFu) << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t s(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (((u >> 5) & 0x7Fu) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | ((u & 0x1Fu) << 7) | op;
}
constexpr uint32_t b(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (((u >> 12) & 1u) << 31) | (((u >> 5) & 0x3Fu) << 25) | (rs2 << 20) | (rs1 << 15) |
         (f3 << 12) | (((u >> 1) & 0xFu) << 8) | (((u >> 11) & 1u) << 7) | 0x63u;
}
constexpr uint32_t u(uint32_t imm20, uint32_t rd, uint32_t op) { return ((imm20 & 0xFFFFFu) << 12) | (rd << 7) | op; }
constexpr uint32_t j(int32_t imm, uint32_t rd) {
  uint32_t v = static_cast<uint32_t>(imm);
  return (((v >> 20) & 1u) << 31) | (((v >> 1) & 0x3FFu) << 21) | (((v >> 11) & 1u) << 20) |
         (((v >> 12) & 0xFFu) << 12) | (rd << 7) | 0x6Fu;
}

constexpr uint32_t kOpImm = 0x13, kOp = 0x33, kLoad = 0x03, kStore = 0x23, kSystem = 0x73;

constexpr uint32_t lui(uint32_t rd, uint32_t imm20) { return u(imm20, rd, 0x37); }
constexpr uint32_t auipc(uint32_t rd, uint32_t imm20) { return u(imm20, rd, 0x17); }
constexpr uint32_t jal(uint32_t rd, int32_t off) { return j(off, rd); }
constexpr uint32_t jalr(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 0, rd, 0x67); }
constexpr uint32_t beq(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 0); }
constexpr uint32_t bne(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 1); }
constexpr uint32_t blt(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 4); }
constexpr uint32_t bge(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 5); }
constexpr uint32_t bltu(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 6); }
constexpr uint32_t bgeu(uint32_t rs1, uint32_t rs2, int32_t off) { return b(off, rs2, rs1, 7); }
constexpr uint32_t lb(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 0, rd, kLoad); }
constexpr uint32_t lh(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 1, rd, kLoad); }
constexpr uint32_t lw(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 2, rd, kLoad); }
constexpr uint32_t lbu(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 4, rd, kLoad); }
constexpr uint32_t lhu(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 5, rd, kLoad); }
constexpr uint32_t sb(uint32_t rs2, uint32_t rs1, int32_t imm) { return s(imm, rs2, rs1, 0, kStore); }
constexpr uint32_t sh(uint32_t rs2, uint32_t rs1, int32_t imm) { return s(imm, rs2, rs1, 1, kStore); }
constexpr uint32_t sw(uint32_t rs2, uint32_t rs1, int32_t imm) { return s(imm, rs2, rs1, 2, kStore); }
constexpr uint32_t addi(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 0, rd, kOpImm); }
constexpr uint32_t slti(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 2, rd, kOpImm); }
constexpr uint32_t sltiu(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 3, rd, kOpImm); }
constexpr uint32_t xori(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 4, rd, kOpImm); }
constexpr uint32_t ori(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 6, rd, kOpImm); }
constexpr uint32_t andi(uint32_t rd, uint32_t rs1, int32_t imm) { return i(imm, rs1, 7, rd, kOpImm); }
constexpr uint32_t slli(uint32_t rd, uint32_t rs1, uint32_t sh) { return r(0x00, sh, rs1, 1, rd, kOpImm); }
constexpr uint32_t srli(uint32_t rd, uint32_t rs1, uint32_t sh) { return r(0x00, sh, rs1, 5, rd, kOpImm); }
constexpr uint32_t srai(uint32_t rd, uint32_t rs1, uint32_t sh) { return r(0x20, sh, rs1, 5, rd, kOpImm); }
constexpr uint32_t add(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 0, rd, kOp); }
constexpr uint32_t sub(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x20, rs2, rs1, 0, rd, kOp); }
constexpr uint32_t sll(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 1, rd, kOp); }
constexpr uint32_t slt(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 2, rd, kOp); }
constexpr uint32_t sltu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 3, rd, kOp); }
constexpr uint32_t xor_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 4, rd, kOp); }
constexpr uint32_t srl(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 5, rd, kOp); }
constexpr uint32_t sra(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x20, rs2, rs1, 5, rd, kOp); }
constexpr uint32_t or_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 6, rd, kOp); }
constexpr uint32_t and_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x00, rs2, rs1, 7, rd, kOp); }
constexpr uint32_t mul(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 0, rd, kOp); }
constexpr uint32_t mulh(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 1, rd, kOp); }
constexpr uint32_t mulhsu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 2, rd, kOp); }
constexpr uint32_t mulhu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 3, rd, kOp); }
constexpr uint32_t div(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 4, rd, kOp); }
constexpr uint32_t divu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 5, rd, kOp); }
constexpr uint32_t rem(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 6, rd, kOp); }
constexpr uint32_t remu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r(0x01, rs2, rs1, 7, rd, kOp); }
constexpr uint32_t csrrw(uint32_t rd, uint32_t csr, uint32_t rs1) { return i(static_cast<int32_t>(csr), rs1, 1, rd, kSystem); }
constexpr uint32_t csrrs(uint32_t rd, uint32_t csr, uint32_t rs1) { return i(static_cast<int32_t>(csr), rs1, 2, rd, kSystem); }
constexpr uint32_t csrrc(uint32_t rd, uint32_t csr, uint32_t rs1) { return i(static_cast<int32_t>(csr), rs1, 3, rd, kSystem); }
constexpr uint32_t csrrwi(uint32_t rd, uint32_t csr, uint32_t uimm) { return i(static_cast<int32_t>(csr), uimm, 5, rd, kSystem); }
constexpr uint32_t csrrsi(uint32_t rd, uint32_t csr, uint32_t uimm) { return i(static_cast<int32_t>(csr), uimm, 6, rd, kSystem); }
constexpr uint32_t csrrci(uint32_t rd, uint32_t csr, uint32_t uimm) { return i(static_cast<int32_t>(csr), uimm, 7, rd, kSystem); }
constexpr uint32_t kEcall = 0x00000073, kEbreak = 0x00100073, kMret = 0x30200073, kWfi = 0x10500073;
constexpr uint32_t kFence = 0x0ff0000f;   // fence iorw,iorw
constexpr uint32_t kFenceI = 0x0000100f;
constexpr uint32_t kNop = 0x00000013;     // addi x0,x0,0

}  // namespace rv

/// One core on one RAM; see the file comment.
class CoreHarness {
 public:
  static constexpr uint32_t kBase = 0x1C000000;
  static constexpr uint32_t kSize = 64 * 1024;
  static constexpr uint32_t kData = kBase + 0x8000;  ///< a data area far from the code
  static constexpr uint32_t kHartId = 0x400;         ///< the FC: cluster 32, core 0

  /// `latency`: cycles per data access to the RAM (1 = single cycle, as the FC's TCDM).
  explicit CoreHarness(sim::TimingParams timing = {}, uint32_t latency = 1)
      : timing_(timing),
        ram_("code+data", kSize),
        cache_(ram_),
        view_("test"),
        core_(nullptr) {
    view_.map_ram(kBase, kSize, ram_, 0, latency, "code+data");
    core_ = std::make_unique<sim::Core>("FC", kHartId, view_, isa::Decoder::gap8(), timing_);
  }

  /// Writes instruction words from the cursor on; each call moves the cursor.
  CoreHarness& at(uint32_t addr) {
    cursor_ = addr;
    return *this;
  }
  CoreHarness& emit(uint32_t word) {
    view_.debug_write(cursor_, word, 4);
    cursor_ += 4;
    return *this;
  }
  CoreHarness& emit16(uint16_t half) {
    view_.debug_write(cursor_, half, 2);
    cursor_ += 2;
    return *this;
  }
  CoreHarness& program(std::initializer_list<uint32_t> words) {
    for (uint32_t w : words) emit(w);
    return *this;
  }
  uint32_t cursor() const { return cursor_; }

  void set(unsigned reg, uint32_t value) { core_->hart().x[reg] = value; }
  uint32_t x(unsigned reg) const { return core_->hart().x[reg]; }
  void poke32(uint32_t addr, uint32_t v) { view_.debug_write(addr, v, 4); }
  void poke8(uint32_t addr, uint8_t v) { view_.debug_write(addr, v, 1); }
  uint32_t peek32(uint32_t addr) { return view_.debug_read(addr, 4); }
  uint32_t peek16(uint32_t addr) { return view_.debug_read(addr, 2); }
  uint32_t peek8(uint32_t addr) { return view_.debug_read(addr, 1); }

  /// Resets the core at `start` and runs until it halts on ebreak; fails the test if it does not
  /// halt within max_cycles. Returns the cycles spent (the ebreak included).
  uint64_t run(uint32_t start = kBase, uint64_t max_cycles = 100000) {
    uint64_t before = core_->cycle();
    core_->reset(start);
    core_->run(before + max_cycles);
    EXPECT_EQ(core_->state(), sim::CoreState::kHalted) << "program did not reach ebreak, PC 0x" << std::hex
                                                       << core_->hart().pc;
    return core_->cycle() - before;
  }

  /// Cycles of a program that is `words` followed by ebreak, on a fresh harness (so nothing from an
  /// earlier run carries over). Registers are set by `init` before running.
  template <typename Init>
  static uint64_t cycles_of(std::initializer_list<uint32_t> words, Init init, sim::TimingParams t = {}) {
    CoreHarness h(t);
    h.program(words).emit(rv::kEbreak);
    init(h);
    return h.run();
  }
  static uint64_t cycles_of(std::initializer_list<uint32_t> words, sim::TimingParams t = {}) {
    return cycles_of(words, [](CoreHarness&) {}, t);
  }

  /// Runs one instruction (rd = x3, rs1 = x1, rs2 = x2 by the tests' convention) with x1 = a and
  /// x2 = b, and returns x3.
  static uint32_t exec1(uint32_t word, uint32_t a, uint32_t b = 0) {
    CoreHarness h;
    h.program({word, rv::kEbreak});
    h.set(1, a);
    h.set(2, b);
    h.run();
    return h.x(3);
  }

  sim::Core& core() { return *core_; }
  isa::Hart& hart() { return core_->hart(); }
  const sim::CoreStats& stats() const { return core_->stats(); }
  memory::AddressSpace& view() { return view_; }
  memory::Ram& ram() { return ram_; }
  sim::DecodeCache& cache() { return cache_; }
  const sim::TimingParams& timing() const { return timing_; }

 private:
  sim::TimingParams timing_;  // the core takes a copy when it is built: declared before it
  memory::Ram ram_;
  sim::DecodeCache cache_;
  memory::AddressSpace view_;
  std::unique_ptr<sim::Core> core_;
  uint32_t cursor_ = kBase;
};

}  // namespace gap8::test
