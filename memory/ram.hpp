// A block of simulated RAM (L2, a TCDM, the ROM): host storage plus the bookkeeping that keeps
// predecoded instructions coherent with stores.
//
// Instructions are decoded once per address and cached (sim/core/decode_cache.hpp). A store into
// memory that holds decoded code must drop those decodings, or self-modifying code and the vector
// table patches of the GAP8 runtime would run stale instructions. Ram keeps the range of offsets that
// have ever been decoded; a store outside it costs one compare, a store inside it tells the observer.
//
// The bytes are a ZeroedArray (memory/zeroed_array.hpp): building a RAM costs the same whatever its
// size, and only the pages a program touches are ever faulted in (destroying it clears them all).
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "memory/zeroed_array.hpp"

namespace gap8::memory {

class CodeObserver {
 public:
  virtual ~CodeObserver() = default;
  /// Bytes [offset, offset+size) of the RAM were written.
  virtual void code_written(uint32_t offset, uint32_t size) = 0;
};

class Ram {
 public:
  /// size bytes, all zero.
  Ram(std::string name, uint32_t size) : name_(std::move(name)), data_(size) {}

  const std::string& name() const { return name_; }
  uint32_t size() const { return static_cast<uint32_t>(data_.size()); }
  uint8_t* data() { return data_.data(); }
  const uint8_t* data() const { return data_.data(); }

  /// Called on every store that reaches this RAM (the fast path inlines the range check). True when
  /// the store may have changed decoded code (the observer was told).
  bool note_store(uint32_t offset, uint32_t size) {
    if (may_hold_code(offset, size)) [[unlikely]] {
      if (observer_ != nullptr) {
        observer_->code_written(offset, size);
        return true;
      }
    }
    return false;
  }
  /// Whether [offset, offset+size) meets the range that holds decoded code (note_store's test).
  bool may_hold_code(uint32_t offset, uint32_t size) const { return offset < code_hi_ && offset + size > code_lo_; }
  /// The decode cache marks [offset, offset+size) as holding decoded instructions.
  void note_code(uint32_t offset, uint32_t size) {
    if (offset < code_lo_) code_lo_ = offset;
    if (offset + size > code_hi_) code_hi_ = offset + size;
  }
  void set_code_observer(CodeObserver* o) { observer_ = o; }
  CodeObserver* code_observer() const { return observer_; }

 private:
  std::string name_;
  ZeroedArray<uint8_t> data_;
  uint32_t code_lo_ = std::numeric_limits<uint32_t>::max();
  uint32_t code_hi_ = 0;
  CodeObserver* observer_ = nullptr;
};

}  // namespace gap8::memory
