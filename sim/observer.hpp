// The interface of observers that watch every retired instruction of a core (the instruction
// tracer, the function profiler). The core calls retire() only from the traced instantiation of its
// loop (sim/core/core.hpp), so the fast loop carries neither the test nor the virtual call.
#pragma once

#include <cstdint>

#include "isa/insn.hpp"

namespace gap8::sim {

class Core;

class RetireObserver {
 public:
  virtual ~RetireObserver() = default;
  /// After an instruction has retired: the core's clock and statistics include its `cycles`.
  virtual void retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) = 0;
};

}  // namespace gap8::sim
