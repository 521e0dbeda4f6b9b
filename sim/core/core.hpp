// A RI5CY core as GAP8 has nine of them (the FC and eight cluster cores): the fetch path through the
// decode cache, the execute loop, and the pipeline timing of sim/core/timing.hpp.
//
// The loop is written for speed: one predecoded slot per PC (no decode per execution), one indirect
// call per instruction into the row's semantics (no virtual call), x0 cleared after each
// instruction, and every non-trivial timing rule behind one test of the timing class. Tracing is a
// second instantiation of the same loop, so the fast one carries no trace test.
//
// run(until) executes until the core's cycle count reaches `until`, the core sleeps or halts, or
// something asks it to stop (request_stop(), used by the exit register).
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "isa/decoder.hpp"
#include "isa/hart.hpp"
#include "memory/icache.hpp"
#include "sim/core/decode_cache.hpp"
#include "sim/core/hazard.hpp"
#include "sim/core/loop_trace.hpp"
#include "sim/core/superblock.hpp"
#include "sim/core/timing.hpp"
#include "sim/observer.hpp"

namespace gap8::sim {

class PerfCounters;

/// Where a core's cycles went. Every cycle is in exactly one bucket: cycles == sum of the buckets.
struct CoreStats {
  uint64_t instructions = 0;    ///< also the issue cycles: one per instruction
  uint64_t load_use = 0;        ///< load-use (and load WAW) stalls
  uint64_t branch = 0;          ///< taken-branch penalties
  uint64_t jump = 0;            ///< jal/jalr penalties, jalr dependency, unaligned targets
  uint64_t multicycle = 0;      ///< mulh, div/rem, mul latency, mret, CSR, trap entry
  uint64_t misaligned = 0;      ///< extra accesses of misaligned loads/stores
  uint64_t memory = 0;          ///< latency of memories slower than one cycle (L2, peripherals)
  uint64_t sleep = 0;           ///< cycles spent asleep (wfi, event and barrier waits)
  uint64_t dma_wait = 0;        ///< asleep waiting for a DMA: an event wait on DMA events only, a full queue
  uint64_t tcdm_conflict = 0;   ///< cycles lost to TCDM bank conflicts (TCDM_CONT)
  uint64_t elw = 0;             ///< extra cycles of p.elw (not the sleep itself)
  uint64_t imiss = 0;           ///< cycles waiting for instruction-cache refills
  uint64_t loads = 0, stores = 0, branches = 0, taken_branches = 0;
  uint64_t jumps = 0;              ///< jal/jalr (and mret)
  uint64_t compressed = 0;         ///< RVC instructions
  uint64_t mac_insns = 0;          ///< multiply-accumulate / dot-product instructions (tag kMac; power model)
  uint64_t ext_loads = 0, ext_stores = 0;  ///< accesses to memories slower than one cycle
  uint64_t ext_load_cycles = 0, ext_store_cycles = 0;  ///< their extra cycles

  uint64_t cycles() const {
    return instructions + load_use + branch + jump + multicycle + misaligned + memory + sleep + dma_wait +
           tcdm_conflict + elw + imiss;
  }
};

enum class CoreState : uint8_t { kRunning, kSleeping, kHalted, kOff };

class Core {
 public:
  Core(std::string name, uint32_t hartid, memory::AddressSpace& view, const isa::Decoder& decoder,
       const TimingParams& timing);
  ~Core();
  Core(const Core&) = delete;
  Core& operator=(const Core&) = delete;

  const std::string& name() const { return name_; }
  isa::Hart& hart() { return hart_; }
  const isa::Hart& hart() const { return hart_; }
  /// (`instructions` is derived: the hart's retired count plus the trapped illegal CSR accesses.)
  const CoreStats& stats() const {
    stats_.instructions = hart_.instret + illegal_csrs_;
    return stats_;
  }
  PerfCounters& perf_counters() { return *perf_; }
  CoreState state() const { return state_; }
  uint64_t cycle() const { return hart_.cycle; }
  const isa::Decoder& decoder() const { return decoder_; }

