#include "sim/trace.hpp"

#include <fmt/format.h>

#include "isa/formats.hpp"
#include "sim/core/core.hpp"
#include "sim/symbols.hpp"

namespace gap8::sim {

Tracer::Tracer(std::FILE* out, const SymbolTable* symbols, TraceFilter filter)
    : out_(out), symbols_(symbols), filter_(filter) {}

void Tracer::retire(const Core& core, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) {
  const isa::Hart& h = core.hart();
  uint64_t start = h.cycle - cycles;  // the cycle the instruction issued in
  if (!filter_.core.empty() && filter_.core != core.name()) return;
  if (pc < filter_.pc_lo || pc > filter_.pc_hi) return;
  if (start < filter_.cycle_lo || start > filter_.cycle_hi) return;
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
  if (d.tags & (isa::tag::kLoad | isa::tag::kStore))
    fmt::format_to(std::back_inserter(buf_), " mem[{:08x}]", h.mem_addr);
  if (cycles > 1) fmt::format_to(std::back_inserter(buf_), " +{}", cycles - 1);
  buf_ += '\n';
  std::fwrite(buf_.data(), 1, buf_.size(), out_);
  ++lines_;
}

}  // namespace gap8::sim
