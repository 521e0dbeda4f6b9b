// Bit-field helpers shared by operand extraction and semantics.
#pragma once

#include <cstdint>

namespace gap8::isa {

/// Bits [hi:lo] of w, right-aligned.
constexpr uint32_t bits(uint32_t w, unsigned hi, unsigned lo) {
  return (w >> lo) & ((hi - lo == 31) ? 0xFFFFFFFFu : ((1u << (hi - lo + 1)) - 1));
}
constexpr uint32_t bit(uint32_t w, unsigned i) { return (w >> i) & 1u; }

/// Sign-extends the low n bits of v.
constexpr int32_t sext(uint32_t v, unsigned n) {
  uint32_t m = 1u << (n - 1);
  v &= (n == 32) ? 0xFFFFFFFFu : ((1u << n) - 1);
  return static_cast<int32_t>((v ^ m) - m);
}

}  // namespace gap8::isa
