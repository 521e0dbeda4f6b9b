#include "sim/soc/soc_event_generator.hpp"

#include <fmt/format.h>

#include "sim/error.hpp"

namespace gap8::soc {

const std::vector<RegName>& SocEventGenerator::reg_names() {
  static const std::vector<RegName> t = {
      {0x00, "SW_EVENT"},     {0x04, "FC_MASK_MSB"},  {0x08, "FC_MASK_LSB"},  {0x0C, "CL_MASK_MSB"},
      {0x10, "CL_MASK_LSB"},  {0x14, "PR_MASK_MSB"},  {0x18, "PR_MASK_LSB"},  {0x1C, "ERR_MASK_MSB"},
      {0x20, "ERR_MASK_LSB"}, {0x24, "TIMER_SEL_HI"}, {0x28, "TIMER_SEL_LO"}};
  return t;
}

void SocEventGenerator::raise(unsigned id, uint64_t ps) {
  if (id >= soc_event::kCount) throw std::logic_error(fmt::format("SoC event {} does not exist", id));
  ++counts_[id];
  if (!cl_masked(id)) push(cl_fifo_, "cluster", id, ps, cl_event_);
  if (!fc_masked(id)) push(fifo_, "FC", id, ps, fc_event_);
}

void SocEventGenerator::push(std::deque<uint8_t>& fifo, const char* owner, unsigned id, uint64_t ps,
                             const std::function<void(uint64_t)>& notify) {
  if (fifo.size() >= kFifoDepth)
    throw GuestFault(fmt::format("{} SoC-event FIFO overflow: {} events not popped (event {} lost)", owner,
                                 fifo.size(), id));
  fifo.push_back(static_cast<uint8_t>(id));
  if (notify) notify(ps);
}

uint32_t SocEventGenerator::pop_from(std::deque<uint8_t>& fifo) {
  if (fifo.empty()) return 0;
  uint32_t v = (1u << 31) | fifo.front();
  fifo.pop_front();
  return v;
}

uint32_t SocEventGenerator::read(uint32_t offset, unsigned size, const memory::Initiator& who) {
  if (size == 4 && (offset & 3) == 0 && offset / 4 < regs_.size()) return offset == 0 ? 0 : regs_[offset / 4];
  if (report_ != nullptr) report_->unmodelled("SoC event generator", 0x1A106000 + offset, nullptr, false, 0, who);
  return 0;
}

void SocEventGenerator::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  if (size != 4 || (offset & 3) != 0 || offset / 4 >= regs_.size()) {
    if (report_ != nullptr) report_->unmodelled("SoC event generator", 0x1A106000 + offset, nullptr, true, value, who);
    return;
  }
  if (offset == 0) {
    uint64_t now = now_ps_ ? now_ps_(who) : 0;
    for (unsigned i = 0; i < 8; ++i)
      if (value & (1u << i)) raise(soc_event::kSwEvent0 + i, now);
    return;
  }
  regs_[offset / 4] = value;
}

}  // namespace gap8::soc
