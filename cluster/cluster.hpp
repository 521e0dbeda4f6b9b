// The GAP8 cluster: 8 RI5CY cores, the 64 KB TCDM behind the logarithmic interconnect, the event
// unit, the cluster control unit, and the cycle scheduler that runs them.
//
// Addresses: the GAP SDK's archi headers. Each core has its own view (its demux window and alias at 0x0
// are its own); the SoC (sim/soc/gap8_soc.cpp) adds the SoC side (L2, peripherals) to each view and
// maps the cluster into the FC's view.
//
// The scheduler: every running core first runs alone up to its next data access (the instructions
// before it touch only the core's own registers, so they cannot interact with another core). Then
// the cores whose access issues earliest, all in the same cycle, go through the interconnect's fixed
// phases: each posts its TCDM request (if the access is to L1), the banks arbitrate, losers stall a
// cycle and retry, and the rest execute their access in core order. So every data access of every
// core happens in global cycle order, as a cycle-by-cycle loop would order them, but the host only
// does the cross-core work once per access instead of once per core per cycle. Cores that sleep are
// not visited. One shared state is touched outside data accesses: the shared instruction cache.
// Its lookups carry the fetching core's cycle (a refill is ready at that cycle + penalty, and the
// LRU ages lines by the cycle of their last lookup, so hits in any order leave the same state), but
// a core running ahead misses and fills lines before a core that is behind in time looks them up,
// so refills and their waits can differ slightly from a strictly cycle-ordered model (seen: 1% of
// the TCDM-conflict cycles of the 8-core benchmark).
#pragma once

#include <array>
#include <functional>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cluster/cluster_ctrl.hpp"
#include "cluster/event_unit.hpp"
#include "cluster/tcdm_interconnect.hpp"
#include "cluster/tcdm_port.hpp"
#include "dma/mchan.hpp"
#include "memory/address_space.hpp"
#include "memory/icache.hpp"
#include "memory/ram.hpp"
#include "memory/test_and_set.hpp"
#include "sim/core/core.hpp"
#include "sim/core/decode_cache.hpp"

namespace gap8::cluster {

inline constexpr uint32_t kTcdmBase = 0x10000000, kTcdmSize = 64 * 1024;
inline constexpr uint32_t kTcdmAlias = 0x00000000;
inline constexpr uint32_t kTasOffset = 0x00100000;  ///< test-and-set alias: +1 MB (ARCHI_L1_TAS_BIT 20)
inline constexpr uint32_t kPeriphBase = 0x10200000, kPeriphAlias = 0x00200000;
inline constexpr uint32_t kCtrlOffset = 0x0000, kCtrlSize = 0x400;
inline constexpr uint32_t kEuGlobalOffset = 0x0800, kEuGlobalSize = 0x800;
inline constexpr uint32_t kIcacheCtrlOffset = 0x1400, kIcacheCtrlSize = 0x400;
inline constexpr uint32_t kDemuxOffset = 0x4000;  ///< 0x10204000 / 0x00204000: per-core window
inline constexpr uint32_t kEuDemuxSize = 0x400;
inline constexpr uint32_t kDmaDemuxOffset = 0x4400, kDmaFcOffset = 0x1800, kDmaWindowSize = 0x400;
inline constexpr unsigned kClusterId = 0;

struct ClusterConfig {
  unsigned cores = 8;
  uint32_t tcdm_latency = 1;   ///< cycles (1 + load-use; PULP-Dronet V2 paper: 0-wait-state TCDM)
  uint32_t periph_latency = 1; ///< cluster peripherals (event unit, control) [U]
  uint32_t wakeup_latency = 8; ///< event to first instruction (GVSoC eu_v3_impl.cpp: 6 + 2)
  memory::ICacheConfig icache;  ///< the shared instruction cache (memory/icache.hpp defaults)
  dma::MchanConfig dma;         ///< the cluster DMA (dma/mchan.hpp)
};

class Cluster {
 public:
  Cluster(const ClusterConfig& config, const isa::Decoder& decoder, const sim::TimingParams& timing);
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  unsigned cores() const { return static_cast<unsigned>(cores_.size()); }
  sim::Core& core(unsigned i) { return *cores_[i]; }
  memory::AddressSpace& view(unsigned i) { return *views_[i]; }
  memory::Ram& tcdm() { return tcdm_; }
  EventUnit& event_unit() { return eu_; }
  TcdmInterconnect& interconnect() { return xbar_; }
  /// Accesses of core c to TCDM bank b (every access, contended or not).
  uint64_t bank_accesses(unsigned c, unsigned b) const { return bank_accesses_[c][b]; }
  ClusterCtrl& ctrl() { return ctrl_; }
  memory::ICache& icache() { return icache_; }
  dma::Mchan& dma() { return dma_; }
  /// The cluster DMA's view of the world outside the cluster (the SoC maps L2 into it).
  memory::AddressSpace& dma_view() { return dma_view_; }
  /// The FC's side of the DMA: an FC-queued transfer ended at cluster cycle `cycle` (notify, with
  /// the event: 8 for ELE, 9 for ILE), the
  /// FC's command store is back-pressured (block), or may be replayed at cluster cycle `cycle`.
  void set_fc_dma(std::function<void(uint64_t, unsigned)> notify, std::function<void()> block,
                  std::function<void(uint64_t)> wake) {
    fc_dma_notify_ = std::move(notify);
    fc_dma_block_ = std::move(block);
    fc_dma_wake_ = std::move(wake);
  }

