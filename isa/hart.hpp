// The architectural state of one RI5CY hart as instruction semantics see it.
//
// Semantics functions (isa/*.cpp) read and write only this: registers, pc/npc, the CSRs, the
// hardware-loop registers and the data port. The core model (sim/core) owns a Hart, runs the loop,
// and adds timing. A load's or store's address and size are known from its decoded form
// (effective_address, DecodedInsn::access_size), and the memory marks a misaligned one in its access
// record, so the semantics record nothing for the timing or the trace.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>

#include "isa/insn.hpp"
#include "memory/address_space.hpp"

namespace gap8::isa {

/// A loaded value `v` as a register holds it: sign- or zero-extended from T (int8_t, uint8_t,
/// int16_t, uint16_t, uint32_t).
template <typename T>
constexpr uint32_t widen(std::make_unsigned_t<T> v) {
  if constexpr (std::is_signed_v<T>)
    return static_cast<uint32_t>(static_cast<int32_t>(static_cast<T>(v)));
  else
    return v;
}

/// Machine cause codes (RISC-V privileged spec).
namespace cause {
inline constexpr uint32_t kIllegalInstruction = 2;
inline constexpr uint32_t kBreakpoint = 3;
inline constexpr uint32_t kEcallM = 11;
inline constexpr uint32_t kInterrupt = 0x80000000u;  ///< mcause bit 31: an interrupt, id in [4:0]
}  // namespace cause

inline constexpr uint32_t kMstatusMie = 1u << 3;  ///< mstatus.MIE: interrupts enabled

/// Where RI5CY (GAP8 generation, RTL18) sends exceptions: the vector table base is mtvec with its low
/// 8 bits ignored, reset at +0x80, illegal instruction at +0x84, ecall at +0x88 (RI5CY RTL
/// riscv_defines.sv EXC_OFF_RST/ILLINSN/ECALL; pulp-os kernel/cluster.c and crt0.S).
namespace vector {
inline constexpr uint32_t kReset = 0x80;
inline constexpr uint32_t kIllegal = 0x84;
inline constexpr uint32_t kEcall = 0x88;
}  // namespace vector

struct HwLoop {
  uint32_t start = 0;
  uint32_t end = 0;  ///< address of the last instruction of the body (inclusive)
  uint32_t count = 0;
};

/// Raised by csr_read/csr_write for a CSR the hart does not have; the core turns it into an illegal
/// instruction.
struct IllegalCsr {
  uint32_t csr;
};

/// CSRs beyond the machine set (performance counters, cluster-specific ones) are answered by the
/// core that owns the hart.
class CsrExtension {
 public:
  virtual ~CsrExtension() = default;
  /// Returns true and sets value if the CSR exists.
  virtual bool csr_read(uint32_t csr, uint32_t& value) = 0;
  virtual bool csr_write(uint32_t csr, uint32_t value) = 0;
};

class Hart {
 public:
  uint32_t x[32] = {};
  uint32_t pc = 0;
  uint32_t npc = 0;  ///< next pc; semantics write it for control flow

  // Machine-mode CSRs a bare-metal runtime needs.
  uint32_t mstatus = 0;
  uint32_t mtvec = 0;
  uint32_t mepc = 0;
  uint32_t mcause = 0;
  uint32_t mtval = 0;
  uint32_t mscratch = 0;
  uint32_t mie = 0;
  uint32_t mip = 0;     ///< the event unit's IRQ lines to this core (buffer & IRQ mask), read-only
  uint32_t hartid = 0;  ///< mhartid: {cluster id at bits 10:5, core id at 3:0}

  /// The core's clock and its count of retired instructions, kept by the core's timing loop.
  uint64_t cycle = 0;
  uint64_t instret = 0;
  /// mcycle = cycle + mcycle_offset, minstret = instret + minstret_offset (modulo 2^64): a CSR write
  /// moves the offset, never the core's clock or its count.
  uint64_t mcycle_offset = 0;
  uint64_t minstret_offset = 0;

  /// pv.vitop.max/sel hidden flags (Xgap8): bit 0 = vf0 (lane 1), bit 1 = vf1 (lane 0).
  uint8_t vitop_flags = 0;

