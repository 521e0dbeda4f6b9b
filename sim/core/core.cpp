// The RI5CY core's fetch path, execute loop and timing (rules: sim/core/timing.hpp).
#include "sim/core/core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "isa/bits.hpp"
#include "isa/formats.hpp"
#include "isa/rvc.hpp"
#include "sim/core/hazard.hpp"
#include "sim/core/perf_counters.hpp"
#include "sim/core/superblock.hpp"
#include "sim/observer.hpp"

namespace gap8::sim {

Core::Core(std::string name, uint32_t hartid, memory::AddressSpace& view,
           const isa::Decoder& decoder, const TimingParams& timing)
    : name_(std::move(name)), view_(view), decoder_(decoder), timing_(timing) {
  hart_.hartid = hartid;
  hart_.mem = &view_;
  perf_ = std::make_unique<PerfCounters>(*this);
  hart_.csr_ext = perf_.get();
}

Core::~Core() = default;

// A refunded store (refund_store()), whose access record access_done has taken and dropped (its
// device latency): the issue cycle and the instruction counts that step_inline adds after this are
// taken back now, so that they net zero.
void Core::take_refund(const isa::DecodedInsn& d) {
  refund_ = false;
  --hart_.cycle;
  --hart_.instret;
  stats_.compressed -= d.len == 2;
}

void Core::reset(uint32_t pc) {
  hart_.pc = pc;
  hart_.npc = pc;
  set_state(CoreState::kRunning);
  hazard_mask_ = 0;
  prev_ = &kNoInsn;
}

void Core::fault(const std::string& what) const {
  throw CoreFault(fmt::format("{} (PC 0x{:08x}, core {})", what, hart_.pc, name_));
}

const isa::DecodedInsn& Core::fetch(uint32_t pc) { return fetch_fast(pc); }

[[gnu::always_inline]] inline const isa::DecodedInsn& Core::fetch_fast(uint32_t pc) {
  uint32_t off = pc - code_base_;
  if (off < code_size_) [[likely]] {
    isa::DecodedInsn& d = code_slots_[off >> 1];
    if (d.exec != nullptr) [[likely]]
      return d;
  }
  return fetch_slow(pc);
}

const isa::DecodedInsn& Core::fetch_slow(uint32_t pc) {
  uint32_t off = pc - code_base_;
  if (off >= code_size_) {
    const memory::Window* w = view_.find(pc);
    if (w == nullptr) fault(fmt::format("instruction fetch from unmapped address 0x{:08x}", pc));
    if (w->host == nullptr)
      fault(fmt::format("instruction fetch from device {} at 0x{:08x}", w->name, pc));
    auto* cache = dynamic_cast<DecodeCache*>(w->ram->code_observer());
    if (cache == nullptr) fault(fmt::format("instruction fetch from {} (not executable)", w->name));
    code_base_ = w->base;
    code_size_ = w->size;
    stop_pc_ = 1;
    code_ram_offset_ = w->ram_offset;
    code_cache_ = cache;
    code_slots_ = cache->slots() + w->ram_offset / 2;
    code_sums_ = cache->sums() + w->ram_offset / 2;
    // Superblocks only where the entries are summed with this core's timing, and where their
    // 16-bit sums cannot overflow (128 instructions at most).
    sums_ok_ = cache->sums_apply_to(timing_, icache_shift_) && timing_.mulh_cycles <= 256 &&
               timing_.load_use_stall <= 255 && timing_.mul_result_latency <= 256;
    off = pc - code_base_;
  }
  if (pc & 1) fault(fmt::format("instruction fetch from odd address 0x{:08x}", pc));
  if (!decode_slot(off)) fault(fmt::format("instruction at 0x{:08x} runs past {}", pc, "its memory"));
  return code_slots_[off >> 1];
}

// Decodes the instruction at offset off of the current code window into its slot (if it is not
// decoded yet); false if it runs past the window.
bool Core::decode_slot(uint32_t off) {
  isa::DecodedInsn& d = code_slots_[off >> 1];
  if (d.exec != nullptr) return true;
  if (off + 2 > code_size_) return false;
  const uint8_t* p = code_cache_->ram().data() + code_ram_offset_ + off;
  uint32_t word = uint32_t{p[0]} | (uint32_t{p[1]} << 8);
  if ((word & 3) == 3) {
    if (off + 4 > code_size_) return false;
    word |= (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
  }
  code_cache_->note_decoded((code_ram_offset_ + off) / 2);  // (the slot is written from here on)
  decoder_.decode(word, d);
  d.timing_class = static_cast<uint8_t>(d.def == isa::Decoder::kIllegalDef ? TimingClass::kIllegal
                                                                          : timing_class_of(d.tags));
  uint32_t word32 = word;  // the 32-bit form, whose bit fields the load stall compares
  if (isa::RvcExpansion e; d.len == 2 && isa::expand_rvc(static_cast<uint16_t>(word), e)) word32 = e.word;
  hazard::annotate(d, timing_, word32);
  d.slot_step = static_cast<uint8_t>(d.len / 2 * sizeof(isa::DecodedInsn));
  code_cache_->ram().note_code(code_ram_offset_ + off, d.len);
  return true;
}

DecodeCache* Core::code_slot_of(uint32_t pc, uint32_t& slot) const {
  const memory::Window* w = view_.find(pc);
  if (w == nullptr || w->host == nullptr || w->ram == nullptr) return nullptr;
  auto* cache = dynamic_cast<DecodeCache*>(w->ram->code_observer());
  if (cache == nullptr) return nullptr;
  slot = (w->ram_offset + (pc - w->base)) / 2;
  return cache;
}

std::vector<std::pair<DecodeCache*, std::vector<uint32_t>>> Core::code_slots_of(const std::vector<Core*>& cores,
                                                                                const std::vector<uint32_t>& pcs) {
  std::vector<std::pair<DecodeCache*, std::vector<uint32_t>>> sets;
  for (const Core* c : cores)
    for (const uint32_t pc : pcs) {
      uint32_t slot = 0;
      DecodeCache* cache = c->code_slot_of(pc, slot);
      if (cache == nullptr) continue;
      auto it = std::find_if(sets.begin(), sets.end(), [&](const auto& e) { return e.first == cache; });
      if (it == sets.end()) it = sets.insert(sets.end(), {cache, {}});
      if (std::find(it->second.begin(), it->second.end(), slot) == it->second.end()) it->second.push_back(slot);
    }
  return sets;
}

// The instruction at pc has a breakpoint's entry: whether the core stops in front of it (never
// without a break hook). It stops with nothing of the instruction done, the PC on it, as the
// observer's check after the instruction before leaves it.
[[gnu::noinline, gnu::cold]] bool Core::break_hit(uint32_t pc) {
  if (!break_hook_ || !break_hook_(*this, pc)) return false;
  hart_.pc = pc;
  return true;
}

// For the loops that do not read superblock entries: whether the instruction at pc is a breakpoint
// the core stops in front of.
bool Core::at_break(uint32_t pc) {
  const uint32_t off = pc - code_base_;
  return off < code_size_ && code_sums_[off >> 1].state == Superblock::kBreak && break_hit(pc);
}

// The count of a load or store; a load's rd feeds the next load-use check.
[[gnu::always_inline]] inline void Core::count_access(const isa::DecodedInsn& d, bool is_load) {
  if (is_load) {
    ++stats_.loads;
    hazard_mask_ = hazard::after_load(d);
  } else {
    ++stats_.stores;
  }
}

// An access to a memory slower than a cycle: its extra cycles, counted.
[[gnu::always_inline]] inline void Core::count_external(bool is_load, uint32_t cycles) {
  stats_.memory += cycles;
  if (is_load) {
    ++stats_.ext_loads;
    stats_.ext_load_cycles += cycles;
  } else {
    ++stats_.ext_stores;
    stats_.ext_store_cycles += cycles;
  }
}

// The cycles an access record that is not 0 adds: a slower memory's latency here, an access that
// took the memory's slow path (a misaligned one) in slow_access_cost.
[[gnu::always_inline]] inline uint32_t Core::record_cost(bool is_load, uint32_t record) {
  if (record & memory::AddressSpace::kSlowAccess) [[unlikely]]
    return slow_access_cost(is_load, record);
  count_external(is_load, record);
  return record;
}

// What the access record says the last access cost beyond its cycle: nothing (the common case)
// unless it was slower than a cycle or took the memory's slow path, the only one that serves
// misaligned accesses.
[[gnu::always_inline]] inline uint32_t Core::access_record_cost(bool is_load) {
  if (const uint32_t record = view_.take_access_record(); record != 0) [[unlikely]]
    return record_cost(is_load, record);
  return 0;
}

// The uncommon part of record_cost: an access that took the memory's slow path (a misaligned one,
// and its memory latency if any).
uint32_t Core::slow_access_cost(bool is_load, uint32_t record) {
  using memory::AddressSpace;
  const uint32_t mem = record & ~(AddressSpace::kSlowAccess | AddressSpace::kCrossesWord);
  if (mem != 0) count_external(is_load, mem);
  if ((record & AddressSpace::kCrossesWord) == 0) return mem;
  stats_.misaligned += timing_.misaligned_penalty;
  return mem + timing_.misaligned_penalty;
}

// A conditional branch's cycles beyond its issue cycle (the taken penalty) and its counts.
[[gnu::always_inline]] inline uint32_t Core::branch_cost() {
  ++stats_.branches;
  if (!hart_.taken) return 0;
  ++stats_.taken_branches;
  stats_.branch += timing_.branch_taken_penalty;
  hazard_mask_ |= hazard::redirect_to(hart_.npc);
  return timing_.branch_taken_penalty;
}

// A stall against the previous instruction's hazard word, counted in its buckets.
[[gnu::always_inline]] inline uint32_t Core::take_stall(const hazard::Stall& s) {
  stats_.load_use += s.load_use;
  stats_.multicycle += s.multicycle;
  stats_.jump += s.jump;
  return s.total();
}

// A jal's or jalr's cycles beyond its issue cycle and its counts; `depends`: a jalr whose rs1 the
// instruction before it wrote.
[[gnu::always_inline]] inline uint32_t Core::jump_cost(bool depends) {
  const TimingParams& t = timing_;
  ++stats_.jumps;
  const uint32_t e = t.jump_penalty + (depends ? t.jalr_dependency_stall : 0);
  stats_.jump += e;
  hazard_mask_ |= hazard::redirect_to(hart_.npc);
  return e;
}

// Cost of everything but the issue cycle and the load-use stall, for instructions that are not
// kSimple, loads or stores. Runs after the semantics, so it sees the branch outcome and npc.
uint32_t Core::dynamic_cost(const isa::DecodedInsn& d, uint32_t divisor) {
  const TimingParams& t = timing_;
  isa::Hart& h = hart_;
  uint32_t extra = 0;
  switch (static_cast<TimingClass>(d.timing_class)) {
    case TimingClass::kBranch:
      extra += branch_cost();
      break;
    case TimingClass::kJal:
      extra += jump_cost(false);
      break;
    case TimingClass::kJalr:
      extra += jump_cost((prev_->writes & isa::reg_bit(d.rs1)) != 0);
      break;
    case TimingClass::kMul:
      hazard_mask_ = hazard::after_mul(d, t);
      break;
    case TimingClass::kMulH:
      extra += t.mulh_cycles - 1;
      stats_.multicycle += t.mulh_cycles - 1;
      break;
    case TimingClass::kDiv: {
      uint32_t c = t.div_cycles(divisor);
      extra += c - 1;
      stats_.multicycle += c - 1;
      break;
    }
    case TimingClass::kCsr:
      extra += t.csr_cycles - 1;
      stats_.multicycle += t.csr_cycles - 1;
      if (irq_ready()) set_irq_lines(h.mip);  // MIE was just set with a line pending
      break;
    case TimingClass::kMret:
      extra += t.mret_cycles - 1;
      stats_.multicycle += t.mret_cycles - 1;
      hazard_mask_ |= hazard::redirect_to(h.npc);
      if (irq_ready()) set_irq_lines(h.mip);
      break;
    case TimingClass::kTrapEntry:
      extra += t.trap_entry_cycles - 1;
      stats_.multicycle += t.trap_entry_cycles - 1;
      break;
    case TimingClass::kWfi:
      set_state(CoreState::kSleeping);
      until_ = 0;
      break;
    case TimingClass::kEbreak:
      if (h.halted) {
        set_state(CoreState::kHalted);
        until_ = 0;
      }
      break;
    case TimingClass::kHwLoopSetup:
      extra += t.hwloop_setup_cycles - 1;
      stats_.multicycle += t.hwloop_setup_cycles - 1;
      break;
    case TimingClass::kElw:
      extra += t.elw_cycles - 1;
      stats_.elw += t.elw_cycles - 1;
      // Its read's latency beyond a cycle is its own, as for any load (not the next access's).
      extra += access_record_cost(true);
      break;
    case TimingClass::kSimple:
    case TimingClass::kLoad:   // (loads and stores: execute's own paths, access_done)
    case TimingClass::kStore:
    case TimingClass::kIllegal:
      break;
  }
  return extra;
}

// RI5CY hardware loops (RI5CY RTL riscv_hwloop_controller.sv): when the instruction at a loop's end
// address (inclusive) completes without a taken control transfer, the count drops and, if still
// non-zero, execution continues at the loop start with no penalty. Loop 0 is the inner loop and is
// checked first; when it exits at an end shared with loop 1, loop 1 is checked next.
void Core::hwloop_step(uint32_t pc) {
  isa::Hart& h = hart_;
  const isa::DecodedInsn& d = code_slots_[(pc - code_base_) >> 1];
  if (h.npc != pc + d.len) return;  // a taken branch or jump leaves the body
  for (isa::HwLoop& l : h.hwloop) {
    if (l.count == 0 || pc != l.end) continue;
    if (--l.count != 0) {
      h.npc = l.start;
      break;
    }
  }
  h.hwloop_armed = h.hwloop[0].count != 0 || h.hwloop[1].count != 0;
}

// The PC after the instruction at pc, the last of a hardware loop's body, which went on to `next`
// (`fallthrough` when it is no taken branch or jump): hwloop_step's common case inline, the inner
// loop (0) going round again, the same rule.
[[gnu::always_inline]] inline uint32_t Core::hwloop_next(uint32_t pc, uint32_t fallthrough, uint32_t next) {
  isa::Hart& h = hart_;
  if (isa::HwLoop& l = h.hwloop[0]; pc == l.end && next == fallthrough && l.count > 1) [[likely]] {
    --l.count;  // (loop 0 keeps a count: hwloop_armed stays set)
    return l.start;
  }
  h.npc = next;
  hwloop_step(pc);
  return h.npc;
}

// The instruction cache's lookup of a new line: a line this core hit before is looked up again
// through its shortcut table while it is there (true); else the full lookup is due.
[[gnu::always_inline]] inline bool Core::icache_hit_again(uint32_t line, uint64_t now) {
  memory::ICache::Shortcut& s = (*shortcuts_)[line % memory::ICache::kShortcutLines];
  if (s.line != line) [[unlikely]]
    return false;
  icache_->hit_shortcut(s, now);
  return true;
}

// The full lookup: its stall cycles, counted as icache stalls. The line takes the entry of the
// table it maps to.
uint32_t Core::icache_lookup_slow(uint32_t pc, uint32_t line, uint64_t now) {
  const uint32_t stall = icache_->fetch_and_file(*shortcuts_, line % memory::ICache::kShortcutLines, pc, now);
  stats_.imiss += stall;
  return stall;
}

// An event-unit wait during the current access (block()): the instruction is undone, the core sleeps
// and replays it when woken; or, after retry(), runs it again at the next run(). Returns the cycles
// the instruction took (the stalls before its issue; and its issue cycle, asleep, unless retried).
uint32_t Core::undo_blocked(uint32_t pc, uint32_t cost) {
  isa::Hart& h = hart_;
  blocked_ = false;
  std::memcpy(h.x, blocked_regs_, sizeof h.x);  // as they were when the device blocked: before any write of the insn
  h.npc = pc;
  until_ = 0;
  view_.take_stall_cycles();
  if (retry_) {  // runs again at the next run(): only the stalls before its issue happened
    retry_ = false;
    h.cycle += cost - 1;
    return cost - 1;
  }
  set_state(CoreState::kSleeping);
  h.cycle += cost;
  stats_.elw += 1;  // the issue cycle: the stalls before it are in their buckets (issue_cost)
  return cost;
}

// The cycles of an instruction up to its issue: 1, its line's icache lookup if the line is new, and
// its stall against the hazard word the instruction before it left (which this clears).
[[gnu::always_inline]] inline uint32_t Core::issue_cost(const isa::DecodedInsn& d, uint32_t pc) {
  uint32_t cost = 1;
  if (const uint32_t line = pc >> icache_shift_; line != icache_line_) [[unlikely]] {
    icache_line_ = line;  // without an icache the shift is 31: one "line" for every GAP8 address
    if (icache_ != nullptr && !icache_hit_again(line, hart_.cycle)) cost += icache_lookup_slow(pc, line, hart_.cycle);
  }
  if (d.touches & static_cast<uint32_t>(hazard_mask_)) [[unlikely]]
    cost += take_stall(hazard::stall_after(hazard_mask_, d, timing_));
  hazard_mask_ = 0;  // set again by this instruction if it is a load or a mul, or redirects
  return cost;
}

template <bool kTrace>
[[gnu::always_inline]] inline uint32_t Core::step_inline(const isa::DecodedInsn& d, uint32_t pc) {
  return execute<kTrace>(d, pc, issue_cost(d, pc));
}

// For the observer of retired instructions: d's data access, its address from the registers before
// d runs (a post-increment moves its base) and its size (Hart::mem_addr, mem_size).
[[gnu::always_inline]] inline void Core::note_access(const isa::DecodedInsn& d) {
  if (d.access_size != 0) {
    hart_.mem_addr = isa::effective_address(hart_, d);
    hart_.mem_size = d.access_size;
  }
}

// One instruction after issue_cost: its semantics and the rest of its cost, then its retirement.
template <bool kTrace>
[[gnu::always_inline]] inline uint32_t Core::execute(const isa::DecodedInsn& d, uint32_t pc, uint32_t cost) {
  isa::Hart& h = hart_;
  if constexpr (kTrace) note_access(d);
  // A simple instruction's semantics do not read or write npc (only control flow does): it is
  // kept in a register and stored only where something reads it (hardware loops, observers).
  uint32_t next = pc + d.len;
  if (d.timing_class == static_cast<uint8_t>(TimingClass::kSimple)) [[likely]] {
    d.exec(h, d);
    h.x[0] = 0;
  } else if (d.timing_class == static_cast<uint8_t>(TimingClass::kLoad)) {
    // Loads have a call site of their own, so that the host predicts each site's few targets
    // better. A load does not move npc.
    h.npc = next;
    d.exec(h, d);
    h.x[0] = 0;
    if (!access_done<true>(d, pc, cost)) [[unlikely]]
      return cost;
  } else if (d.timing_class == static_cast<uint8_t>(TimingClass::kStore)) {
    h.npc = next;  // (nor does a store)
    d.exec(h, d);
    h.x[0] = 0;
    if (!access_done<false>(d, pc, cost)) [[unlikely]]
      return cost;
  } else {
    h.npc = next;
    uint32_t divisor = 0;
    if (d.timing_class == static_cast<uint8_t>(TimingClass::kDiv)) [[unlikely]] {
      // div/rem (funct3 100, 110) time on |divisor|; divu/remu (101, 111) on the divisor as is.
      uint32_t v = h.x[d.rs2];
      bool is_signed = (isa::bits(d.raw, 14, 12) & 1) == 0;
      divisor = (is_signed && static_cast<int32_t>(v) < 0) ? 0u - v : v;
    }
    d.exec(h, d);
    h.x[0] = 0;
    if (blocked_) [[unlikely]]
      return undo_blocked(pc, cost);
    if (d.timing_class == static_cast<uint8_t>(TimingClass::kBranch)) {  // inline: the common case
      cost += branch_cost();
    } else {
      cost += dynamic_cost(d, divisor);
    }
    next = h.npc;
  }
  retire<kTrace>(d, pc, next, cost);
  return cost;
}

// After a load's or store's semantics: its access record (a device that blocked, a store the
// region markers refund, memory latency, a misaligned access) and its count. The blocked and the
// refund tests sit behind the record's: a device blocks (block(), retry()) or refunds only during
// the memory's slow path, which marks the record. False when the access was undone (undo_blocked
// then set `cost`).
template <bool kLoad>
[[gnu::always_inline]] inline bool Core::access_done(const isa::DecodedInsn& d, uint32_t pc, uint32_t& cost) {
  if (const uint32_t record = view_.take_access_record(); record != 0) [[unlikely]] {
    if (blocked_) [[unlikely]] {
      cost = undo_blocked(pc, cost);
      return false;
    }
    if constexpr (!kLoad) {
      if (refund_) [[unlikely]] {
        take_refund(d);
        return true;
      }
    }
    cost += record_cost(kLoad, record);
  }
  count_access(d, kLoad);
  return true;
}

// The end of one instruction: the jalr rule's predecessor, a hardware loop's end, the counts, the
// clock and the next PC.
template <bool kTrace>
[[gnu::always_inline]] inline void Core::retire(const isa::DecodedInsn& d, uint32_t pc, uint32_t next, uint32_t cost) {
  isa::Hart& h = hart_;
  prev_ = &d;
  if (h.hwloop_armed) [[unlikely]] {
    if (pc == h.hwloop[0].end || pc == h.hwloop[1].end)  // hwloop_step acts at a loop's end only
      next = hwloop_next(pc, pc + d.len, next);
  }
  stats_.compressed += d.rvc;
  stats_.mac_insns += d.mac;
  ++h.instret;
  h.cycle += cost;
  if constexpr (kTrace) {
    h.npc = next;
    observer_->retire(*this, d, pc, cost);
  }
  h.pc = next;
}

// A superblock's first instruction, an access that took the memory's slow path (a device, a
// misaligned access, a store into code): the rest of it as the step does it; the superblock ends
// there. Returns its cycles.
uint32_t Core::finish_access(const isa::DecodedInsn& d, uint32_t pc, uint32_t cost) {
  hart_.npc = pc + d.len;
  if (d.timing_class == static_cast<uint8_t>(TimingClass::kLoad)) {
    if (!access_done<true>(d, pc, cost)) return cost;
  } else if (!access_done<false>(d, pc, cost)) {
    return cost;
  }
  retire<false>(d, pc, hart_.npc, cost);
  return cost;
}

// The slot of the instruction after d (slots are one per halfword).
inline const isa::DecodedInsn* next_slot(const isa::DecodedInsn& d) {
  return reinterpret_cast<const isa::DecodedInsn*>(reinterpret_cast<const char*>(&d) + d.slot_step);
}

// The part [d, stop) of the superblock that starts at d, after d's semantics and access: the
// instructions of (d, stop), then the sums of the part (the difference of the two entries; stop
// continues the superblock, so its own stall belongs to the part). h.cycle is d's start; `cost`:
// d's cycles beyond the sums (its stall, icache, memory latency).
uint32_t Core::run_part(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc, uint32_t stop_pc,
                        uint32_t cost) {
  isa::Hart& h = hart_;
  const uint32_t stop_hw = (stop_pc - pc) >> 1;
  const Superblock& e = *(&b + stop_hw);
  const isa::DecodedInsn* before = &d;
  for (const isa::DecodedInsn *p = next_slot(d), *const end = &d + stop_hw; p != end; p = next_slot(*p)) {
    p->exec(h, *p);
    h.x[0] = 0;
    before = p;
  }
  const uint32_t own_lu = e.own_load_use();
  stats_.load_use += b.load_use - e.load_use - own_lu;
  stats_.multicycle += b.multicycle - e.multicycle - (e.own_stall - own_lu);
  stats_.compressed += b.rvc - e.rvc;
  stats_.mac_insns += b.mac - e.mac;
  h.instret += b.insns - e.insns;
  h.cycle += cost + b.cycles - e.cycles - e.own_stall;
  hazard_mask_ = hazard::left_by(*before, timing_);
  prev_ = before;
  icache_line_ = (stop_pc - before->len) >> icache_shift_;
  h.pc = stop_pc;
  return stop_pc;
}

// The lines after the first of the superblock (or its part) that starts at entry b, at pc, which
// issues at cycle `at` (after its own stall): each looked up at its first instruction's cycle
// through the shortcut table (the instructions before it are not accesses, so their semantics do
// not bear on it). Returns the PC of the first instruction whose line the table does not hold (the
// superblock ends before it), or 0.
uint32_t Core::look_up_lines(const Superblock& b, uint32_t pc, uint64_t at) {
  for (uint32_t hw = b.cross; hw != 0;) {
    const Superblock& e = *(&b + hw);
    const uint32_t jpc = pc + 2 * hw;
    if (!icache_hit_again(jpc >> icache_shift_, at + b.cycles - e.cycles - e.own_stall)) return jpc;
    if (e.cross == 0) break;
    hw += e.cross;
  }
  return 0;
}

// The end of a superblock whose last instruction leaves a hazard word, or whose end needs the
// instructions' own fields: the word, and the cost of a final jalr entered directly.
uint32_t Core::end_superblock_slow(const isa::DecodedInsn& d, const Superblock& b) {
  const isa::DecodedInsn& last = *(&d + b.last);
  hazard_mask_ = hazard::left_by(last, timing_);
  switch (b.flags & Superblock::kEndMask) {
    case Superblock::kEndsBranch: return branch_cost();
    case Superblock::kEndsJal: return jump_cost(false);
    case Superblock::kEndsJalr:
      return jump_cost(b.insns > 1 ? (b.flags & Superblock::kJalrDepends) != 0
                                   : (prev_->writes & isa::reg_bit(last.rs1)) != 0);
    default: return 0;
  }
}

// Runs the superblock that starts at d (see sim/core/superblock.hpp and docs/performance.md), of
// two instructions or more: the core's loop has checked that d starts before until_ (and, if it is
// an access, before access_limit_ where the core stops at accesses). The whole superblock in the
// common case; else the part the common case covers, the next instruction starting a superblock of
// its own. Returns the PC of the next instruction.
[[gnu::always_inline]] inline uint32_t Core::run_superblock(const isa::DecodedInsn& d, const Superblock& b,
                                                           uint32_t pc) {
  isa::Hart& h = hart_;
  // What the step does first: the icache lookup of a new line, the stall against the instruction
  // before (both depend on what ran before the superblock).
  uint32_t cost = issue_cost(d, pc) - 1;  // (the sums hold the issue cycles)
  const uint32_t last_pc = pc + 2u * b.last;
  // The whole superblock must end before until_ (else it goes an instruction at a time up to it),
  // and no hardware loop may end before its last instruction (else it steps there).
  bool alone = h.cycle + cost + b.cycles >= until_;
  if (h.hwloop_armed) [[unlikely]] {
    for (const isa::HwLoop& l : h.hwloop) alone |= l.count != 0 && l.end - pc < 2u * b.last;
  }
  if (alone) [[unlikely]]
    return execute<false>(d, pc, cost + 1), h.pc;
  h.pc = pc;
  h.npc = pc + 2u * b.halfwords;  // the fall-through of the final branch or jump
  d.exec(h, d);
  h.x[0] = 0;
  const uint8_t cls = d.timing_class;
  if (cls == static_cast<uint8_t>(TimingClass::kLoad) || cls == static_cast<uint8_t>(TimingClass::kStore)) {
    const bool is_load = cls == static_cast<uint8_t>(TimingClass::kLoad);
    if (const uint32_t record = view_.access_record(); record != 0) [[unlikely]] {
      if (record & memory::AddressSpace::kSlowAccess) return finish_access(d, pc, cost + 1), h.pc;
      view_.take_access_record();  // memory latency alone, as the step counts it
      cost += record_cost(is_load, record);
      if (h.cycle + cost + b.cycles >= until_) [[unlikely]]
        return count_access(d, is_load), run_part(d, b, pc, pc + d.len, cost);
    }
    ++(is_load ? stats_.loads : stats_.stores);
  }
  if (b.cross != 0 && icache_ != nullptr) [[unlikely]] {
    // The first new line here (most superblocks cross one at most), looked up at the start of its
    // first instruction; the further ones in look_up_lines from the entry that starts that line.
    const uint32_t jpc = pc + 2u * b.cross;
    const uint64_t at = h.cycle + cost + b.cross_cycles;
    if (!icache_hit_again(jpc >> icache_shift_, at)) [[unlikely]]
      return run_part(d, b, pc, jpc, cost);
    if (b.flags & Superblock::kCrossesAgain) [[unlikely]] {
      const Superblock& e = *(&b + b.cross);
      if (const uint32_t stop = look_up_lines(e, jpc, at + e.own_stall); stop != 0)
        return run_part(d, b, pc, stop, cost);
    }
  }
  h.cycle += cost + b.cycles;
  h.pc = last_pc;
  for (const isa::DecodedInsn *p = next_slot(d), *const end = &d + b.halfwords; p != end; p = next_slot(*p)) {
    p->exec(h, *p);
    h.x[0] = 0;
  }
  // The last instruction: the hazard word it leaves, the cost of a final branch or jump.
  if ((b.flags & Superblock::kEndsWithHazard) == 0) [[likely]] {
    hazard_mask_ = 0;
    if (const uint32_t end_kind = b.flags & Superblock::kEndMask; end_kind == Superblock::kEndsBranch)
      h.cycle += branch_cost();
    else if (end_kind != 0)
      h.cycle += end_superblock_slow(d, b);
  } else {
    h.cycle += end_superblock_slow(d, b);
  }
  prev_ = &d + b.last;
  stats_.load_use += b.load_use;
  stats_.multicycle += b.multicycle;
  stats_.compressed += b.rvc;
  stats_.mac_insns += b.mac;
  h.instret += b.insns;
  icache_line_ = last_pc >> icache_shift_;
  uint32_t next = h.npc;
  if (h.hwloop_armed) [[unlikely]] {
    if (last_pc == h.hwloop[0].end || last_pc == h.hwloop[1].end)
      next = hwloop_next(last_pc, pc + 2u * b.halfwords, next);
  }
  h.pc = next;
  return next;
}

// iterate_loop's common case, a loop of one superblock without an access (a CRC's or a bit count's
// inner loop, a delay loop), with the clock and the two lines it may look up kept in registers; the
// same rules. The superblock at pc has just run whole, its branch taken back to pc.
uint32_t Core::iterate_one_superblock(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc) {
  isa::Hart& h = hart_;
  memory::ICache::Shortcut* entry_line = nullptr;
  memory::ICache::Shortcut* cross_line = nullptr;
  if (icache_ != nullptr && b.cross != 0) {  // (else it lies in the branch's line: no lookups)
    const uint32_t line = pc >> icache_shift_, next_line = (pc + 2u * b.cross) >> icache_shift_;
    entry_line = &(*shortcuts_)[line % memory::ICache::kShortcutLines];
    cross_line = &(*shortcuts_)[next_line % memory::ICache::kShortcutLines];
    if (entry_line->line != line || cross_line->line != next_line) return pc;
  }
  const hazard::Stall stall = (d.touches & static_cast<uint32_t>(hazard_mask_)) != 0
                                  ? hazard::stall_after(hazard_mask_, d, timing_)
                                  : hazard::Stall{};
  const uint32_t lead = stall.total();
  const uint32_t last_pc = pc + 2u * b.last, fall_through = pc + 2u * b.halfwords;
  const isa::DecodedInsn* const end = &d + b.halfwords;
  uint64_t n = 0;
  bool taken = true;
  while (h.cycle + lead + b.cycles < until_) {
    if (entry_line != nullptr) {
      icache_->hit_shortcut(*entry_line, h.cycle);
      icache_->hit_shortcut(*cross_line, h.cycle + lead + b.cross_cycles);
    }
    h.cycle += lead + b.cycles;
    h.pc = pc;  // (its first instruction may read the PC: an auipc starts a superblock)
    h.npc = fall_through;
    d.exec(h, d);
    h.x[0] = 0;
    h.pc = last_pc;
    for (const isa::DecodedInsn* p = next_slot(d); p != end; p = next_slot(*p)) {
      p->exec(h, *p);
      h.x[0] = 0;
    }
    ++n;
    if (!h.taken) {
      taken = false;
      break;
    }
    h.cycle += timing_.branch_taken_penalty;
  }
  const uint64_t taken_n = taken ? n : n - 1;
  stats_.load_use += n * (b.load_use + stall.load_use);
  stats_.multicycle += n * (b.multicycle + stall.multicycle);
  stats_.jump += n * stall.jump;
  stats_.compressed += n * b.rvc;
  stats_.mac_insns += n * b.mac;
  stats_.branches += n;
  stats_.taken_branches += taken_n;
  stats_.branch += taken_n * timing_.branch_taken_penalty;
  h.instret += n * b.insns;
  if (taken) {
    h.pc = pc;  // (hazard_mask_ is the taken branch's, as after the first pass)
    return pc;
  }
  hazard_mask_ = 0;
  h.pc = fall_through;
  return fall_through;
}

// Describes the loop body from `target` to the superblock at lpc into t (see iterate_loop), keyed
// by the core's state now. False when it cannot run in place; t then remembers that, unless only a
// line outside the shortcut table stood in the way (that may change by the next pass).
bool Core::describe_loop(LoopTrace& t, uint32_t target, uint32_t lpc, bool may_access) {
  t.target = target;
  t.lpc = lpc;
  t.window = code_sums_;
  t.invalidations = code_cache_->invalidations();
  t.mask_at_entry = hazard_mask_;  // the taken branch's (its redirect)
  t.line_at_entry = icache_line_;  // the branch's line
  t.may_access = may_access;
  t.runs_in_place = false;
  t.k = 0;
  // What may change by the loop's next entry (a body not run yet, a line not in the shortcut table):
  // nothing is remembered, and the body is described again then.
  const auto not_remembered = [&t] {
    t.window = nullptr;
    return false;
  };
  uint64_t mask = t.mask_at_entry;
  uint32_t line = t.line_at_entry;
  for (uint32_t pc = target;;) {
    const uint32_t off = pc - code_base_;
    if (off >= code_size_ || t.k == LoopTrace::kMaxPieces) return false;
    const Superblock& b = code_sums_[off >> 1];
    const isa::DecodedInsn& d = code_slots_[off >> 1];
    if (b.state == Superblock::kUnknown) return not_remembered();  // not run yet (a loop entered at its condition)
    if (b.state != Superblock::kLine) return false;
    LoopPiece& p = t.pieces[t.k++];
    p = LoopPiece{};
    p.d = &d;
    p.b = &b;
    p.pc = pc;
    p.step = b.insns == 1;
    if (d.timing_class == static_cast<uint8_t>(TimingClass::kLoad)) p.access = 1;
    if (d.timing_class == static_cast<uint8_t>(TimingClass::kStore)) p.access = 2;
    if (p.access != 0 && !may_access) return false;
    if (p.step ? p.access == 0
               : (b.flags & Superblock::kCrossesAgain) != 0 || (pc != lpc && (b.flags & Superblock::kEndMask) != 0))
      return false;
    if (d.touches & static_cast<uint32_t>(mask)) p.stall = hazard::stall_after(mask, d, timing_);
    if (icache_ != nullptr) {
      if (const uint32_t entry = pc >> icache_shift_; entry != line) {
        p.entry_line = &(*shortcuts_)[entry % memory::ICache::kShortcutLines];
        p.entry_line_no = entry;
        if (p.entry_line->line != entry) return not_remembered();  // (the next pass may file it)
      }
      if (!p.step && b.cross != 0) {
        const uint32_t crossed = (pc + 2u * b.cross) >> icache_shift_;
        p.cross_line = &(*shortcuts_)[crossed % memory::ICache::kShortcutLines];
        p.cross_line_no = crossed;
        if (p.cross_line->line != crossed) return not_remembered();
      }
    }
    p.last = p.step ? &d : &d + b.last;
    p.last_pc = p.step ? pc : pc + 2u * b.last;
    p.npc = pc + (p.step ? d.len : 2u * b.halfwords);
    p.walk = p.step ? &d : next_slot(d);
    p.end = p.step ? &d : &d + b.halfwords;
    p.lead = p.stall.total() + (p.step ? 1 : 0);
    p.cycles = p.step ? 0 : b.cycles;
    p.fit = p.step ? 0 : p.stall.total() + b.cycles;
    p.cross_cycles = b.cross_cycles;
    p.line_after = p.last_pc >> icache_shift_;
    if (p.step)
      p.mask_after = p.access == 1 ? hazard::after_load(d) : 0;
    else
      p.mask_after = (b.flags & Superblock::kEndsWithHazard) ? hazard::left_by(*p.last, timing_) : 0;
    mask = p.mask_after;
    line = p.line_after;
    if (pc == lpc) break;
    pc += p.step ? d.len : 2u * b.halfwords;
    if (pc > lpc) return false;
  }
  t.runs_in_place = true;
  return true;
}

// The superblock at lpc has just run whole (superblock_loop) and its final branch went back to
// `target`, at or before it: if the code from target to that branch is a loop body that every pass
// runs the same way, the next passes run here, without the core's loop around each piece of the
// body, until the branch falls through, a pass would reach until_, or an access takes the memory's
// slow path. The body must be superblocks and data accesses that are superblocks of one instruction
// in a row (no other branch or jump in it, nothing the core steps for its operands or state); the
// lines it crosses held by the icache shortcut table (one crossing per superblock at most); no
// hardware loop armed; no hazard word left by the branch; no data access at all on a core that stops
// at accesses (may_access false: the scheduler must see each). Each piece then costs what the core's
// loop would charge it: its entry's stall after the piece before it (the same every pass), its sums,
// its access's memory latency, the branch's penalty; the lines are looked up through the table at the
// cycles the step looks them up at; the counts are added once, for all the passes. A pass that cannot
// go on as the others leaves the core exactly where the core's loop would stand (at a piece's start,
// or after its issue, finishing the access as run_superblock does). Returns the PC to go on from.
uint32_t Core::iterate_loop(uint32_t target, const Superblock& lb, uint32_t lpc, bool may_access) {
  isa::Hart& h = hart_;
  constexpr uint8_t kShape = Superblock::kEndMask | Superblock::kEndsWithHazard | Superblock::kCrossesAgain;
  // (At or after until_ nothing runs: that includes an access that a device blocked or retried,
  // after which dispatch returns its own PC with until_ 0.)
  if (h.cycle >= until_ || lb.state != Superblock::kLine || lb.insns == 1 ||
      (lb.flags & kShape) != Superblock::kEndsBranch || h.hwloop_armed || lpc - target >= Superblock::kMaxBytes)
    return target;
  if (target == lpc && (code_slots_[(lpc - code_base_) >> 1].tags & (isa::tag::kLoad | isa::tag::kStore)) == 0)
    return iterate_one_superblock(code_slots_[(lpc - code_base_) >> 1], lb, lpc);
  // The body as described the last time (kept per core: four loops), or described now.
  static_assert(std::tuple_size_v<decltype(loop_traces_)> == 4);
  LoopTrace& t = loop_traces_[((lpc >> 1) * 0x9E3779B1u) >> 30];  // (Fibonacci hashing: the top two bits)
  bool known = t.lpc == lpc && t.target == target && t.window == code_sums_ &&
               t.invalidations == code_cache_->invalidations() && t.mask_at_entry == hazard_mask_ &&
               t.line_at_entry == icache_line_ && t.may_access == may_access;
  if (known && !t.runs_in_place) return target;
  // Its lines still in the shortcut table (the pieces before lpc have not run yet this time when the
  // loop is entered at its condition: other code may have taken their lines' entries meanwhile).
  for (unsigned j = 0; known && j < t.k; ++j) {
    const LoopPiece& p = t.pieces[j];
    known = (p.entry_line == nullptr || p.entry_line->line == p.entry_line_no) &&
            (p.cross_line == nullptr || p.cross_line->line == p.cross_line_no);
  }
  if (!known && !describe_loop(t, target, lpc, may_access)) return target;
  LoopPiece* const pieces = t.pieces;
  const unsigned k = t.k;
  const uint64_t mask_at_entry = t.mask_at_entry;

  // The counts of `passes` whole passes (`taken` of them ending with the branch taken) and of the
  // pieces before piece i of the next one, and the core's state at piece i's start, or after its
  // issue.
  uint64_t passes = 0;
  unsigned i = 0;
  auto settle = [&](bool at_issue, uint64_t taken) {
    for (unsigned j = 0; j < k; ++j) {
      const LoopPiece& p = pieces[j];
      const uint64_t times = passes + (j < i ? 1 : 0);
      const Superblock& b = *p.b;
      stats_.load_use += times * (p.stall.load_use + (p.step ? 0u : b.load_use));
      stats_.multicycle += times * (p.stall.multicycle + (p.step ? 0u : b.multicycle));
      stats_.jump += times * p.stall.jump;
      stats_.compressed += times * (p.step ? p.d->rvc : b.rvc);
      stats_.mac_insns += times * (p.step ? p.d->mac : b.mac);
      h.instret += times * b.insns;
      if (p.access == 1) stats_.loads += times;
      if (p.access == 2) stats_.stores += times;
    }
    stats_.branches += passes;
    stats_.taken_branches += taken;
    stats_.branch += taken * timing_.branch_taken_penalty;
    const LoopPiece& before = pieces[i == 0 ? k - 1 : i - 1];
    prev_ = before.last;
    h.pc = pieces[i].pc;
    if (at_issue) {
      const hazard::Stall& st = pieces[i].stall;
      stats_.load_use += st.load_use;
      stats_.multicycle += st.multicycle;
      stats_.jump += st.jump;
      hazard_mask_ = 0;
      icache_line_ = pieces[i].pc >> icache_shift_;
    } else {
      hazard_mask_ = i == 0 ? mask_at_entry : before.mask_after;
      icache_line_ = before.line_after;
    }
  };

  // The pass loop keeps the clock and until_ in registers: nothing a pass runs changes until_ or
  // throws (its accesses lie in the RAM window the inline paths serve, so they reach no device and
  // cannot fault: one that would leaves the loop first); the hart's clock is stored before each
  // piece's first instruction and wherever the loop ends.
  uint64_t cycle = h.cycle;
  const uint64_t until = until_;
  for (;; ++passes) {
    for (i = 0; i < k; ++i) {
      const LoopPiece& p = pieces[i];
      // The core's loop takes the piece that would reach until_, and an access outside the RAM
      // window the inline paths serve (it may reach a device, which may read the core's counts),
      // with the counts settled.
      if (cycle + p.fit >= until || (p.access != 0 && !view_.in_fast_ram(isa::effective_address(h, *p.d))))
          [[unlikely]] {
        h.cycle = cycle;
        settle(false, passes);
        return p.pc;
      }
      if (p.entry_line != nullptr) icache_->hit_shortcut(*p.entry_line, cycle);
      h.pc = p.pc;
      h.npc = p.npc;
      h.cycle = cycle;
      const isa::DecodedInsn& d = *p.d;
      d.exec(h, d);
      h.x[0] = 0;
      uint32_t cost = p.lead;
      if (p.access != 0) {
        if (const uint32_t record = view_.access_record(); record != 0) [[unlikely]] {
          if (record & memory::AddressSpace::kSlowAccess) {  // the rest as run_superblock and the step do it
            settle(true, passes);
            finish_access(d, p.pc, p.step ? cost : cost + 1);
            return h.pc;
          }
          view_.take_access_record();
          count_external(p.access == 1, record);
          cost += record;
          if (!p.step && cycle + cost + p.cycles >= until) [[unlikely]] {  // only the access runs
            settle(true, passes);
            count_access(d, p.access == 1);
            return run_part(d, *p.b, p.pc, p.pc + d.len, cost);
          }
        }
      }
      if (p.cross_line != nullptr) icache_->hit_shortcut(*p.cross_line, cycle + cost + p.cross_cycles);
      cycle += cost + p.cycles;
      h.pc = p.last_pc;
      for (const isa::DecodedInsn *q = p.walk, *const end = p.end; q != end; q = next_slot(*q)) {
        q->exec(h, *q);
        h.x[0] = 0;
      }
    }
    if (!h.taken) break;
    cycle += timing_.branch_taken_penalty;
  }
  // The branch fell through at the end of a pass: that pass is counted whole, its branch not taken.
  h.cycle = cycle;
  ++passes;
  i = 0;
  settle(false, passes - 1);
  hazard_mask_ = 0;
  h.pc = lpc + 2u * lb.halfwords;
  return h.pc;
}

// The instruction at slot `off` of the code window, in front of which the loop stands: its
// superblock (summed on first use), or the step for an instruction that is none's (or the last of
// one: a superblock of one instruction is the step).
[[gnu::always_inline]] inline uint32_t Core::dispatch(const isa::DecodedInsn& d, const Superblock& b, uint32_t pc) {
  if (b.state != Superblock::kLine || b.insns == 1) [[unlikely]] {
    if (b.state == Superblock::kUnknown) sum_superblock(pc - code_base_);
    if (b.state != Superblock::kLine || b.insns == 1) {
      step_inline<false>(d, pc);
      return hart_.pc;
    }
  }
  return run_superblock(d, b, pc);
}

// Whether the core stops in front of d, a data access at or after access_limit_ (where it stops
// at accesses: the cluster's scheduler), with its address noted.
[[gnu::always_inline]] inline bool Core::stops_in_front(const isa::DecodedInsn& d) {
  if ((d.tags & (isa::tag::kLoad | isa::tag::kStore)) == 0 || hart_.cycle < access_limit_) return false;
  at_access_ = true;
  access_addr_ = isa::effective_address(hart_, d);
  return true;
}

// The instructions retired since the retired count was `before` (none: nothing to report), from
// first_pc to `last`, which went on to next_pc, to the block observer.
[[gnu::always_inline]] inline void Core::report_block(uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc,
                                                     uint64_t before) {
  if (hart_.instret != before) block_observer_->retire_block(*this, first_pc, last, next_pc, hart_.instret - before);
}

// The core's loop: by superblocks where the code window has them, else one instruction at a time;
// traced (kTrace: every instruction to the observer, one at a time), reporting each superblock,
// part or step to the block observer (kBlocks), or plain.
template <bool kTrace, bool kBlocks, bool kStopAtMemory>
void Core::loop() {
  static_assert(!(kTrace && kBlocks), "one observer at a time");
  // (sums_ok_ is that of the current code window; outside it, superblock_loop finds the window)
  if (sums_ok_ || hart_.pc - code_base_ >= code_size_) [[likely]] {
    if constexpr (!kTrace) {
      superblock_loop<kStopAtMemory, kBlocks, false>();
      return;
    } else if (gate_for_ != nullptr && gate_for_ == observer_) {  // a traced loop with its gate
      superblock_loop<kStopAtMemory, false, true>();
      return;
    }
  }
  step_loop<kTrace, kBlocks, kStopAtMemory>();
}

// The loop one instruction at a time: traced (kTrace), reporting each instruction to the block
// observer (kBlocks), or plain.
template <bool kTrace, bool kBlocks, bool kStopAtMemory>
void Core::step_loop() {
  // The PC goes from one instruction to the next in a register: read back from the hart, it would
  // wait for its own store every instruction.
  uint32_t pc = hart_.pc;
  while (hart_.cycle < until_) {
    const isa::DecodedInsn& d = fetch_fast(pc);
    if constexpr (!kTrace) {
      if (break_hook_ && at_break(pc)) [[unlikely]]
        return;
    }
    if constexpr (kStopAtMemory) {
      if (stops_in_front(d)) return;
    }
    if constexpr (kBlocks) {
      const uint64_t before = hart_.instret;
      step_inline<false>(d, pc);
      report_block(pc, d, hart_.pc, before);
    } else {
      step_inline<kTrace>(d, pc);
    }
    pc = hart_.pc;
  }
}

// loop() by superblocks: the same stops (until_, a data access at or after access_limit_), a
// superblock at a time. kBlocks: each superblock, part or step is reported to the block observer,
// and no loop runs in place (each pass is reported). kGated: the observer's gate (set_observer_gate)
// is on, so an instruction in its ranges is stepped with the observer, and no loop runs in place.
template <bool kStopAtMemory, bool kBlocks, bool kGated>
[[gnu::always_inline]] inline void Core::superblock_loop() {
  uint32_t pc = hart_.pc;
  while (hart_.cycle < until_) {
    const uint32_t off = pc - code_base_;
    if (off >= code_size_) [[unlikely]] {
      fetch_slow(pc);  // decodes it and moves to its window
      if (!sums_ok_) [[unlikely]]
        return loop<kGated, kBlocks, kStopAtMemory>();
      continue;
    }
    const isa::DecodedInsn& d = code_slots_[off >> 1];
    const Superblock& b = code_sums_[off >> 1];
    // A summed entry's slot is decoded (a store into code clears the entries of the slots it
    // clears), so only an instruction that no superblock covers is looked at again. A breakpoint's
    // entry is looked at as the core arrives at it, before it may stop in front of an access there
    // (a core that the scheduler lets go on through that access arrived at it earlier).
    if (b.state != Superblock::kLine) [[unlikely]] {
      if (d.exec == nullptr) {
        fetch_slow(pc);  // decodes it
        continue;
      }
      if (b.state == Superblock::kBreak && break_hit(pc)) [[unlikely]]
        return;
    }
    if constexpr (kStopAtMemory) {
      if (stops_in_front(d)) {
        stop_pc_ = pc;
        stop_slot_ = &d;
        stop_sums_ = &b;
        return;
      }
    }
    if constexpr (kBlocks) {
      const uint64_t before = hart_.instret;
      const uint32_t next = dispatch(d, b, pc);
      report_block(pc, *prev_, next, before);
      pc = next;
      continue;
    }
    if constexpr (kGated) {
      if (in_gate(pc)) {
        step_inline<true>(d, pc);
        pc = hart_.pc;
      } else {
        pc = dispatch(d, b, pc);
      }
      continue;
    }
    const uint32_t next = dispatch(d, b, pc);
    // A branch back to the superblock's own entry or before it: a loop that may run in place (a
    // core that stops at accesses tries only the loops of one superblock, which cannot hold one).
    if constexpr (kStopAtMemory)
      pc = next != pc ? next : iterate_loop(next, b, pc, false);
    else
      pc = next > pc ? next : iterate_loop(next, b, pc, true);
  }
}

// The functional mode's loop: each instruction's semantics, and of the loop's work only what they
// need (hardware loops, the event unit's block and replay, wfi, ebreak, an interrupt enabled by a
// CSR write or mret, the profiler's free stores). Every instruction costs one cycle.
template <bool kTrace>
void Core::loop_functional() {
  isa::Hart& h = hart_;
  uint32_t pc = h.pc;
  while (h.cycle < until_) {
    const isa::DecodedInsn& d = fetch_fast(pc);
    h.npc = pc + d.len;
    if constexpr (kTrace) note_access(d);
    d.exec(h, d);
    h.x[0] = 0;
    if (blocked_) [[unlikely]] {
      undo_blocked(pc, 1);
      return;
    }
    constexpr uint32_t kSpecial = 1u << static_cast<unsigned>(TimingClass::kStore) |
                                  1u << static_cast<unsigned>(TimingClass::kCsr) |
                                  1u << static_cast<unsigned>(TimingClass::kMret) |
                                  1u << static_cast<unsigned>(TimingClass::kWfi) |
                                  1u << static_cast<unsigned>(TimingClass::kEbreak);
    const bool counted = ((kSpecial >> d.timing_class) & 1u) == 0 || functional_step_end(d);
    if (h.hwloop_armed) [[unlikely]] {
      if (pc == h.hwloop[0].end || pc == h.hwloop[1].end) hwloop_step(pc);
    }
    if (counted) [[likely]] {  // (a free store is not an instruction)
      ++h.instret;
      ++h.cycle;
    }
    if constexpr (kTrace) observer_->retire(*this, d, pc, counted ? 1 : 0);
    pc = h.npc;
    h.pc = pc;
  }
  view_.take_access_record();  // (latencies are not counted in this mode)
}

// The classes of loop_functional's kSpecial after their semantics; false for a free store.
bool Core::functional_step_end(const isa::DecodedInsn& d) {
  switch (static_cast<TimingClass>(d.timing_class)) {
    case TimingClass::kStore:
      if (!refund_) return true;
      refund_ = false;
      return false;
    case TimingClass::kCsr:
    case TimingClass::kMret:
      if (irq_ready()) set_irq_lines(hart_.mip);  // MIE was just set with a line pending
      return true;
    case TimingClass::kWfi:
      set_state(CoreState::kSleeping);
      until_ = 0;
      return true;
    case TimingClass::kEbreak:
      if (hart_.halted) {
        set_state(CoreState::kHalted);
        until_ = 0;
      }
      return true;
    default:
      return true;
  }
}

void Core::handle_illegal_csr(const isa::IllegalCsr& e) {
  const isa::DecodedInsn& d = fetch(hart_.pc);
  if (!hart_.illegal_traps)
    fault(fmt::format("illegal instruction 0x{:08x} ({}: CSR 0x{:03x} does not exist or is "
                      "read-only)",
                      d.raw, decoder_.disassemble(d, hart_.pc), e.csr));
  hart_.take_exception(isa::cause::kIllegalInstruction, isa::vector::kIllegal, d.raw);
  ++hart_.cycle;
  ++illegal_csrs_;
  hart_.pc = hart_.npc;
}

// Runs body; turns what the semantics and the memory system throw into the core's own handling:
// an illegal CSR traps (or faults) and returns false so that the caller resumes after the trap;
// other faults get the core's name and PC.
template <typename F>
bool Core::guarded(F&& body) {
  try {
    body();
    return true;
  } catch (const isa::IllegalCsr& e) {
    handle_illegal_csr(e);
    return false;
  } catch (const isa::IllegalInstruction& e) {
    fault(e.len == 2 ? fmt::format("illegal instruction 0x{:04x}", e.word)
                     : fmt::format("illegal instruction 0x{:08x}", e.word));
  } catch (const CoreFault&) {
    throw;
  } catch (const GuestFault& e) {
    fault(e.what());  // an access fault from the memory system or a device: add PC and core
  }
}

uint32_t Core::step() {
  uint32_t cycles = 1;
  guarded([&] {
    const uint32_t pc = hart_.pc;
    const isa::DecodedInsn& d = fetch_fast(pc);
    cycles = observer_ != nullptr ? step_inline<true>(d, pc) : step_inline<false>(d, pc);
  });
  return cycles;
}

void Core::wake(uint64_t cycle) {
  if (state_ != CoreState::kSleeping) return;
  set_state(CoreState::kRunning);
  sleep_until(cycle);
  sleep_bucket_ = &CoreStats::sleep;
  if (wake_hook_) wake_hook_();
}

// Interrupt entry (as pulp-rt kernel/irq.c uses it): the highest pending line wins [U: RI5CY's event unit
// gives the IRQ id; the priority order among several pending lines is not documented for GAP8].
// The entry costs trap_entry_cycles like an exception, and the pipeline state is flushed.
void Core::take_interrupt() {
  unsigned irq = 31u - static_cast<unsigned>(__builtin_clz(hart_.mip));
  if (irq_ack_) irq_ack_(irq);  // the event unit clears buffer bit irq and updates the lines
  hart_.take_interrupt(irq);
  ++interrupts_;
  hart_.cycle += timing_.trap_entry_cycles;
  stats_.multicycle += timing_.trap_entry_cycles;
  hazard_mask_ = 0;
  prev_ = &kNoInsn;
  icache_line_ = ~0u;
}

uint64_t Core::run(uint64_t until, bool stop_at_memory, uint64_t access_limit) {
  at_access_ = false;
  if (state_ != CoreState::kRunning) return hart_.cycle;
  until_ = until;
  access_limit_ = access_limit;
  stop_requested_ = false;
  for (;;) {
    if (irq_ready()) [[unlikely]]
      take_interrupt();
    irq_stop_ = false;
    bool done = guarded([&] {
      if (functional_) [[unlikely]]
        observer_ != nullptr ? loop_functional<true>() : loop_functional<false>();
      else if (observer_ != nullptr)
        stop_at_memory ? loop<true, false, true>() : loop<true, false, false>();
      else if (block_observer_ != nullptr)
        stop_at_memory ? loop<false, true, true>() : loop<false, true, false>();
      else
        stop_at_memory ? loop<false, false, true>() : loop<false, false, false>();
    });
    if (!done) continue;
    // The loop was cut short for an interrupt alone: take it and go on to `until`.
    if (irq_stop_ && !stop_requested_ && state_ == CoreState::kRunning && !at_access_) {
      until_ = until;
      continue;
    }
    return hart_.cycle;
  }
}

uint64_t Core::run_to_access_general(uint64_t until, uint64_t access_limit) {
  run(until, true, access_limit);
  return at_access_ && state_ == CoreState::kRunning ? hart_.cycle : kNotAtAccess;
}

template <bool kFromAccess, bool kBlocks, bool kGated>
[[gnu::always_inline]] inline uint64_t Core::run_to_access_fast(uint64_t until, uint64_t access_limit) {
  if constexpr (!kBlocks && !kGated) {
    if (general_entry_) [[unlikely]] {  // an observer, an IRQ line up, or not running
      if (blocks_entry_) return run_to_access_fast<kFromAccess, true, false>(until, access_limit);  // (a block observer)
      if (gated_entry_) return run_to_access_fast<kFromAccess, false, true>(until, access_limit);  // (a gated observer)
      return run_to_access_general(until, access_limit);
    }
  }
  at_access_ = false;
  until_ = until;
  run_until_ = until;  // until_ may be cut to 0 during the loop; access_limit_ is not changed
  access_limit_ = access_limit;
  stop_requested_ = false;
  irq_stop_ = false;
  // As run()'s loop: after an illegal CSR trapped, or when the loop was cut short for an interrupt
  // alone, the general entry goes on (it takes the interrupt first). The arguments are read back
  // from members, so that they are not kept on the host's stack across the loop.
  // kFromAccess: the first instruction is a data access known to issue before access_limit (the
  // core stopped in front of it, and the scheduler now lets it go): it runs without the test.
  if (!guarded([&] {
        if constexpr (kFromAccess) {
          if (hart_.cycle >= until_) return;
          const uint32_t pc = hart_.pc;
          const uint64_t before = hart_.instret;  // (kBlocks)
          if (kGated && in_gate(pc)) {
            step_inline<true>(fetch_fast(pc), pc);
          } else if (pc == stop_pc_ && stop_slot_->exec != nullptr) [[likely]] {  // (sums_ok_: the window's)
            dispatch(*stop_slot_, *stop_sums_, pc);
          } else {
            const isa::DecodedInsn& d = fetch_fast(pc);
            if (sums_ok_) [[likely]]
              dispatch(d, code_sums_[(pc - code_base_) >> 1], pc);
            else
              step_inline<false>(d, pc);
          }
          if constexpr (kBlocks) report_block(pc, *prev_, hart_.pc, before);
        }
        loop<kGated, kBlocks, true>();
      })) [[unlikely]]
    return run_to_access_general(run_until_, access_limit_);
  if (at_access_) [[likely]]
    return hart_.cycle;  // the loop returns in front of an access only while running
  if (irq_stop_ && !stop_requested_ && state_ == CoreState::kRunning) [[unlikely]]
    return run_to_access_general(run_until_, access_limit_);
  return kNotAtAccess;
}

[[gnu::flatten]] uint64_t Core::run_to_access(uint64_t until, uint64_t access_limit) {
  return run_to_access_fast<false, false, false>(until, access_limit);
}

[[gnu::flatten]] uint64_t Core::run_from_access(uint64_t until, uint64_t access_limit) {
  return run_to_access_fast<true, false, false>(until, access_limit);
}

void Core::sleep_until(uint64_t cycle) {
  if (cycle > hart_.cycle) {
    stats_.*sleep_bucket_ += cycle - hart_.cycle;
    if (sleep_hook_) [[unlikely]]
      sleep_hook_(hart_.cycle, cycle);
    hart_.cycle = cycle;
  }
}

template void Core::loop<true, false, true>();
template void Core::loop<true, false, false>();
template void Core::loop<false, true, true>();
template void Core::loop<false, true, false>();
template void Core::loop<false, false, true>();
template void Core::loop<false, false, false>();

}  // namespace gap8::sim
