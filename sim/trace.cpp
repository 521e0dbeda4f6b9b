#include "sim/trace.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "isa/formats.hpp"
#include "sim/core/core.hpp"
#include "sim/symbols.hpp"

namespace gap8::sim {

namespace {
// A number in decimal or 0x-prefixed hex; an empty string is `dflt`.
bool parse_number(std::string s, uint64_t dflt, uint64_t& out) {
  if (s.empty()) {
    out = dflt;
    return true;
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s = s.substr(2);
    base = 16;
  }
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return ec == std::errc() && p == s.data() + s.size();
}

bool parse_range(const std::string& r, uint64_t max, TraceFilter::Range& out) {
  size_t colon = r.find(':');
  if (colon == std::string::npos) return false;
  if (!parse_number(r.substr(0, colon), 0, out.lo) || !parse_number(r.substr(colon + 1), max, out.hi))
    return false;
  return out.lo < out.hi;
}
}  // namespace

std::string TraceFilter::add_cores(const std::string& list) {
  size_t start = 0;
  for (;;) {
    size_t comma = list.find(',', start);
    std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    bool ok = name == "FC" || (name.size() == 3 && name[0] == 'C' && name[1] == 'L' && name[2] >= '0' && name[2] <= '7');
    if (!ok) return fmt::format("--trace-core: '{}' is not a core (FC, CL0..CL7)", name);
    cores.push_back(name);
    if (comma == std::string::npos) return "";
    start = comma + 1;
  }
}

std::string TraceFilter::add_pc_range(const std::string& range) {
  Range r{};
  if (!parse_range(range, 0x100000000ull, r) || r.hi > 0x100000000ull)
    return fmt::format("--trace-pc: '{}' is not a range START:END of addresses (START < END)", range);
  pcs.push_back(r);
  return "";
}

std::string TraceFilter::add_symbol(const std::string& name, const SymbolTable& symbols) {
  auto addr = symbols.lookup(name);
  if (!addr) return fmt::format("--trace-symbol: the program has no symbol '{}'", name);
  const Symbol* s = symbols.find(*addr);
  uint64_t end = *addr + uint64_t{s != nullptr && s->addr == *addr ? s->size : 0};
  if (end == *addr) {  // no size: up to the next symbol above it
    end = 0x100000000ull;
    for (const Symbol& o : symbols.symbols())
      if (o.addr > *addr) end = std::min<uint64_t>(end, o.addr);
  }
  pcs.push_back({*addr, end});
  return "";
}

std::string TraceFilter::set_cycles(const std::string& range) {
  Range r{};
  if (!parse_range(range, UINT64_MAX, r))
    return fmt::format("--trace-cycles: '{}' is not a range START:END of cycles (START < END)", range);
  cycle_lo = r.lo;
  cycle_hi = r.hi;
  return "";
}

Tracer::Tracer(std::FILE* out, const SymbolTable* symbols, TraceFilter filter)
    : out_(out), symbols_(symbols), filter_(std::move(filter)) {}

bool Tracer::may_trace(const Core& core) const { return filter_.admits_core(core.name()); }

void Tracer::gate(const std::vector<Core*>& cores) const {
  if (filter_.pcs.empty()) return;
  std::vector<uint32_t> starts;
  for (const TraceFilter::Range& r : filter_.pcs) {
    // The range's first instruction starts at its (even) start or, where that is the second half
    // of a 32-bit instruction, one halfword later: both are boundaries.
    const uint64_t first = (r.lo + 1) & ~uint64_t{1};
    for (const uint64_t pc : {first, first + 2})
      if (pc < r.hi && pc <= UINT32_MAX) starts.push_back(static_cast<uint32_t>(pc));
  }
  for (Core* c : cores) c->set_observer_gate(this, filter_.pcs);
  for (auto& [cache, slots] : Core::code_slots_of(cores, starts)) cache->set_boundaries(slots);
}

bool Tracer::wanted(const Core& core, uint32_t pc, uint64_t start) const {
  if (start < filter_.cycle_lo || start >= filter_.cycle_hi) return false;
  if (!filter_.admits_core(core.name())) return false;
  return filter_.pcs.empty() || in_ranges(filter_.pcs, pc);
}

void Tracer::retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) {
  const isa::Hart& h = core.hart();
  uint64_t start = h.cycle - cycles;  // the cycle the instruction issued in
  if (!wanted(core, pc, start)) return;
  buf_.clear();
  fmt::format_to(std::back_inserter(buf_), "{:>10} {:<4} {:08x} ", start, core.name(), pc);
  if (symbols_ != nullptr) {
    std::string s = symbols_->describe(pc);
    if (!s.empty()) fmt::format_to(std::back_inserter(buf_), "<{}> ", s);
  }
  if (d.len == 2)
    fmt::format_to(std::back_inserter(buf_), "{:04x}     ", d.raw);
  else
    fmt::format_to(std::back_inserter(buf_), "{:08x} ", d.raw);
  std::string dis = core.decoder().disassemble(d, pc);
  for (char& c : dis)
    if (c == '\t') c = ' ';
  fmt::format_to(std::back_inserter(buf_), "{:<36}", dis);
  for (unsigned r = 1; r < 32; ++r)
    if (d.writes & (1u << r)) fmt::format_to(std::back_inserter(buf_), " {}={:08x}", isa::reg_name(r), h.x[r]);
  if (d.tags & (isa::tag::kLoad | isa::tag::kStore)) {
    // The value of the access: a store's data register, a load's destination (as loaded, before
    // sign extension: the low mem_size bytes). A load into x0 shows no value.
    bool store = (d.tags & isa::tag::kStore) != 0;
    unsigned size = h.mem_size == 0 ? 4 : h.mem_size;
    uint32_t mask = size >= 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1u;
    fmt::format_to(std::back_inserter(buf_), " {}[{:08x}]", store ? "st" : "ld", h.mem_addr);
    if (store || d.rd != 0)
      fmt::format_to(std::back_inserter(buf_), "={:0{}x}", (store ? h.x[d.rs2] : h.x[d.rd]) & mask, 2 * size);
  }
  if (cycles > 1) fmt::format_to(std::back_inserter(buf_), " +{}", cycles - 1);
  buf_ += '\n';
  std::fwrite(buf_.data(), 1, buf_.size(), out_);
  ++lines_;
}

}  // namespace gap8::sim