  HwLoop hwloop[2];
  bool hwloop_armed = false;  ///< a loop with count > 0 exists: the core checks loop ends

  memory::AddressSpace* mem = nullptr;
  CsrExtension* csr_ext = nullptr;

  bool taken = false;     ///< outcome of the last conditional branch (set by branch semantics)
  /// The current load's or store's address and size, for observers of retired instructions (the
  /// trace, watchpoints): set by the core's observed loops before the instruction, not by the
  /// semantics (size 0: none yet).
  uint32_t mem_addr = 0;
  uint8_t mem_size = 0;

  /// Illegal instructions: false (default) stops the run with an error naming PC, word and core;
  /// true takes the trap to mtvec+0x84 as the silicon does.
  bool illegal_traps = false;
  /// p.clipr/p.clipur with bounds that cross (rs2 < 0), where the sources disagree: false (default)
  /// tests the upper bound first, as RI5CY's RTL of GAP8's generation does (RTL18 riscv_alu.sv
  /// clip_result, is_greater first; GVSoC lib_CLIP does the same); true tests the lower bound first,
  /// as the RI5CY user manual v4.2 states and RI5CY's RTL does from its September 2019 fix on
  /// (openhwgroup/cv32e40p issue 104; cv32e40p_alu.sv). The two agree whenever the bounds do not cross.
  bool clip_lower_first = false;
  /// Set by ebreak: the core halts (RI5CY enters debug mode) and the owner decides what follows.
  bool halted = false;

  template <typename T>
  T load(uint32_t addr) {
    return mem->load<T>(addr);
  }
  template <typename T>
  void store(uint32_t addr, T value) {
    mem->store<T>(addr, value);
  }
  /// load() and store() where the memory's fast path applies (AddressSpace::load_fast): false,
  /// and nothing done, otherwise.
  template <typename T>
  bool load_fast(uint32_t addr, T& v) {
    return mem->load_fast<T>(addr, v);
  }
  template <typename T>
  bool store_fast(uint32_t addr, T value) {
    return mem->store_fast<T>(addr, value);
  }

  /// x[rd] = M[addr], sign- or zero-extended from T (int8_t, uint8_t, int16_t, uint16_t, uint32_t),
  /// written after the load (rd may be the address's register). The memory's fast path inline, the
  /// slow one (a device, a misaligned or unmapped address) a tail call, so that the fast one saves
  /// no registers.
  template <typename T>
  void load_reg(unsigned rd, uint32_t addr) {
    std::make_unsigned_t<T> v;
    if (!load_fast(addr, v)) [[unlikely]]
      return load_reg_slow<T>(rd, addr);
    x[rd] = widen<T>(v);
  }

  uint32_t csr_read(uint32_t csr);
  void csr_write(uint32_t csr, uint32_t value);

  /// Takes an exception: mepc = pc, mcause, mtval, mstatus.MPIE/MIE, npc = vector.
  void take_exception(uint32_t cause_code, uint32_t vector_offset, uint32_t tval);
  /// Takes interrupt irq at an instruction boundary (RI5CY vectored mode, as pulp-rt kernel/irq.c uses it):
  /// mepc = pc (the instruction not yet executed), mcause = 0x80000000 | irq, MPIE = MIE, MIE = 0,
  /// pc = npc = mtvec base + 4 irq.
  void take_interrupt(unsigned irq);
  /// Returns from a trap (mret).
  void mret();

 private:
  template <typename T>
  [[gnu::noinline]] void load_reg_slow(unsigned rd, uint32_t addr) {
    x[rd] = widen<T>(load<std::make_unsigned_t<T>>(addr));
  }
};

/// The address the load or store d will access, from the current registers: its addr_mode as the
/// decoder reduced it to x[rs1] + x[ea_reg] + ea_imm (x0 reads 0), so no switch.
inline uint32_t effective_address(const Hart& h, const struct DecodedInsn& d) {
  return h.x[d.rs1] + h.x[d.ea_reg] + static_cast<uint32_t>(d.ea_imm);
}

}  // namespace gap8::isa
