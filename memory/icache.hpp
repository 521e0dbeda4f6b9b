// An instruction cache in front of L2 (and the ROM): the cluster's shared one and the FC's private
// one are both this class (GAP SDK doc/source/gap8.rst; GVSoC gap8_revc.json).
//
// Model: set-associative, LRU in simulated time (a line's age is the latest cycle it was looked up
// at, whatever order the cores' lookups reach the cache in; ties evict the lower way), lines of
// line_bytes; a fetch from a cacheable address looks up the line; a miss stalls the fetching core
// for miss_penalty cycles and the line is then present for every core sharing the cache. A core
// that hits a line still being refilled by another core waits for the refill to finish (so two
// cores missing together do not both get it early). Fetches from TCDMs are not cached. Only line
// changes are looked up by the core (sim/core/core.cpp), so a loop inside one line costs one lookup.
//
// Sizes [M/U]: the SDK doc says cluster 16 KB shared, FC 4 KB; gvsoc models 4 KB and 1 KB with
// 16-byte lines and 4 ways. The defaults follow the SDK doc (silicon documentation over a model).
// Miss penalty [M]: not documented; gvsoc's refill path is cluster_ico +2, SoC AXI +9, L2 +8 = 19
// cluster cycles; the FC's is taken as one L2 access (8 cycles).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "memory/device.hpp"
#include "memory/zeroed_array.hpp"

namespace gap8::memory {

struct ICacheConfig {
  uint32_t size_bytes = 16 * 1024;
  uint32_t line_bytes = 16;
  uint32_t ways = 4;
  uint32_t miss_penalty = 19;
  bool enabled_at_reset = true;  ///< the GAP8 runtime enables it at boot; ours does not need to
};

struct ICacheStats {
  uint64_t lookups = 0;
  uint64_t misses = 0;
  uint64_t refill_waits = 0;  ///< hits on a line another core was still refilling
};

class ICache {
 public:
  ICache(std::string name, const ICacheConfig& cfg);
  ICache(const ICache&) = delete;  // the fetchers hold pointers into it
  ICache& operator=(const ICache&) = delete;

  const std::string& name() const { return name_; }
  unsigned line_shift() const { return line_shift_; }
  /// Adds a cacheable range (L2, ROM).
  void add_cacheable(uint32_t base, uint32_t size) { ranges_.push_back({base, size}); }

  /// A core fetches from the line holding pc at cycle `now`: returns the stall cycles.
  uint32_t fetch(uint32_t pc, uint64_t now) {
    // The common case inline: a hit on a ready line in the first way checked.
    uint32_t line = pc >> line_shift_;
    Line& l = lines_[static_cast<size_t>(line & (sets_ - 1)) * cfg_.ways + mru_[line & (sets_ - 1)]];
    if (enabled_ && l.valid && l.tag == line && l.ready_at <= now) {
      ++stats_.lookups;
      l.last_use = std::max(l.last_use, now);
      last_hit_ = &l.last_use;
      return 0;
    }
    return fetch_slow(pc, now);
  }

