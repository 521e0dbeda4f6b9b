// Predecoded instructions of one RAM, one slot per halfword, shared by every core that runs code
// from that RAM (all nine cores fetch the same L2 code).
//
// A slot is decoded on first fetch and then reused; a store into the RAM clears the slots it covers
// (and the one before, which may be a 32-bit instruction straddling the store). Slots are indexed by
// RAM offset, not address, so an alias (the FC TCDM at 0x0 and 0x1B000000) shares its decodings;
// decoded operands never hold absolute addresses, so that is safe.
#pragma once

#include <cstdint>
#include <vector>

#include "isa/insn.hpp"
#include "memory/ram.hpp"

namespace gap8::sim {

class DecodeCache final : public memory::CodeObserver {
 public:
  explicit DecodeCache(memory::Ram& ram) : ram_(ram), slots_(ram.size() / 2) {
    ram.set_code_observer(this);
  }
  ~DecodeCache() override { ram_.set_code_observer(nullptr); }
  DecodeCache(const DecodeCache&) = delete;
  DecodeCache& operator=(const DecodeCache&) = delete;

  memory::Ram& ram() { return ram_; }
  isa::DecodedInsn* slots() { return slots_.data(); }

  void code_written(uint32_t offset, uint32_t size) override {
    uint32_t first = offset >= 2 ? (offset - 2) / 2 : 0;
    uint32_t last = (offset + size - 1) / 2;
    for (uint32_t i = first; i <= last && i < slots_.size(); ++i) slots_[i].exec = nullptr;
    ++invalidations_;
  }
  uint64_t invalidations() const { return invalidations_; }

 private:
  memory::Ram& ram_;
  std::vector<isa::DecodedInsn> slots_;
  uint64_t invalidations_ = 0;
};

}  // namespace gap8::sim
