// The GAP8 SoC as gap8sim models it: memories, the fabric controller and its event unit, the
// 8-core cluster, the peripherals, and the run loop that advances the two clock domains and ends a
// simulation for the right reason. The SoC around the cores that GAP8 SDK programs need (FLLs,
// APB SoC control, SoC event generator and FIFO, FC timer, PMU, interrupts, the uDMA's serial
// peripherals and camera) is described in README.md "Running GAP8 SDK programs".
//
// This is the library's entry point: construct with a SocConfig, load() an ELF, run(). It throws
// SimError subclasses for everything that is not a normal end (see sim/error.hpp).
//
// Two clock domains (FC and cluster) share one simulated time in picoseconds; each domain's
// cycles map to time through its DomainClock, whose frequency the program may change through the
// FLLs (sim/soc/fll.hpp). The domain that is
// behind runs next, for at most sync_quantum_ps beyond the other, so that one domain sees the
// other's stores and events at most one quantum late; a domain that sleeps costs nothing and is
// woken at the exact time of the event that wakes it. Timed SoC events (uDMA ends, FC timer
// matches) cut the domains' slices; when every core sleeps, time jumps to the next one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <array>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "cluster/cluster.hpp"
#include "cluster/event_unit.hpp"
#include "dma/udma.hpp"
#include "memory/address_space.hpp"
#include "memory/ram.hpp"
#include "sim/core/core.hpp"
#include "sim/core/decode_cache.hpp"
#include "sim/core/timing.hpp"
#include "sim/elf_loader.hpp"
#include "sim/file_io.hpp"
#include "sim/profile/region_device.hpp"
#include "sim/soc/apb_soc_ctrl.hpp"
#include "sim/soc/domain_clock.hpp"
#include "sim/soc/fc_timer.hpp"
#include "sim/soc/fll.hpp"
#include "sim/soc/memory_map.hpp"
#include "sim/soc/peripheral_report.hpp"
#include "sim/soc/pmu.hpp"
#include "sim/soc/soc_event_generator.hpp"
#include "sim/soc/stdout_device.hpp"

namespace gap8::soc {

/// Cluster event-unit event of a SoC event in the cluster's FIFO (ARCHI_CL_EVT_SOC_EVT, SDK archi
/// chips/gap/properties.h).
inline constexpr unsigned kClusterSocEvent = 30;

struct SocConfig {
  sim::TimingParams timing;
  MemoryLatency latency;
  cluster::ClusterConfig cluster;
  /// The FC's private instruction cache: 4 KB (SDK doc), miss = one L2 access [M].
  memory::ICacheConfig fc_icache{4 * 1024, 16, 4, 8, true};
  double fc_mhz = 50.0;   ///< FC (SoC) clock at reset (PULP-Dronet's 50/100 MHz operating point)
  double cl_mhz = 100.0;  ///< cluster clock at reset
  /// kFollow: a program that programs an FLL changes the clock from then on (sim/soc/fll.hpp);
  /// kFixed: the clocks stay at fc_mhz / cl_mhz.
  FllMode fll = FllMode::kFollow;
  uint64_t sync_quantum_ps = 1'000'000;  ///< 1 us: how far one domain may run ahead of the other
  /// The functional mode (cluster/functional.cpp): the program's results without the cycle model.
  bool functional = false;
  bool illegal_traps = false;
  bool clip_lower_first = false;  ///< isa::Hart::clip_lower_first for every core (--clip-lower-first)
  StdoutDevice::Sink stdout_sink;  ///< where program output goes; default: the process's stdout
  dma::UdmaConfig udma;            ///< the micro-DMA and its HyperBus memories (dma/udma.hpp)
  std::string flash_path;          ///< loaded at the start of the HyperFlash (empty: erased flash)
  std::string uart_path;           ///< where UART TX bytes go (empty: the process's stdout)
  std::string uart_in_path;        ///< the bytes UART RX receives (--uart-in; empty: none, RX never ends)
  /// SoC peripherals: an access to a register gap8sim does not model is reported once
  /// (strict_periph: it stops the run, exit 70); a core polling one register unchanged for longer
  /// than poll_limit_us of simulated time while nothing is pending stops the run (exit 71).
  std::vector<std::string> camera_paths;  ///< PGM frames the CPI camera delivers, in order (--camera)
  std::string spim_path;                  ///< where SPIM TX payload bytes go (--spim; "-": stdout; empty: dropped)
  bool strict_periph = false;
  uint64_t poll_limit_us = 100'000;
  /// Where those reports go (default: stderr, "gap8sim: warning: ...").
  std::function<void(const std::string&)> diagnostic_sink;

