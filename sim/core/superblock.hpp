// Superblocks: straight lines of instructions that the core times once, when it first runs them,
// and then executes by calling the instructions' semantics in a row (docs/performance.md).
//
// A superblock is a run of instructions that follow each other in memory and whose cost does not
// depend on their operands: simple ALU instructions, mul and mulh, loads and stores, branches and
// jumps. It ends after a branch or a jump, before a data access (an access only ever starts one),
// before any other instruction (div, CSR, mret, ecall, wfi, ebreak, p.elw, a hardware-loop setup, an
// illegal word, which the core steps one at a time), before an instruction that reads the PC
// (tag::kReadsPc), after the end of a hardware loop armed when it is summed, before a debugger's
// breakpoint (kBreak) and a block observer's boundary (DecodeCache::set_breaks, set_boundaries),
// and before it would span more than kMaxBytes. Each instruction in it is an entry point: its entry
// holds the sums from it to the end, and the sums of a part are the difference of two entries. A
// superblock summed from an entry point that reaches an instruction already summed continues that
// one's superblock (so all the entries of one superblock share its end), unless the two together
// would span too much.
//
// Entries sit beside the decode cache's slots, one per halfword (sim/core/decode_cache.hpp); a store
// into code clears those from kMaxBytes before it to the instruction after it.
#pragma once

#include <cstdint>

namespace gap8::sim {

struct Superblock {
  /// The longest a superblock spans, from its first instruction's address to its end (so that a
  /// store into code finds every superblock it may touch, and the sums fit their fields).
  static constexpr uint32_t kMaxBytes = 256;

  enum State : uint8_t {
    kUnknown = 0,  ///< not summed yet
    kLine = 1,     ///< summed: the instruction starts (or continues) a superblock
    kStep = 2,     ///< an instruction the core steps alone (its cost depends on its operands or state)
    /// A debugger's breakpoint (DecodeCache::set_breaks): no superblock runs into it, and the
    /// core's loop asks its break hook before it steps the instruction (Core::set_break_hook).
    kBreak = 3,
  };
  enum Flags : uint8_t {
    /// The superblock ends with a jalr whose rs1 is written by the instruction before it, inside
    /// the superblock (not set on the jalr's own entry: there the instruction before is dynamic).
    kJalrDepends = 1,
    /// own_stall is a load-use stall (else a mul result's latency).
    kOwnLoadUse = 2,
    /// own_stall was set (by a superblock summed through the instruction before this one).
    kOwnKnown = 4,
    /// How the superblock ends (kEndMask): a branch, a jal, a jalr, or none of them.
    kEndsBranch = 8,
    kEndsJal = 16,
    kEndsJalr = 24,
    kEndMask = 24,
    /// Its last instruction leaves a hazard word for the next one (a mul with mul_result_latency > 1).
    kEndsWithHazard = 32,
    /// The entry at `cross` crosses into a further line (its own `cross` is not 0).
    kCrossesAgain = 64,
  };

  /// Cycles from the start of this instruction to the end of the superblock, without this
  /// instruction's own stall (which depends on what ran before): issue cycles, mulh's extra cycles,
  /// and the load-use and mul-latency stalls between the instructions after it.
  uint16_t cycles = 0;
  /// The multicycle part of `cycles` (mulh's extra cycles, mul-latency stalls).
  uint16_t multicycle = 0;
  uint8_t load_use = 0;   ///< the load-use part of `cycles`
  uint8_t insns = 0;      ///< instructions from this one to the end
  uint8_t halfwords = 0;  ///< from this instruction to the first one after the end
  uint8_t last = 0;       ///< halfwords from this instruction to the last one
  uint8_t rvc = 0;        ///< compressed instructions from this one to the end
  uint8_t mac = 0;        ///< MAC / dot-product instructions from this one to the end
  /// Halfwords from this instruction to the first one in another icache line (lines of the decode
  /// cache's line size), 0 if the superblock stays in this one's line.
  uint8_t cross = 0;
  /// This instruction's stall after the instruction before it in the superblock (valid where it
  /// continues one; kOwnLoadUse tells its bucket).
  uint8_t own_stall = 0;
  State state = kUnknown;
  uint8_t flags = 0;
  /// Where `cross` is not 0: cycles from this instruction's issue to the start (before its own
  /// stall) of the instruction at `cross`, the first in the next line.
  uint16_t cross_cycles = 0;

  uint32_t own_load_use() const { return (flags & kOwnLoadUse) ? own_stall : 0u; }
};
static_assert(sizeof(Superblock) == 16);

}  // namespace gap8::sim
