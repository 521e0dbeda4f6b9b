// Predecoded instructions of one RAM, one slot per halfword, shared by every core that runs code
// from that RAM (all nine cores fetch the same L2 code), and beside each slot its superblock entry
// (sim/core/superblock.hpp).
//
// A slot is decoded on first fetch and then reused; a store into the RAM clears the slots it covers
// (and the one before, which may be a 32-bit instruction straddling the store), and the superblock
// entries that may cover them (from Superblock::kMaxBytes before, up to the instruction after the
// store, whose stall after the stored one is in its entry). Slots are indexed by RAM offset, not
// address, so an alias (the FC TCDM at 0x0 and 0x1B000000) shares its decodings; decoded operands
// never hold absolute addresses, so that is safe.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "isa/insn.hpp"
#include "memory/ram.hpp"
#include "memory/zeroed_array.hpp"
#include "sim/core/superblock.hpp"
#include "sim/core/timing.hpp"

namespace gap8::sim {

class DecodeCache final : public memory::CodeObserver {
 public:
  // All-zero slots are undecoded ones (exec == nullptr), and all-zero superblock entries are
  // Superblock::kUnknown. Both are ZeroedArrays (memory/zeroed_array.hpp), so only the pages of
  // the code that runs are ever touched (the L2's 256 K slots are 16 MB: zeroing them all was most
  // of gap8sim's start-up time), and when the cache goes it clears the blocks of slots it decoded
  // into and their entries, no others (random code that jumps about L2 decodes a few slots far
  // apart).
  explicit DecodeCache(memory::Ram& ram)
      : ram_(ram),
        slots_(ram.size() / 2),
        sums_(ram.size() / 2 + 1),
        decoded_((slots_.size() + kBlock * 64 - 1) / (kBlock * 64), 0) {
    ram.set_code_observer(this);
  }
  ~DecodeCache() override {
    ram_.set_code_observer(nullptr);
    // Slots are written where code is decoded (note_decoded) and by code_written(), which writes
    // exec = nullptr alone: a slot never decoded stays all zero. Entries are summed only at decoded
    // slots (Core::sum_superblock), and code_written() writes all-zero entries.
    for (size_t w = 0; w < decoded_.size(); ++w)
      for (uint64_t m = decoded_[w]; m != 0; m &= m - 1) {
        const size_t first = (w * 64 + static_cast<size_t>(__builtin_ctzll(m))) * kBlock;
        const size_t n = std::min(kBlock, slots_.size() - first);
        std::memset(static_cast<void*>(slots_.data() + first), 0, n * sizeof(isa::DecodedInsn));
        std::memset(static_cast<void*>(sums_.data() + first), 0, n * sizeof(Superblock));
      }
    slots_.only_written(0, 0);
    sums_.only_written(0, 0);
  }
  DecodeCache(const DecodeCache&) = delete;
  DecodeCache& operator=(const DecodeCache&) = delete;

  memory::Ram& ram() { return ram_; }
  isa::DecodedInsn* slots() { return slots_.data(); }
  /// A core decodes into slot i (before it writes the slot or its superblock entry).
  void note_decoded(size_t i) { decoded_[i / kBlock / 64] |= uint64_t{1} << (i / kBlock % 64); }
  /// The superblock entries, one per slot (one more at the end, never summed).
  Superblock* sums() { return sums_.data(); }
  /// Whether a core with timing `t` and instruction-cache lines of 2^line_shift bytes may use the
  /// superblock entries: they are summed for the first core that asks, and only a core with the
  /// same timing and line size (or no instruction cache: line_shift 31) uses them.
  bool sums_apply_to(const TimingParams& t, unsigned line_shift) {
    if (!sums_timing_) {
      sums_timing_ = t;
      sums_line_shift_ = line_shift;
    }
    return *sums_timing_ == t && (line_shift == sums_line_shift_ || line_shift == 31);
  }
  /// The line size the entries' `cross` fields are for.
  unsigned sums_line_shift() const { return sums_line_shift_; }

