// The profiler: every simulated cycle of every core attributed to a region (marked by the program,
// sim/profile/region_device.hpp) or to an ELF function, split by cause.
//
// It is an observer and changes no simulated cycle. Regions cost nothing per instruction: at each
// REGION_BEGIN and REGION_END it snapshots the statistics of every core (sim::CoreStats, whose
// buckets add up to the core's cycles), and a region's figures are the differences. A core that
// sleeps at that moment has not yet been charged its sleep (cores count sleep when they wake), so the
// snapshot adds the sleep up to the marker's time. The timeline's sleep periods come from the cores'
// sleep hooks (sim::Core::set_sleep_hook), called when a core's clock jumps over a sleep, so they
// cost nothing per instruction either. Function attribution needs to see each instruction: it uses
// the traced instantiation of the core loop (sim/observer.hpp), so only runs that ask for it pay
// for it.
//
// Clocks: a region's `cycles` are counted on the clock of the core that marked it (its owner). Other
// cores of the same domain are snapshot at the owner's time, within the length of one of their
// instructions; cores of the other domain are within one sync quantum (SocConfig::sync_quantum_ps).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/core/core.hpp"
#include "sim/observer.hpp"
#include "sim/profile/activity.hpp"
#include "sim/profile/frames.hpp"
#include "sim/profile/region_device.hpp"
#include "sim/soc/domain_clock.hpp"

namespace gap8::soc {
class Gap8Soc;
}
namespace gap8::sim {
struct Symbol;
class SymbolTable;
}  // namespace gap8::sim

namespace gap8::profile {

/// A core's cycles by cause. exec (= instructions: one issue cycle each) plus the stall buckets
/// add up to cycles(). Mapping from sim::CoreStats: misaligned, memory (L2 and peripheral
/// latency), event_wait (p.elw overhead), dma_wait (asleep waiting for a DMA transfer: an event
/// wait on the DMA events only, or a store held by a full DMA queue), sleep (wfi, other event and
/// barrier waits).
struct Breakdown {
  uint64_t exec = 0, load_use = 0, branch = 0, jump = 0, multicycle = 0, misaligned = 0,
           tcdm_conflict = 0, icache_miss = 0, memory = 0, event_wait = 0, dma_wait = 0, sleep = 0;
  uint64_t loads = 0, stores = 0;

  static Breakdown of(const sim::CoreStats& s);
  uint64_t cycles() const;
  uint64_t instructions() const { return exec; }
  uint64_t active() const { return cycles() - sleep - dma_wait - event_wait; }
  Breakdown& operator+=(const Breakdown& o);
  Breakdown operator-(const Breakdown& o) const;
};

/// The cycle buckets in report order, with their report names.
struct BucketField {
  const char* name;
  uint64_t Breakdown::*field;
};
extern const std::array<BucketField, 12> kBuckets;

/// DMA bytes per direction (the cluster DMA's, queued); the bytes both engines move over time
/// (dma_bins(): the cluster DMA and the micro-DMA, per direction) and, with --timeline, every
/// transfer of the cluster DMA (track "DMA 0") and the micro-DMA (track "DMA 1"): the profiler
/// connects to both engines' observers when it is built.
struct DmaBytes {
  uint64_t l2_to_l1 = 0, l1_to_l2 = 0;
};

struct CoreInfo {
  std::string name;     ///< "FC", "CL0".."CL7"
  bool cluster = false;
  const soc::DomainClock* clock = nullptr;  ///< its domain's clock (cycles to ps, frequency changes included)
};

/// A region aggregated over all its executions (a layer run 3 times: calls = 3).
struct RegionStats {
  std::string name;
  std::string parent;   ///< the enclosing region on the owner's stack, "" at top level
  int owner = 0;        ///< the core that marked it (index into Profiler::cores())
  unsigned depth = 0;
  uint64_t calls = 0;
  uint64_t cycles = 0;  ///< on the owner's clock, summed over calls
  uint64_t macs = 0;
  std::vector<Breakdown> cores;  ///< per core, summed over calls
  DmaBytes dma;
};

struct FunctionStats {
  std::string name;
  uint64_t calls = 0, instructions = 0, exclusive = 0, inclusive = 0;
};

struct TimelineEvent {
  int core = 0;          ///< track: core index, or -1 - engine for a DMA engine
  std::string name, category;  ///< category: "region", "sleep", "dma"
  uint64_t start_ps = 0, end_ps = 0;
};

struct ProfilerOptions {
  bool functions = false;  ///< attribute cycles to ELF functions (per retired instruction or run of them)
  bool timeline = false;   ///< record the events of --timeline (sleep periods from the sleep hooks)
};

class Profiler final : public RegionListener, public sim::RetireObserver, public sim::BlockObserver {
 public:
  Profiler(soc::Gap8Soc& soc, ProfilerOptions options);
  Profiler(const Profiler&) = delete;
  Profiler& operator=(const Profiler&) = delete;
  ~Profiler() override;