  void reset(uint32_t pc);
  void set_state(CoreState s) {
    state_ = s;
    update_entry();
  }
  /// The functional mode (cluster/functional.cpp): run() executes with loop_functional, the
  /// semantics without the timing rules (one cycle per instruction of a nominal clock, no icache,
  /// no hazards, no latencies, no statistics but the instruction count).
  void set_functional(bool on) { functional_ = on; }
  /// Any observer of retired instructions (the tracer, the profiler); nullptr: the fast loop.
  void set_observer(RetireObserver* o) {
    observer_ = o;
    update_entry();
  }
  /// A gate for observer `o` (a trace of some functions or addresses, sim/trace.hpp): while `o` is
  /// this core's observer, only the instructions whose PC lies in one of `ranges` are stepped and
  /// reported to it, and the others run as superblocks (no loop runs in place). The caller makes
  /// each range's first instruction a boundary of the decode cache that holds it
  /// (DecodeCache::set_boundaries), so that no superblock runs into a range. Empty ranges: no gate,
  /// every instruction is reported.
  void set_observer_gate(const RetireObserver* o, std::vector<PcRange> ranges) {
    gate_ = std::move(ranges);
    gate_for_ = gate_.empty() ? nullptr : o;
    update_entry();
  }
  /// An observer of runs of retired instructions (sim/observer.hpp): the superblock loop calls it
  /// after each superblock, part or step, without loops run in place. An observer of every
  /// instruction (set_observer) takes precedence, and the functional mode calls neither.
  void set_block_observer(BlockObserver* o) {
    block_observer_ = o;
    update_entry();
  }
  /// A debugger's breakpoints in the loops without an observer: where the core reaches an
  /// instruction whose superblock entry is a breakpoint (DecodeCache::set_breaks), before anything
  /// of it happens, it calls `hook(core, pc)`; true stops the core there (the hook has called
  /// request_stop), false steps the instruction as usual. nullptr: the core never stops there (the
  /// caller clears the entries). The functional mode's loop does not look at breakpoints.
  void set_break_hook(std::function<bool(Core&, uint32_t pc)> hook) { break_hook_ = std::move(hook); }
  /// The decode cache and the slot index (RAM offset / 2) of the instruction at pc in this core's
  /// view; nullptr where pc is no executable RAM.
  DecodeCache* code_slot_of(uint32_t pc, uint32_t& slot) const;
  /// The slots of `pcs` in the views of `cores`, by decode cache (each slot once): the sets that
  /// DecodeCache::set_breaks and set_boundaries take. PCs in no executable RAM are left out.
  static std::vector<std::pair<DecodeCache*, std::vector<uint32_t>>> code_slots_of(const std::vector<Core*>& cores,
                                                                                   const std::vector<uint32_t>& pcs);
  /// The instruction cache this core fetches through (nullptr: fetches cost nothing extra); each
  /// call attaches a new shortcut table to it.
  void set_icache(memory::ICache* c) {
    icache_ = c;
    icache_line_ = ~0u;
    code_size_ = 0;  // the next fetch looks at the code window again (sums_ok_ depends on the line size)
    stop_pc_ = 1;
    icache_shift_ = c != nullptr ? c->line_shift() : 31;
    shortcuts_ = c != nullptr ? &c->attach_fetcher() : nullptr;
    for (LoopTrace& t : loop_traces_) t.window = nullptr;  // (they point into the old table)
  }

  /// Runs until cycle() >= until or the core stops running. Returns the cycle reached.
  /// Throws GuestFault for an illegal instruction (unless the hart traps them), an unmapped access
  /// or a fetch outside RAM, with the core's name and the PC in the message.
  /// With stop_at_memory, also returns before a load or store that would issue at or after cycle
  /// access_limit (the cluster's scheduler runs a core alone while its data accesses come before
  /// every other core's: data accesses are the only instructions that interact with other cores).
  uint64_t run(uint64_t until, bool stop_at_memory = false, uint64_t access_limit = 0);
  /// run(until, true, access_limit) for the cluster's scheduler, which calls it at nearly every data
  /// access of every core: the plain loop entered directly when there is no observer and no
  /// interrupt to take (the general entry otherwise). Same results as run(), but returns the cycle
  /// of the data access it stopped in front of (the core is then running), or kNotAtAccess.
  uint64_t run_to_access(uint64_t until, uint64_t access_limit);
  /// run_to_access for a core that run_to_access left in front of an access that issues before
  /// access_limit: that access is executed without testing it again.
  uint64_t run_from_access(uint64_t until, uint64_t access_limit);
  static constexpr uint64_t kNotAtAccess = UINT64_MAX;
  /// After run(..., true): whether it stopped in front of a data access, and its address.
  bool stopped_at_access() const { return at_access_; }
  uint32_t pending_access_addr() const { return access_addr_; }
  /// Makes run() return after the current instruction (e.g. the program wrote its exit status).
  void request_stop() {
    until_ = 0;
    stop_requested_ = true;
  }

