#include "sim/profile/region_device.hpp"

#include <fmt/format.h>

#include "sim/core/core.hpp"

namespace gap8::profile {

void RegionDevice::attach(int core_index, sim::Core* core, memory::AddressSpace* view) {
  if (core_index < 0) throw std::invalid_argument("region device: negative core index");
  if (masters_.size() <= static_cast<size_t>(core_index)) masters_.resize(core_index + 1);
  masters_[core_index].core = core;
  masters_[core_index].view = view;
}

RegionDevice::Master& RegionDevice::master(const memory::Initiator& who) {
  if (who.core_index < 0 || static_cast<size_t>(who.core_index) >= masters_.size() ||
      masters_[who.core_index].core == nullptr)
    throw GuestFault(fmt::format("profile region marker written by an unknown master ({})", who.core_index));
  return masters_[who.core_index];
}

uint32_t RegionDevice::read(uint32_t, unsigned, const memory::Initiator&) { return 0; }

std::string RegionDevice::read_name(Master& m, uint32_t addr) {
  std::string s;
  for (uint32_t i = 0; i < 256; ++i) {
    char c;
    try {
      c = static_cast<char>(m.view->debug_read(addr + i, 1));
    } catch (const GuestFault&) {
      throw GuestFault(fmt::format("profile region name at 0x{:08x} is not in memory", addr));
    }
    if (c == '\0') return s;
    s += c;
  }
  throw GuestFault(fmt::format("profile region name at 0x{:08x} is not NUL-terminated within 256 bytes", addr));
}

void RegionDevice::write(uint32_t offset, uint32_t value, unsigned, const memory::Initiator& who) {
  Master& m = master(who);
  if (offset != kRegionMacs && offset != kRegionBegin && offset != kRegionEnd)
    throw UnmappedAccess(kRegionBase + offset, 4, true);
  m.core->refund_store();
  if (offset == kRegionMacs) {
    m.macs = value;
    return;
  }
  if (listener_ == nullptr) {
    m.macs = 0;
    return;
  }
  std::string name = read_name(m, value);
  if (offset == kRegionBegin) {
    listener_->region_begin(who.core_index, name, m.macs);
    m.macs = 0;
  } else {
    listener_->region_end(who.core_index, name);
  }
}

}  // namespace gap8::profile
