// The interfaces of observers that watch the instructions a core retires: every one of them
// (RetireObserver: the instruction tracer, the GDB server), or runs of them inside one function
// (BlockObserver: the function profiler). The core calls retire() only from the traced
// instantiation of its loop and retire_block() only from the block observer's (sim/core/core.hpp),
// so the fast loop carries neither the test nor the virtual call.
#pragma once

#include <cstdint>
#include <vector>

#include "isa/insn.hpp"

namespace gap8::sim {

class Core;

/// A PC range [lo, hi): a trace filter's, and a RetireObserver's gate (Core::set_observer_gate).
struct PcRange {
  uint64_t lo, hi;
};
/// Whether pc lies in one of the ranges.
inline bool in_ranges(const std::vector<PcRange>& ranges, uint64_t pc) {
  for (const PcRange& r : ranges)
    if (pc >= r.lo && pc < r.hi) return true;
  return false;
}

class RetireObserver {
 public:
  virtual ~RetireObserver() = default;
  /// After an instruction has retired: the core's clock and statistics include its `cycles`.
  virtual void retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) = 0;
};

class BlockObserver {
 public:
  virtual ~BlockObserver() = default;
  /// After `count` instructions retired in a row (the core's clock and statistics include them):
  /// the first at first_pc, the last `last` (its slot), which went on to next_pc; none of them but
  /// the first starts at one of the boundaries the observer gave the decode cache
  /// (DecodeCache::set_boundaries), and only the last may be a jump, a taken branch, an mret or the
  /// end of a hardware loop.
  virtual void retire_block(const Core& core, uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc,
                            uint64_t count) = 0;
};

}  // namespace gap8::sim
