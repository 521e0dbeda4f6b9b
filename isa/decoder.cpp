// Decoder construction, decode, disassembly and the overlap check.
#include "isa/decoder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "isa/formats.hpp"
#include "isa/hart.hpp"
#include "isa/rvc.hpp"
#include "isa/tables.hpp"

namespace gap8::isa {

std::vector<InsnTable> gap8_tables() {
  std::vector<InsnTable> base_rows;
  static std::vector<InsnDef> base;
  if (base.empty()) {
    for (const InsnDef& r : rv32i_rows()) base.push_back(r);
    for (const InsnDef& r : rv32m_rows()) base.push_back(r);
  }
  return {InsnTable{"rv32im", base}, InsnTable{"xpulpv2", xpulpv2_rows()}};
}

Decoder::Decoder(std::vector<InsnTable> tables) : tables_(std::move(tables)) {
  for (size_t t = 0; t < tables_.size(); ++t) {
    for (const InsnDef& row : tables_[t].rows) {
      if ((row.match & ~row.mask) != 0)
        throw std::logic_error(std::string("match has bits outside mask: ") + row.mnemonic);
      if ((row.mask & 0x7F) != 0x7F)
        throw std::logic_error(std::string("row does not fix the major opcode: ") + row.mnemonic);
      defs_.push_back(&row);
      table_of_.push_back(static_cast<uint16_t>(t));
    }
  }
  if (defs_.size() >= kIllegalDef) throw std::logic_error("too many instruction rows");
  for (uint16_t i = 0; i < defs_.size(); ++i) buckets_[defs_[i]->match & 0x7F].push_back(i);
  for (auto& b : buckets_) {
    std::stable_sort(b.begin(), b.end(), [this](uint16_t x, uint16_t y) {
      if (table_of_[x] != table_of_[y]) return table_of_[x] < table_of_[y];
      return std::popcount(defs_[x]->mask) > std::popcount(defs_[y]->mask);
    });
  }
}

const Decoder& Decoder::gap8() {
  static const Decoder d(gap8_tables());
  return d;
}

void exec_illegal(Hart& h, const DecodedInsn& d) {
  if (h.illegal_traps) {
    h.take_exception(cause::kIllegalInstruction, vector::kIllegal, d.raw);
    return;
  }
  throw IllegalInstruction{h.pc, d.raw, d.len};
}

namespace {

// The bytes a load or store moves, from its (expanded) word: 1 << funct3[1:0] (lb and lbu 0, lh and
// lhu 1, lw 2; sb 0, sh 1, sw 2; p.elw 6; the post-increment forms and the register-register
// stores, funct3 4-6, alike), but 1 << bits 29:28 for the register-register loads, whose funct3 is 7
// (funct7 p.lb 0x00, p.lh 0x08, p.lw 0x10, p.lbu 0x20, p.lhu 0x28: isa/xpulpv2_encodings.tsv).
uint8_t access_size(Format f, uint32_t w) {
  const unsigned log2 = (f == Format::kLoadRR || f == Format::kLoadRRPost) ? (w >> 28) & 3 : (w >> 12) & 3;
  return static_cast<uint8_t>(1u << log2);
}

}  // namespace

bool Decoder::decode(uint32_t word, DecodedInsn& d) const {
  d = DecodedInsn{};
  uint32_t w = word;
  if ((word & 3) != 3) {
    d.len = 2;
    d.raw = word & 0xFFFF;
    RvcExpansion e;
    if (!expand_rvc(static_cast<uint16_t>(word), e)) {
      d.exec = exec_illegal;
      d.def = kIllegalDef;
      return false;
    }
    w = e.word;
  } else {
    d.len = 4;
    d.raw = word;
  }
  for (uint16_t i : buckets_[w & 0x7F]) {
    const InsnDef& row = *defs_[i];
    if ((w & row.mask) == row.match) {
      d.def = i;
      d.tags = row.tags;
      d.exec = row.exec;
      extract_operands(row.format, w, row.tags, d);
      constexpr uint32_t kNoDest = tag::kNoRd | tag::kStore | tag::kBranch;
      d.writes = (row.tags & kNoDest) ? 0u : reg_bit(d.rd);
      if (row.tags & tag::kPostInc) d.writes |= reg_bit(d.rs1);
      if ((row.tags & (tag::kLoad | tag::kStore)) && d.addr_mode == AddrMode::kNone)
        d.addr_mode = (row.tags & tag::kPostInc) ? AddrMode::kRs1 : AddrMode::kRs1Imm;
      d.ea_imm = d.addr_mode == AddrMode::kRs1Imm ? d.imm : 0;
      d.ea_reg = d.addr_mode == AddrMode::kRs1Rs2 ? d.rs2 : d.addr_mode == AddrMode::kRs1Rs3 ? d.rs3 : 0;
      if (row.tags & (tag::kLoad | tag::kStore)) d.access_size = access_size(row.format, w);
      d.touches = d.reads | d.writes;
      d.rvc = d.len == 2;
      d.mac = (row.tags & tag::kMac) != 0;
      return true;
    }
  }
  d.exec = exec_illegal;
  d.def = kIllegalDef;
  d.touches = 0;
  d.rvc = d.mac = 0;
  return false;
}

std::string Decoder::disassemble(const DecodedInsn& d, uint32_t pc) const {
  if (d.def == kIllegalDef) return d.len == 2 ? fmt::format("0x{:04x}", d.raw) : fmt::format("0x{:08x}", d.raw);
  const InsnDef& row = *defs_[d.def];
  std::string out = row.mnemonic;
  std::string ops;
  print_operands(row.format, d, pc, ops);
  if (!ops.empty()) {
    out += '\t';
    out += ops;
  }
  return out;
}

std::vector<Overlap> Decoder::unintended_overlaps() const {
  std::vector<Overlap> found;
  for (const auto& bucket : buckets_) {
    for (size_t i = 0; i < bucket.size(); ++i) {
      for (size_t j = i + 1; j < bucket.size(); ++j) {
        const InsnDef& a = *defs_[bucket[i]];
        const InsnDef& b = *defs_[bucket[j]];
        uint32_t common = a.mask & b.mask;
        if ((a.match & common) != (b.match & common)) continue;  // disjoint
        bool same_table = table_of_[bucket[i]] == table_of_[bucket[j]];
        // An alias that repeats a row of an earlier table word for word is never decoded as itself.
        // Inside one table, an alias row (p.clipi for p.clip, ...) that repeats another row word for
        // word is also declared: the earlier row decodes, the alias only names the word.
        bool alias = (a.tags & tag::kAlias) || (b.tags & tag::kAlias);
        if (alias && a.mask == b.mask && a.match == b.match) continue;
        // A declared special case inside its own table: the more specific row is a subset.
        const InsnDef& specific = std::popcount(a.mask) >= std::popcount(b.mask) ? a : b;
        const InsnDef& general = &specific == &a ? b : a;
        bool subset = (specific.mask & general.mask) == general.mask &&
                      (specific.match & general.mask) == general.match && specific.mask != general.mask;
        if (same_table && subset && (specific.tags & tag::kSubset)) continue;
        found.push_back({&a, &b, (a.match | b.match)});
      }
    }
  }
  return found;
}

}  // namespace gap8::isa
