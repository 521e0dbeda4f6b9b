#include "sim/soc/fll.hpp"

#include <fmt/format.h>

#include <cmath>

namespace gap8::soc {

const std::vector<RegName>& Fll::reg_names() {
  static const std::vector<RegName> t = {{0x00, "FLL_SOC STATUS"}, {0x04, "FLL_SOC CONF1"}, {0x08, "FLL_SOC CONF2"},
                                         {0x0C, "FLL_SOC INTEG"},  {0x10, "FLL_CL STATUS"},  {0x14, "FLL_CL CONF1"},
                                         {0x18, "FLL_CL CONF2"},   {0x1C, "FLL_CL INTEG"}};
  return t;
}

double Fll::conf1_hz(uint32_t conf1) {
  uint32_t mult = conf1 & 0xFFFF, div = (conf1 >> 26) & 0xF;
  return 32768.0 * mult / static_cast<double>(1u << (div == 0 ? 0 : div - 1));
}

double Fll::selected_mhz(unsigned i, double programmed_mhz) const {
  return std::fabs(programmed_mhz - reset_mhz_[i]) <= kSnapTolerance * reset_mhz_[i] ? reset_mhz_[i] : programmed_mhz;
}

double Fll::programmed_hz(unsigned i) const { return fll_[i].conf1 ? conf1_hz(fll_[i].conf1) : 0.0; }

uint32_t Fll::read(uint32_t offset, unsigned size, const memory::Initiator& who) {
  if (size != 4 || (offset & 3) || offset >= 0x20) {
    if (report_ != nullptr) report_->unmodelled("FLL", kFllBase + offset, nullptr, false, 0, who);
    return 0;
  }
  const Regs& r = fll_[offset / 0x10];
  switch (offset & 0xF) {
    case 0x0: return r.conf1 & 0xFFFF;  // STATUS: the DCO has locked on the multiplier
    case 0x4: return r.conf1;
    case 0x8: return r.conf2;
    default: return r.integ;
  }
}

void Fll::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  if (size != 4 || (offset & 3) || offset >= 0x20 || (offset & 0xF) == 0) {
    if (report_ != nullptr)
      report_->unmodelled("FLL", kFllBase + offset, find_reg_name(reg_names(), offset), true, value, who);
    return;
  }
  unsigned i = offset / 0x10;
  Regs& r = fll_[i];
  switch (offset & 0xF) {
    case 0x4: {
      r.conf1 = value;
      double mhz = conf1_hz(value) / 1e6;
      const char* fll = i ? "cluster" : "SoC";  // the FLL's name, and the clock domain it drives
      const char* domain = i ? "cluster" : "FC";
      if (mode_ == FllMode::kFixed) {
        if (report_ != nullptr && std::fabs(mhz - reset_mhz_[i]) > kSnapTolerance * reset_mhz_[i])
          report_->note_once(fmt::format("fll{}-{:.2f}", i, mhz),
                             fmt::format("FLL {} programmed to {:.2f} MHz (CONF1 0x{:08x}); the simulated {} clock "
                                         "stays at {} MHz (--fll fixed)",
                                         fll, mhz, value, domain, reset_mhz_[i]));
        return;
      }
      if (!(value & (1u << 31)) || (value & 0xFFFF) == 0) {
        if (report_ != nullptr)
          report_->note_once(fmt::format("fll{}-openloop", i),
                             fmt::format("FLL {} CONF1 0x{:08x}: open-loop mode or multiplier 0 is not modelled; "
                                         "the {} clock is unchanged",
                                         fll, value, domain));
        return;
      }
      if (set_clock_) set_clock_(i, selected_mhz(i, mhz), who);
      return;
    }
    case 0x8: r.conf2 = value; return;
    default: r.integ = value; return;
  }
}

}  // namespace gap8::soc