  /// Interrupts (RI5CY vectored, as pulp-rt kernel/irq.c uses it): the event unit tells the core its IRQ
  /// lines (buffer & IRQ mask) whenever they change. The core takes the highest pending line at an
  /// instruction boundary when mstatus.MIE is set: at run() entry, after the instruction during
  /// which a line rose (the loop is cut short, never tested per instruction), or after the CSR
  /// write or mret that set MIE. Taking IRQ n calls the acknowledge hook (the event unit clears
  /// buffer bit n), then jumps to mtvec + 4n.
  void set_irq_lines(uint32_t lines) {
    hart_.mip = lines;
    update_entry();
    if (lines != 0 && (hart_.mstatus & isa::kMstatusMie)) {
      irq_stop_ = true;
      until_ = 0;
    }
  }
  void set_irq_ack(std::function<void(unsigned irq)> f) { irq_ack_ = std::move(f); }
  /// Interrupts taken so far.
  uint64_t interrupts() const { return interrupts_; }
  /// Whether run() will return after the current instruction (request_stop, wfi, ebreak...); a
  /// loop cut short only to take an interrupt goes on.
  bool stop_requested() const { return until_ == 0 && (stop_requested_ || !irq_stop_); }

  /// Advances a sleeping core's clock to `cycle`, counting the gap as sleep.
  void sleep_until(uint64_t cycle);

  /// Executes exactly one instruction (the cluster's cycle scheduler drives cores with this).
  /// Returns its cycles; the core's clock has advanced by them. Same errors as run().
  uint32_t step();

  /// Called by a device during the current load (an event-unit wait that cannot complete): the
  /// load is undone, the core sleeps, and it replays the load when woken.
  /// Every semantics routine reads memory before it writes a register, so the registers saved here
  /// are those before the instruction: restoring them makes the replay exact (post-increment too).
  /// `bucket`: where the sleep until the wake-up is counted (CoreStats::sleep, or dma_wait).
  void block(uint64_t CoreStats::*bucket = &CoreStats::sleep) {
    blocked_ = true;
    sleep_bucket_ = bucket;
    std::memcpy(blocked_regs_, hart_.x, sizeof blocked_regs_);
  }
  /// Called by a device during the current access when it cannot be served yet (the FC's access to
  /// the cluster's L1 waits for the cluster to reach its cycle): the instruction is undone as for
  /// block(), but the core stays running and run() returns; the next run() executes it again. The
  /// stalls it met before issuing (icache, load-use) stay counted and are not counted again.
  void retry() {
    block();
    retry_ = true;
  }
  /// The bucket the current (or next) sleep is counted in.
  uint64_t CoreStats::*sleep_bucket() const { return sleep_bucket_; }
  /// Wakes a sleeping core so that it issues again at `cycle` (its clock jumps there; the gap is
  /// sleep). A core already running is not affected.
  void wake(uint64_t cycle);
  void set_wake_hook(std::function<void()> f) { wake_hook_ = std::move(f); }
  /// Called each time the core's clock jumps over a sleep (sleep_until, wake): the cycles
  /// [from, to) it slept, in the bucket sleep_bucket() names. The timeline's sleep periods come from
  /// it, so they cost nothing per instruction.
  void set_sleep_hook(std::function<void(uint64_t from, uint64_t to)> f) { sleep_hook_ = std::move(f); }
  /// Called by a device during the current store (the profiler's region markers,
  /// sim/profile/region_device.hpp): the store is free. It adds no cycle to the core's clock and
  /// no count to its statistics (not even an instruction), as if it were not in the program; stalls
  /// that instructions around it cause (an icache refill of its line, a load-use on its operands)
  /// stay. Taken in access_done behind the access record's test (a device refunds only during the
  /// memory's slow path, which marks the record), so the fast path carries no test of its own.
  void refund_store() { refund_ = true; }
  /// Adds stall cycles decided outside the core (a lost TCDM arbitration).
  void stall(uint64_t cycles, uint64_t CoreStats::*bucket) {
    hart_.cycle += cycles;
    stats_.*bucket += cycles;
  }

  /// The predecoded instruction at pc (decoding it if needed); throws GuestFault if pc is not in RAM.
  const isa::DecodedInsn& fetch(uint32_t pc);

