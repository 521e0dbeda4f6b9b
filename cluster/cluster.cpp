#include "cluster/cluster.hpp"

#include <fmt/format.h>

#include <bit>

#include "sim/error.hpp"

namespace gap8::cluster {

Cluster::Cluster(const ClusterConfig& config, const isa::Decoder& decoder, const sim::TimingParams& timing)
    : config_(config),
      eu_("cluster event unit", config.cores, 1, config.wakeup_latency),
      ctrl_([this](unsigned c, uint32_t pc) { start_core(c, pc); }),
      icache_("cluster icache", config.icache),
      dma_(config.dma, dma_view_, tcdm_, kTcdmBase),
      xbar_(config.cores + config.dma.tcdm_ports + 1),
      ext_id_(config.cores + config.dma.tcdm_ports) {
  if (config.cores == 0 || config.cores > ClusterCtrl::kCores)
    throw std::invalid_argument("a GAP8 cluster has 1 to 8 cores");
  std::vector<sim::Core*> raw;
  for (unsigned c = 0; c < config.cores; ++c) {
    auto v = std::make_unique<memory::AddressSpace>(fmt::format("CL{}", c));
    uint32_t hartid = (kClusterId << 5) | c;
    v->set_initiator({static_cast<int>(c) + 1, hartid});
    // The core's own view of the cluster: L1 at its address and at 0x0, the test-and-set alias,
    // the peripherals at their address and at 0x00200000, and its demux window.
    for (uint32_t base : {kTcdmBase, kTcdmAlias}) {
      v->map_ram(base, kTcdmSize, tcdm_, 0, config.tcdm_latency, base ? "L1" : "L1 (alias)",
                 bank_accesses_[c].data());
      v->map_device(base + kTasOffset, kTcdmSize, tas_, config.tcdm_latency, "L1 test-and-set");
    }
    for (uint32_t base : {kPeriphBase, kPeriphAlias}) {
      v->map_device(base + kCtrlOffset, kCtrlSize, ctrl_, config.periph_latency, "cluster control");
      v->map_device(base + kEuGlobalOffset, kEuGlobalSize, eu_.global_view(), config.periph_latency,
                    "event unit");
      v->map_device(base + kIcacheCtrlOffset, kIcacheCtrlSize, icache_ctrl_, config.periph_latency,
                    "icache control");
      v->map_device(base + kDemuxOffset, kEuDemuxSize, eu_, config.periph_latency, "event unit (demux)");
      v->map_device(base + kDmaDemuxOffset, kDmaWindowSize, dma_.core_window(), config.periph_latency,
                    "cluster DMA (demux)");
    }
    cores_.push_back(std::make_unique<sim::Core>(fmt::format("CL{}", c), hartid, *v, decoder, timing));
    cores_.back()->set_icache(&icache_);
    // A core woken while another runs alone may bring an earlier access: the lone run must yield.
    cores_.back()->set_wake_hook([this, c] {
      need_ |= 1u << c;  // a woken core is not at an access (it slept in one of its own runs)
      if (current_ != nullptr) current_->request_stop();
    });
    raw.push_back(cores_.back().get());
    core_ptrs_[c] = cores_.back().get();
    views_.push_back(std::move(v));
  }
  eu_.attach(raw);
  for (unsigned c = 0; c < raw.size(); ++c)  // interrupts: the event unit acknowledges on entry
    raw[c]->set_irq_ack([this, c](unsigned irq) { eu_.acknowledge(c, irq); });
  // The DMA's channels 0..7 are the cores, channel 8 the FC (through set_fc_dma).
  dma_.set_clock([this](unsigned ch) { return ch < cores() ? cores_[ch]->cycle() : external_now(); });
  dma_.set_notify([this](unsigned ch, uint32_t mask, uint64_t cycle, unsigned e) {
    if (ch < cores())
      eu_.trigger(mask & ((1u << cores()) - 1u), e, cycle);
    else if (fc_dma_notify_)
      fc_dma_notify_(cycle, e);
  });
  dma_.set_backpressure(
      [this](unsigned ch) {
        if (ch < cores())
          cores_[ch]->block(&sim::CoreStats::dma_wait);  // a full DMA queue
        else if (fc_dma_block_)
          fc_dma_block_();
        else
          throw GuestFault("cluster DMA: queue overflow on the FC channel");
      },
      [this](unsigned ch, uint64_t cycle) {
        if (ch < cores())
          cores_[ch]->wake(cycle);
        else if (fc_dma_wake_)
          fc_dma_wake_(cycle);
      });
  dma_.set_on_activity([this] {
    if (current_ != nullptr) current_->request_stop();  // its lone run may now meet the DMA
    if (on_activity_) on_activity_();
  });
  eu_.set_external_clock([this] {
    if (on_activity_) on_activity_();
    return external_now();
  });
}

void Cluster::map_into_external(memory::AddressSpace& view, uint32_t latency) {
  view.map_ram_timed(kTcdmBase, kTcdmSize, tcdm_, 0, latency, "cluster L1", fc_port_);
  view.map_device(kTcdmBase + kTasOffset, kTcdmSize, tas_, latency, "cluster L1 test-and-set");
  view.map_device(kPeriphBase + kCtrlOffset, kCtrlSize, ctrl_, latency, "cluster control");
  view.map_device(kPeriphBase + kEuGlobalOffset, kEuGlobalSize, eu_.global_view(), latency,
                  "cluster event unit");
  view.map_device(kPeriphBase + kIcacheCtrlOffset, kIcacheCtrlSize, icache_ctrl_, latency,
                  "cluster icache control");
  view.map_device(kPeriphBase + kDmaFcOffset, kDmaWindowSize, dma_.fc_window(), latency, "cluster DMA (FC)");
}

uint64_t Cluster::external_now() const { return external_now_ ? std::max(now_, external_now_()) : now_; }

void Cluster::start_core(unsigned c, uint32_t pc) {
  sim::Core& core = *cores_[c];
  core.reset(pc);
  at_access_ &= ~(1u << c);
  cal_.remove(c);
  need_ |= 1u << c;
  core.sleep_until(external_now());  // the core was off until now; counted as sleep (clock-gated)
  powered_since_ = std::min(powered_since_, external_now());
  if (on_activity_) on_activity_();
}

bool Cluster::any_running() const {
  for (const auto& c : cores_)
    if (c->state() == sim::CoreState::kRunning) return true;
  return false;
}

uint64_t Cluster::next_ready() const {
  uint64_t t = UINT64_MAX;
  for (const auto& c : cores_)
    if (c->state() == sim::CoreState::kRunning) t = std::min(t, std::max(c->cycle(), now_));
  if (dma_.busy()) t = std::min(t, dma_.next_cycle(now_));
  return t;
}

std::string Cluster::describe(unsigned i) const {
  const sim::Core& c = *cores_[i];
  const char* state = "off";
  switch (c.state()) {
    case sim::CoreState::kRunning: state = "running"; break;
    case sim::CoreState::kSleeping: state = "asleep"; break;
    case sim::CoreState::kHalted: state = "halted"; break;
    case sim::CoreState::kOff: state = "off"; break;
  }
  std::string s = fmt::format("{}: {} at PC 0x{:08x}", c.name(), state, c.hart().pc);
  if (c.state() == sim::CoreState::kSleeping) s += ", " + eu_.describe_wait(i);
  return s;
}

void Cluster::check_halted(sim::Core& core) {
  if (core.state() != sim::CoreState::kHalted) [[likely]]
    return;
  if (halt_hook_) {
    halt_hook_(core);
    return;
  }
  throw GuestFault(fmt::format("ebreak at PC 0x{:08x} on core {} and no debugger is attached",
                                 core.hart().pc, core.name()));
}

// Runs core c alone (see run_until) and records whether it stopped in front of a data access.
// kAtAccess: the core starts in front of one (in at_access_, not in need_), and its round has taken
// it out of the calendar.
template <bool kAtAccess>
[[gnu::always_inline]] inline void Cluster::run_alone(unsigned c, uint64_t until, uint64_t access_limit) {
  sim::Core& core = *core_ptrs_[c];
  current_ = &core;
  const uint64_t at = kAtAccess ? core.run_from_access(until, access_limit) : core.run_to_access(until, access_limit);
  current_ = nullptr;
  const uint32_t bit = 1u << c;
  if (at != sim::Core::kNotAtAccess) [[likely]] {  // running, in front of an access: settle(c) in short
    if constexpr (!kAtAccess) {  // (a resumed lone run may have been filed by run_until's settle)
      at_access_ |= bit;
      need_ &= ~bit;
      cal_.remove(c);
    }
    cal_.insert(c, at, now_);  // (a core at an access is in the calendar)
    return;
  }
  at_access_ &= ~bit;
  if (core.state() == sim::CoreState::kHalted) [[unlikely]]
    check_halted(core);  // the debugger's halt hook, or a fault
  settle(c);
}

[[gnu::always_inline]] inline void Cluster::settle(unsigned c) {
  const uint32_t bit = 1u << c;
  cal_.remove(c);
  need_ &= ~bit;
  const sim::Core& core = *core_ptrs_[c];
  if (core.state() != sim::CoreState::kRunning) return;
  if (at_access_ & bit)
    cal_.insert(c, core.cycle(), now_);
  else
    need_ |= bit;
}

// The commit phase of a group of same-cycle accesses (3b below): losers stall a cycle, winners run
// alone through their access in core order. The members are out of the calendar (each is filed
// again here). False when stopped; a debug stop saves where, so that the next run_until goes on
// with the rest of the group without arbitrating it again (the calendar is rebuilt then).
[[gnu::always_inline]] inline bool Cluster::commit_group(uint32_t members, uint32_t losers, uint64_t first,
                                                        uint64_t until) {
  for (uint32_t r = members; r != 0; r &= r - 1) {
    unsigned c = static_cast<unsigned>(std::countr_zero(r));
    sim::Core& core = *core_ptrs_[c];
    if (losers & (1u << c)) {
      core.stall(1, &sim::CoreStats::tcdm_conflict);
      cal_.insert(c, core.cycle(), now_);
      continue;
    }
    run_alone<true>(c, until, first + 1);
    if (stop_) [[unlikely]] {
      if (!debug_stop_ || plain_stop_) return false;
      resume_.kind = Resume::kGroup;
      resume_.core = c;
      resume_.members = r & (r - 1);
      resume_.losers = losers;
      resume_.limit = first + 1;
      resume_.core_goes_on = debug_resumable_;
      return false;
    }
  }
  return true;
}

// Where run_until starts: the calendar and need_ from the cores' states (something outside may have
// changed them since the last run).
void Cluster::begin_run() {
  stop_ = false;
  debug_stop_ = false;
  plain_stop_ = false;
  cal_.clear();
  need_ = 0;
  for (unsigned c = 0; c < cores(); ++c) settle(c);
}

// After a debug stop, the interrupted step goes on first, so that the scheduler's decisions (and
// now_) are those of a run without the stop. False when stopped again.
bool Cluster::resume_interrupted(uint64_t until) {
  const Resume r = resume_;
  resume_.kind = Resume::kNone;
  if (r.kind != Resume::kNone && r.core_goes_on) {
    // The interrupted lone run goes on (up to the pause, if it is a lone round's: a group's member
    // runs to its next access, which the group's commit order needs).
    run_alone<false>(r.core, r.kind == Resume::kLone ? std::min(until, pause_at_) : until, r.limit);
    if (stop_) {
      if (debug_stop_ && !plain_stop_) {
        resume_ = r;
        resume_.core_goes_on = debug_resumable_;
      }
      return false;
    }
    if (r.kind == Resume::kLone && paused_in_lone_run(r.core, until, r.limit)) return false;
  }
  if (r.kind == Resume::kGroup) {
    cal_.remove_each(r.members);  // (commit_group files them again)
    if (!commit_group(r.members, r.losers, r.limit - 1, until)) return false;
  }
  return true;
}

// Step 1: every running core that is not already stopped in front of a data access (need_) runs
// alone up to its next one: what it executes before that touches only its own registers. A core
// woken during the round before joins here. Left in need_: running cores at or after `until` (not at
// an access), which only end the run. False when stopped.
[[gnu::always_inline]] inline bool Cluster::run_waiting_cores(uint64_t until) {
  for (uint32_t r = need_; r != 0; r &= r - 1) {
    const unsigned c = static_cast<unsigned>(std::countr_zero(r));
    sim::Core& core = *core_ptrs_[c];
    if (core.state() != sim::CoreState::kRunning) {
      need_ &= ~(1u << c);
      continue;
    }
    if (core.cycle() < now_) core.sleep_until(now_);  // woken for a cycle already under way
    if (core.cycle() < until) {
      run_alone<false>(c, until, 0);
      if (stop_) return false;
    }
  }
  return true;
}

// Step 2: from the calendar, the earliest access (`first`, by the cores in `tied`) and the next one
// after it (`second`): from the occupied-slot mask while every member is in the wheel, else by
// visiting the members.
[[gnu::always_inline]] inline Cluster::Round Cluster::Calendar::earliest(uint64_t now) const {
  Round r;
  if (far == 0) [[likely]] {
    if (occupied != 0) {
      const unsigned base = static_cast<unsigned>(now % kSlots);
      const uint64_t rot = std::rotr(occupied, static_cast<int>(base));
      const unsigned off = static_cast<unsigned>(std::countr_zero(rot));
      r.first = now + off;
      r.slot = (base + off) % kSlots;
      r.tied = slot[r.slot];
      const uint64_t rest = rot & (rot - 1);
      if (rest != 0) r.second = now + static_cast<unsigned>(std::countr_zero(rest));
    }
    return r;
  }
  for (uint32_t m = members; m != 0; m &= m - 1) r.first = std::min(r.first, at[std::countr_zero(m)]);
  for (uint32_t m = members; m != 0; m &= m - 1) {
    const unsigned c = static_cast<unsigned>(std::countr_zero(m));
    if (at[c] == r.first)
      r.tied |= 1u << c;
    else
      r.second = std::min(r.second, at[c]);
  }
  return r;
}

// The uncommon round: cores not at an access (at or after `until`), cores far ahead, a DMA transfer
// or an FC request. The DMA is one more requester: its next beat (or transfer end) is at r.dma_at;
// the FC's request (cluster/tcdm_port.hpp), if one is waiting, at r.ext_at. Settles what happens
// before the cores' earliest access, or makes those requesters part of its round (kRound); kPause
// when the earliest of them is at or after the pause (set_pause).
[[gnu::always_inline]] inline Cluster::Outcome Cluster::other_requesters(Round& r, uint64_t until) {
  const unsigned n = cores();
  const bool any = cal_.members != 0 || need_ != 0;
  if (need_ != 0) r.first = std::min(r.first, until);  // their cycles are >= until: the same decisions
  if (dma_.busy()) r.dma_at = dma_.next_cycle(now_);
  if (ext_.pending) r.ext_at = std::max(ext_.cycle, now_);
  if (!any && r.dma_at == UINT64_MAX && r.ext_at == UINT64_MAX) return Outcome::kEnd;  // nothing to advance
  if (std::min({r.first, r.dma_at, r.ext_at}) >= until) {
    now_ = until;
    return Outcome::kEnd;
  }
  if (std::min({r.first, r.dma_at, r.ext_at}) >= pause_at_) return Outcome::kPause;
  if (r.dma_at < std::min(r.first, r.ext_at)) {
    // No core reaches a bank before `first`: the DMA runs alone until then (or until a transfer
    // ends, whose event may wake a core).
    // (A pause due before then ends the DMA's run there too: its beats move one by one.)
    now_ = dma_.run_alone(std::max(now_, r.dma_at), std::min({r.first, until, r.ext_at, pause_at_}));
    return Outcome::kNext;
  }
  if (r.ext_at < r.first) {
    // The FC's request before any core's: it meets at most the DMA's beats of that cycle.
    now_ = r.ext_at;
    xbar_.post(ext_id_, ext_.bank);
    const uint32_t dma_posted = r.dma_at == now_ ? dma_.post(now_, xbar_, n) : 0;
    const uint32_t losers = dma_posted != 0 ? xbar_.arbitrate() : (xbar_.clear(), 0u);
    if (r.dma_at == now_) dma_.commit(now_, dma_posted, losers >> n);
    return external_won(losers) ? Outcome::kReturn : Outcome::kNext;
  }
  r.second = std::min({r.second, r.dma_at, r.ext_at});
  return Outcome::kRound;
}

// 3a. One core alone is earliest: no other access can meet its accesses in a bank until cycle
// r.second, so it runs on, accesses included, until its next access at or after r.second (or until
// someone is woken, which may bring an earlier access). False when stopped.
[[gnu::always_inline]] inline bool Cluster::lone_round(const Round& r, uint64_t until, uint64_t stop_at) {
  const unsigned c = static_cast<unsigned>(std::countr_zero(r.tied));
  // A pause before r.second ends the run there as well (pause_at_ > r.first here); the run goes on
  // as the interrupted lone run of a debug stop does when run_until is called again.
  run_alone<true>(c, stop_at, r.second);
  if (!stop_) [[likely]]
    return stop_at == until || !paused_in_lone_run(c, until, r.second);
  if (debug_stop_ && !plain_stop_) {
    resume_.kind = Resume::kLone;
    resume_.core = c;
    resume_.limit = r.second;
    resume_.core_goes_on = debug_resumable_;
  }
  return false;
}

// After a lone run bounded by the pause (lone_round, resume_interrupted): whether it stopped there,
// and not for another reason (a core it woke, a stop, a sleep, its access at or after `limit`).
// Then run_until returns, and goes on with that run when called again (resume_).
bool Cluster::paused_in_lone_run(unsigned c, uint64_t until, uint64_t limit) {
  if (pause_at_ >= until) return false;
  const sim::Core& core = *core_ptrs_[c];
  if (core.state() != sim::CoreState::kRunning || (at_access_ & (1u << c)) || core.cycle() < pause_at_ ||
      core.stop_requested())
    return false;
  resume_ = Resume{Resume::kLone, c, 0, 0, limit, true};
  paused_ = true;
  return true;
}

// 3b, phase 1: the L1 requests of the round's cores (each core's bank in bank_of_core_). Returns
// the cores that request L1; `shared_banks`: the banks that two of them or more want.
[[gnu::always_inline]] inline uint32_t Cluster::post_core_requests(uint32_t tied, uint32_t& shared_banks) {
  uint32_t requested = 0, banks = 0, shared = 0;
  for (uint32_t m = tied; m != 0; m &= m - 1) {
    const unsigned c = static_cast<unsigned>(std::countr_zero(m));
    const uint32_t addr = core_ptrs_[c]->pending_access_addr();
    if (addr - kTcdmBase < kTcdmSize || addr - kTcdmAlias < kTcdmSize) {
      const unsigned b = TcdmInterconnect::bank_of(addr);
      const uint32_t bank_bit = 1u << b;
      bank_of_core_[c] = static_cast<uint8_t>(b);
      shared |= banks & bank_bit;
      banks |= bank_bit;
      requested |= 1u << c;
    }
  }
  shared_banks = shared;
  return requested;
}

// 3b with another requester (the DMA or the FC) or two cores in one bank: the interconnect's phases.
// Post the requests, arbitrate (losers retry next cycle), commit the DMA's beats, then the cores'
// accesses in core order. Without another requester, only the cores of the banks two of them want
// are posted: a bank with one requester grants it, as grant_distinct does. Returns false when
// run_until must return (a stop in the group, or the FC's request granted: the grant stands either
// way).
[[gnu::always_inline]] inline bool Cluster::arbitrated_round(const Round& r, uint32_t requested, uint32_t shared_banks,
                                                 uint64_t until) {
  const unsigned n = cores();
  const uint32_t dma_posted = r.dma_at == r.first ? dma_.post(now_, xbar_, n) : 0;
  const bool ext_here = r.ext_at == r.first;
  const bool others = dma_posted != 0 || ext_here;  // requesters besides the cores
  uint32_t losers = 0;
  if (!others) {
    uint32_t contested = 0;
    for (uint32_t m = requested; m != 0; m &= m - 1) {
      const unsigned c = static_cast<unsigned>(std::countr_zero(m));
      if (shared_banks & (1u << bank_of_core_[c])) {
        xbar_.post(c, bank_of_core_[c]);
        contested |= 1u << c;
      }
    }
    if (const uint32_t alone = requested & ~contested; alone != 0 && (requested & (requested - 1)) != 0)
      xbar_.grant_distinct(alone, bank_of_core_);  // (a single requester is not arbitrated)
    if (contested != 0) losers = xbar_.arbitrate();
  } else {
    for (uint32_t m = requested; m != 0; m &= m - 1) {
      const unsigned c = static_cast<unsigned>(std::countr_zero(m));
      xbar_.post(c, bank_of_core_[c]);
    }
    if (ext_here) xbar_.post(ext_id_, ext_.bank);
    losers = ((requested & (requested - 1)) != 0 || (requested != 0 && others) || (ext_here && dma_posted != 0))
                 ? xbar_.arbitrate()
                 : (xbar_.clear(), 0u);
  }
  if (r.dma_at == r.first) dma_.commit(now_, dma_posted, losers >> n);
  const bool granted = ext_here && external_won(losers);
  return commit_group(r.tied, losers, r.first, until) && !granted;
}

// 3b. Several cores issue an access in the same cycle: the interconnect's phases. A winner's commit
// is a run alone that executes its access (issued this cycle, before now + 1) and stops in front of
// its next one, which issues in a later cycle. The common cycle, cores alone in different banks, is
// granted without posting (the general path grants such a cycle the same way; folding this one into
// it costs 0.6%). False when run_until must return.
[[gnu::always_inline]] inline bool Cluster::group_round(const Round& r, bool cores_only, uint64_t until) {
  uint32_t shared_banks = 0;
  const uint32_t requested = post_core_requests(r.tied, shared_banks);
  if (cores_only && shared_banks == 0) [[likely]] {
    if ((requested & (requested - 1)) != 0) xbar_.grant_distinct(requested, bank_of_core_);  // else: not arbitrated
    return commit_group(r.tied, 0, r.first, until);
  }
  return arbitrated_round(r, requested, shared_banks, until);
}

// The scheduler (see cluster.hpp): rounds until `until` or a stop. Each round runs the cores not at
// an access (step 1), finds the earliest access (step 2) and lets its cores go (3a alone, 3b as a
// group), with the DMA and the FC as further requesters in the uncommon round.
uint64_t Cluster::run_until(uint64_t until) {
  if (functional_) [[unlikely]]
    return run_functional(until);
  begin_run();
  paused_ = false;
  const uint64_t stop_at = std::min(until, pause_at_);  // the common round's one test: the end or the pause
  if (!resume_interrupted(until)) return now_;
  while (!stop_) {
    if (!run_waiting_cores(until)) return now_;
    Round r = cal_.earliest(now_);
    if ((need_ | cal_.far) == 0 && !ext_.pending && !dma_.busy()) [[likely]] {
      // The common round: only cores at accesses, all within the calendar's wheel (r.slot is
      // first's), no DMA transfer and no FC request (r.dma_at and r.ext_at stay UINT64_MAX). Its own
      // copy of the round's steps, with those terms known.
      if (r.first >= stop_at) [[unlikely]] {
        if (r.first < until) {  // the pause
          paused_ = true;
          return now_;
        }
        if (cal_.members != 0) now_ = until;  // (first is UINT64_MAX when the calendar is empty)
        break;
      }
      now_ = r.first;
      cal_.take_slot(r.slot);  // the cores of `first` leave the calendar; their runs file them again
      if ((r.tied & (r.tied - 1)) == 0) {
        if (!lone_round(r, until, stop_at)) return now_;
      } else if (!group_round(r, true, until)) {
        return now_;
      }
      continue;
    }
    const Outcome o = other_requesters(r, until);
    if (o == Outcome::kEnd) break;
    if (o == Outcome::kReturn) return now_;
    if (o == Outcome::kNext) continue;
    if (o == Outcome::kPause) {
      paused_ = true;
      return now_;
    }
    now_ = r.first;
    // The cores of `first` leave the calendar; their runs (or stalls) file them again.
    if (r.slot != Calendar::kSlots) [[likely]]
      cal_.take_slot(r.slot);
    else
      cal_.remove_each(r.tied);
    if ((r.tied & (r.tied - 1)) == 0 && r.dma_at != r.first && r.ext_at != r.first) {
      if (!lone_round(r, until, stop_at)) return now_;
      continue;
    }
    if (!group_round(r, false, until)) return now_;
  }
  return now_;
}

}  // namespace gap8::cluster