  /// The timing parameters of --timing / --list-timing: the cores' (sim::TimingParams), then the
  /// peripherals' (dma::UdmaConfig::timing_entries).
  struct TimingRow {
    const char* name;
    uint32_t value;
    const char* source;
  };
  std::vector<TimingRow> timing_rows() const;
  /// Sets one by name; false if there is none or the value is below its minimum.
  bool set_timing(const std::string& name, uint32_t value);
};

/// kBreak: a debugger asked run() to return (sim/debug): calling run() again resumes exactly.
enum class StopReason { kExit, kCycleLimit, kBreak };

struct RunResult {
  StopReason reason = StopReason::kExit;
  uint32_t exit_status = 0;
  uint64_t fc_cycles = 0;
  uint64_t cluster_cycles = 0;
  uint64_t instructions = 0;          ///< all cores
  uint64_t fc_instructions = 0;
  uint64_t cluster_instructions = 0;
  double simulated_us = 0;
};

/// Where one core stood when a run ended (any end: exit, cycle limit, deadlock, fault).
struct CoreStatus {
  std::string core;      ///< "FC", "CL0".."CL7"
  sim::CoreState state = sim::CoreState::kOff;
  uint32_t pc = 0;
  uint64_t cycle = 0;    ///< on the core's own clock (a sleeping core: when it went to sleep)
  std::string waiting;   ///< a sleeping core: what it waits for ("waiting for events 0x..."), else ""
  /// "running", "asleep", "halted", "off".
  const char* state_name() const;
  /// "CL3: asleep at PC 0x1c000124, cycle 5012, waiting for events 0x00000080 (buffer 0x00000000)".
  std::string describe() const;
};

class Gap8Soc {
 public:
  explicit Gap8Soc(SocConfig config);
  ~Gap8Soc();
  Gap8Soc(const Gap8Soc&) = delete;
  Gap8Soc& operator=(const Gap8Soc&) = delete;

  /// Loads the program and resets the FC at its entry point.
  const sim::LoadedProgram& load(const std::string& elf_path);
  /// The same for an ELF image in memory (`name` stands for its path in messages and reports).
  const sim::LoadedProgram& load_image(const std::string& name, std::string image);
  /// Runs until the program exits or simulated time reaches max_fc_cycles FC clock periods. Throws
  /// GuestFault (bad instruction or access, ebreak with no debugger) and SimError kDeadlock.
  RunResult run(uint64_t max_fc_cycles);
  /// The figures of the run so far, every domain's clock brought to the latest time (at least
  /// `end_ps`): what run() returns at its end, and what a run that ended by an error (a fault, a
  /// deadlock) reached.
  RunResult result(StopReason reason, uint64_t end_ps = 0);
  /// Where each core stands: the FC, then the cluster cores.
  std::vector<CoreStatus> core_states() const;
  /// Flushes the program's console and closes the UART and SPIM files: the messages of those that
  /// could not be written completely (sim/file_io.hpp), or nothing.
  std::vector<std::string> close_outputs();