 private:
  template <bool kTrace, bool kBlocks, bool kStopAtMemory>
  void loop();
  template <bool kTrace>
  void loop_functional();
  bool functional_step_end(const isa::DecodedInsn& d);
  template <bool kFromAccess, bool kBlocks, bool kGated>
  uint64_t run_to_access_fast(uint64_t until, uint64_t access_limit);
  template <bool kTrace>
  uint32_t step_inline(const isa::DecodedInsn& d, uint32_t pc);  ///< pc: hart().pc, from a register
  uint32_t issue_cost(const isa::DecodedInsn& d, uint32_t pc);
  template <bool kTrace>
  uint32_t execute(const isa::DecodedInsn& d, uint32_t pc, uint32_t cost);
  void note_access(const isa::DecodedInsn& d);
  template <bool kLoad>
  bool access_done(const isa::DecodedInsn& d, uint32_t pc, uint32_t& cost);
  template <bool kTrace>
  void retire(const isa::DecodedInsn& d, uint32_t pc, uint32_t next, uint32_t cost);
  // Superblocks (sim/core/superblock.hpp).
  template <bool kStopAtMemory, bool kBlocks, bool kGated>
  void superblock_loop();
  template <bool kTrace, bool kBlocks, bool kStopAtMemory>
  void step_loop();
  bool stops_in_front(const isa::DecodedInsn& d);
  bool in_gate(uint32_t pc) const { return in_ranges(gate_, pc); }
  void report_block(uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc, uint64_t before);
  uint32_t dispatch(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc);
  uint32_t run_superblock(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc);
  uint32_t iterate_loop(uint32_t target, const Superblock& lb, uint32_t lpc, bool may_access);
  uint32_t iterate_one_superblock(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc);
  bool describe_loop(LoopTrace& t, uint32_t target, uint32_t lpc, bool may_access);
  uint32_t run_part(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc, uint32_t stop_pc, uint32_t cost);
  uint32_t finish_access(const isa::DecodedInsn& d, uint32_t pc, uint32_t cost);
  uint32_t look_up_lines(const Superblock& b, uint32_t pc, uint64_t at);
  uint32_t end_superblock_slow(const isa::DecodedInsn& d, const Superblock& b);
  void sum_superblock(uint32_t off);
  bool decode_slot(uint32_t off);
  void handle_illegal_csr(const isa::IllegalCsr& e);
  uint64_t run_to_access_general(uint64_t until, uint64_t access_limit);
  template <typename F>
  bool guarded(F&& body);
  const isa::DecodedInsn& fetch_fast(uint32_t pc);
  const isa::DecodedInsn& fetch_slow(uint32_t pc);
  uint32_t dynamic_cost(const isa::DecodedInsn& d, uint32_t divisor);
  void hwloop_step(uint32_t pc);
  uint32_t hwloop_next(uint32_t pc, uint32_t fallthrough, uint32_t next);
  bool icache_hit_again(uint32_t line, uint64_t now);
  uint32_t icache_lookup_slow(uint32_t pc, uint32_t line, uint64_t now);
  void count_external(bool is_load, uint32_t cycles);
  void count_access(const isa::DecodedInsn& d, bool is_load);
  uint32_t access_record_cost(bool is_load);
  uint32_t record_cost(bool is_load, uint32_t record);
  uint32_t slow_access_cost(bool is_load, uint32_t record);
  uint32_t branch_cost();
  uint32_t jump_cost(bool depends);
  uint32_t take_stall(const hazard::Stall& s);
  uint32_t undo_blocked(uint32_t pc, uint32_t cost);
  void take_refund(const isa::DecodedInsn& d);
  void take_interrupt();
  bool irq_ready() const { return hart_.mip != 0 && (hart_.mstatus & isa::kMstatusMie) != 0; }
  bool break_hit(uint32_t pc);
  bool at_break(uint32_t pc);
  [[noreturn]] void fault(const std::string& what) const;

