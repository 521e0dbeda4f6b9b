// What an instruction is, once: the table row (InsnDef) and the predecoded form (DecodedInsn).
//
// isa/ knows encodings, operands, semantics and assembly text, and nothing of cycles or ports. Every
// instruction is one InsnDef row: mnemonic, match/mask, operand format, tags and the semantics
// function. The decoder, the disassembler and the overlap test are all built from those rows. Timing
// attaches to the tags elsewhere (sim/core/timing.hpp).
#pragma once

#include <cstdint>
#include <span>

namespace gap8::isa {

class Hart;
struct DecodedInsn;

/// Semantics of one instruction. Reads operands from d, updates h; control flow writes h.npc.
using ExecFn = void (*)(Hart& h, const DecodedInsn& d);

/// Properties the timing model, the statistics and the tests key on. A bit set, so one row can be
/// "load | post-increment".
namespace tag {
enum : uint32_t {
  kLoad = 1u << 0,
  kStore = 1u << 1,
  kBranch = 1u << 2,     ///< conditional branch (B-type, p.beqimm/p.bneimm)
  kJal = 1u << 3,        ///< direct jump
  kJalr = 1u << 4,       ///< register jump
  kMul = 1u << 5,        ///< 32x32 -> low 32
  kMulH = 1u << 6,       ///< mulh/mulhsu/mulhu (multi-cycle)
  kDiv = 1u << 7,        ///< div/divu/rem/remu (serial divider)
  kCsr = 1u << 8,
  kEcall = 1u << 9,
  kEbreak = 1u << 10,
  kMret = 1u << 11,
  kWfi = 1u << 12,
  kFence = 1u << 13,
  kReadsRd = 1u << 14,   ///< rD is also a source (accumulators, insert, pack...)
  kPostInc = 1u << 15,   ///< writes rs1 back (post-increment)
  kHwLoop = 1u << 16,    ///< hardware-loop setup
  kMac = 1u << 17,       ///< single-cycle multiply-accumulate or dot product (counted as MACs)
  kSimd = 1u << 18,
  kElw = 1u << 19,       ///< event-unit load (p.elw)
  kAlias = 1u << 20,     ///< same word as a base instruction under a p. name (never decoded as it)
  kSubset = 1u << 21,    ///< intentionally a special case of a more general row (decoded first)
  kNoRd = 1u << 22,      ///< the rd field is not a destination
  /// Its semantics read h.pc though it is no control transfer (auipc); branches, jumps, hardware-loop
  /// setups and traps read it too.
  kReadsPc = 1u << 23,
};
}  // namespace tag

/// Operand layout: which bit fields are registers and how the immediates are built. Decoding the
/// operands happens once per PC (operands()), so this switch is not on the hot path.
enum class Format : uint8_t {
  kR,        // rd, rs1, rs2
  kR1,       // rd, rs1 (rs2 field fixed)
  kI,        // rd, rs1, imm12
  kIShift,   // rd, rs1, shamt (imm = bits 24:20)
  kLoad,     // rd, imm12(rs1)
  kStore,    // rs2, imm12(rs1)       S-type immediate
  kBranch,   // rs1, rs2, B-type offset
  kU,        // rd, imm20 (imm = value << 12)
  kJal,      // rd, J-type offset
  kJalr,     // rd, imm12(rs1)
  kCsr,      // rd, csr (imm), rs1
  kCsrI,     // rd, csr (imm), uimm5 (imm2)
  kNone,     // no operands (ecall, ebreak, mret, wfi)
  kFence,    // pred, succ (imm2 = bits 27:20)
  kFirstExtension,  // extension formats follow (isa/xpulpv2*)
  // Xpulpv2 / Xgap8 (isa/xpulpv2.cpp). Registers not listed sit in their usual fields.
  kLoadPostImm,   // rd, imm12(rs1!)      imm = I-type immediate; rs1 written back
  kLoadRR,        // rd, rs2(rs1)
  kLoadRRPost,    // rd, rs2(rs1!)
  kStorePostImm,  // rs2, imm12(rs1!)     imm = S-type immediate
  kStoreRR,       // rs2, rs3(rs1)        rs3 = bits 11:7 (the rd field)
  kStoreRRPost,   // rs2, rs3(rs1!)
  kRUimm5,        // rd, rs1, uimm5       imm = bits 24:20 (p.clip Is2)
  kBitImm,        // rd, rs1, Is3, Is2    imm = Is3 (29:25, width-1), imm2 = Is2 (24:20, position)
  kRShift5,       // rd, rs1, rs2, Is3    imm = Is3 (29:25)
  kHwLoopI,       // L, target            rd = L (bit 7), imm = uimm12 << 1 (offset from pc)
  kHwLoopCountI,  // L, uimm12            rd = L, imm = uimm12
  kHwLoopR,       // L, rs1               rd = L
  kHwLoopRI,      // L, rs1, target       rd = L, imm = uimm12 << 1
  kHwLoopII,      // L, uimm12, target    rd = L, imm = uimm5 (19:15) << 1, imm2 = uimm12 (count)
  kBranchImm5,    // rs1, simm5, target   imm = B-type offset, imm2 = Sext(bits 24:20)
  kVecImm6S,      // rd, rs1, simm6       imm = Sext({bits 24:20, bit 25}) (Imm6[0] = bit 25)
  kVecImm6U,      // rd, rs1, uimm6       imm = Zext({bits 24:20, bit 25})
  kVecImm6Shift,  // rd, rs1, uimm6       as kVecImm6U (a shift amount; printed with 4 bits)
  kVecLaneH,      // rd, rs1, lane        as kVecImm6U (pv.extract/insert .h: lane Imm6[0], printed so)
  kVecLaneB,      // rd, rs1, lane        as kVecImm6U (pv.extract/insert .b: lane Imm6[1:0], printed so)
};

/// How a load or store forms its address (the cluster's arbitration needs it before executing).
enum class AddrMode : uint8_t {
  kNone,
  kRs1Imm,  ///< rs1 + imm (RV32I, p.elw)
  kRs1,     ///< rs1 (post-increment forms: the access uses the old rs1)
  kRs1Rs2,  ///< rs1 + rs2 (reg-reg loads)
  kRs1Rs3,  ///< rs1 + rs3 (reg-reg stores: rs3 sits in the rd field)
};

struct InsnDef {
  const char* mnemonic;
  uint32_t match;
  uint32_t mask;
  Format format;
  uint32_t tags;
  ExecFn exec;
};

/// One instruction as the core executes it: operands extracted once, the row it came from, and the
/// fields the core's timing fills in when it caches the decoding (timing_class, rd_written). 64
/// bytes, aligned: the core finds a decoded slot with a shift, not a multiply by 48.
struct alignas(64) DecodedInsn {
  ExecFn exec = nullptr;  ///< nullptr: not decoded yet
  int32_t imm = 0;
  int32_t imm2 = 0;
  uint32_t raw = 0;       ///< the fetched bits (16 of them for a compressed instruction)
  uint32_t reads = 0;     ///< bit mask of the x registers this instruction reads
  uint32_t writes = 0;    ///< bit mask of the x registers it writes (rd, post-increment rs1)
  uint8_t rd = 0, rs1 = 0, rs2 = 0, rs3 = 0;
  uint8_t len = 4;        ///< 2 for a compressed instruction
  uint8_t timing_class = 0;  ///< owned by the core's timing (sim/core/timing.hpp)
  AddrMode addr_mode = AddrMode::kNone;
  uint8_t rvc = 0;        ///< 1 for a compressed instruction (len == 2): the statistics add it as is
  uint16_t def = 0;       ///< index of the InsnDef in the decoder's table
  uint8_t mac = 0;        ///< 1 for a MAC or dot-product row (tag kMac): added as is, like rvc
  uint32_t tags = 0;      ///< copy of the row's tags
  uint32_t touches = 0;   ///< reads | writes: the registers a load-use or mul hazard can hit
  uint32_t rd_written = 0;  ///< writes & reg_bit(rd): the result a load-use or mul hazard waits for (set by the core)
  /// addr_mode as a sum: a load's or store's address is x[rs1] + x[ea_reg] + ea_imm (x0 reads 0;
  /// effective_address()). Set by the decoder with addr_mode.
  int32_t ea_imm = 0;
  uint8_t ea_reg = 0;
  /// The bytes a load or store moves (1, 2, 4; 0 for other instructions). Set by the decoder.
  uint8_t access_size = 0;
  /// Bytes from this slot to the next instruction's in the core's decode cache (one 64-byte slot per
  /// halfword: 32 * len), set by the core.
  uint8_t slot_step = 0;
};

/// A group of rows tried in order after the groups before it (base first, then extensions).
struct InsnTable {
  const char* name;
  std::span<const InsnDef> rows;
};

}  // namespace gap8::isa
