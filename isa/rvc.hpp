// RV32C: every compressed instruction expands to the 32-bit base instruction it stands for, so it
// decodes into the base row's semantics (as QEMU's insn16.decode does).
#pragma once

#include <cstdint>

namespace gap8::isa {

struct RvcExpansion {
  uint32_t word = 0;           ///< the equivalent 32-bit instruction
  const char* name = nullptr;  ///< the compressed mnemonic ("c.addi")
};

/// Expands a 16-bit instruction (low two bits != 11). Returns false for reserved and illegal
/// encodings, and for the floating-point forms (GAP8 has no FPU).
bool expand_rvc(uint16_t c, RvcExpansion& out);

}  // namespace gap8::isa