  void code_written(uint32_t offset, uint32_t size) override {
    const uint32_t count = static_cast<uint32_t>(slots_.size());
    uint32_t first = offset >= 2 ? (offset - 2) / 2 : 0;
    uint32_t last = (offset + size - 1) / 2;
    for (uint32_t i = first; i <= last && i < count; ++i) slots_[i].exec = nullptr;
    clear_sums(first, last);
    if (!breaks_.empty()) [[unlikely]]
      mark_breaks();  // (the entries just cleared may hold one)
  }
  uint64_t invalidations() const { return invalidations_; }

  /// A debugger's breakpoints, as slot indices (RAM offset / 2): their entries become
  /// Superblock::kBreak, and the superblocks that may run into them are summed again without them
  /// (the entries from Superblock::kMaxBytes before each to the instruction after it are cleared,
  /// as for a store there). The previous set's entries are cleared first; an empty set removes
  /// them all. Only the entries change: the slots, and so what the instructions do, stay.
  void set_breaks(std::vector<uint32_t> slots) {
    for (const uint32_t i : breaks_) clear_sums(i, i);
    breaks_ = std::move(slots);
    for (const uint32_t i : breaks_) clear_sums(i, i);
    mark_breaks();
  }

  /// Slots (RAM offset / 2) that no superblock runs into: each starts one (a block observer's
  /// boundaries, sim/observer.hpp: the function profiler's function starts and ends). The entries
  /// that may cover them are cleared; an empty set removes them.
  void set_boundaries(const std::vector<uint32_t>& slots) {
    for (size_t w = 0; w < boundaries_.size(); ++w)
      for (uint64_t m = boundaries_[w]; m != 0; m &= m - 1) {
        const uint32_t i = static_cast<uint32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(m)));
        clear_sums(i, i);
      }
    boundaries_.clear();
    if (slots.empty()) return;
    boundaries_.assign((slots_.size() + 63) / 64, 0);
    for (const uint32_t i : slots) {
      if (i >= slots_.size()) continue;
      boundaries_[i / 64] |= uint64_t{1} << (i % 64);
      clear_sums(i, i);
    }
    if (!breaks_.empty()) mark_breaks();
  }
  /// Whether slot i is such a boundary.
  bool boundary(uint32_t i) const { return !boundaries_.empty() && ((boundaries_[i / 64] >> (i % 64)) & 1) != 0; }

 private:
  // The superblock entries that may cover slots [first, last]: from kMaxBytes before them to the
  // instruction after them (whose stall after the last one is in its entry).
  void clear_sums(uint32_t first, uint32_t last) {
    const uint32_t count = static_cast<uint32_t>(slots_.size());
    constexpr uint32_t kSpanSlots = Superblock::kMaxBytes / 2;
    for (uint32_t i = first >= kSpanSlots ? first - kSpanSlots : 0; i <= last + 2 && i < count; ++i)
      sums_[i] = Superblock{};
    ++invalidations_;
  }
  void mark_breaks() {
    for (const uint32_t i : breaks_) {
      if (i >= slots_.size()) continue;
      note_decoded(i);  // (its block is cleared when the cache goes, even if the slot never runs)
      sums_[i].state = Superblock::kBreak;
    }
  }

  static constexpr size_t kBlock = 16;  ///< slots per bit of decoded_
  memory::Ram& ram_;
  memory::ZeroedArray<isa::DecodedInsn> slots_;
  memory::ZeroedArray<Superblock> sums_;
  std::vector<uint64_t> decoded_;  ///< bit b of word w: block 64 w + b holds a decoded slot
  std::optional<TimingParams> sums_timing_;
  unsigned sums_line_shift_ = 31;
  uint64_t invalidations_ = 0;
  std::vector<uint32_t> breaks_;  ///< set_breaks
  std::vector<uint64_t> boundaries_;  ///< set_boundaries: bit i % 64 of word i / 64 (empty: none)
};

}  // namespace gap8::sim
