#include "sim/soc/apb_soc_ctrl.hpp"

#include <cstring>

#include "sim/soc/memory_map.hpp"

namespace gap8::soc {

uint32_t ApbSocCtrl::read(uint32_t offset, unsigned size, const memory::Initiator&) {
  uint32_t word = regs_[(offset >> 2) & (regs_.size() - 1)];
  uint32_t v = word >> (8 * (offset & 3));
  return size == 4 ? v : (v & ((1u << (8 * size)) - 1));
}

void ApbSocCtrl::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator&) {
  uint32_t& word = regs_[(offset >> 2) & (regs_.size() - 1)];
  uint32_t shift = 8 * (offset & 3);
  uint32_t mask = size == 4 ? 0xFFFFFFFFu : (((1u << (8 * size)) - 1) << shift);
  word = (word & ~mask) | ((value << shift) & mask);
  if ((offset & ~3u) == kApbCoreStatus && (word & 0x80000000u)) on_exit_(word & 0x7FFFFFFFu);
}

}  // namespace gap8::soc