  /// Maps L1, its test-and-set alias and the cluster peripherals (global view) into an outside
  /// master's view (the FC).
  void map_into_external(memory::AddressSpace& view, uint32_t latency);

  /// Current cluster cycle.
  uint64_t now() const { return now_; }
  /// The cluster's time as a master outside it sees an access the cluster makes: the clock of the
  /// core running alone if one is (a lone run goes on through its accesses past now(), which only
  /// moves at scheduling points), else now().
  uint64_t activity_now() const { return current_ != nullptr ? std::max(now_, current_->cycle()) : now_; }
  /// The cluster cycle at which the first core was started (the cluster powered on), or UINT64_MAX.
  uint64_t powered_since() const { return powered_since_; }
  /// Runs until cycle `until` or until stop() is called. Returns the cycle reached.
  uint64_t run_until(uint64_t until);
  /// A pause: run_until returns (paused() true) in front of its first round at or after `cycle`,
  /// between two rounds, so that calling it again with the same `until` goes on exactly. UINT64_MAX:
  /// none. For the power waveform's samples (Gap8Soc::set_sampler).
  void set_pause(uint64_t cycle) { pause_at_ = cycle; }
  bool paused() const { return paused_; }
  /// The functional mode (cluster/functional.cpp): no interconnect, no cycle-ordered accesses; each
  /// running core runs alone up to its next sleep or a quantum, and the DMA moves a transfer's data
  /// when it is queued. Called once, before the program runs; run_until then schedules that way.
  void enter_functional_mode();
  bool functional() const { return functional_; }
  /// Makes run_until() return soon: the core running alone stops after its current instruction.
  void stop() {
    stop_ = true;
    plain_stop_ = true;
    if (current_ != nullptr) current_->request_stop();
  }
  /// Whether the last run_until was also stopped for a reason other than the debugger (stop()): a
  /// plain run returns there too, so a debug stop at the same point keeps no resume state.
  bool plain_stopped() const { return plain_stop_; }
  /// The debugger's stop: run_until returns at its next point where calling it again with the same
  /// `until` continues exactly (never inside a group of same-cycle accesses).
  /// `resumable`: the core that asks had no other reason to stop after this instruction (so the
  /// interrupted lone run goes on when run_until is called again).
  void debug_stop(bool resumable) {
    if (!debug_stop_) debug_resumable_ = resumable;
    debug_stop_ = true;
    stop_ = true;  // the scheduler's one test after each lone run; debug_stop_ tells the two apart
  }
  /// With a hook, a core that executes ebreak calls it instead of ending the run with a fault.
  void set_halt_hook(std::function<void(sim::Core&)> f) { halt_hook_ = std::move(f); }
  /// True while some core is running (not sleeping, halted or off).
  bool any_running() const;
  /// The cycle at which the cluster must be re-run when nothing else happens: the earliest
  /// running core's clock or the DMA's next step, or UINT64_MAX when every core sleeps or is off
  /// and the DMA is idle.
  uint64_t next_ready() const;

  /// True while the cluster can contend with an outside access to L1: a core runs or the DMA moves.
  bool busy() const { return any_running() || dma_.busy(); }
  /// The FC's requests to the TCDM interconnect (cluster/tcdm_port.hpp): the current outside time
  /// in cluster cycles; post a request for bank `bank` at cycle `cycle` (>= now()); whether one is
  /// waiting and the cycle it asks now; the grant, taken once: the cycle first asked and the cycle
  /// granted (false while none is granted).
  uint64_t external_cycle_now() const { return external_now_ ? external_now_() : now_; }
  void post_external(uint64_t cycle, unsigned bank) {
    ext_ = {true, false, cycle, cycle, bank, 0};
  }
  bool external_pending() const { return ext_.pending; }
  uint64_t external_cycle() const { return ext_.cycle; }
  bool take_external_grant(uint64_t& asked, uint64_t& granted) {
    if (!ext_.granted) return false;
    ext_.granted = false;
    asked = ext_.asked;
    granted = ext_.grant;
    return true;
  }
  TcdmPort& fc_port() { return fc_port_; }

