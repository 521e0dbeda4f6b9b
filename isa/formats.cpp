// Base RV32 operand formats: how each builds its operands from the word, and how it prints them.
#include "isa/formats.hpp"

#include <fmt/format.h>

#include "isa/bits.hpp"

namespace gap8::isa {

namespace {
int32_t imm_i(uint32_t w) { return sext(bits(w, 31, 20), 12); }
int32_t imm_s(uint32_t w) { return sext((bits(w, 31, 25) << 5) | bits(w, 11, 7), 12); }
int32_t imm_b(uint32_t w) {
  return sext((bit(w, 31) << 12) | (bit(w, 7) << 11) | (bits(w, 30, 25) << 5) | (bits(w, 11, 8) << 1),
              13);
}
int32_t imm_j(uint32_t w) {
  return sext((bit(w, 31) << 20) | (bits(w, 19, 12) << 12) | (bit(w, 20) << 11) |
                  (bits(w, 30, 21) << 1),
              21);
}
}  // namespace

void extract_operands(Format f, uint32_t w, uint32_t tags, DecodedInsn& d) {
  d.rd = static_cast<uint8_t>(bits(w, 11, 7));
  d.rs1 = static_cast<uint8_t>(bits(w, 19, 15));
  d.rs2 = static_cast<uint8_t>(bits(w, 24, 20));
  d.rs3 = 0;
  d.imm = 0;
  d.imm2 = 0;
  uint32_t reads = 0;
  switch (f) {
    case Format::kR: reads = reg_bit(d.rs1) | reg_bit(d.rs2); break;
    case Format::kR1: reads = reg_bit(d.rs1); break;
    case Format::kI:
    case Format::kLoad:
    case Format::kJalr: d.imm = imm_i(w); reads = reg_bit(d.rs1); break;
    case Format::kIShift: d.imm = static_cast<int32_t>(bits(w, 24, 20)); reads = reg_bit(d.rs1); break;
    case Format::kStore: d.imm = imm_s(w); reads = reg_bit(d.rs1) | reg_bit(d.rs2); break;
    case Format::kBranch: d.imm = imm_b(w); reads = reg_bit(d.rs1) | reg_bit(d.rs2); break;
    case Format::kU: d.imm = static_cast<int32_t>(w & 0xFFFFF000u); break;
    case Format::kJal: d.imm = imm_j(w); break;
    case Format::kCsr: d.imm = static_cast<int32_t>(bits(w, 31, 20)); reads = reg_bit(d.rs1); break;
    case Format::kCsrI:
      d.imm = static_cast<int32_t>(bits(w, 31, 20));
      d.imm2 = static_cast<int32_t>(bits(w, 19, 15));
      break;
    case Format::kFence: d.imm2 = static_cast<int32_t>(bits(w, 27, 20)); break;
    case Format::kNone: break;
    default: extract_extension_operands(f, w, tags, d); return;
  }
  if (tags & tag::kReadsRd) reads |= reg_bit(d.rd);
  d.reads = reads;
}

const char* reg_name(unsigned r) {
  static const char* const kNames[32] = {"x0",  "x1",  "x2",  "x3",  "x4",  "x5",  "x6",  "x7",
                                         "x8",  "x9",  "x10", "x11", "x12", "x13", "x14", "x15",
                                         "x16", "x17", "x18", "x19", "x20", "x21", "x22", "x23",
                                         "x24", "x25", "x26", "x27", "x28", "x29", "x30", "x31"};
  return kNames[r & 31];
}

const char* csr_name(uint32_t csr) {
  switch (csr) {
    case 0x000: return "ustatus";
    case 0x014: return "uhartid";
    case 0x300: return "mstatus";
    case 0x301: return "misa";
    case 0x304: return "mie";
    case 0x305: return "mtvec";
    case 0x340: return "mscratch";
    case 0x341: return "mepc";
    case 0x342: return "mcause";
    case 0x343: return "mbadaddr";  // binutils 2.28 still uses the priv-1.9 name for mtval
    case 0x344: return "mip";
    case 0xB00: return "mcycle";
    case 0xB02: return "minstret";
    case 0xB80: return "mcycleh";
    case 0xB82: return "minstreth";
    case 0xC00: return "cycle";
    case 0xC01: return "time";
    case 0xC02: return "instret";
    case 0xC80: return "cycleh";
    case 0xC82: return "instreth";
    case 0xF11: return "mvendorid";
    case 0xF12: return "marchid";
    case 0xF13: return "mimpid";
    case 0xF14: return "mhartid";
    default: return nullptr;
  }
}

namespace {
std::string csr_text(uint32_t csr) {
  const char* n = csr_name(csr);
  return n != nullptr ? std::string(n) : fmt::format("0x{:x}", csr);
}
}  // namespace

void print_operands(Format f, const DecodedInsn& d, uint32_t pc, std::string& out) {
  auto r = [](unsigned x) { return reg_name(x); };
  switch (f) {
    case Format::kR: out += fmt::format("{},{},{}", r(d.rd), r(d.rs1), r(d.rs2)); break;
    case Format::kR1: out += fmt::format("{},{}", r(d.rd), r(d.rs1)); break;
    case Format::kI: out += fmt::format("{},{},{}", r(d.rd), r(d.rs1), d.imm); break;
    case Format::kIShift: out += fmt::format("{},{},0x{:x}", r(d.rd), r(d.rs1), d.imm); break;
    case Format::kLoad:
    case Format::kJalr: out += fmt::format("{},{}({})", r(d.rd), d.imm, r(d.rs1)); break;
    case Format::kStore: out += fmt::format("{},{}({})", r(d.rs2), d.imm, r(d.rs1)); break;
    case Format::kBranch:
      out += fmt::format("{},{},{:x}", r(d.rs1), r(d.rs2), pc + static_cast<uint32_t>(d.imm));
      break;
    case Format::kU:
      out += fmt::format("{},0x{:x}", r(d.rd), static_cast<uint32_t>(d.imm) >> 12);
      break;
    case Format::kJal:
      out += fmt::format("{},{:x}", r(d.rd), pc + static_cast<uint32_t>(d.imm));
      break;
    case Format::kCsr:
      out += fmt::format("{},{},{}", r(d.rd), csr_text(static_cast<uint32_t>(d.imm)), r(d.rs1));
      break;
    case Format::kCsrI:
      out += fmt::format("{},{},{}", r(d.rd), csr_text(static_cast<uint32_t>(d.imm)), d.imm2);
      break;
    case Format::kFence: {
      auto set = [](int v) {
        std::string s;
        if (v & 8) s += 'i';
        if (v & 4) s += 'o';
        if (v & 2) s += 'r';
        if (v & 1) s += 'w';
        return s.empty() ? std::string("0") : s;
      };
      out += fmt::format("{},{}", set((d.imm2 >> 4) & 15), set(d.imm2 & 15));
      break;
    }
    case Format::kNone: break;
    default: print_extension_operands(f, d, pc, out); break;
  }
}

}  // namespace gap8::isa
