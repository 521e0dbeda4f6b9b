#include "sim/soc/pmu.hpp"

#include "sim/soc/soc_event_generator.hpp"

namespace gap8::soc {

const std::vector<RegName>& Pmu::reg_names() {
  static const std::vector<RegName> t = {{0x00, "PCTRL"},   {0x04, "PRDATA"},    {0x08, "DLC_SR"},
                                         {0x0C, "DLC_IMR"}, {0x10, "DLC_IFR"},   {0x14, "DLC_IOIFR"},
                                         {0x18, "DLC_IDIFR"}, {0x1C, "DLC_IMCIFR"}};
  return t;
}

uint32_t Pmu::read(uint32_t offset, unsigned size, const memory::Initiator& who) {
  if (size == 4 && !(offset & 3) && offset < 0x20) {
    switch (offset) {
      case 0x00: return pctrl_ & ~1u;  // the start bit reads back clear: the sequence is done
      case 0x04: return prdata_;
      case 0x0C: return imr_;
      default: return 0;  // DLC_SR and the interrupt flag registers
    }
  }
  if (report_ != nullptr) report_->unmodelled("PMU", kPmuBase + offset, nullptr, false, 0, who);
  return 0;
}

void Pmu::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  if (size == 4 && !(offset & 3) && offset < 0x20) {
    switch (offset) {
      case 0x00:
        pctrl_ = value;
        if (value & 1u) {
          ++sequences_;
          if (soc_event_) soc_event_(soc_event::kPmuScuOk, now_ps_ ? now_ps_(who) : 0);
        }
        return;
      case 0x04: prdata_ = value; return;
      case 0x0C: imr_ = value; return;
      default: return;  // writes to the flag registers clear flags, none are kept
    }
  }
  if (report_ != nullptr) report_->unmodelled("PMU", kPmuBase + offset, nullptr, true, value, who);
}

}  // namespace gap8::soc
