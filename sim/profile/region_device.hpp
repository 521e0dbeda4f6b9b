// The virtual-platform profiling window at 0x1A120000: the region markers of
// workloads/runtime/gap8_profile.h.
//
//   +0x0 REGION_MACS   MAC count of the next region this core begins
//   +0x4 REGION_BEGIN  value: address of the region's NUL-terminated name
//   +0x8 REGION_END    value: address of the same name
//
// A marker store costs no simulated cycles: the device asks the writing core to refund it
// (Core::refund_store()), whether or not a profiler listens, so that a program takes the same cycles
// with and without --profile. The window exists only on the simulator (like stdout at 0x1A110000).
// Which core wrote comes from the access's Initiator (0 = FC, 1..8 = cluster cores 0..7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "memory/address_space.hpp"
#include "memory/device.hpp"

namespace gap8::sim {
class Core;
}

namespace gap8::profile {

inline constexpr uint32_t kRegionBase = 0x1A120000, kRegionSize = 0x1000;
inline constexpr uint32_t kRegionMacs = 0x0, kRegionBegin = 0x4, kRegionEnd = 0x8;

/// Receives the markers (the profiler). core_index as in memory::Initiator.
class RegionListener {
 public:
  virtual ~RegionListener() = default;
  virtual void region_begin(int core_index, const std::string& name, uint64_t macs) = 0;
  virtual void region_end(int core_index, const std::string& name) = 0;
};

class RegionDevice final : public memory::Device {
 public:
  /// The cores and their views, indexed by Initiator::core_index.
  void attach(int core_index, sim::Core* core, memory::AddressSpace* view);
  void set_listener(RegionListener* l) { listener_ = l; }
  RegionListener* listener() const { return listener_; }

  const char* name() const override { return "profile regions"; }
  uint32_t read(uint32_t offset, unsigned size, const memory::Initiator& who) override;
  void write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) override;

 private:
  struct Master {
    sim::Core* core = nullptr;
    memory::AddressSpace* view = nullptr;
    uint64_t macs = 0;  ///< REGION_MACS, consumed by the next REGION_BEGIN
  };
  Master& master(const memory::Initiator& who);
  std::string read_name(Master& m, uint32_t addr);

  std::vector<Master> masters_;
  RegionListener* listener_ = nullptr;
};

}  // namespace gap8::profile
