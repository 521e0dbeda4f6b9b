// A memory-mapped device: a register block answering loads and stores inside its window.
//
// Contract: offsets are relative to the device's base address; size is 1, 2 or 4 bytes; the value of a
// narrower access sits in the low bits. A device that does not decode an offset throws
// UnmappedAccess (through unmapped()), so a bad register address is reported like any bad address.
// Devices are reached only through the slow path of AddressSpace: a virtual call here is fine.
#pragma once

#include <cstdint>
#include <string>

#include "sim/error.hpp"

namespace gap8::memory {

/// Who issued an access: the core's index in the SoC (see sim/soc) and its hart id.
struct Initiator {
  int core_index = 0;   ///< 0 = FC, 1..8 = cluster cores 0..7, -1 = a DMA engine or the loader
  uint32_t hartid = 0;  ///< {cluster id[10:5], core id[3:0]}
};

class Device {
 public:
  virtual ~Device() = default;
  virtual const char* name() const = 0;
  virtual uint32_t read(uint32_t offset, unsigned size, const Initiator& who) = 0;
  virtual void write(uint32_t offset, uint32_t value, unsigned size, const Initiator& who) = 0;
};

}  // namespace gap8::memory
