#include "memory/icache.hpp"

#include <bit>
#include <fmt/format.h>

#include <stdexcept>

#include "sim/error.hpp"

namespace gap8::memory {

uint32_t ICache::sets_of(const ICacheConfig& cfg) {
  const uint64_t set_bytes = uint64_t{cfg.line_bytes} * cfg.ways;
  return set_bytes == 0 || cfg.size_bytes % set_bytes != 0 ? 0 : static_cast<uint32_t>(cfg.size_bytes / set_bytes);
}

ICache::ICache(std::string name, const ICacheConfig& cfg)
    : name_(std::move(name)),
      cfg_(cfg),
      sets_(sets_of(cfg)),
      lines_(static_cast<size_t>(sets_) * cfg.ways),
      enabled_(cfg.enabled_at_reset) {
  if (!std::has_single_bit(cfg.line_bytes) || cfg.ways == 0 || cfg.size_bytes % (cfg.line_bytes * cfg.ways) != 0)
    throw std::invalid_argument(name_ + ": line size must be a power of two and size a multiple of line*ways");
  line_shift_ = static_cast<unsigned>(std::countr_zero(cfg.line_bytes));
  if (!std::has_single_bit(sets_)) throw std::invalid_argument(name_ + ": the number of sets must be a power of two");
  mru_.resize(sets_, 0);
}

void ICache::flush() {
  for (size_t i = 0; i < lines_.size(); ++i) lines_[i].valid = false;
  drop_shortcuts();
}

void ICache::drop_shortcuts() {
  for (ShortcutTable& t : tables_) {
    for (uint64_t m = t.filled; m != 0; m &= m - 1) t.entry[static_cast<unsigned>(__builtin_ctzll(m))].release();
    t.filled = 0;
  }
}

uint32_t ICache::fetch_slow(uint32_t pc, uint64_t now) {
  last_hit_ = nullptr;
  bool cacheable = false;
  for (const Range& r : ranges_)
    if (pc - r.base < r.size) cacheable = true;
  if (!cacheable) return 0;
  // Disabled, every fetch of a line goes to L2.
  if (!enabled_) return cfg_.miss_penalty;
  ++stats_.lookups;
  uint32_t line = pc >> line_shift_;
  uint32_t set = line & (sets_ - 1);
  Line* ways = &lines_[static_cast<size_t>(set) * cfg_.ways];
  for (uint32_t w = 0; w < cfg_.ways; ++w)
    if (ways[w].valid && ways[w].tag == line) return lookup_hit(set, w, now);
  // A miss: the ages the fetchers' tables hold back are applied before the victim is picked, and
  // the tables are emptied (the victim may be a line in them).
  drop_shortcuts();
  Line* victim = &ways[0];
  for (uint32_t w = 0; w < cfg_.ways; ++w) {
    Line& l = ways[w];
    if (!l.valid || (victim->valid && l.last_use < victim->last_use)) victim = &l;
  }
  ++stats_.misses;
  mru_[set] = static_cast<uint8_t>(victim - ways);
  victim->valid = true;
  victim->tag = line;
  victim->last_use = now;
  victim->ready_at = now + cfg_.miss_penalty;
  return cfg_.miss_penalty;
}

uint32_t ICache::lookup_hit(uint32_t set, uint32_t way, uint64_t now) {
  Line& l = lines_[static_cast<size_t>(set) * cfg_.ways + way];
  l.last_use = std::max(l.last_use, now);
  mru_[set] = static_cast<uint8_t>(way);
  if (l.ready_at > now) {
    ++stats_.refill_waits;
    return static_cast<uint32_t>(l.ready_at - now);
  }
  last_hit_ = &l.last_use;
  return 0;
}

uint32_t ICacheCtrl::read(uint32_t offset, unsigned size, const Initiator&) {
  if (offset == 0x00 && size == 4) return cache_.enabled() ? 0xFFFFFFFFu : 0u;
  throw GuestFault(fmt::format("load at {} offset 0x{:03x}: register not modelled", cache_.name(), offset));
}

void ICacheCtrl::write(uint32_t offset, uint32_t value, unsigned size, const Initiator&) {
  if (size == 4 && offset == 0x00) {
    cache_.set_enabled(value != 0);
    return;
  }
  if (size == 4 && offset == 0x04) {
    cache_.flush();
    return;
  }
  throw GuestFault(fmt::format("store at {} offset 0x{:03x}: register not modelled", cache_.name(), offset));
}

}  // namespace gap8::memory
