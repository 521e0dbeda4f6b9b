// The decoder: built from the instruction tables, decodes a fetched word into a DecodedInsn.
//
// Rows are bucketed by the 7-bit major opcode. Inside a bucket the base table's rows come first,
// then each extension table's; inside a table the more specific mask (more fixed bits) comes first,
// so an intentional special case (tag::kSubset) wins over its general form. Decoding is done once
// per PC by the core's decode cache, never per execution.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "isa/insn.hpp"

namespace gap8::isa {

/// Thrown by the semantics of an undecodable word when the hart does not trap illegal instructions.
struct IllegalInstruction {
  uint32_t pc;
  uint32_t word;
  uint8_t len;
};

struct Overlap {
  const InsnDef* a;
  const InsnDef* b;
  uint32_t example;  ///< a word both rows match
};

class Decoder {
 public:
  static constexpr uint16_t kIllegalDef = 0xFFFF;

  explicit Decoder(std::vector<InsnTable> tables);
  /// The decoder for GAP8: RV32IMC, then Xpulpv2/Xgap8.
  static const Decoder& gap8();

  /// Decodes the instruction whose first bytes are `word` (only the low 16 bits are used for a
  /// compressed one). An illegal word yields exec = the illegal-instruction handler and
  /// def = kIllegalDef; the function returns false for it.
  bool decode(uint32_t word, DecodedInsn& d) const;

  const InsnDef& def(uint16_t index) const { return *defs_[index]; }
  size_t size() const { return defs_.size(); }
  const std::vector<InsnTable>& tables() const { return tables_; }

  /// GAP8 objdump text of d (fetched at pc): "addi x10,x10,1".
  std::string disassemble(const DecodedInsn& d, uint32_t pc) const;

  /// Pairs of rows in the same table or across tables that match a common word, except those the
  /// tables declare (kSubset rows inside a more general row of their own table, kAlias rows that
  /// duplicate a base row exactly).
  std::vector<Overlap> unintended_overlaps() const;

 private:
  std::vector<InsnTable> tables_;
  std::vector<const InsnDef*> defs_;
  std::vector<uint16_t> table_of_;  ///< index of each def's table
  std::array<std::vector<uint16_t>, 128> buckets_;
};

/// Semantics of an undecodable word: trap to mtvec+0x84 if the hart traps illegal instructions,
/// otherwise throw IllegalInstruction.
void exec_illegal(class Hart& h, const DecodedInsn& d);

}  // namespace gap8::isa