  /// True when the profiler must see the retired instructions: install it as the cores' observer,
  /// of every instruction (the traced loop, with a tracer or the GDB server) or, alone, of their runs
  /// (attach_blocks: the fast loop's superblocks, which then end at every symbol's start and end).
  bool wants_retire() const { return options_.functions; }
  void attach_blocks();

  /// DMA hook: a function that returns the DMA bytes moved so far (snapshot at region markers).
  void set_dma_counters(std::function<DmaBytes()> f) { dma_counters_ = std::move(f); }
  /// DMA hook: one transfer, for the timeline (engine 0..n, times in ps).
  void dma_transfer(unsigned engine, uint64_t start_ps, uint64_t end_ps, const std::string& what);
  /// DMA hook: one transfer's bytes over time (series: DmaSeries).
  void dma_bytes(DmaSeries series, uint64_t start_ps, uint64_t end_ps, uint64_t bytes) {
    dma_bins_.add(series, start_ps, end_ps, bytes);
  }

  void region_begin(int core_index, const std::string& name, uint64_t macs) override;
  void region_end(int core_index, const std::string& name) override;
  void retire(const sim::Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) override;
  void retire_block(const sim::Core& core, uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc,
                    uint64_t count) override;

  /// After the run: closes regions left open (listed in warnings()) and takes the final snapshot.
  void finish();