  isa::Hart hart_;  ///< first: the semantics' Hart& is the core's own address (one register less in the loop)
  std::string name_;
  memory::AddressSpace& view_;
  const isa::Decoder& decoder_;
  const TimingParams timing_;  ///< a copy, fixed at construction: read off the core's own address in the loop
  mutable CoreStats stats_;  ///< all but `instructions`, which stats() fills in
  uint64_t illegal_csrs_ = 0;  ///< trapped CSR accesses: issued and counted as instructions, not retired
  std::unique_ptr<PerfCounters> perf_;
  CoreState state_ = CoreState::kOff;
  bool functional_ = false;
  RetireObserver* observer_ = nullptr;
  std::vector<PcRange> gate_;              ///< set_observer_gate
  const RetireObserver* gate_for_ = nullptr;  ///< the observer the gate is for (nullptr: none)
  /// observer_ != nullptr || block_observer_ != nullptr || hart_.mip != 0 || state_ != kRunning,
  /// kept by the only writers of the four (set_observer, set_block_observer, set_irq_lines,
  /// set_state, and set_observer_gate for gated_entry_): run_to_access then takes the general entry
  /// (which takes an interrupt if MIE is set), or blocks_entry_'s or gated_entry_'s. One test where
  /// there were four.
  bool general_entry_ = true;
  void update_entry() {
    const bool plain = hart_.mip == 0 && state_ == CoreState::kRunning;
    general_entry_ = observer_ != nullptr || block_observer_ != nullptr || !plain;
    blocks_entry_ = observer_ == nullptr && block_observer_ != nullptr && plain;
    gated_entry_ = observer_ != nullptr && observer_ == gate_for_ && block_observer_ == nullptr && plain;
  }
  memory::ICache* icache_ = nullptr;
  unsigned icache_shift_ = 31;  ///< icache_->line_shift(), kept here (one load less per fetch); 31 without one
  uint32_t icache_line_ = ~0u;  ///< the line of the previous fetch (looked up only on a change)
  /// Lines this core hit (ICache::ShortcutTable): a line looked up again through it is the same
  /// lookup for less work.
  memory::ICache::ShortcutTable* shortcuts_ = nullptr;
  uint64_t until_ = 0;
  uint64_t access_limit_ = 0;
  uint64_t run_until_ = 0;  ///< run_to_access's `until` (until_ may be cut short during the loop)
  bool at_access_ = false;     ///< run(..., stop_at_memory) returned in front of a data access
  uint32_t access_addr_ = 0;   ///< that access's address
  std::function<void()> wake_hook_;
  std::function<void(uint64_t, uint64_t)> sleep_hook_;
  std::function<void(unsigned)> irq_ack_;
  uint64_t interrupts_ = 0;
  bool irq_stop_ = false;        ///< run()'s loop was cut short for an interrupt
  bool stop_requested_ = false;  ///< request_stop() was called during run()
  std::function<bool(Core&, uint32_t)> break_hook_;  ///< set_break_hook

  // Current code window: [code_base_, code_base_ + code_size_) maps onto code_slots_.
  uint32_t code_base_ = 0;
  uint32_t code_size_ = 0;
  isa::DecodedInsn* code_slots_ = nullptr;
  DecodeCache* code_cache_ = nullptr;
  std::array<LoopTrace, 4> loop_traces_{};  ///< loop bodies run in place (iterate_loop), by the branch's PC
  uint32_t code_ram_offset_ = 0;
  Superblock* code_sums_ = nullptr;  ///< the superblock entries beside code_slots_
  bool sums_ok_ = false;             ///< this core runs superblocks in the current window
  /// Where the superblock loop last stopped in front of an access: its PC, its slot and its
  /// superblock entry in the current window (an odd PC, never fetched: none since the window
  /// changed). run_from_access takes them instead of looking the PC up again when the core goes on
  /// from there; the slot's and the entry's contents are read as they are then.
  uint32_t stop_pc_ = 1;
  const isa::DecodedInsn* stop_slot_ = nullptr;
  const Superblock* stop_sums_ = nullptr;

  // Pipeline state carried between instructions.
  /// The hazard word the previous instruction left (sim/core/hazard.hpp): one test of touches &
  /// hazard_mask_ covers the load-use, mul and unaligned-target rules.
  uint64_t hazard_mask_ = 0;
  /// The previous instruction's slot (its `writes`: the jalr dependency rule). A slot's fields change
  /// only when it is decoded again, which only a fetch of that slot does: so they are those of the
  /// instruction that ran. kNoInsn (writes nothing) after a reset or an interrupt entry.
  static inline const isa::DecodedInsn kNoInsn{};
  const isa::DecodedInsn* prev_ = &kNoInsn;
  bool blocked_ = false;             ///< set by block() during the current instruction
  bool retry_ = false;               ///< set by retry(): the blocked instruction runs again, no sleep
  uint32_t blocked_regs_[32] = {};  ///< the registers when block() was called
  uint64_t CoreStats::*sleep_bucket_ = &CoreStats::sleep;  ///< where the current sleep is counted
  bool refund_ = false;              ///< set by refund_store() during the current store
  BlockObserver* block_observer_ = nullptr;  ///< set_block_observer
  /// Of the general entries, the one that is the plain loop with a block observer: run_to_access
  /// takes the plain entry's path with the observer's loop.
  bool blocks_entry_ = false;
  /// Of the general entries, the one that is the plain loop with a gated observer
  /// (set_observer_gate): run_to_access takes the plain entry's path with the gated loop.
  bool gated_entry_ = false;
};

}  // namespace gap8::sim
