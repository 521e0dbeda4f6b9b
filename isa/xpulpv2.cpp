// Xpulpv2 + Xgap8 instruction table (placeholder until the extension lands: no rows yet).
#include "isa/formats.hpp"
#include "isa/tables.hpp"

namespace gap8::isa {

std::span<const InsnDef> xpulpv2_rows() { return {}; }

void extract_extension_operands(Format, uint32_t, uint32_t, DecodedInsn& d) { d.reads = 0; }
void print_extension_operands(Format, const DecodedInsn&, uint32_t, std::string&) {}

}  // namespace gap8::isa