  /// A core's state in one line, for deadlock reports.
  std::string describe(unsigned core) const;


  /// The time of masters outside the cluster, in cluster cycles (the FC's clock, converted): cores
  /// started or woken by the FC begin at that time.
  void set_external_clock(std::function<uint64_t()> now) { external_now_ = std::move(now); }
  /// Called when an outside master starts or wakes cluster cores, so that it can yield to them.
  void set_on_activity(std::function<void()> f) { on_activity_ = std::move(f); }

 private:
  uint64_t external_now() const;
  template <bool kAtAccess>
  void run_alone(unsigned c, uint64_t until, uint64_t access_limit);
  void check_halted(sim::Core& core);
  bool commit_group(uint32_t members, uint32_t losers, uint64_t first, uint64_t until);
  void start_core(unsigned c, uint32_t pc);
  uint64_t run_functional(uint64_t until);

  // The pieces of run_until (cluster.cpp), in the order a round takes them.
  static constexpr unsigned kCalendarSlots = 64;
  /// A round: the earliest access and the requesters it meets.
  struct Round {
    uint64_t first = UINT64_MAX;   ///< the cycle of the earliest access
    uint64_t second = UINT64_MAX;  ///< the earliest access (or DMA beat, FC request) after it
    uint32_t tied = 0;             ///< the cores whose access issues at `first`
    unsigned slot = kCalendarSlots;  ///< the calendar slot of `first` (kCalendarSlots: found by visiting)
    uint64_t dma_at = UINT64_MAX;  ///< the DMA's next beat or transfer end, if it is busy
    uint64_t ext_at = UINT64_MAX;  ///< the FC's request, if one waits
  };
  /// What the uncommon round settles: the run ends, run_until returns, the next round, this round
  /// goes on with the DMA and the FC in it, or the run pauses (set_pause).
  enum class Outcome : uint8_t { kEnd, kReturn, kNext, kRound, kPause };
  void begin_run();
  bool resume_interrupted(uint64_t until);
  bool paused_in_lone_run(unsigned c, uint64_t until, uint64_t limit);
  bool run_waiting_cores(uint64_t until);
  Outcome other_requesters(Round& r, uint64_t until);
  bool lone_round(const Round& r, uint64_t until, uint64_t stop_at);
  uint32_t post_core_requests(uint32_t tied, uint32_t& shared_banks);
  bool group_round(const Round& r, bool cores_only, uint64_t until);
  bool arbitrated_round(const Round& r, uint32_t requested, uint32_t shared_banks, uint64_t until);

