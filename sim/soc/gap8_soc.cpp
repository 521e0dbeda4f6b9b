#include "sim/soc/gap8_soc.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

#include "isa/decoder.hpp"
#include "sim/error.hpp"

namespace gap8::soc {

std::vector<SocConfig::TimingRow> SocConfig::timing_rows() const {
  std::vector<TimingRow> rows;
  for (const auto& e : sim::TimingParams::entries()) rows.push_back({e.name, timing.*e.field, e.source});
  for (const auto& e : dma::UdmaConfig::timing_entries()) rows.push_back({e.name, udma.*e.field, e.source});
  return rows;
}

bool SocConfig::set_timing(const std::string& name, uint32_t value) {
  return timing.set(name, value) || udma.set_timing(name, value);
}

namespace {
void write_to_stdout(std::string_view s) {
  std::fwrite(s.data(), 1, s.size(), stdout);
  std::fflush(stdout);
}
}  // namespace

Gap8Soc::Gap8Soc(SocConfig config)
    : config_(std::move(config)),
      fc_clock_(config_.fc_mhz),
      cl_clock_(config_.cl_mhz),
      console_(config_.stdout_sink ? config_.stdout_sink : StdoutDevice::Sink(write_to_stdout)),
      stdout_(console_),
      polls_(config_.poll_limit_us * 1'000'000,
             [this] { return next_timed_event_ps() == UINT64_MAX && cluster_->next_ready() == UINT64_MAX; }),
      soc_eu_([this](uint64_t ps) { fc_eu_.levels_changed(fc_clock_.cycles_ceil(ps)); }),
      fc_timer_(fc_clock_, [this](unsigned e, uint64_t ps) { fc_eu_.trigger(1, e, fc_clock_.cycles_ceil(ps)); }),
      fll_(config_.fc_mhz, config_.cl_mhz, config_.fll,
           [this](unsigned i, double mhz, const memory::Initiator& who) { set_clock(i, mhz, now_ps(who)); }),
      pmu_([this](unsigned id, uint64_t ps) { soc_eu_.raise(id, ps); }),
      apb_soc_ctrl_([this](uint32_t status) { on_exit(status); }),
      udma_(config_.udma, l2_, kL2Base, config_.fc_mhz),
      fc_eu_("FC event unit", 1, 0, config_.cluster.wakeup_latency),
      fc_icache_("FC icache", config_.fc_icache) {
  for (memory::Ram* r : {&l2_, &fc_tcdm_, &rom_})
    code_caches_.push_back(std::make_unique<sim::DecodeCache>(*r));
  cluster_ = std::make_unique<cluster::Cluster>(config_.cluster, isa::Decoder::gap8(), config_.timing);
  map_fc_view();
  map_cluster_views();
  map_soc_peripherals();
  connect_soc_event_fifos();
  build_fc();
  connect_clock_domains();
  connect_cluster_dma();
  connect_udma();
  if (config_.functional) {  // (cluster/functional.cpp), after the FC port's master is set
    cluster_->enter_functional_mode();
    fc_->set_functional(true);
  }
  open_streams();
}

void Gap8Soc::map_windows(memory::AddressSpace& view, std::initializer_list<Window> windows) {
  for (const Window& w : windows) {
    if (w.ram != nullptr)
      view.map_ram(w.base, w.size, *w.ram, 0, w.latency, w.name, w.counters);
    else
      view.map_device(w.base, w.size, *w.device, w.latency, w.name);
  }
}

// The FC's view (memory_map.hpp): its TCDM and event unit at their addresses and in the 0x0 alias,
// its own peripherals beside the event unit (the timer, the event unit's global view with the
// SoC-event FIFO at +0x700), L2, ROM, the virtual stdout and the profiler's markers, and the cluster
// over the SoC-to-cluster bus.
void Gap8Soc::map_fc_view() {
  const MemoryLatency& lat = config_.latency;
  memory::Device& eu_global = fc_eu_.global_view();
  map_windows(fc_view_, {
      {kFcTcdmAlias, kFcTcdmSize, "FC TCDM (alias)", &fc_tcdm_, nullptr, lat.fc_tcdm},
      {kFcTcdmBase, kFcTcdmSize, "FC TCDM", &fc_tcdm_, nullptr, lat.fc_tcdm},
      {kFcEuDemuxAlias, kFcEuDemuxSize, "FC event unit (demux)", nullptr, &fc_eu_, lat.fc_eu},
      {kFcEuDemux, kFcEuDemuxSize, "FC event unit (demux)", nullptr, &fc_eu_, lat.fc_eu},
      {kFcEuGlobal, kFcEuGlobalSize, "FC event unit", nullptr, &eu_global, lat.fc_eu},
      {kFcIcacheCtrl, kFcIcacheCtrlSize, "FC icache control", nullptr, &fc_icache_ctrl_, lat.fc_eu},
      {kFcIcacheCtrlAlias, kFcIcacheCtrlSize, "FC icache control (alias)", nullptr, &fc_icache_ctrl_, lat.fc_eu},
      {kL2Base, kL2Size, "L2", &l2_, nullptr, lat.fc_l2, l2_counts_fc_.data()},
      {kRomBase, kRomSize, "ROM", &rom_, nullptr, lat.fc_rom},
      {kStdoutBase, kStdoutSize, "stdout", nullptr, &stdout_, lat.fc_periph},
      {profile::kRegionBase, profile::kRegionSize, "profile regions", nullptr, &region_dev_, lat.fc_periph},
      {kFcTimer, kFcTimerSize, "FC timer", nullptr, &fc_timer_, lat.fc_eu},
      {kFcTimerAlias, kFcTimerSize, "FC timer (alias)", nullptr, &fc_timer_, lat.fc_eu},
      {kFcEuGlobalAlias, kFcEuGlobalSize, "FC event unit (alias)", nullptr, &eu_global, lat.fc_eu},
  });
  cluster_->map_into_external(fc_view_, lat.fc_l1);
  fc_view_.set_initiator({0, kFcHartId});
}

// Each cluster core's view (its L1 and cluster peripherals are the cluster's own) gets the SoC side,
// every window behind the cluster-to-SoC bus.
void Gap8Soc::map_cluster_views() {
  const MemoryLatency& lat = config_.latency;
  for (unsigned c = 0; c < cluster_->cores(); ++c) {
    memory::AddressSpace& v = cluster_->view(c);
    map_windows(v, {
        {kFcTcdmBase, kFcTcdmSize, "FC TCDM", &fc_tcdm_, nullptr, lat.cl_soc},
        {kFcEuGlobal, kFcEuGlobalSize, "FC event unit", nullptr, &fc_eu_.global_view(), lat.cl_soc},
        {kL2Base, kL2Size, "L2", &l2_, nullptr, lat.cl_l2, l2_counts_cl_.data()},
        {kRomBase, kRomSize, "ROM", &rom_, nullptr, lat.cl_soc},
        {kStdoutBase, kStdoutSize, "stdout", nullptr, &stdout_, lat.cl_soc},
        {profile::kRegionBase, profile::kRegionSize, "profile regions", nullptr, &region_dev_, lat.cl_soc},
    });
    region_dev_.attach(static_cast<int>(c) + 1, &cluster_->core(c), &v);
    cluster_->core(c).hart().illegal_traps = config_.illegal_traps;
    cluster_->core(c).hart().clip_lower_first = config_.clip_lower_first;
  }
}

// The SoC peripherals (0x1A100000...), in every view, through the unmodelled-register report and the
// stuck-polling detector (sim/soc/peripheral_report.hpp).
void Gap8Soc::map_soc_peripherals() {
  report_.set_sink(config_.diagnostic_sink ? config_.diagnostic_sink : [](const std::string& m) {
    std::fprintf(stderr, "gap8sim: warning: %s\n", m.c_str());
  });
  report_.set_fatal(config_.strict_periph);
  report_.set_pc_of([this](const memory::Initiator& who) { return pc_of(who); });
  auto clock = [this](const memory::Initiator& who) { return now_ps(who); };
  fll_.set_report(&report_);
  pmu_.set_report(&report_);
  pmu_.set_clock(clock);
  soc_eu_.set_report(&report_);
  soc_eu_.set_clock(clock);
  fc_timer_.set_report(&report_);
  fc_timer_.set_clock(clock);
  fc_timer_.set_on_activity([this] { fc_->request_stop(); });
  apb_soc_ctrl_.set_report(&report_);
  apb_soc_ctrl_.set_clock(clock);
  apb_soc_ctrl_.set_soc_event([this](unsigned id, uint64_t ps) { soc_eu_.raise(id, ps); });
  map_watched(kFllBase, kFllSize, fll_, "FLL", Fll::reg_names());
  map_unmodelled(kGpioBase, kBlockSize, "GPIO", gpio_reg_names());
  std::vector<RegName> udma_names;
  for (const auto& [offset, name] : dma::Udma::register_names()) udma_names.push_back({offset, name});
  map_watched(kUdmaBase, kUdmaSize, udma_, "uDMA", udma_names);
  map_watched(kApbSocCtrlBase, kApbSocCtrlSize, apb_soc_ctrl_, "APB SoC control", ApbSocCtrl::reg_names());
  map_unmodelled(kPwmBase, kBlockSize, "PWM", pwm_reg_names());
  map_watched(kSocEuBase, kBlockSize, soc_eu_, "SoC event generator", SocEventGenerator::reg_names());
  map_watched(kPmuBase, kPmuSize, pmu_, "PMU", Pmu::reg_names());
  map_unmodelled(kRtcBase, kBlockSize, "RTC", rtc_reg_names());
  map_unmodelled(kEfuseBase, kBlockSize, "eFuse", efuse_reg_names());
}

// The SoC event generator's two FIFOs. The FC's keeps event 27 asserted while it holds ids. The
// cluster's (cluster event unit global +0x700) holds event 30 on every core while it is not empty;
// an event pushed wakes the cores waiting for it, and both domains return to the run loop (the
// cluster may have been asleep, the FC may have raised it).
void Gap8Soc::connect_soc_event_fifos() {
  fc_eu_.set_level_events([this] { return soc_eu_.fifo_empty() ? 0u : 1u << cluster::event::kSocEvent; });
  fc_eu_.set_soc_fifo([this] { return soc_eu_.pop(); });
  cluster::EventUnit& cl_eu = cluster_->event_unit();
  cl_eu.set_level_events([this] { return soc_eu_.cl_fifo_empty() ? 0u : 1u << kClusterSocEvent; });
  cl_eu.set_soc_fifo([this] { return soc_eu_.cl_pop(); });
  soc_eu_.set_cluster_event([this](uint64_t ps) {
    cluster_->event_unit().levels_changed(std::max(cluster_->now(), cl_clock_.cycles_ceil(ps)));
    fc_->request_stop();
    cluster_->stop();
  });
}

// The FC core, its instruction cache (L2 and ROM are cacheable, for the cluster's shared cache too),
// its event unit's interrupt lines and the profiler's markers.
void Gap8Soc::build_fc() {
  for (memory::ICache* ic : {&fc_icache_, &cluster_->icache()}) {
    ic->add_cacheable(kL2Base, kL2Size);
    ic->add_cacheable(kRomBase, kRomSize);
  }
  fc_ = std::make_unique<sim::Core>("FC", kFcHartId, fc_view_, isa::Decoder::gap8(), config_.timing);
  fc_->set_icache(&fc_icache_);
  fc_->hart().illegal_traps = config_.illegal_traps;
  fc_->hart().clip_lower_first = config_.clip_lower_first;
  fc_eu_.attach({fc_.get()});
  fc_->set_irq_ack([this](unsigned irq) { fc_eu_.acknowledge(0, irq); });
  region_dev_.attach(0, fc_.get(), &fc_view_);
}

// Clock-domain crossings: the FC's clock in cluster cycles and back, wake-ups across the domains,
// and the FC's L1 accesses arbitrated with the cluster's (cluster/tcdm_port.hpp).
void Gap8Soc::connect_clock_domains() {
  cluster_->set_external_clock([this] { return cl_clock_.cycles_floor(fc_ps()); });
  cluster_->set_on_activity([this] { fc_->request_stop(); });
  // A cluster core waking the FC (an event to the FC's unit) while the cluster runs alone: the
  // cluster yields, so the FC runs from its wake-up time instead of after the cluster's whole
  // slice (which, with the FC asleep, extends to the end of the run).
  fc_->set_wake_hook([this] { cluster_->stop(); });
  cluster_->fc_port().set_master(fc_.get(), [this](uint64_t lost) -> uint64_t {
    const uint64_t fc = fc_clock_.period_ps();
    return (lost * cl_clock_.period_ps() + fc - 1) / fc;
  });
  // A cluster core's event to the FC happens at that core's time (the cluster's now() lags a core
  // running alone through its accesses).
  fc_eu_.set_external_clock([this] { return cl_to_fc_cycle(cluster_->activity_now()); });
}

// The cluster DMA reaches L2 and the FC TCDM. An FC-queued transfer's end raises event 8 (ELE) or 9
// (ILE, the DMA IRQ line) in the FC's event unit [U: the SDK's FC side polls STATUS]; its
// back-pressure blocks the FC.
void Gap8Soc::connect_cluster_dma() {
  map_windows(cluster_->dma_view(), {
      {kL2Base, kL2Size, "L2", &l2_, nullptr, 1},
      {kFcTcdmBase, kFcTcdmSize, "FC TCDM", &fc_tcdm_, nullptr, 1},
  });
  cluster_->set_fc_dma([this](uint64_t cycle, unsigned e) { fc_eu_.trigger(1, e, cl_to_fc_cycle(cycle)); },
                       [this] { fc_->block(&sim::CoreStats::dma_wait); },
                       [this](uint64_t cycle) { fc_->wake(cl_to_fc_cycle(cycle)); });
}

// The micro-DMA: its events go through the SoC event generator (FC mask, FIFO, event 27). A
// transfer queued by either domain makes both return to the run loop, which then stops at its end
// (a cluster core polling a channel's pending bits must see it end).
void Gap8Soc::connect_udma() {
  udma_.set_clock([this](const memory::Initiator& who) { return now_ps(who); });
  udma_.set_soc_event([this](unsigned id, uint64_t ps) { soc_eu_.raise(id, ps); });
  udma_.set_on_activity([this] {
    fc_->request_stop();
    cluster_->stop();
  });
  udma_.set_note([this](const std::string& key, const std::string& message) { report_.note_once(key, message); });
  for (unsigned i = 0; i < 2; ++i)
    udma_.i2c(i).set_note([this, i](uint8_t addr, bool write) {
      report_.note_once(fmt::format("i2c{}-{:02x}", i, addr),
                        fmt::format("I2C{}: no device at address 0x{:02x} (only the HiMax camera at 0x48 is "
                                    "modelled): {} (GAP8's I2C v2 reports no NACK)",
                                    i, addr, write ? "its writes are dropped" : "its reads return 0xFF"));
    });
}

// The SoC's files: the flash image, UART input and camera frames it reads, the UART and SPIM streams
// it writes (the console when not given: the program's stdout, in program order with its printf).
void Gap8Soc::open_streams() {
  if (!config_.flash_path.empty()) udma_.load_flash(config_.flash_path);
  if (!config_.uart_in_path.empty()) udma_.load_uart_input(config_.uart_in_path);
  if (!config_.camera_paths.empty()) {
    dma::CameraFrames frames;
    for (const std::string& f : config_.camera_paths) frames.load(f);
    udma_.set_camera(std::move(frames));
  }
  if (config_.spim_path == "-") {
    udma_.set_spim_sink([this](std::string_view s) {
      stdout_.flush();  // in program order with its printf output
      console_(s);
    });
  } else if (!config_.spim_path.empty()) {
    spim_file_ = sim::OutputFile(config_.spim_path, "SPIM file");
    udma_.set_spim_sink([this](std::string_view s) { spim_file_.write(s); });
  }
  if (config_.uart_path.empty()) {
    udma_.set_uart_sink(console_);
  } else {
    uart_file_ = sim::OutputFile(config_.uart_path, "UART file");
    udma_.set_uart_sink([this](std::string_view s) { uart_file_.write(s); });
  }
}

uint64_t Gap8Soc::now_ps(const memory::Initiator& who) const {
  if (who.core_index >= 1 && static_cast<unsigned>(who.core_index) <= cluster_->cores())
    return cl_clock_.ps(cluster_->core(static_cast<unsigned>(who.core_index - 1)).cycle());
  return fc_ps();
}

uint32_t Gap8Soc::pc_of(const memory::Initiator& who) const {
  if (who.core_index >= 1 && static_cast<unsigned>(who.core_index) <= cluster_->cores())
    return cluster_->core(static_cast<unsigned>(who.core_index - 1)).hart().pc;
  return who.core_index == 0 ? fc_->hart().pc : 0;
}

void Gap8Soc::map_watched(uint32_t base, uint32_t size, memory::Device& dev, const std::string& block,
                          const std::vector<RegName>& names) {
  wrappers_.push_back(std::make_unique<WatchedDevice>(dev, base, block, names, report_, polls_,
                                                      [this](const memory::Initiator& who) { return now_ps(who); }));
  fc_view_.map_device(base, size, *wrappers_.back(), config_.latency.fc_periph, block);
  for (unsigned c = 0; c < cluster_->cores(); ++c)
    cluster_->view(c).map_device(base, size, *wrappers_.back(), config_.latency.cl_soc, block);
}

void Gap8Soc::map_unmodelled(uint32_t base, uint32_t size, const std::string& block, const std::vector<RegName>& names) {
  wrappers_.push_back(std::make_unique<UnmodelledBlock>(block, base, names, report_));
  fc_view_.map_device(base, size, *wrappers_.back(), config_.latency.fc_periph, block);
  for (unsigned c = 0; c < cluster_->cores(); ++c)
    cluster_->view(c).map_device(base, size, *wrappers_.back(), config_.latency.cl_soc, block);
}

Gap8Soc::~Gap8Soc() { stdout_.flush(); }

std::vector<std::string> Gap8Soc::close_outputs() {
  stdout_.flush();
  std::vector<std::string> errors;
  for (sim::OutputFile* f : {&uart_file_, &spim_file_})
    if (std::string e = f->close(); !e.empty()) errors.push_back(std::move(e));
  return errors;
}

const sim::LoadedProgram& Gap8Soc::load(const std::string& elf_path) {
  std::string image = sim::read_file(elf_path, "program");
  return load_image(elf_path, std::move(image));
}

const sim::LoadedProgram& Gap8Soc::load_image(const std::string& name, std::string image) {
  // Segments linked to the load-only L3 window go to the HyperRAM / HyperFlash (dma/udma.hpp).
  program_ = sim::load_elf_image(name, image, fc_view_, [this](uint32_t paddr, const uint8_t* data, uint32_t filesz,
                                                             uint32_t memsz) {
    return udma_.load_segment(paddr, data, filesz, memsz);
  });
  fc_->reset(program_.entry);
  return program_;
}

std::vector<sim::Core*> Gap8Soc::cores() {
  std::vector<sim::Core*> all{fc_.get()};
  for (unsigned c = 0; c < cluster_->cores(); ++c) all.push_back(&cluster_->core(c));
  return all;
}

void Gap8Soc::set_observer(sim::RetireObserver* o) {
  for (sim::Core* c : cores()) c->set_observer(o);
}

uint64_t Gap8Soc::l2_accesses_fc() const {
  uint64_t n = 0;
  for (uint64_t c : l2_counts_fc_) n += c;
  return n;
}

uint64_t Gap8Soc::l2_accesses_cluster() const {
  uint64_t n = 0;
  for (uint64_t c : l2_counts_cl_) n += c;
  return n;
}

void Gap8Soc::set_debug_halts(bool on) {
  debug_halts_ = on;
  cluster_->set_halt_hook(on ? std::function<void(sim::Core&)>([this](sim::Core& c) {
    break_ = true;
    break_core_ = &c;
    cluster_->debug_stop(false);
  })
                             : std::function<void(sim::Core&)>());
}

void Gap8Soc::debug_break(sim::Core& core) {
  bool resumable = !core.stop_requested();  // nothing else ends the core's run here
  if (!break_) {
    break_resumes_ = resumable;
    break_core_ = &core;
  }
  break_ = true;
  core.request_stop();
  if (&core != fc_.get()) cluster_->debug_stop(resumable);
}

void Gap8Soc::set_clock(unsigned i, double mhz, uint64_t ps) {
  if (i == 0) {
    // A domain's cycles up to its current one keep their times (the FC may be ahead of a cluster
    // writer by at most a sync quantum).
    if (!fc_clock_.change(std::max(fc_->cycle(), fc_clock_.cycles_ceil(ps)), mhz)) return;
    fc_timer_.soc_clock_changed();
    udma_.set_soc_mhz(mhz);
    fc_->request_stop();  // its run target was computed with the old period
  } else {
    uint64_t c = std::max(cluster_->now(), cl_clock_.cycles_ceil(ps));
    for (unsigned k = 0; k < cluster_->cores(); ++k) c = std::max(c, cluster_->core(k).cycle());
    if (!cl_clock_.change(c, mhz)) return;
    cluster_->stop();
  }
}

std::string Gap8Soc::clock_changes() const {
  if (!fc_clock_.changed() && !cl_clock_.changed()) return "";
  return fmt::format("FC {}; cluster {}", fc_clock_.describe(), cl_clock_.describe());
}

void Gap8Soc::on_exit(uint32_t status) {
  exited_ = true;
  exit_status_ = status;
  fc_->request_stop();
  cluster_->stop();
}

void Gap8Soc::deadlock() const {
  std::string cores = fmt::format("FC: asleep at PC 0x{:08x}, {}", fc_->hart().pc,
                                  fc_eu_.waiting(0) ? fc_eu_.describe_wait(0) : "in wfi");
  for (unsigned c = 0; c < cluster_->cores(); ++c) cores += "; " + cluster_->describe(c);
  if (std::string stalled = udma_.stalled_transfers(); !stalled.empty())
    throw SimError(ExitCode::kDeadlock, fmt::format("deadlock: every core is asleep and no pending transfer can end "
                                                    "({}; {})", cores, stalled));
  throw SimError(ExitCode::kDeadlock,
                 fmt::format("deadlock: every core is asleep and nothing is pending ({})", cores));
}

RunResult Gap8Soc::run(uint64_t max_fc_cycles) {
  sim::Core& fc = *fc_;
  cluster::Cluster& cl = *cluster_;
  // The limit is in FC cycles: its time moves when the program changes the FC clock.
  uint64_t limit_ps = fc_clock_.ps(max_fc_cycles);
  const uint64_t q = config_.sync_quantum_ps;
  bool limit = false;
  break_ = false;
  break_core_ = nullptr;
  RunResult stopped;
  stopped.reason = StopReason::kBreak;
  // A domain interrupted by the debugger first finishes the run it was given.
  if (resume_ == Resume::kFc) {
    resume_ = Resume::kNone;
    run_fc(resume_target_);
  } else if (resume_ == Resume::kCluster) {
    resume_ = Resume::kNone;
    run_cluster(resume_target_);
    if (break_ && !cl.plain_stopped()) resume_ = Resume::kCluster;
  }
  while (!exited_) {
    if (break_) {
      if (break_core_ == &fc && break_resumes_) resume_ = Resume::kFc;
      return stopped;
    }
    limit_ps = fc_clock_.ps(max_fc_cycles);
    if (cl.external_pending()) {
      // The FC waits for its L1 access to be arbitrated: the cluster runs through that cycle
      // (and the ones after it, while the request loses), then the FC replays the access.
      resume_target_ = cl.external_cycle() + 1;
      run_cluster(resume_target_);
      if (break_ && !cl.plain_stopped()) resume_ = Resume::kCluster;
      continue;
    }
    bool fc_active = fc.state() == sim::CoreState::kRunning;
    if (fc.state() == sim::CoreState::kHalted) {
      if (debug_halts_) {
        break_core_ = &fc;
        return stopped;
      }
      throw GuestFault(fmt::format("ebreak at PC 0x{:08x} on core FC and no debugger is attached",
                                   fc.hart().pc));
    }
    uint64_t cl_next = cl.next_ready();
    bool cl_active = cl_next != UINT64_MAX;
    // Timed events of the SoC (uDMA transfer ends, FC timer matches): the earliest one is handled
    // once every active domain has reached it; when every core sleeps, time jumps to it (a timer
    // wait of a second costs no host time).
    uint64_t t_ev = next_timed_event_ps();
    if (!fc_active && !cl_active && t_ev == UINT64_MAX) deadlock();
    uint64_t t_fc = fc_active ? fc_ps() : UINT64_MAX;
    uint64_t t_cl = cl_active ? std::max(cl_ps(), cl_clock_.ps(cl_next)) : UINT64_MAX;
    if (sampler_) {
      for (uint64_t t = std::min({t_fc, t_cl, t_ev, limit_ps}); next_sample_ps_ <= t; next_sample_ps_ += sample_period_ps_)
        sampler_(next_sample_ps_, SamplePart::kAll);
      fc_sample_ps_ = std::max(fc_sample_ps_, next_sample_ps_);
      cl_sample_ps_ = std::max(cl_sample_ps_, next_sample_ps_);
      if (take_sample_pause(nullptr)) return stopped;  // (between two domains' runs: nothing to resume)
    }
    if (std::min({t_fc, t_cl, t_ev}) >= limit_ps) {
      limit = true;
      break;
    }
    if (t_ev <= std::min(t_fc, t_cl)) {
      udma_.advance(t_ev);
      fc_timer_.advance(t_ev);
      continue;
    }
    if (fc_active && (!cl_active || t_fc <= t_cl)) {
      uint64_t target = cl_active ? std::min(limit_ps, std::max(t_fc, t_cl) + q) : limit_ps;
      target = std::min(target, t_ev);
      resume_target_ = fc_clock_.cycles_ceil(target);
      run_fc(resume_target_);
    } else {
      // The cluster never runs ahead of a running FC (here t_fc > t_cl), so that the FC's accesses
      // to L1 find the cluster behind them and can be arbitrated in their cycle (tcdm_port.hpp).
      uint64_t target = fc_active ? std::min(limit_ps, t_fc) : limit_ps;
      target = std::min(target, t_ev);
      resume_target_ = cl_clock_.cycles_ceil(target);
      run_cluster(resume_target_);
      if (break_ && !cl.plain_stopped()) resume_ = Resume::kCluster;
    }
  }
  // A run that reached the limit simulated up to it, also when every core sleeps then and the next
  // event lies beyond it (the domains' clocks stand at their last activity).
  return limit ? result(StopReason::kCycleLimit, limit_ps) : result(StopReason::kExit);
}

// A pause the sampler asked for (pause_at_sample), taken here: run() returns kBreak, reporting
// `core` (the FC, whose interrupted run then resumes as Resume::kFc; nullptr otherwise).
bool Gap8Soc::take_sample_pause(sim::Core* core) {
  if (!sample_pause_) return false;
  sample_pause_ = false;
  break_ = true;
  break_core_ = core;
  break_resumes_ = core != nullptr;
  return true;
}

// A domain has passed sample time `t` (its part is due: *next is t). When the other domain does
// not run (it sleeps, or has nothing to do) it cannot run before this domain's run ends: its
// counters stand, and the whole sample is taken now, unless an earlier one still waits for it.
void Gap8Soc::sample_passed(uint64_t& next, SamplePart part, bool other_idle) {
  const uint64_t t = next;
  next += sample_period_ps_;
  if (other_idle && t == next_sample_ps_) {
    sampler_(t, SamplePart::kAll);
    next_sample_ps_ = fc_sample_ps_ = cl_sample_ps_ = t + sample_period_ps_;
    return;
  }
  sampler_(t, part);
}

// The FC's run to `until` in pieces, one to each sample time on the way: the FC alone runs, so the
// pieces execute what one run would. A piece that ends for another reason than its end (a stop, a
// sleep, an access that waits for the cluster) ends the run there, as one run would have.
void Gap8Soc::run_fc(uint64_t until) {
  sim::Core& fc = *fc_;
  // (Cluster activity during the FC's run stops the run: on_activity.)
  const bool cluster_idle = cluster_->next_ready() == UINT64_MAX;
  while (sampler_ && fc_sample_ps_ <= fc_clock_.ps(until)) {
    const uint64_t at = fc_clock_.cycles_ceil(fc_sample_ps_);
    if (at > fc.cycle()) {
      fc.run(at);
      if (fc.state() != sim::CoreState::kRunning || fc.cycle() < at || fc.stop_requested() ||
          cluster_->external_pending())
        return;
    }
    sample_passed(fc_sample_ps_, SamplePart::kFc, cluster_idle);
    if (take_sample_pause(&fc)) [[unlikely]]
      return;  // run() returns; the next one goes on with this run (Resume::kFc)
  }
  fc.run(until);
}

// The cluster's run to `until`, paused at its first round at or after each sample time on the way
// (a pause between rounds, from which run_until goes on as if it had not returned).
void Gap8Soc::run_cluster(uint64_t until) {
  cluster::Cluster& cl = *cluster_;
  // (The FC's wake-up during the cluster's run stops the run: the FC's wake hook.)
  const bool fc_idle = fc_->state() != sim::CoreState::kRunning;
  for (;;) {
    const bool sampling = sampler_ && cl_sample_ps_ <= cl_clock_.ps(until);
    cl.set_pause(sampling ? cl_clock_.cycles_ceil(cl_sample_ps_) : UINT64_MAX);
    cl.run_until(until);
    if (!cl.paused()) break;
    sample_passed(cl_sample_ps_, SamplePart::kCluster, fc_idle);
    if (take_sample_pause(nullptr)) [[unlikely]]
      return;  // run() returns; the next one goes on with this run (Resume::kCluster)
  }
  cl.set_pause(UINT64_MAX);
}

RunResult Gap8Soc::result(StopReason reason, uint64_t end_ps) {
  sim::Core& fc = *fc_;
  cluster::Cluster& cl = *cluster_;
  stdout_.flush();
  // Report the domains' clocks at the end of the run, sleeping ones included.
  end_ps = std::max({end_ps, fc_ps(), cl_ps()});
  fc.sleep_until(fc_clock_.cycles_floor(end_ps));
  RunResult r;
  r.reason = reason;
  r.exit_status = exit_status_;
  r.fc_cycles = fc.cycle();
  r.cluster_cycles = cl.now();
  r.fc_instructions = fc.stats().instructions;
  for (unsigned c = 0; c < cl.cores(); ++c) r.cluster_instructions += cl.core(c).stats().instructions;
  r.instructions = r.fc_instructions + r.cluster_instructions;
  r.simulated_us = static_cast<double>(end_ps) / 1e6;
  return r;
}

const char* CoreStatus::state_name() const {
  switch (state) {
    case sim::CoreState::kRunning: return "running";
    case sim::CoreState::kSleeping: return "asleep";
    case sim::CoreState::kHalted: return "halted";
    case sim::CoreState::kOff: return "off";
  }
  return "off";
}

std::string CoreStatus::describe() const {
  std::string s = fmt::format("{}: {} at PC 0x{:08x}, cycle {}", core, state_name(), pc, cycle);
  if (!waiting.empty()) s += ", " + waiting;
  return s;
}

std::vector<CoreStatus> Gap8Soc::core_states() const {
  auto status = [](const sim::Core& c, std::string waiting) {
    CoreStatus s{c.name(), c.state(), c.hart().pc, c.cycle(), {}};
    if (c.state() == sim::CoreState::kSleeping)
      s.waiting = c.sleep_bucket() == &sim::CoreStats::dma_wait ? "waiting for a DMA transfer" : std::move(waiting);
    return s;
  };
  std::vector<CoreStatus> out;
  out.push_back(status(*fc_, fc_eu_.waiting(0) ? fc_eu_.describe_wait(0) : "in wfi"));
  const cluster::EventUnit& eu = cluster_->event_unit();
  for (unsigned c = 0; c < cluster_->cores(); ++c)
    out.push_back(status(cluster_->core(c), eu.waiting(c) ? eu.describe_wait(c) : "in wfi"));
  return out;
}

}  // namespace gap8::soc
