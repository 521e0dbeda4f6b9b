// RV32I, Zicsr, Zifencei and the machine-mode system instructions: encodings and semantics.
//
// One row per instruction (see isa/insn.hpp). Semantics are captureless lambdas: the decoder stores
// the function pointer in the predecoded instruction, so there is no dispatch switch at run time.
// Writes to x0 are allowed here; the core clears x0 after every instruction.
#include "isa/hart.hpp"
#include "isa/tables.hpp"

namespace gap8::isa {

namespace {

using H = Hart;
using D = DecodedInsn;

inline uint32_t rs1v(const H& h, const D& d) { return h.x[d.rs1]; }
inline uint32_t rs2v(const H& h, const D& d) { return h.x[d.rs2]; }
inline int32_t srs1(const H& h, const D& d) { return static_cast<int32_t>(h.x[d.rs1]); }
inline int32_t srs2(const H& h, const D& d) { return static_cast<int32_t>(h.x[d.rs2]); }
inline uint32_t ea(const H& h, const D& d) { return h.x[d.rs1] + static_cast<uint32_t>(d.imm); }
inline void branch_if(H& h, const D& d, bool c) {
  h.taken = c;
  if (c) h.npc = h.pc + static_cast<uint32_t>(d.imm);
}

// CSR access with the spec's side-effect rules: csrrw with rd = x0 does not read; csrrs/csrrc with
// rs1 = x0 (or uimm = 0) do not write.
inline void csr_rw(H& h, const D& d, uint32_t v) {
  uint32_t csr = static_cast<uint32_t>(d.imm);
  uint32_t old = d.rd != 0 ? h.csr_read(csr) : 0;
  h.csr_write(csr, v);
  h.x[d.rd] = old;
}
inline void csr_set(H& h, const D& d, uint32_t v, bool write) {
  uint32_t csr = static_cast<uint32_t>(d.imm);
  uint32_t old = h.csr_read(csr);
  if (write) h.csr_write(csr, old | v);
  h.x[d.rd] = old;
}
inline void csr_clear(H& h, const D& d, uint32_t v, bool write) {
  uint32_t csr = static_cast<uint32_t>(d.imm);
  uint32_t old = h.csr_read(csr);
  if (write) h.csr_write(csr, old & ~v);
  h.x[d.rd] = old;
}

using namespace tag;
using F = Format;

constexpr InsnDef kRows[] = {
    {"lui", 0x00000037, 0x0000007f, F::kU, 0,
     [](H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>(d.imm); }},
    {"auipc", 0x00000017, 0x0000007f, F::kU, kReadsPc,
     [](H& h, const D& d) { h.x[d.rd] = h.pc + static_cast<uint32_t>(d.imm); }},
    {"jal", 0x0000006f, 0x0000007f, F::kJal, kJal,
     [](H& h, const D& d) {
       h.x[d.rd] = h.pc + d.len;
       h.npc = h.pc + static_cast<uint32_t>(d.imm);
     }},
    {"jalr", 0x00000067, 0x0000707f, F::kJalr, kJalr,
     [](H& h, const D& d) {
       uint32_t target = ea(h, d) & ~1u;
       h.x[d.rd] = h.pc + d.len;
       h.npc = target;
     }},
    {"beq", 0x00000063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, rs1v(h, d) == rs2v(h, d)); }},
    {"bne", 0x00001063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, rs1v(h, d) != rs2v(h, d)); }},
    {"blt", 0x00004063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, srs1(h, d) < srs2(h, d)); }},
    {"bge", 0x00005063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, srs1(h, d) >= srs2(h, d)); }},
    {"bltu", 0x00006063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, rs1v(h, d) < rs2v(h, d)); }},
    {"bgeu", 0x00007063, 0x0000707f, F::kBranch, kBranch,
     [](H& h, const D& d) { branch_if(h, d, rs1v(h, d) >= rs2v(h, d)); }},
    {"lb", 0x00000003, 0x0000707f, F::kLoad, kLoad,
     [](H& h, const D& d) { h.load_reg<int8_t>(d.rd, ea(h, d)); }},
    {"lh", 0x00001003, 0x0000707f, F::kLoad, kLoad,
     [](H& h, const D& d) { h.load_reg<int16_t>(d.rd, ea(h, d)); }},
    {"lw", 0x00002003, 0x0000707f, F::kLoad, kLoad,
     [](H& h, const D& d) { h.load_reg<uint32_t>(d.rd, ea(h, d)); }},
    {"lbu", 0x00004003, 0x0000707f, F::kLoad, kLoad,
     [](H& h, const D& d) { h.load_reg<uint8_t>(d.rd, ea(h, d)); }},
    {"lhu", 0x00005003, 0x0000707f, F::kLoad, kLoad,
     [](H& h, const D& d) { h.load_reg<uint16_t>(d.rd, ea(h, d)); }},
    {"sb", 0x00000023, 0x0000707f, F::kStore, kStore | kNoRd,
     [](H& h, const D& d) { h.store<uint8_t>(ea(h, d), static_cast<uint8_t>(rs2v(h, d))); }},
    {"sh", 0x00001023, 0x0000707f, F::kStore, kStore | kNoRd,
     [](H& h, const D& d) { h.store<uint16_t>(ea(h, d), static_cast<uint16_t>(rs2v(h, d))); }},
    {"sw", 0x00002023, 0x0000707f, F::kStore, kStore | kNoRd,
     [](H& h, const D& d) { h.store<uint32_t>(ea(h, d), rs2v(h, d)); }},
    {"addi", 0x00000013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) + static_cast<uint32_t>(d.imm); }},
    {"slti", 0x00002013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = srs1(h, d) < d.imm ? 1 : 0; }},
    {"sltiu", 0x00003013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) < static_cast<uint32_t>(d.imm) ? 1 : 0; }},
    {"xori", 0x00004013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) ^ static_cast<uint32_t>(d.imm); }},
    {"ori", 0x00006013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) | static_cast<uint32_t>(d.imm); }},
    {"andi", 0x00007013, 0x0000707f, F::kI, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) & static_cast<uint32_t>(d.imm); }},
    {"slli", 0x00001013, 0xfe00707f, F::kIShift, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) << d.imm; }},
    {"srli", 0x00005013, 0xfe00707f, F::kIShift, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) >> d.imm; }},
    {"srai", 0x40005013, 0xfe00707f, F::kIShift, 0,
     [](H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>(srs1(h, d) >> d.imm); }},
    {"add", 0x00000033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) + rs2v(h, d); }},
    {"sub", 0x40000033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) - rs2v(h, d); }},
    {"sll", 0x00001033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) << (rs2v(h, d) & 31); }},
    {"slt", 0x00002033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = srs1(h, d) < srs2(h, d) ? 1 : 0; }},
    {"sltu", 0x00003033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) < rs2v(h, d) ? 1 : 0; }},
    {"xor", 0x00004033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) ^ rs2v(h, d); }},
    {"srl", 0x00005033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) >> (rs2v(h, d) & 31); }},
    {"sra", 0x40005033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = static_cast<uint32_t>(srs1(h, d) >> (rs2v(h, d) & 31)); }},
    {"or", 0x00006033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) | rs2v(h, d); }},
    {"and", 0x00007033, 0xfe00707f, F::kR, 0,
     [](H& h, const D& d) { h.x[d.rd] = rs1v(h, d) & rs2v(h, d); }},
    // fence and fence.i order nothing in this model: memory is sequentially consistent and the
    // decode cache is kept coherent with stores (memory/ram.hpp).
    {"fence", 0x0000000f, 0x0000707f, F::kFence, kFence | kNoRd, [](H&, const D&) {}},
    {"fence.i", 0x0000100f, 0x0000707f, F::kNone, kFence | kNoRd, [](H&, const D&) {}},
    {"ecall", 0x00000073, 0xffffffff, F::kNone, kEcall | kNoRd,
     [](H& h, const D&) { h.take_exception(cause::kEcallM, vector::kEcall, 0); }},
    // RI5CY enters debug mode on ebreak; with no debugger the owner of the core decides.
    {"ebreak", 0x00100073, 0xffffffff, F::kNone, kEbreak | kNoRd,
     [](H& h, const D&) {
       h.halted = true;
       h.npc = h.pc;
     }},
    {"mret", 0x30200073, 0xffffffff, F::kNone, kMret | kNoRd, [](H& h, const D&) { h.mret(); }},
    {"wfi", 0x10500073, 0xffffffff, F::kNone, kWfi | kNoRd, [](H&, const D&) {}},
    {"csrrw", 0x00001073, 0x0000707f, F::kCsr, kCsr,
     [](H& h, const D& d) { csr_rw(h, d, rs1v(h, d)); }},
    {"csrrs", 0x00002073, 0x0000707f, F::kCsr, kCsr,
     [](H& h, const D& d) { csr_set(h, d, rs1v(h, d), d.rs1 != 0); }},
    {"csrrc", 0x00003073, 0x0000707f, F::kCsr, kCsr,
     [](H& h, const D& d) { csr_clear(h, d, rs1v(h, d), d.rs1 != 0); }},
    {"csrrwi", 0x00005073, 0x0000707f, F::kCsrI, kCsr,
     [](H& h, const D& d) { csr_rw(h, d, static_cast<uint32_t>(d.imm2)); }},
    {"csrrsi", 0x00006073, 0x0000707f, F::kCsrI, kCsr,
     [](H& h, const D& d) { csr_set(h, d, static_cast<uint32_t>(d.imm2), d.imm2 != 0); }},
    {"csrrci", 0x00007073, 0x0000707f, F::kCsrI, kCsr,
     [](H& h, const D& d) { csr_clear(h, d, static_cast<uint32_t>(d.imm2), d.imm2 != 0); }},
};

}  // namespace

std::span<const InsnDef> rv32i_rows() { return kRows; }

}  // namespace gap8::isa
