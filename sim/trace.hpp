// Instruction trace: one line per retired instruction.
//
//   cycle core pc <symbol+off> raw disassembly [reg=value ...] [mem addr]  +stall
//
// The tracer is an observer: the core calls retire() from the traced instantiation of its loop,
// after the instruction's cycles are known, and nothing in the simulation depends on it, so a
// traced run and an untraced run take the same simulated cycles.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "isa/insn.hpp"
#include "sim/observer.hpp"

namespace gap8::sim {

class Core;
class SymbolTable;

struct TraceFilter {
  std::string core;            ///< only the core of this name ("FC", "CL3"); empty: all
  uint32_t pc_lo = 0, pc_hi = 0xFFFFFFFF;  ///< inclusive PC range
  uint64_t cycle_lo = 0, cycle_hi = UINT64_MAX;
};

class Tracer final : public RetireObserver {
 public:
  Tracer(std::FILE* out, const SymbolTable* symbols, TraceFilter filter = {});
  void retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) override;
  uint64_t lines() const { return lines_; }

 private:
  std::FILE* out_;
  const SymbolTable* symbols_;
  TraceFilter filter_;
  uint64_t lines_ = 0;
  std::string buf_;
};

}  // namespace gap8::sim
