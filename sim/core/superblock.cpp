// Summing a superblock (sim/core/superblock.hpp): the walk from its entry point to its end and the
// entries of the instructions on the way, with the core's timing and the hazard rule of
// sim/core/hazard.hpp.
#include "sim/core/superblock.hpp"

#include <array>

#include "isa/formats.hpp"
#include "sim/core/core.hpp"
#include "sim/core/hazard.hpp"

namespace gap8::sim {

namespace {

// Whether the core times an instruction of this class without its operands or the core's state.
bool timed_statically(uint8_t cls) {
  switch (static_cast<TimingClass>(cls)) {
    case TimingClass::kSimple:
    case TimingClass::kLoad:
    case TimingClass::kStore:
    case TimingClass::kBranch:
    case TimingClass::kJal:
    case TimingClass::kJalr:
    case TimingClass::kMul:
    case TimingClass::kMulH:
      return true;
    default:
      return false;
  }
}

bool is_access(uint8_t cls) {
  return cls == static_cast<uint8_t>(TimingClass::kLoad) || cls == static_cast<uint8_t>(TimingClass::kStore);
}

bool transfers_control(uint8_t cls) {
  return cls == static_cast<uint8_t>(TimingClass::kBranch) || cls == static_cast<uint8_t>(TimingClass::kJal) ||
         cls == static_cast<uint8_t>(TimingClass::kJalr);
}

}  // namespace

// Sums the superblock that the instruction at slot `off` of the code window starts (or continues,
// when the instructions before it have not run yet): walks to its end, decoding on the way, and
// fills in the entries from the end back. It stops early at an instruction already summed, whose
// entry then gives the rest.
void Core::sum_superblock(uint32_t off) {
  Superblock* const sums = code_sums_;
  const isa::DecodedInsn* const slots = code_slots_;
  const TimingParams& t = timing_;
  if (!timed_statically(slots[off >> 1].timing_class)) {
    sums[off >> 1].state = Superblock::kStep;
    return;
  }
  const uint32_t span_end = off + Superblock::kMaxBytes;  // no instruction of it ends after this
  const isa::Hart& h = hart_;
  std::array<uint32_t, Superblock::kMaxBytes / 2> members;
  unsigned n = 0;
  uint32_t tail = UINT32_MAX;  // the slot of an instruction already summed that the walk reached
  for (uint32_t o = off;;) {
    members[n++] = o;
    const isa::DecodedInsn& d = slots[o >> 1];
    if (transfers_control(d.timing_class)) break;
    const uint32_t pc = code_base_ + o;
    if (h.hwloop_armed && ((h.hwloop[0].count != 0 && h.hwloop[0].end == pc) ||
                           (h.hwloop[1].count != 0 && h.hwloop[1].end == pc)))
      break;  // the end of a hardware loop
    const uint32_t next = o + d.len;
    if (!decode_slot(next)) break;
    const isa::DecodedInsn& e = slots[next >> 1];
    if (next + e.len > span_end) break;
    if (!timed_statically(e.timing_class) || is_access(e.timing_class) || (e.tags & isa::tag::kReadsPc) ||
        sums[next >> 1].state == Superblock::kBreak || code_cache_->boundary((code_ram_offset_ + next) >> 1))
      break;
    if (sums[next >> 1].state == Superblock::kLine) {
      // Continue it, unless the two would span too much, or another line of instructions (decoded
      // from the middle of one of these) already gave it a different stall after its predecessor.
      const Superblock& s = sums[next >> 1];
      const uint32_t stall = hazard::stall_after(hazard::left_by(d, t), e, t).total();
      if (next + 2u * s.halfwords <= span_end && ((s.flags & Superblock::kOwnKnown) == 0 || s.own_stall == stall))
        tail = next;
      break;
    }
    o = next;
  }
  // From the end back: each entry is its instruction plus the entry after it.
  const unsigned shift = code_cache_->sums_line_shift();
  const isa::DecodedInsn* after_insn = tail != UINT32_MAX ? &slots[tail >> 1] : nullptr;
  Superblock* after = tail != UINT32_MAX ? &sums[tail >> 1] : nullptr;
  for (unsigned i = n; i-- > 0;) {
    const uint32_t m = members[i];
    const isa::DecodedInsn& d = slots[m >> 1];
    Superblock& e = sums[m >> 1];
    const uint32_t extra = d.timing_class == static_cast<uint8_t>(TimingClass::kMulH) ? t.mulh_cycles - 1 : 0;
    const uint8_t own_stall = e.own_stall;  // (set by the instruction before it, if summed already)
    const uint8_t own_flags = e.flags & (Superblock::kOwnLoadUse | Superblock::kOwnKnown);
    e = Superblock{};
    e.own_stall = own_stall;
    e.flags = own_flags;
    e.cycles = static_cast<uint16_t>(1 + extra);
    e.multicycle = static_cast<uint16_t>(extra);
    e.insns = 1;
    e.halfwords = static_cast<uint8_t>(d.len / 2);
    e.rvc = d.rvc;
    e.mac = d.mac;
    if (after == nullptr) {  // the last instruction
      switch (static_cast<TimingClass>(d.timing_class)) {
        case TimingClass::kBranch: e.flags |= Superblock::kEndsBranch; break;
        case TimingClass::kJal: e.flags |= Superblock::kEndsJal; break;
        case TimingClass::kJalr: e.flags |= Superblock::kEndsJalr; break;
        default: break;
      }
      if (hazard::left_by(d, t) != 0) e.flags |= Superblock::kEndsWithHazard;
    } else {
      const uint32_t pc = code_base_ + m;
      if ((pc >> shift) != ((pc + d.len) >> shift))
        e.cross = e.halfwords;
      else if (after->cross != 0)
        e.cross = static_cast<uint8_t>(e.halfwords + after->cross);
      e.flags |= after->flags & (Superblock::kEndMask | Superblock::kEndsWithHazard);
      const hazard::Stall st = hazard::stall_after(hazard::left_by(d, t), *after_insn, t);
      after->own_stall = static_cast<uint8_t>(st.total());
      after->flags = static_cast<uint8_t>((after->flags & ~Superblock::kOwnLoadUse) | Superblock::kOwnKnown |
                                          (st.load_use != 0 ? Superblock::kOwnLoadUse : 0));
      e.cycles = static_cast<uint16_t>(e.cycles + after->cycles + st.total());
      e.multicycle = static_cast<uint16_t>(e.multicycle + after->multicycle + st.multicycle);
      e.load_use = static_cast<uint8_t>(after->load_use + st.load_use);
      e.insns = static_cast<uint8_t>(e.insns + after->insns);
      e.last = static_cast<uint8_t>(e.halfwords + after->last);
      e.halfwords = static_cast<uint8_t>(e.halfwords + after->halfwords);
      e.rvc = static_cast<uint8_t>(e.rvc + after->rvc);
      e.mac = static_cast<uint8_t>(e.mac + after->mac);
      if (after->insns == 1) {
        if (after_insn->timing_class == static_cast<uint8_t>(TimingClass::kJalr) &&
            (d.writes & isa::reg_bit(after_insn->rs1)) != 0)
          e.flags |= Superblock::kJalrDepends;
      } else {
        e.flags |= after->flags & Superblock::kJalrDepends;
      }
    }
    if (e.cross != 0) {
      const Superblock& x = *(&e + e.cross);
      e.cross_cycles = static_cast<uint16_t>(e.cycles - x.cycles - x.own_stall);
      if (x.cross != 0) e.flags |= Superblock::kCrossesAgain;
    }
    e.state = Superblock::kLine;
    after = &e;
    after_insn = &d;
  }
}

}  // namespace gap8::sim
