// Operand extraction and operand printing, per Format. Base formats live in formats.cpp; the
// extension formats (Format::kFirstExtension and above) in the extension's own file, which
// provides the two *_extension functions.
#pragma once

#include <cstdint>
#include <string>

#include "isa/insn.hpp"

namespace gap8::isa {

/// Fills rd/rs1/rs2/rs3/imm/imm2 and the `reads` register mask of d from the 32-bit word w.
void extract_operands(Format f, uint32_t w, uint32_t tags, DecodedInsn& d);
void extract_extension_operands(Format f, uint32_t w, uint32_t tags, DecodedInsn& d);

/// Appends the operand text ("x10,x11,5") of d, fetched at pc, in GAP8 objdump syntax (-M numeric).
void print_operands(Format f, const DecodedInsn& d, uint32_t pc, std::string& out);
void print_extension_operands(Format f, const DecodedInsn& d, uint32_t pc, std::string& out);

/// "x5"
const char* reg_name(unsigned r);
/// CSR name as objdump prints it, or nullptr for a CSR it has no name for.
const char* csr_name(uint32_t csr);

inline constexpr uint32_t reg_bit(unsigned r) { return r == 0 ? 0u : (1u << r); }

}  // namespace gap8::isa
