// The two FLLs at 0x1A100000 (SoC/FC) and 0x1A100010 (cluster) (gap8/SDK_RUNTIME.md 2 steps 9-11,
// 5 item 5; SDK archi chips/gap/memory_map.h). Each: STATUS +0x0 (read-only), CONF1 +0x4, CONF2 +0x8,
// INTEG +0xC.
//
// CONF1: [15:0] multiplication factor, [29:26] DCO output divider, 30 lock enable, 31 mode
// (1 = normal). The frequency is 32768 Hz x mult / 2^(div - 1) (div 0 taken as 1); 0x840005F5 is
// mult 1525, div 1: 49.97 MHz. STATUS answers the programmed multiplier at once (CONF1[15:0]): the
// DCO's convergence is not modelled, so the runtime's lock tolerance |STATUS - mult| <= 76 holds on
// the first poll.
//
// Decision: programming an FLL does not change the simulated clocks. The FC and the cluster run at
// --fc-mhz / --cl-mhz (defaults 50 / 100 MHz, PULP-Dronet's operating point, which the runtime's
// rt_freq_set programs); a programmed frequency more than 1% away from the simulated one is reported
// once per frequency, so a user sees that cycles are right but times scale differently.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "memory/device.hpp"
#include "sim/soc/peripheral_report.hpp"

namespace gap8::soc {

inline constexpr uint32_t kFllBase = 0x1A100000, kFllSize = 0x1000;

class Fll final : public memory::Device {
 public:
  /// soc_mhz / cl_mhz: the simulated clocks the programmed frequencies are compared with.
  Fll(double soc_mhz, double cl_mhz) : sim_mhz_{soc_mhz, cl_mhz} {}

  const char* name() const override { return "FLL"; }
  uint32_t read(uint32_t offset, unsigned size, const memory::Initiator& who) override;
  void write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) override;
  void set_report(PeripheralReport* r) { report_ = r; }

  /// Frequency programmed into FLL i (0 = SoC, 1 = cluster) in Hz; 0 before CONF1 is written.
  double programmed_hz(unsigned i) const;
  static double conf1_hz(uint32_t conf1);
  static const std::vector<RegName>& reg_names();

 private:
  struct Regs {
    uint32_t conf1 = 0, conf2 = 0, integ = 0;
  };
  std::array<Regs, 2> fll_{};
  std::array<double, 2> sim_mhz_;
  PeripheralReport* report_ = nullptr;
};

}  // namespace gap8::soc
