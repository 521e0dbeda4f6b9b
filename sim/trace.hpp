// Instruction trace: one line per retired instruction.
//
//   cycle core pc <symbol+off> raw disassembly [reg=value ...] [ld|st[addr]=value] [+stall]
//
// cycle is the cycle the instruction issued in, on its core's clock (FC cycles for the FC, cluster
// cycles for CL0..CL7); registers written are shown with their new values; a load or store shows its
// address and the value loaded or stored (of the access's size); +N are the cycles the instruction
// took beyond its issue cycle (stalls, latencies, penalties).
//
// The tracer is an observer: the core calls retire() from the traced instantiation of its loop,
// after the instruction's cycles are known, and nothing in the simulation depends on it, so a
// traced run and an untraced run take the same simulated cycles (ctest trace.cycles_unchanged).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "isa/insn.hpp"
#include "sim/observer.hpp"

namespace gap8::sim {

class Core;
class SymbolTable;

/// Which instructions are traced: every condition must hold. Ranges are half-open [lo, hi).
struct TraceFilter {
  using Range = PcRange;
  std::vector<std::string> cores;  ///< core names ("FC", "CL3"); empty: all
  std::vector<Range> pcs;          ///< PC ranges (any of them); empty: all
  uint64_t cycle_lo = 0, cycle_hi = UINT64_MAX;

  /// Adds the filters of the command line. Each returns an error message, or "" when the value is
  /// good. cores: "FC,CL0"; pc range: "A:B" (hex with 0x, or decimal; an empty end is open);
  /// symbol: an ELF symbol's [address, address + size) (size 0: up to the next symbol);
  /// cycles: "A:B".
  std::string add_cores(const std::string& list);
  std::string add_pc_range(const std::string& range);
  std::string add_symbol(const std::string& name, const SymbolTable& symbols);
  std::string set_cycles(const std::string& range);
  /// Whether a core of this name may have instructions traced (its name alone).
  bool admits_core(const std::string& name) const {
    return cores.empty() || std::find(cores.begin(), cores.end(), name) != cores.end();
  }
};

class Tracer final : public RetireObserver {
 public:
  Tracer(std::FILE* out, const SymbolTable* symbols, TraceFilter filter = {});
  void retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) override;
  uint64_t lines() const { return lines_; }
  /// Whether the filter lets any instruction of this core through (its core names alone).
  bool may_trace(const Core& core) const;
  /// Where the filter has PC ranges (--trace-pc, --trace-symbol): gives `cores`, whose observer is
  /// this tracer, those ranges as their observer gate, so that they run as superblocks outside
  /// them, and makes each range's first instruction a superblock boundary (Core::set_observer_gate).
  void gate(const std::vector<Core*>& cores) const;

 private:
  bool wanted(const Core& core, uint32_t pc, uint64_t start) const;

  std::FILE* out_;
  const SymbolTable* symbols_;
  TraceFilter filter_;
  uint64_t lines_ = 0;
  std::string buf_;
};

}  // namespace gap8::sim