  /// A fetcher's shortcut table (Core keeps one): lines it hit, direct-mapped by line, each with
  /// the line's age in the cache. A hit through the table (hit_shortcut) is the same lookup as
  /// fetch() of that line, for less work: it counts the lookup and notes its cycle in `pending`,
  /// and the age becomes max(age, pending) when the cache next picks a victim or the entry is
  /// reused. That gives the same victims as ageing at once: an age only grows by max, and only the
  /// choice of a victim reads it. A refill, a flush or an enable change empties every table (a line
  /// may be gone), after applying what is pending. A fetcher's clock never goes back, so its latest
  /// hit is its greatest.
  struct Shortcut {
    uint32_t line = ~0u;
    uint64_t* age = nullptr;
    uint64_t pending = 0;
    void settle() {
      if (age != nullptr) *age = std::max(*age, pending);
    }
    /// Applies what the entry holds back and empties it.
    void release() {
      settle();
      *this = Shortcut{};
    }
  };
  /// 1 KB of code with 16-byte lines: a kernel's loop nest and what it calls (with 16 lines, the
  /// PULP-Dronet frame took 2.6% more host instructions, with 256 lines 0.7% fewer).
  static constexpr unsigned kShortcutLines = 64;
  struct ShortcutTable {
    std::array<Shortcut, kShortcutLines> entry;
    uint64_t filled = 0;  ///< bit i: entry[i] was filled since the table was last emptied
    Shortcut& operator[](unsigned i) { return entry[i]; }
  };
  static_assert(kShortcutLines <= 64, "ShortcutTable::filled has a bit per entry");
  /// A new fetcher's table, emptied by the cache when needed; valid as long as the cache.
  ShortcutTable& attach_fetcher() { return tables_.emplace_back(); }
  void hit_shortcut(Shortcut& s, uint64_t now) {
    ++stats_.lookups;
    s.pending = now;
  }
  /// fetch() for a fetcher whose table missed: the line takes entry i of its table `t` (what the
  /// entry held back is applied first), filed there if the lookup hit a ready line. Returns the
  /// stall cycles.
  uint32_t fetch_and_file(ShortcutTable& t, unsigned i, uint32_t pc, uint64_t now) {
    Shortcut& s = t[i];
    s.release();
    const uint32_t stall = fetch(pc, now);  // (a refill empties every table, s too)
    if (last_hit_ != nullptr) {
      s = {pc >> line_shift_, last_hit_, now};
      t.filled |= uint64_t{1} << i;
    }
    return stall;
  }
  /// After a fetch() that returned 0 from a lookup, last_hit() is that line's age, else nullptr.
  uint64_t* last_hit() const { return last_hit_; }

  void set_enabled(bool on) {
    enabled_ = on;
    drop_shortcuts();
  }
  bool enabled() const { return enabled_; }
  void flush();
  const ICacheStats& stats() const { return stats_; }
  const ICacheConfig& config() const { return cfg_; }

 private:
  struct Line {
    uint32_t tag = 0;
    bool valid = false;
    uint64_t ready_at = 0;   ///< cycle the refill completes
    uint64_t last_use = 0;   ///< the latest cycle of a lookup (LRU in simulated time, see fetch_slow)
  };
  struct Range {
    uint32_t base, size;
  };
  /// The sets of a configuration (0 when it is not valid: the constructor then throws).
  static uint32_t sets_of(const ICacheConfig& cfg);
  uint32_t fetch_slow(uint32_t pc, uint64_t now);
  /// fetch_slow's hit in way `way` of set `set`: ages the line; a refill still under way is waited for.
  uint32_t lookup_hit(uint32_t set, uint32_t way, uint64_t now);
  /// Applies every table's pending ages and empties the tables.
  void drop_shortcuts();

  std::string name_;
  ICacheConfig cfg_;
  unsigned line_shift_;
  uint32_t sets_;
  /// sets_ x ways; all zero is all invalid (a ZeroedArray: building a cache clears nothing).
  ZeroedArray<Line> lines_;
  std::vector<uint8_t> mru_;  ///< per set, the way looked up last: fetch()'s first guess (no effect on results)
  std::vector<Range> ranges_;
  bool enabled_;
  ICacheStats stats_;
  uint64_t* last_hit_ = nullptr;  ///< see last_hit()
  std::deque<ShortcutTable> tables_;  ///< the fetchers' (a deque: they never move)
};

/// The icache control block (GAP SDK memory_map.h: ENABLE at 0x00 - the runtime writes 0xFFFFFFFF - and
/// FLUSH at 0x04), at 0x10201400 for the cluster's cache and 0x1B201400 for the FC's.
class ICacheCtrl final : public Device {
 public:
  explicit ICacheCtrl(ICache& cache) : cache_(cache) {}
  const char* name() const override { return "icache control"; }
  uint32_t read(uint32_t offset, unsigned size, const Initiator& who) override;
  void write(uint32_t offset, uint32_t value, unsigned size, const Initiator& who) override;

 private:
  ICache& cache_;
};

}  // namespace gap8::memory
