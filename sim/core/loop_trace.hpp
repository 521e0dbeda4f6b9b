// Loops run in place (Core::iterate_loop, docs/performance.md): a loop body described once, piece
// by piece, and kept per core for the next time the loop is entered.
//
// The body of a loop that a core runs in place is its code from a backward branch's target to that
// branch: superblocks and data accesses that are superblocks of one instruction, in a row. Each
// piece holds what every pass repeats (its entry's stall after the piece before it, the icache lines
// it looks up through the core's shortcut table) and what settling the counts and the core's state
// needs. A described body stays valid while its code is unchanged (the decode cache counts the
// stores into code), the core enters it from the same state (the branch's hazard word and line),
// and each line it looks up is still in the shortcut table.
#pragma once

#include <cstdint>

#include "isa/insn.hpp"
#include "memory/icache.hpp"
#include "sim/core/hazard.hpp"
#include "sim/core/superblock.hpp"

namespace gap8::sim {

struct LoopPiece {
  // What a pass needs.
  const isa::DecodedInsn* d = nullptr;     ///< its first instruction
  const isa::DecodedInsn* walk = nullptr;  ///< the instructions after it, up to `end` (none for a step)
  const isa::DecodedInsn* end = nullptr;
  uint32_t pc = 0, npc = 0, last_pc = 0;   ///< its PC, its fall-through, its last instruction's PC
  uint32_t fit = 0;     ///< it starts only if cycle + fit < until (the core loop's test)
  uint32_t lead = 0;    ///< its cycles before its sums: the entry's stall (and a step's issue)
  uint32_t cycles = 0;  ///< its sums' cycles (none for a step)
  uint32_t cross_cycles = 0;
  memory::ICache::Shortcut* entry_line = nullptr;  ///< its line, looked up at its start, or none
  memory::ICache::Shortcut* cross_line = nullptr;  ///< the line it crosses into, or none
  uint32_t entry_line_no = 0, cross_line_no = 0;   ///< the lines those entries must hold
  uint8_t access = 0;   ///< its first instruction: 0 no access, 1 a load, 2 a store
  bool step = false;    ///< one instruction: an access, run as the step runs it
  // What settling the counts and the state needs.
  const Superblock* b = nullptr;
  hazard::Stall stall;  ///< its entry's stall after the piece before it (the same every pass)
  uint64_t mask_after = 0;                 ///< the hazard word it leaves
  uint32_t line_after = 0;                 ///< the line of its last instruction
  const isa::DecodedInsn* last = nullptr;  ///< its last instruction
};

struct LoopTrace {
  static constexpr unsigned kMaxPieces = 8;
  // The key: the loop, the code it was described from, the state it is entered in.
  uint32_t target = 0, lpc = 0;           ///< the branch's target; the entry of the branch's superblock
  const Superblock* window = nullptr;     ///< the code window's entries (nullptr: nothing remembered)
  uint64_t invalidations = 0;             ///< the decode cache's count of stores into code then
  uint64_t mask_at_entry = 0;             ///< the hazard word after the taken branch
  uint32_t line_at_entry = 0;             ///< the branch's line
  bool may_access = false;
  bool runs_in_place = false;             ///< false: the body cannot run in place
  unsigned k = 0;                         ///< pieces
  LoopPiece pieces[kMaxPieces];
};

}  // namespace gap8::sim