  ClusterConfig config_;
  memory::Ram tcdm_{"cluster TCDM", kTcdmSize};
  sim::DecodeCache tcdm_code_{tcdm_};
  memory::TestAndSet tas_{tcdm_};
  std::vector<std::unique_ptr<memory::AddressSpace>> views_;
  std::vector<std::unique_ptr<sim::Core>> cores_;
  std::array<sim::Core*, ClusterCtrl::kCores> core_ptrs_{};  ///< cores_ without the indirection
  EventUnit eu_;
  ClusterCtrl ctrl_;
  memory::ICache icache_;
  memory::ICacheCtrl icache_ctrl_{icache_};
  memory::AddressSpace dma_view_{"cluster DMA"};
  dma::Mchan dma_;
  TcdmInterconnect xbar_;
  unsigned ext_id_;  ///< the FC's requester number in xbar_ (after the cores and the DMA's ports)
  struct External {
    bool pending = false, granted = false;
    uint64_t asked = 0;  ///< the cycle of the access
    uint64_t cycle = 0;  ///< the cycle it requests (again, after a lost arbitration)
    unsigned bank = 0;
    uint64_t grant = 0;  ///< the cycle it was granted
  } ext_;
  TcdmPort fc_port_{*this, tcdm_};
  /// The arbitration of now_ with the FC's request: granted (run_until then returns, and the SoC
  /// replays the FC's access), or lost (it asks again the next cycle).
  bool external_won(uint32_t losers) {
    if (losers & (1u << ext_id_)) {
      ext_.cycle = now_ + 1;
      return false;
    }
    ext_.pending = false;
    ext_.granted = true;
    ext_.grant = now_;
    return true;
  }
  std::function<void(uint64_t, unsigned)> fc_dma_notify_;  ///< (cluster cycle, event 8 or 9)
  std::function<void()> fc_dma_block_;
  std::function<void(uint64_t)> fc_dma_wake_;
  uint64_t now_ = 0;
  uint64_t powered_since_ = UINT64_MAX;
  bool functional_ = false;
  bool stop_ = false;
  bool debug_stop_ = false;
  uint64_t pause_at_ = UINT64_MAX;
  bool paused_ = false;
  bool plain_stop_ = false;  ///< stop() was called during this run_until
  bool debug_resumable_ = false;
  // Where a debug stop interrupted run_until: a lone run (3a), or the commit of a group (3b: the
  // interrupted winner, then the members after it, with the arbitration's losers). A stop in step 1
  // needs nothing: runs there end in front of an access, so restarting step 1 is the same.
  struct Resume {
    enum Kind : uint8_t { kNone, kLone, kGroup } kind = kNone;
    unsigned core = 0;
    uint32_t members = 0, losers = 0;
    uint64_t limit = 0;
    bool core_goes_on = false;  ///< the interrupted core's run continues (else it had ended there)
  };
  Resume resume_;
  std::function<void(sim::Core&)> halt_hook_;
  uint32_t at_access_ = 0;  ///< cores stopped in front of their next data access
  // The scheduler's calendar of those accesses (valid during run_until, rebuilt when it starts): core
  // c, at an access issuing at cycle t, sits in slot t % kSlots while t < now_ + kSlots (always the
  // case but for long stalls: then in `far`). The earliest access and the next one after it are
  // found from the occupied-slot mask, not by visiting every core.
  struct Calendar {
    static constexpr unsigned kSlots = kCalendarSlots;
    std::array<uint32_t, kSlots> slot{};
    uint64_t occupied = 0;  ///< bit s: slot s holds a core
    uint32_t members = 0, far = 0;
    std::array<uint64_t, ClusterCtrl::kCores> at{};  ///< each member's access cycle
    void insert(unsigned c, uint64_t t, uint64_t now) {
      at[c] = t;
      members |= 1u << c;
      if (t - now >= kSlots) {
        far |= 1u << c;
        return;
      }
      slot[t % kSlots] |= 1u << c;
      occupied |= uint64_t{1} << (t % kSlots);
    }
    void remove(unsigned c) {
      const uint32_t bit = 1u << c;
      if (!(members & bit)) return;
      members &= ~bit;
      if (far & bit) {
        far &= ~bit;
        return;
      }
      const unsigned s = static_cast<unsigned>(at[c] % kSlots);
      if ((slot[s] &= ~bit) == 0) occupied &= ~(uint64_t{1} << s);
    }
    /// Takes each of `cores` out of the calendar (those that are in it).
    void remove_each(uint32_t cores) {
      for (uint32_t m = cores; m != 0; m &= m - 1) remove(static_cast<unsigned>(__builtin_ctz(m)));
    }
    /// Takes every core filed in slot s out of the calendar (a round's earliest cores, which the
    /// round then runs and files again with insert()).
    void take_slot(unsigned s) {
      members &= ~slot[s];
      slot[s] = 0;
      occupied &= ~(uint64_t{1} << s);
    }
    /// The round's earliest access and the one after it (no DMA or FC terms).
    Round earliest(uint64_t now) const;
    void clear() {
      for (uint64_t o = occupied; o != 0; o &= o - 1) slot[static_cast<unsigned>(__builtin_ctzll(o))] = 0;
      occupied = 0;
      members = far = 0;
    }
  };
  Calendar cal_;
  std::array<uint8_t, TcdmInterconnect::kMaxRequesters> bank_of_core_{};  ///< 3b: each tied core's bank
  uint32_t need_ = 0;  ///< running cores not at an access (step 1 runs them), during run_until
  /// Puts core c where its state says after a run: in the calendar (at an access), in need_ (running
  /// otherwise) or nowhere (asleep, halted, off).
  void settle(unsigned c);
  sim::Core* current_ = nullptr;  ///< the core running alone, if any
  std::array<std::array<uint64_t, TcdmInterconnect::kBanks>, ClusterCtrl::kCores> bank_accesses_{};
  std::function<uint64_t()> external_now_;
  std::function<void()> on_activity_;
};

}  // namespace gap8::cluster
