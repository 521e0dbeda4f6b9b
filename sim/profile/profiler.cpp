#include "sim/profile/profiler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/core/timing.hpp"
#include "sim/error.hpp"
#include "sim/soc/gap8_soc.hpp"
#include "sim/symbols.hpp"

namespace gap8::profile {

const std::array<BucketField, 12> kBuckets = {{
    {"exec", &Breakdown::exec},
    {"load_use", &Breakdown::load_use},
    {"branch", &Breakdown::branch},
    {"jump", &Breakdown::jump},
    {"multicycle", &Breakdown::multicycle},
    {"misaligned", &Breakdown::misaligned},
    {"tcdm_conflict", &Breakdown::tcdm_conflict},
    {"icache_miss", &Breakdown::icache_miss},
    {"memory", &Breakdown::memory},
    {"event_wait", &Breakdown::event_wait},
    {"dma_wait", &Breakdown::dma_wait},
    {"sleep", &Breakdown::sleep},
}};

Breakdown Breakdown::of(const sim::CoreStats& s) {
  Breakdown b;
  b.exec = s.instructions;
  b.load_use = s.load_use;
  b.branch = s.branch;
  b.jump = s.jump;
  b.multicycle = s.multicycle;
  b.misaligned = s.misaligned;
  b.tcdm_conflict = s.tcdm_conflict;
  b.icache_miss = s.imiss;
  b.memory = s.memory;
  b.event_wait = s.elw;
  b.sleep = s.sleep;
  b.dma_wait = s.dma_wait;
  b.loads = s.loads;
  b.stores = s.stores;
  return b;
}

uint64_t Breakdown::cycles() const {
  uint64_t c = 0;
  for (const BucketField& f : kBuckets) c += this->*f.field;
  return c;
}

Breakdown& Breakdown::operator+=(const Breakdown& o) {
  for (const BucketField& f : kBuckets) this->*f.field += o.*f.field;
  loads += o.loads;
  stores += o.stores;
  return *this;
}

Breakdown Breakdown::operator-(const Breakdown& o) const {
  Breakdown r = *this;
  for (const BucketField& f : kBuckets) r.*f.field -= o.*f.field;
  r.loads -= o.loads;
  r.stores -= o.stores;
  return r;
}

Profiler::Profiler(soc::Gap8Soc& soc, ProfilerOptions options)
    : soc_(soc), options_(options), symbols_(soc.program().symbols) {
  cores_.push_back(&soc.fc());
  info_.push_back({soc.fc().name(), false, &soc.fc_clock()});
  for (unsigned c = 0; c < soc.cluster().cores(); ++c) {
    cores_.push_back(&soc.cluster().core(c));
    info_.push_back({soc.cluster().core(c).name(), true, &soc.cl_clock()});
  }
  stacks_.resize(cores_.size());
  tracks_.resize(cores_.size());
  for (size_t i = 0; i < cores_.size(); ++i) {
    const unsigned key = hart_key(cores_[i]->hart().hartid);
    for (size_t j = 0; j < i; ++j)
      if (hart_key(cores_[j]->hart().hartid) == key)
        throw std::logic_error(fmt::format("profiler: cores {} and {} have the same hart key", j, i));
    track_index_[key] = static_cast<uint8_t>(i);
  }
  soc.region_device().set_listener(this);
  if (options_.timeline) {
    for (size_t i = 0; i < cores_.size(); ++i)
      cores_[i]->set_sleep_hook([this, i](uint64_t from, uint64_t to) {
        sleep_event(static_cast<int>(i), from, to);
        tracks_[i].last_sleep += to - from;
      });
  }
  dma::Mchan& mchan = soc.cluster().dma();
  set_dma_counters([&mchan] { return DmaBytes{mchan.stats().bytes_to_l1, mchan.stats().bytes_to_l2}; });
  // The engines' observers are called once per transfer: the byte bins always, the timeline's
  // events with --timeline.
  const soc::DomainClock* cl = &soc.cl_clock();
  mchan.set_transfer_observer([this, cl](unsigned ch, uint64_t start, uint64_t end, uint32_t bytes, bool to_l1) {
    dma_bytes(to_l1 ? kClusterToL1 : kClusterToL2, cl->ps(start), cl->ps(end), bytes);
    if (options_.timeline)
      dma_transfer(0, cl->ps(start), cl->ps(end),
                   fmt::format("{} {} B ({})", to_l1 ? "L2->L1" : "L1->L2", bytes, ch == 8 ? "FC" : fmt::format("CL{}", ch)));
  });
  // The micro-DMA's transfers: the byte bins, the frame loop's camera frames and UART packets, and
  // the timeline.
  soc.udma().set_transfer_observer([this](unsigned p, uint64_t start, uint64_t end, uint32_t bytes, bool rx) {
    dma_bytes(rx ? kMicroToL2 : kMicroFromL2, start, end, bytes);
    if (p == dma::Udma::kCpi && rx) frames_.camera_frame(end);
    if (p == dma::Udma::kUart && !rx) frames_.uart_tx(start, end);
    if (!options_.timeline) return;
    const char* dir = p == dma::Udma::kHyper ? (rx ? "L3->L2" : "L2->L3") : (rx ? "RX" : "TX");
    dma_transfer(1, start, end, fmt::format("{} {} B (periph {})", dir, bytes, p));
  });
}

Profiler::~Profiler() {
  soc_.region_device().set_listener(nullptr);
  if (options_.timeline)
    for (sim::Core* c : cores_) c->set_sleep_hook({});
  soc_.cluster().dma().set_transfer_observer(nullptr);
  soc_.udma().set_transfer_observer(nullptr);
  if (!block_caches_.empty()) {  // attach_blocks: the cores' fast loop as it was
    for (sim::Core* c : cores_) c->set_block_observer(nullptr);
    for (sim::DecodeCache* cache : block_caches_) cache->set_boundaries({});
  }
}

uint64_t Profiler::now_ps(int core_index) const {
  return info_[core_index].clock->ps(core(core_index).cycle());
}

std::vector<Breakdown> Profiler::snapshot(uint64_t t_ps) const {
  std::vector<Breakdown> s(cores_.size());
  for (size_t i = 0; i < cores_.size(); ++i) {
    const sim::Core& c = *cores_[i];
    s[i] = Breakdown::of(c.stats());
    if (c.state() == sim::CoreState::kSleeping) {
      uint64_t t = info_[i].clock->cycles_floor(t_ps);
      if (t > c.cycle())  // sleep not yet charged, in the bucket it will be charged to
        (c.sleep_bucket() == &sim::CoreStats::dma_wait ? s[i].dma_wait : s[i].sleep) += t - c.cycle();
    }
  }
  return s;
}

void Profiler::region_begin(int core_index, const std::string& name, uint64_t macs) {
  Open o;
  o.name = name;
  o.macs = macs;
  o.start_ps = now_ps(core_index);
  o.snap = snapshot(o.start_ps);
  // The owner's statistics are its clock here: they include the stalls charged before the marker
  // store executes (its fetch's icache refill), which its clock takes only after the store.
  o.start_cycle = o.snap[core_index].cycles();
  if (by_name_.find(name) == by_name_.end()) {  // regions are listed in the order first entered
    const auto& st = stacks_[core_index];
    by_name_.emplace(name, regions_.size());
    RegionStats r;
    r.name = name;
    r.parent = st.empty() ? "" : st.back().name;
    r.owner = core_index;
    r.depth = static_cast<unsigned>(st.size());
    r.cores.resize(cores_.size());
    regions_.push_back(std::move(r));
  }
  o.dma = dma_now();
  stacks_[core_index].push_back(std::move(o));
}

void Profiler::region_end(int core_index, const std::string& name) {
  auto& st = stacks_[core_index];
  if (st.empty())
    throw GuestFault(fmt::format("profile region '{}' ended on core {}, which has no open region", name,
                                 info_[core_index].name));
  if (st.back().name != name)
    throw GuestFault(fmt::format("profile region '{}' ended on core {} while '{}' is the innermost open "
                                 "region (regions must nest)",
                                 name, info_[core_index].name, st.back().name));
  close(core_index, now_ps(core_index));
}

void Profiler::close(int core_index, uint64_t t_ps) {
  auto& st = stacks_[core_index];
  Open o = std::move(st.back());
  st.pop_back();
  std::vector<Breakdown> snap = snapshot(t_ps);
  DmaBytes dma = dma_now();
  RegionStats& r = regions_[by_name_.at(o.name)];
  ++r.calls;
  r.cycles += snap[core_index].cycles() - o.start_cycle;
  r.macs += o.macs;
  for (size_t i = 0; i < cores_.size(); ++i) r.cores[i] += snap[i] - o.snap[i];
  r.dma.l2_to_l1 += dma.l2_to_l1 - o.dma.l2_to_l1;
  r.dma.l1_to_l2 += dma.l1_to_l2 - o.dma.l1_to_l2;
  if (st.empty()) {
    if (spans_.size() < kMaxSpans)
      spans_.push_back({o.name, core_index, o.start_ps, t_ps});
    else
      ++spans_dropped_;
  }
  if (options_.timeline) events_.push_back({core_index, o.name, "region", o.start_ps, t_ps});
  if (st.empty()) frames_.region(core_index, o.name, o.start_ps, t_ps);
}

const RegionStats* Profiler::region(const std::string& name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &regions_[it->second];
}

uint64_t Profiler::total_macs() const {
  uint64_t m = 0;
  for (const RegionStats& r : regions_)
    if (r.depth == 0) m += r.macs;
  return m;
}

void Profiler::dma_transfer(unsigned engine, uint64_t start_ps, uint64_t end_ps, const std::string& what) {
  if (options_.timeline) events_.push_back({-1 - static_cast<int>(engine), what, "dma", start_ps, end_ps});
}

// ---- Per-instruction observation (traced loop only) ----------------------------------------------

const sim::Symbol* Profiler::function_at(CoreTrack& t, uint32_t pc) {
  const sim::Symbol* s = symbols_.find(pc);
  t.cur = s;
  t.cur_counters = &t.fns[s];
  if (s != nullptr && s->size != 0 && pc - s->addr < s->size) {
    t.lo = s->addr;
    t.hi = s->addr + s->size;
  } else {
    t.lo = pc;
    t.hi = pc + 2;
  }
  return s;
}

void Profiler::enter(CoreTrack& t, const sim::Symbol* fn, uint64_t now, bool tail, bool trap) {
  t.stack.push_back({fn, tail, trap});
  FnCounters& f = t.fns[fn];
  ++f.calls;
  if (f.active++ == 0) f.outer_entry = now;
}

// Leaves the top frame (the stack is not empty), closing its function's inclusive cycles if that
// was its outermost frame; returns it.
Profiler::Frame Profiler::pop_frame(CoreTrack& t, uint64_t now) {
  const Frame f = t.stack.back();
  t.stack.pop_back();
  FnCounters& c = t.fns[f.fn];
  if (--c.active == 0) c.inclusive += now - c.outer_entry;
  return f;
}

// A return: it leaves the top frame, and the frames below it that tail calls replaced (a function
// entered by a tail call returns to its caller's caller).
void Profiler::leave(CoreTrack& t, uint64_t now) {
  while (!t.stack.empty() && pop_frame(t, now).tail) {
  }
}

// An mret: it leaves the frames down to the one the last trap entered (none if no trap is open:
// boot code may use mret to start a program).
void Profiler::leave_trap(CoreTrack& t, uint64_t now) {
  bool open = false;
  for (const Frame& f : t.stack) open |= f.trap;
  while (open && !t.stack.empty()) open = !pop_frame(t, now).trap;
}

// One sleep period of a core; one that starts where the core's last one ended extends it (a core
// woken for a cycle already under way, a wake-up into another wait).
void Profiler::sleep_event(int core_index, uint64_t start_cycle, uint64_t end_cycle) {
  const soc::DomainClock& clk = *info_[core_index].clock;
  CoreTrack& t = tracks_[core_index];
  if (t.sleep_event < events_.size() && events_[t.sleep_event].end_ps == clk.ps(start_cycle)) {
    events_[t.sleep_event].end_ps = clk.ps(end_cycle);
    return;
  }
  t.sleep_event = events_.size();
  events_.push_back({core_index, "sleep", "sleep", clk.ps(start_cycle), clk.ps(end_cycle)});
}

void Profiler::retire(const sim::Core& c, const isa::DecodedInsn& d, uint32_t pc, uint32_t /*cycles*/) {
  account(c, pc, d, c.hart().npc);
}

void Profiler::retire_block(const sim::Core& c, uint32_t first_pc, const isa::DecodedInsn& last, uint32_t next_pc,
                            uint64_t /*count*/) {
  account(c, first_pc, last, next_pc);
}

// The fast loop's runs of instructions as blocks: superblocks end at every address where the
// symbol that SymbolTable::find gives may change (each symbol's start and end), so all the
// instructions of a block lie in the function of its first; calls, returns, tail calls and mret
// are last instructions. So a block is accounted as its instructions one by one would be.
void Profiler::attach_blocks() {
  std::vector<uint32_t> pcs;
  for (const sim::Symbol& sym : symbols_.symbols()) {
    pcs.push_back(sym.addr);
    pcs.push_back(sym.addr + sym.size);
  }
  std::sort(pcs.begin(), pcs.end());
  pcs.erase(std::unique(pcs.begin(), pcs.end()), pcs.end());
  for (auto& [cache, slots] : sim::Core::code_slots_of(cores_, pcs)) {
    cache->set_boundaries(slots);
    block_caches_.push_back(cache);
  }
  for (sim::Core* c : cores_) c->set_block_observer(this);
}

// Instructions retired in a row in the function of first_pc, the last one `last`, which went on to
// next_pc. They are counted as the core counts them (its retired count): a store the profiler's
// region markers made free is not an instruction of the program. Their cycles are the clock's
// advance, which is the sum of the core's cycle buckets (stats().cycles(), which finish() reads):
// every cycle of the clock is in one bucket.
void Profiler::account(const sim::Core& c, uint32_t pc, const isa::DecodedInsn& d, uint32_t next_pc) {
  CoreTrack& t = track_of(c);
  const uint64_t count = c.hart().instret - t.last_instret;
  t.last_instret = c.hart().instret;
  const uint64_t total = c.cycle();
  const sim::Symbol* fn = pc - t.lo < t.hi - t.lo ? t.cur : function_at(t, pc);
  if (!t.started) {
    t.started = true;
    enter(t, fn, t.last_cycles);
  } else if (pc != t.next_pc && c.hart().mepc == t.next_pc) {
    // A trap (an interrupt, an exception) between the last instruction and this one: its handler
    // runs in a frame of its own, which its mret leaves.
    enter(t, fn, t.last_cycles, false, true);
  }
  FnCounters& f = *t.cur_counters;  // (fns[fn])
  f.exclusive += total - t.last_cycles;
  f.instructions += count;
  t.last_cycles = total;
  t.next_pc = next_pc;
  auto tc = static_cast<sim::TimingClass>(d.timing_class);
  if (tc == sim::TimingClass::kMret) leave_trap(t, total);
  if (tc == sim::TimingClass::kJal || tc == sim::TimingClass::kJalr) {
    const uint32_t target = next_pc;
    if (d.rd == 1 || d.rd == 5) {
      enter(t, symbols_.find(target), total);
    } else if (tc == sim::TimingClass::kJalr && d.rd == 0 && (d.rs1 == 1 || d.rs1 == 5)) {
      leave(t, total);
    } else if (d.rd == 0 && target - t.lo >= t.hi - t.lo) {
      // A jump out of the function (t.lo, t.hi: pc's) to another function's first instruction is a
      // tail call (-O2 code ends many functions with one): the target returns for both.
      const sim::Symbol* s = symbols_.find(target);
      if (s != nullptr && s->is_function && s->addr == target && s != fn) enter(t, s, total, true);
    }
  }
}

void Profiler::finish() {
  if (finished_) return;
  finished_ = true;
  const soc::SocConfig& cfg = soc_.config();
  (void)cfg;
  end_ps_ = 0;
  for (size_t i = 0; i < cores_.size(); ++i) end_ps_ = std::max(end_ps_, now_ps(static_cast<int>(i)));
  for (size_t i = 0; i < cores_.size(); ++i) {
    while (!stacks_[i].empty()) {
      warnings_.push_back(fmt::format("region '{}' on core {} was still open at the end of the run; "
                                      "closed there",
                                      stacks_[i].back().name, info_[i].name));
      close(static_cast<int>(i), end_ps_);
    }
  }
  total_ = snapshot(end_ps_);
  dma_bins_.extend_to(end_ps_);
  for (size_t i = 0; i < cores_.size(); ++i) {
    CoreTrack& t = tracks_[i];
    uint64_t c = total_[i].cycles();
    const uint64_t asleep = total_[i].sleep + total_[i].dma_wait;
    if (options_.timeline && asleep > t.last_sleep && t.last_cycles + 0 <= c) {
      uint64_t end = info_[i].clock->cycles_floor(end_ps_);
      sleep_event(static_cast<int>(i), end - (asleep - t.last_sleep), end);
    }
    if (options_.functions && t.started) {
      // Cycles after the last instruction (the final sleep) go to the function it was in.
      t.fns[t.cur].exclusive += c - t.last_cycles;
      t.last_cycles = c;
      while (!t.stack.empty()) leave(t, c);
    }
  }
}

std::vector<FunctionStats> Profiler::functions(unsigned core) const {
  std::vector<FunctionStats> out;
  for (const auto& [sym, f] : tracks_[core].fns) {
    if (f.exclusive == 0 && f.inclusive == 0 && f.instructions == 0) continue;
    out.push_back({sym != nullptr ? sym->name : "?", f.calls, f.instructions, f.exclusive, f.inclusive});
  }
  std::sort(out.begin(), out.end(), [](const FunctionStats& a, const FunctionStats& b) {
    return a.exclusive != b.exclusive ? a.exclusive > b.exclusive : a.name < b.name;
  });
  return out;
}

}  // namespace gap8::profile
