// The instruction tables gap8sim decodes from, in the order the decoder tries them.
#pragma once

#include <span>
#include <vector>

#include "isa/insn.hpp"

namespace gap8::isa {

std::span<const InsnDef> rv32i_rows();     ///< RV32I, Zicsr, Zifencei, machine-mode system (rv32i.cpp)
std::span<const InsnDef> rv32m_rows();     ///< RV32M (rv32m.cpp)
std::span<const InsnDef> xpulpv2_rows();   ///< Xpulpv2 + Xgap8, from gap8/xpulpv2_encodings.tsv

/// The tables GAP8 decodes: base (RV32IM + system), then the GAP8 extension table.
std::vector<InsnTable> gap8_tables();

}  // namespace gap8::isa
