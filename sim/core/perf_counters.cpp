#include "sim/core/perf_counters.hpp"

#include "sim/core/core.hpp"

namespace gap8::sim {

uint64_t PerfCounters::event_total(unsigned e) const {
  const CoreStats& s = core_.stats();
  switch (e) {
    case pcer::kCycles: return s.cycles() - s.sleep - s.dma_wait;  // the clock is gated while asleep
    case pcer::kInstr: return s.instructions;
    case pcer::kLdStall: return s.load_use;
    case pcer::kJmpStall: return s.jump + s.branch;
    case pcer::kImiss: return s.imiss;
    case pcer::kLd: return s.loads;
    case pcer::kSt: return s.stores;
    case pcer::kJump: return s.jumps;
    case pcer::kBranch: return s.branches;
    case pcer::kTakenBranch: return s.taken_branches;
    case pcer::kRvc: return s.compressed;
    case pcer::kElw: return s.elw;
    case pcer::kLdExt: return s.ext_loads;
    case pcer::kStExt: return s.ext_stores;
    case pcer::kLdExtCyc: return s.ext_load_cycles;
    case pcer::kStExtCyc: return s.ext_store_cycles;
    case pcer::kTcdmCont: return s.tcdm_conflict;
    case pcer::kMisaligned: return s.misaligned;
    default: return 0;
  }
}

void PerfCounters::fold() {
  for (unsigned e = 0; e < pcer::kEvents; ++e) {
    uint64_t now = event_total(e);
    if (counting(e)) counters_[e] += now - last_[e];
    last_[e] = now;
  }
}

uint32_t PerfCounters::counter(unsigned e) {
  fold();
  uint64_t v = counters_[e];
  if ((pcmr_ & 2) && v > 0xFFFFFFFFull) return 0xFFFFFFFFu;  // saturating mode
  return static_cast<uint32_t>(v);
}

bool PerfCounters::csr_read(uint32_t csr, uint32_t& value) {
  if (csr == 0x7A0) {
    value = pcer_;
  } else if (csr == 0x7A1) {
    value = pcmr_;
  } else if (csr >= 0x780 && csr < 0x780 + pcer::kEvents) {
    value = counter(csr - 0x780);
  } else if (csr == 0x79F) {
    value = 0;
  } else {
    return false;
  }
  return true;
}

bool PerfCounters::csr_write(uint32_t csr, uint32_t value) {
  if (csr == 0x7A0 || csr == 0x7A1) {
    fold();  // what happened so far counts under the old enables
    (csr == 0x7A0 ? pcer_ : pcmr_) = value;
  } else if (csr >= 0x780 && csr < 0x780 + pcer::kEvents) {
    fold();
    counters_[csr - 0x780] = value;
  } else if (csr == 0x79F) {
    fold();
    counters_.fill(value);
  } else {
    return false;
  }
  return true;
}

}  // namespace gap8::sim