  sim::Core& fc() { return *fc_; }
  /// Every core: the FC, then the cluster's CL0..CL7.
  std::vector<sim::Core*> cores();
  memory::AddressSpace& fc_view() { return fc_view_; }
  cluster::Cluster& cluster() { return *cluster_; }
  cluster::EventUnit& fc_event_unit() { return fc_eu_; }
  const sim::LoadedProgram& program() const { return program_; }
  const SocConfig& config() const { return config_; }
  memory::Ram& l2() { return l2_; }
  /// The profiler's region markers (sim/profile/region_device.hpp); a profiler listens here.
  profile::RegionDevice& region_device() { return region_dev_; }
  dma::Udma& udma() { return udma_; }
  const memory::ICacheStats& fc_icache_stats() const { return fc_icache_.stats(); }
  SocEventGenerator& soc_events() { return soc_eu_; }
  FcTimer& fc_timer() { return fc_timer_; }
  ApbSocCtrl& apb_soc_ctrl() { return apb_soc_ctrl_; }
  Fll& fll() { return fll_; }
  Pmu& pmu() { return pmu_; }
  /// The two clock domains' clocks: cycle numbers to picoseconds, with the frequency changes the
  /// program made (sim/soc/domain_clock.hpp).
  const DomainClock& fc_clock() const { return fc_clock_; }
  const DomainClock& cl_clock() const { return cl_clock_; }
  /// Sets clock domain i (0 = FC/SoC, 1 = cluster) to mhz from time ps on (the FLLs call it; a
  /// domain that has run past ps changes at its current cycle).
  void set_clock(unsigned i, double mhz, uint64_t ps);
  /// When the program changed a clock: both domains' frequencies over time ("FC 50 MHz at reset,
  /// 100 MHz from 12.345 us; cluster 100 MHz at reset"); "" otherwise.
  std::string clock_changes() const;
  PeripheralReport& peripheral_report() { return report_; }

  /// Any observer of retired instructions (the tracer, the profiler, the debugger) on all nine
  /// cores; nullptr: the fast loop.
  void set_observer(sim::RetireObserver* o);

  /// Data accesses to L2 by the FC and by the cluster cores (DMA traffic is in the engines' stats).
  uint64_t l2_accesses_fc() const;
  uint64_t l2_accesses_cluster() const;
  /// For the power waveform (sim/power/), at the times t = k * period_ps (k = 1, 2, ...): f(t,
  /// kFc) when the FC's run passes t (the FC stops there, within one instruction, and goes on to
  /// the target it was given), f(t, kCluster) when the cluster's scheduler reaches its first round
  /// at or after t (each core then stands at its next data access, at or past t), and f(t, kAll)
  /// once every running domain has passed t; a part not given by then belongs to a domain that has
  /// not run since t. The runs' targets are those of a run without a sampler, so the simulated
  /// results do not depend on it. 0 / empty: none.
  enum class SamplePart : uint8_t { kFc, kCluster, kAll };
  void set_sampler(uint64_t period_ps, std::function<void(uint64_t, SamplePart)> f) {
    sample_period_ps_ = period_ps;
    next_sample_ps_ = fc_sample_ps_ = cl_sample_ps_ = period_ps;
    sampler_ = std::move(f);
  }
  /// set_sampler with the first sample the next multiple of period_ps after both domains' time now
  /// (the debugger's polls while it runs the program without watching each instruction).
  void set_sampler_from_now(uint64_t period_ps, std::function<void(uint64_t, SamplePart)> f) {
    set_sampler(period_ps, std::move(f));
    next_sample_ps_ = fc_sample_ps_ = cl_sample_ps_ = (std::max(fc_ps(), cl_ps()) / period_ps + 1) * period_ps;
  }
  bool sampling() const { return static_cast<bool>(sampler_); }
  /// Called by the sampler: run() returns StopReason::kBreak at the point where the sample was
  /// taken (break_core() the FC when it was the FC's part, else nullptr), and the next run() goes
  /// on from there as if it had not returned.
  void pause_at_sample() { sample_pause_ = true; }
  /// The debugger (sim/debug/gdb_server.hpp). With debug halts on, an ebreak ends run() with
  /// StopReason::kBreak instead of a fault. debug_break(core), called while `core` retires an
  /// instruction, makes run() return after that instruction at the next point where the scheduling
  /// can resume unchanged (the cluster finishes a group of same-cycle accesses first); the next
  /// run() continues with the interrupted domain's target, so a run with stops takes exactly the
  /// simulated cycles of one without.
  void set_debug_halts(bool on);
  void debug_break(sim::Core& core);
  /// The core that stopped the last kBreak run (ebreak or debug_break), or nullptr.
  sim::Core* break_core() const { return break_core_; }

