#include "sim/soc/gap8_soc.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "isa/decoder.hpp"
#include "sim/error.hpp"

namespace gap8::soc {

namespace {
void write_to_stdout(std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), stdout);
  std::fflush(stdout);
}
}  // namespace

Gap8Soc::Gap8Soc(SocConfig config)
    : config_(std::move(config)),
      stdout_(config_.stdout_sink ? config_.stdout_sink : StdoutDevice::Sink(write_to_stdout)),
      apb_soc_ctrl_([this](uint32_t status) { on_exit(status); }) {
  for (memory::Ram* r : {&l2_, &fc_tcdm_, &rom_, &cluster_tcdm_})
    code_caches_.push_back(std::make_unique<sim::DecodeCache>(*r));

  const MemoryLatency& lat = config_.latency;
  fc_view_.map_ram(kFcTcdmAlias, kFcTcdmSize, fc_tcdm_, 0, lat.fc_tcdm, "FC TCDM (alias)");
  fc_view_.map_ram(kFcTcdmBase, kFcTcdmSize, fc_tcdm_, 0, lat.fc_tcdm, "FC TCDM");
  fc_view_.map_ram(kL2Base, kL2Size, l2_, 0, lat.fc_l2, "L2");
  fc_view_.map_ram(kRomBase, kRomSize, rom_, 0, lat.fc_rom, "ROM");
  fc_view_.map_ram(kClusterTcdmBase, kClusterTcdmSize, cluster_tcdm_, 0, lat.fc_l1, "cluster TCDM");
  fc_view_.map_device(kApbSocCtrlBase, kApbSocCtrlSize, apb_soc_ctrl_, lat.fc_periph, "APB SoC control");
  fc_view_.map_device(kStdoutBase, kStdoutSize, stdout_, lat.fc_periph, "stdout");
  fc_view_.set_initiator({0, kFcHartId});

  fc_ = std::make_unique<sim::Core>("FC", kFcHartId, fc_view_, isa::Decoder::gap8(), config_.timing);
  fc_->hart().illegal_traps = config_.illegal_traps;
}

Gap8Soc::~Gap8Soc() { stdout_.flush(); }

const sim::LoadedProgram& Gap8Soc::load(const std::string& elf_path) {
  program_ = sim::load_elf(elf_path, fc_view_);
  fc_->reset(program_.entry);
  return program_;
}

void Gap8Soc::set_tracer(sim::Tracer* t) { fc_->set_tracer(t); }

void Gap8Soc::on_exit(uint32_t status) {
  exited_ = true;
  exit_status_ = status;
  fc_->request_stop();
}

RunResult Gap8Soc::run(uint64_t max_cycles) {
  sim::Core& fc = *fc_;
  while (!exited_ && fc.cycle() < max_cycles) {
    fc.run(max_cycles);
    if (exited_) break;
    switch (fc.state()) {
      case sim::CoreState::kHalted:
        throw GuestFault(fmt::format("ebreak at PC 0x{:08x} on core FC and no debugger is attached",
                                     fc.hart().pc));
      case sim::CoreState::kSleeping:
        // Nothing in today's SoC can wake a core (no timer, event unit or DMA yet), so a sleeping
        // FC is a deadlock.
        throw SimError(ExitCode::kDeadlock,
                       fmt::format("deadlock: every core is asleep and nothing is pending (FC in wfi "
                                   "at PC 0x{:08x}, cycle {})",
                                   fc.hart().pc - 4 /* wfi has no compressed form */, fc.cycle()));
      default: break;
    }
  }
  stdout_.flush();
  RunResult r;
  r.reason = exited_ ? StopReason::kExit : StopReason::kCycleLimit;
  r.exit_status = exit_status_;
  r.fc_cycles = fc.cycle();
  r.instructions = fc.stats().instructions;
  r.simulated_us = static_cast<double>(r.fc_cycles) / config_.fc_mhz;
  return r;
}

}  // namespace gap8::soc