  const std::vector<CoreInfo>& cores() const { return info_; }
  /// Regions in the order they were first entered.
  const std::vector<RegionStats>& regions() const { return regions_; }
  const RegionStats* region(const std::string& name) const;
  /// The whole run, per core.
  const std::vector<Breakdown>& total() const { return total_; }
  /// Sum of the MACs of top-level regions.
  uint64_t total_macs() const;
  /// Per core, by exclusive cycles (largest first); empty unless options.functions.
  std::vector<FunctionStats> functions(unsigned core) const;
  const std::vector<TimelineEvent>& timeline() const { return events_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  uint64_t end_ps() const { return end_ps_; }
  /// The bytes the DMA engines moved per time bin, extended to end_ps() by finish().
  const ByteBins& dma_bins() const { return dma_bins_; }
  /// Executions of top-level regions in the order they ended: the first kMaxSpans of them.
  static constexpr size_t kMaxSpans = 10'000;
  const std::vector<RegionSpan>& spans() const { return spans_; }
  uint64_t spans_dropped() const { return spans_dropped_; }
  /// The frame loop of a program that marks "frame" regions (sim/profile/frames.hpp): the
  /// profiler feeds it the regions, the CPI's frames and the UART's transfers.
  const FrameLoop& frame_loop() const { return frames_; }

 private:
  struct Open {
    std::string name;
    uint64_t macs = 0;
    uint64_t start_ps = 0;
    uint64_t start_cycle = 0;
    std::vector<Breakdown> snap;
    DmaBytes dma;
  };
  struct Frame {
    const sim::Symbol* fn;
    bool tail = false;  ///< entered by a tail call: it returns to its caller's caller
    bool trap = false;  ///< entered by a trap (an interrupt or an exception): mret leaves it
  };
  struct FnCounters {
    uint64_t calls = 0, instructions = 0, exclusive = 0, inclusive = 0;
    unsigned active = 0;       ///< frames of this function on the stack (recursion)
    uint64_t outer_entry = 0;  ///< core cycles when the outermost frame was entered
  };
  struct CoreTrack {
    uint64_t last_cycles = 0;  ///< stats cycles at the previous retire
    uint64_t last_instret = 0; ///< the core's retired count then
    uint64_t last_sleep = 0;   ///< sleep + dma_wait cycles the timeline has recorded
    size_t sleep_event = SIZE_MAX;  ///< index in events_ of the core's last sleep period
    bool started = false;
    const sim::Symbol* cur = nullptr;
    FnCounters* cur_counters = nullptr;  ///< fns[cur] (the map's nodes stay where they are)
    uint32_t lo = 0, hi = 0;   ///< address range [lo, hi) of cur (empty: the first retire looks it up)
    uint32_t next_pc = 0;      ///< where the last retired instruction went on (its npc)
    std::vector<Frame> stack;
    std::unordered_map<const sim::Symbol*, FnCounters> fns;
  };

  const sim::Core& core(unsigned i) const { return *cores_[i]; }
  /// The track of core c (cores_[i]'s is tracks_[i]), by its hart ID: {cluster id at bits 10:5,
  /// core id at 3:0}, the FC's cluster id 32 (the cluster cores alternate from one run to the next).
  static unsigned hart_key(uint32_t hartid) { return ((hartid >> 5) & 32u) | (hartid & 15u); }
  CoreTrack& track_of(const sim::Core& c) { return tracks_[track_index_[hart_key(c.hart().hartid)]]; }
  uint64_t now_ps(int core_index) const;
  std::vector<Breakdown> snapshot(uint64_t t_ps) const;
  DmaBytes dma_now() const { return dma_counters_ ? dma_counters_() : DmaBytes{}; }
  void close(int core_index, uint64_t t_ps);
  /// The function pc lies in, for a pc outside t's current range [lo, hi): t.cur, its counters
  /// and range follow it.
  const sim::Symbol* function_at(CoreTrack& t, uint32_t pc);
  void enter(CoreTrack& t, const sim::Symbol* fn, uint64_t now, bool tail = false, bool trap = false);
  void leave_trap(CoreTrack& t, uint64_t now);
  Frame pop_frame(CoreTrack& t, uint64_t now);
  void leave(CoreTrack& t, uint64_t now);
  void account(const sim::Core& c, uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc);
  void sleep_event(int core_index, uint64_t start_cycle, uint64_t end_cycle);

  soc::Gap8Soc& soc_;
  ProfilerOptions options_;
  const sim::SymbolTable& symbols_;
  std::vector<sim::Core*> cores_;  ///< FC, CL0..CL7 (the profiler installs their sleep hooks)
  std::vector<CoreInfo> info_;
  std::vector<std::vector<Open>> stacks_;
  std::vector<RegionStats> regions_;
  std::map<std::string, size_t> by_name_;
  std::vector<Breakdown> total_;
  std::vector<CoreTrack> tracks_;
  std::array<uint8_t, 64> track_index_{};  ///< by hart_key
  std::vector<sim::DecodeCache*> block_caches_;  ///< attach_blocks: the caches given boundaries
  std::vector<TimelineEvent> events_;
  std::vector<std::string> warnings_;
  std::function<DmaBytes()> dma_counters_;
  ByteBins dma_bins_{kDmaSeries};
  std::vector<RegionSpan> spans_;
  uint64_t spans_dropped_ = 0;
  FrameLoop frames_;
  uint64_t end_ps_ = 0;
  bool finished_ = false;
};

}  // namespace gap8::profile
