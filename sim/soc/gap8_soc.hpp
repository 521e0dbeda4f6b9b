// The GAP8 SoC as gap8sim models it today: memories, the fabric controller, the peripherals that a
// program needs to print and exit, and the run loop that ends a simulation for the right reason.
//
// This is the library's entry point: construct with a SocConfig, load() an ELF, run(). It throws
// SimError subclasses for everything that is not a normal end (see sim/error.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "memory/address_space.hpp"
#include "memory/ram.hpp"
#include "sim/core/core.hpp"
#include "sim/core/decode_cache.hpp"
#include "sim/core/timing.hpp"
#include "sim/elf_loader.hpp"
#include "sim/soc/apb_soc_ctrl.hpp"
#include "sim/soc/memory_map.hpp"
#include "sim/soc/stdout_device.hpp"

namespace gap8::soc {

struct SocConfig {
  sim::TimingParams timing;
  MemoryLatency latency;
  double fc_mhz = 50.0;   ///< FC clock, for simulated time (PULP-Dronet's 50/100 MHz point)
  bool illegal_traps = false;
  StdoutDevice::Sink stdout_sink;  ///< where program output goes; default: the process's stdout
};

enum class StopReason { kExit, kCycleLimit };

struct RunResult {
  StopReason reason = StopReason::kExit;
  uint32_t exit_status = 0;
  uint64_t fc_cycles = 0;
  uint64_t instructions = 0;
  double simulated_us = 0;
};

class Gap8Soc {
 public:
  explicit Gap8Soc(SocConfig config);
  ~Gap8Soc();
  Gap8Soc(const Gap8Soc&) = delete;
  Gap8Soc& operator=(const Gap8Soc&) = delete;

  /// Loads the program and resets the FC at its entry point.
  const sim::LoadedProgram& load(const std::string& elf_path);
  /// Runs until the program exits or the FC reaches max_cycles. Throws GuestFault (bad
  /// instruction or access, ebreak with no debugger) and SimError kDeadlock.
  RunResult run(uint64_t max_cycles);

  sim::Core& fc() { return *fc_; }
  memory::AddressSpace& fc_view() { return fc_view_; }
  const sim::LoadedProgram& program() const { return program_; }
  const SocConfig& config() const { return config_; }
  memory::Ram& l2() { return l2_; }

  void set_tracer(sim::Tracer* t);

 private:
  void on_exit(uint32_t status);

  SocConfig config_;
  memory::Ram l2_{"L2", kL2Size};
  memory::Ram fc_tcdm_{"FC TCDM", kFcTcdmSize};
  memory::Ram rom_{"ROM", kRomSize};
  memory::Ram cluster_tcdm_{"cluster TCDM", kClusterTcdmSize};
  std::vector<std::unique_ptr<sim::DecodeCache>> code_caches_;
  StdoutDevice stdout_;
  ApbSocCtrl apb_soc_ctrl_;
  memory::AddressSpace fc_view_{"FC"};
  std::unique_ptr<sim::Core> fc_;
  sim::LoadedProgram program_;
  bool exited_ = false;
  uint32_t exit_status_ = 0;
};

}  // namespace gap8::soc