 private:
  /// One window of an initiator's view (memory_map.hpp): a RAM or a device, with the latency of the
  /// path to it and the RAM's access counters (or nullptr).
  struct Window {
    uint32_t base, size;
    const char* name;
    memory::Ram* ram;
    memory::Device* device;
    uint32_t latency;
    uint64_t* counters = nullptr;
  };
  static void map_windows(memory::AddressSpace& view, std::initializer_list<Window> windows);
  // The constructor's steps, in order.
  void map_fc_view();
  void map_cluster_views();
  void map_soc_peripherals();
  void connect_soc_event_fifos();
  void build_fc();
  void connect_clock_domains();
  void connect_cluster_dma();
  void connect_udma();
  void open_streams();

  void on_exit(uint32_t status);
  uint64_t fc_ps() const { return fc_clock_.ps(fc_->cycle()); }
  uint64_t cl_ps() const { return cl_clock_.ps(cluster_->now()); }
  uint64_t now_ps(const memory::Initiator& who) const;
  /// The first FC cycle edge at or after cluster cycle edge `cycle`.
  uint64_t cl_to_fc_cycle(uint64_t cycle) const { return fc_clock_.cycles_ceil(cl_clock_.ps(cycle)); }
  uint32_t pc_of(const memory::Initiator& who) const;
  uint64_t next_timed_event_ps() const { return std::min(udma_.next_event_ps(), fc_timer_.next_event_ps()); }
  /// Maps a SoC register block into every view through the report and the poll detector.
  void map_watched(uint32_t base, uint32_t size, memory::Device& dev, const std::string& block,
                   const std::vector<RegName>& names);
  void map_unmodelled(uint32_t base, uint32_t size, const std::string& block, const std::vector<RegName>& names);
  [[noreturn]] void deadlock() const;

  SocConfig config_;
  DomainClock fc_clock_;
  DomainClock cl_clock_;
  memory::Ram l2_{"L2", kL2Size};
  memory::Ram fc_tcdm_{"FC TCDM", kFcTcdmSize};
  memory::Ram rom_{"ROM", kRomSize};
  std::vector<std::unique_ptr<sim::DecodeCache>> code_caches_;
  StdoutDevice::Sink console_;  ///< the program's console: stdout_sink, or the process's stdout
  StdoutDevice stdout_;
  PeripheralReport report_;
  PollDetector polls_;
  SocEventGenerator soc_eu_;
  FcTimer fc_timer_;
  Fll fll_;
  Pmu pmu_;
  std::vector<std::unique_ptr<memory::Device>> wrappers_;
  ApbSocCtrl apb_soc_ctrl_;
  profile::RegionDevice region_dev_;
  dma::Udma udma_;
  sim::OutputFile uart_file_, spim_file_;
  cluster::EventUnit fc_eu_;
  memory::ICache fc_icache_;
  memory::ICacheCtrl fc_icache_ctrl_{fc_icache_};
  memory::AddressSpace fc_view_{"FC"};
  std::unique_ptr<sim::Core> fc_;
  std::unique_ptr<cluster::Cluster> cluster_;
  sim::LoadedProgram program_;
  bool exited_ = false;
  uint32_t exit_status_ = 0;
  std::array<uint64_t, 16> l2_counts_fc_{}, l2_counts_cl_{};  ///< per-window access counters of L2
  uint64_t sample_period_ps_ = 0, next_sample_ps_ = 0;
  uint64_t fc_sample_ps_ = 0, cl_sample_ps_ = 0;  ///< the next time whose part the FC, the cluster gives
  std::function<void(uint64_t, SamplePart)> sampler_;
  bool sample_pause_ = false;  ///< pause_at_sample() was called
  /// The FC's run to `until` (FC cycles), and the cluster's, stopping at the sample times on the way.
  void run_fc(uint64_t until);
  void run_cluster(uint64_t until);
  void sample_passed(uint64_t& next, SamplePart part, bool other_idle);
  bool take_sample_pause(sim::Core* core);
  // The debugger's stop (debug_break) and what the interrupted run must resume.
  enum class Resume : uint8_t { kNone, kFc, kCluster };
  bool debug_halts_ = false;
  bool break_ = false;
  bool break_resumes_ = false;  ///< the stopped core had no other reason to stop there
  sim::Core* break_core_ = nullptr;
  Resume resume_ = Resume::kNone;
  uint64_t resume_target_ = 0;  ///< cycles of the interrupted domain's run
};

}  // namespace gap8::soc
