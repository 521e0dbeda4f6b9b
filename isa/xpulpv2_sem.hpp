// Semantics functions of the Xpulpv2 / Xgap8 rows, and the helpers the family files share.
//
// The rows themselves (isa/xpulpv2_table.inc) are generated from gap8/xpulpv2_encodings.tsv and name
// these functions; each family file (xpulpv2_mem.cpp, _alu.cpp, _hwloop.cpp, _simd.cpp) defines its
// share of them. Internal to isa/: not part of the library's interface.
#pragma once

#include <cstdint>

#include "isa/hart.hpp"
#include "isa/insn.hpp"

namespace gap8::isa::xpulpv2 {

#define XPULPV2_SEM(name) void name(Hart& h, const DecodedInsn& d);
#include "isa/xpulpv2_table.inc"
#undef XPULPV2_SEM

inline int32_t as_signed(uint32_t v) { return static_cast<int32_t>(v); }
inline uint32_t as_unsigned(int64_t v) { return static_cast<uint32_t>(v); }
/// Sign-extends the low 16 / 8 bits.
inline int32_t sext16(uint32_t v) { return static_cast<int16_t>(static_cast<uint16_t>(v)); }
inline int32_t sext8(uint32_t v) { return static_cast<int8_t>(static_cast<uint8_t>(v)); }

}  // namespace gap8::isa::xpulpv2
