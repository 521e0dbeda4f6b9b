// RV32C expansion table (RISC-V unprivileged spec, chapter "C" Standard Extension, RV32 rows).
#include "isa/rvc.hpp"

#include "isa/bits.hpp"

namespace gap8::isa {

namespace {

constexpr uint32_t enc_r(uint32_t f7, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t rd,
                         uint32_t op) {
  return (f7 << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t enc_i(int32_t imm, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return ((static_cast<uint32_t>(imm) & 0xFFF) << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t enc_s(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (bits(u, 11, 5) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (bits(u, 4, 0) << 7) |
         op;
}
constexpr uint32_t enc_b(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (bit(u, 12) << 31) | (bits(u, 10, 5) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) |
         (bits(u, 4, 1) << 8) | (bit(u, 11) << 7) | 0x63;
}
constexpr uint32_t enc_j(int32_t imm, uint32_t rd) {
  uint32_t u = static_cast<uint32_t>(imm);
  return (bit(u, 20) << 31) | (bits(u, 10, 1) << 21) | (bit(u, 11) << 20) | (bits(u, 19, 12) << 12) |
         (rd << 7) | 0x6F;
}
constexpr uint32_t enc_u(uint32_t imm20, uint32_t rd, uint32_t op) {
  return ((imm20 & 0xFFFFF) << 12) | (rd << 7) | op;
}

constexpr uint32_t kOpImm = 0x13, kLoad = 0x03, kStore = 0x23, kOp = 0x33, kLui = 0x37,
                   kJalr = 0x67;

// Immediate scramblings, each named by the instruction format that uses it.
uint32_t ciw_uimm(uint32_t c) {  // c.addi4spn: nzuimm[5:4|9:6|2|3]
  return (bits(c, 12, 11) << 4) | (bits(c, 10, 7) << 6) | (bit(c, 6) << 2) | (bit(c, 5) << 3);
}
uint32_t cl_uimm(uint32_t c) {  // c.lw/c.sw: uimm[5:3|2|6]
  return (bits(c, 12, 10) << 3) | (bit(c, 6) << 2) | (bit(c, 5) << 6);
}
int32_t ci_imm(uint32_t c) { return sext((bit(c, 12) << 5) | bits(c, 6, 2), 6); }
int32_t cj_imm(uint32_t c) {  // imm[11|4|9:8|10|6|7|3:1|5]
  uint32_t v = (bit(c, 12) << 11) | (bit(c, 11) << 4) | (bits(c, 10, 9) << 8) | (bit(c, 8) << 10) |
               (bit(c, 7) << 6) | (bit(c, 6) << 7) | (bits(c, 5, 3) << 1) | (bit(c, 2) << 5);
  return sext(v, 12);
}
int32_t cb_imm(uint32_t c) {  // imm[8|4:3] at 12:10, imm[7:6|2:1|5] at 6:2
  uint32_t v = (bit(c, 12) << 8) | (bits(c, 11, 10) << 3) | (bits(c, 6, 5) << 6) |
               (bits(c, 4, 3) << 1) | (bit(c, 2) << 5);
  return sext(v, 9);
}
int32_t addi16sp_imm(uint32_t c) {  // nzimm[9] at 12, [4|6|8:7|5] at 6:2
  uint32_t v = (bit(c, 12) << 9) | (bit(c, 6) << 4) | (bit(c, 5) << 6) | (bits(c, 4, 3) << 7) |
               (bit(c, 2) << 5);
  return sext(v, 10);
}
uint32_t lwsp_uimm(uint32_t c) {  // uimm[5] at 12, [4:2|7:6] at 6:2
  return (bit(c, 12) << 5) | (bits(c, 6, 4) << 2) | (bits(c, 3, 2) << 6);
}
uint32_t swsp_uimm(uint32_t c) {  // uimm[5:2|7:6] at 12:7
  return (bits(c, 12, 9) << 2) | (bits(c, 8, 7) << 6);
}

bool set(RvcExpansion& out, uint32_t word, const char* name) {
  out.word = word;
  out.name = name;
  return true;
}

}  // namespace

bool expand_rvc(uint16_t c16, RvcExpansion& out) {
  const uint32_t c = c16;
  const uint32_t f3 = bits(c, 15, 13);
  const uint32_t rd = bits(c, 11, 7);       // full register fields
  const uint32_t rs2 = bits(c, 6, 2);
  const uint32_t rdp = bits(c, 4, 2) + 8;   // x8..x15 fields
  const uint32_t rs1p = bits(c, 9, 7) + 8;
  switch (c & 3) {
    case 0:
      switch (f3) {
        case 0: {
          uint32_t imm = ciw_uimm(c);
          if (imm == 0) return false;  // includes the all-zero illegal instruction
          return set(out, enc_i(static_cast<int32_t>(imm), 2, 0, rdp, kOpImm), "c.addi4spn");
        }
        case 2: return set(out, enc_i(static_cast<int32_t>(cl_uimm(c)), rs1p, 2, rdp, kLoad), "c.lw");
        case 6: return set(out, enc_s(static_cast<int32_t>(cl_uimm(c)), rdp, rs1p, 2, kStore), "c.sw");
        default: return false;  // c.fld/c.flw/c.fsd/c.fsw (no FPU), reserved
      }
    case 1:
      switch (f3) {
        case 0: return set(out, enc_i(ci_imm(c), rd, 0, rd, kOpImm), rd == 0 ? "c.nop" : "c.addi");
        case 1: return set(out, enc_j(cj_imm(c), 1), "c.jal");
        case 2: return set(out, enc_i(ci_imm(c), 0, 0, rd, kOpImm), "c.li");
        case 3:
          if (rd == 2) {
            int32_t imm = addi16sp_imm(c);
            if (imm == 0) return false;
            return set(out, enc_i(imm, 2, 0, 2, kOpImm), "c.addi16sp");
          } else {
            int32_t imm = ci_imm(c);
            if (imm == 0) return false;
            return set(out, enc_u(static_cast<uint32_t>(imm), rd, kLui), "c.lui");
          }
        case 4:
          switch (bits(c, 11, 10)) {
            case 0:
              if (bit(c, 12)) return false;  // shamt[5] = 1 is reserved on RV32
              return set(out, enc_r(0x00, rs2, rs1p, 5, rs1p, kOpImm), "c.srli");
            case 1:
              if (bit(c, 12)) return false;
              return set(out, enc_r(0x20, rs2, rs1p, 5, rs1p, kOpImm), "c.srai");
            case 2: return set(out, enc_i(ci_imm(c), rs1p, 7, rs1p, kOpImm), "c.andi");
            default:
              if (bit(c, 12)) return false;  // c.subw/c.addw are RV64
              switch (bits(c, 6, 5)) {
                case 0: return set(out, enc_r(0x20, rdp, rs1p, 0, rs1p, kOp), "c.sub");
                case 1: return set(out, enc_r(0x00, rdp, rs1p, 4, rs1p, kOp), "c.xor");
                case 2: return set(out, enc_r(0x00, rdp, rs1p, 6, rs1p, kOp), "c.or");
                default: return set(out, enc_r(0x00, rdp, rs1p, 7, rs1p, kOp), "c.and");
              }
          }
        case 5: return set(out, enc_j(cj_imm(c), 0), "c.j");
        case 6: return set(out, enc_b(cb_imm(c), 0, rs1p, 0), "c.beqz");
        default: return set(out, enc_b(cb_imm(c), 0, rs1p, 1), "c.bnez");
      }
    case 2:
      switch (f3) {
        case 0:
          if (bit(c, 12)) return false;
          return set(out, enc_r(0x00, rs2, rd, 1, rd, kOpImm), "c.slli");
        case 2:
          if (rd == 0) return false;
          return set(out, enc_i(static_cast<int32_t>(lwsp_uimm(c)), 2, 2, rd, kLoad), "c.lwsp");
        case 4:
          if (!bit(c, 12)) {
            if (rs2 == 0) {
              if (rd == 0) return false;
              return set(out, enc_i(0, rd, 0, 0, kJalr), "c.jr");
            }
            return set(out, enc_r(0, rs2, 0, 0, rd, kOp), "c.mv");
          }
          if (rs2 == 0) {
            if (rd == 0) return set(out, 0x00100073, "c.ebreak");
            return set(out, enc_i(0, rd, 0, 1, kJalr), "c.jalr");
          }
          return set(out, enc_r(0, rs2, rd, 0, rd, kOp), "c.add");
        case 6: return set(out, enc_s(static_cast<int32_t>(swsp_uimm(c)), rs2, 2, 2, kStore), "c.swsp");
        default: return false;  // c.fldsp/c.flwsp/c.fsdsp/c.fswsp
      }
    default: return false;  // not a compressed instruction
  }
}

}  // namespace gap8::isa
