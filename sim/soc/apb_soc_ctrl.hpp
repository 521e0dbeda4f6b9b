// APB SoC control at 0x1A104000 (gap8/FACTS.md C; SDK_RUNTIME.md 2).
//
// What is modelled: CORESTATUS (+0xA0) as the GAP8 runtime's exit(): writing (1 << 31) | status
// ends the run with that status. The other registers of the block (CL_BYPASS, JTAGREG, pad
// functions, ...) keep what was written and read it back; their side effects (cluster power
// sequencing, SoC events) are not modelled yet.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "memory/device.hpp"

namespace gap8::soc {

class ApbSocCtrl final : public memory::Device {
 public:
  using ExitHandler = std::function<void(uint32_t status)>;
  explicit ApbSocCtrl(ExitHandler on_exit) : on_exit_(std::move(on_exit)) {}

  const char* name() const override { return "apb_soc_ctrl"; }
  uint32_t read(uint32_t offset, unsigned size, const memory::Initiator& who) override;
  void write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) override;

 private:
  ExitHandler on_exit_;
  std::array<uint32_t, 0x1000 / 4> regs_{};
};

}  // namespace gap8::soc
