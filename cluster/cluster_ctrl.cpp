#include "cluster/cluster_ctrl.hpp"

#include <fmt/format.h>

#include "sim/error.hpp"

namespace gap8::cluster {

namespace {
[[noreturn]] void unmodelled(uint32_t offset, unsigned size, bool write) {
  throw GuestFault(fmt::format("{} of {} bytes at cluster control offset 0x{:03x}: register not modelled",
                               write ? "store" : "load", size, offset));
}
}  // namespace

uint32_t ClusterCtrl::read(uint32_t offset, unsigned size, const memory::Initiator&) {
  if (size != 4 || (offset & 3)) unmodelled(offset, size, false);
  switch (offset) {
    case 0x00: return eoc_;
    case 0x08: return fetch_en_;
    case 0x10: return event_;
    case 0x18: return cfg_;
    case 0x20: return clk_gate_;
    case 0x28: return 0;  // DBG_STATUS: no core halted by the debug unit
    case 0x38: return dbg_halt_mask_;
    default:
      if (offset >= 0x40 && offset < 0x40 + 4 * kCores) return boot_addr_[(offset - 0x40) / 4];
      unmodelled(offset, size, false);
  }
}

void ClusterCtrl::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator&) {
  if (size != 4 || (offset & 3)) unmodelled(offset, size, true);
  switch (offset) {
    case 0x00: eoc_ = value; return;
    case 0x08: {
      uint32_t rising = value & ~fetch_en_ & ((1u << kCores) - 1);
      fetch_en_ = value;
      for (unsigned c = 0; c < kCores; ++c)
        if (rising & (1u << c)) start_(c, boot_addr_[c] + 0x80);
      return;
    }
    case 0x10: event_ = value; return;
    case 0x18: cfg_ = value; return;
    case 0x20: clk_gate_ = value; return;
    case 0x38: dbg_halt_mask_ = value; return;
    default:
      if (offset >= 0x40 && offset < 0x40 + 4 * kCores) {
        boot_addr_[(offset - 0x40) / 4] = value;
        return;
      }
      unmodelled(offset, size, true);
  }
}

}  // namespace gap8::cluster
