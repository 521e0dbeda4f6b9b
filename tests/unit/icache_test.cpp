// The instruction cache model (memory/icache.hpp): misses, refill waits, uncached ranges, the
// disabled cache, LRU in simulated time, flush, and the fetcher's shortcut to a line it hit.
#include <gtest/gtest.h>

#include "memory/icache.hpp"

namespace gap8::memory {
namespace {

constexpr uint32_t kL2 = 0x1C000000;
// Lines one way's size apart (size / ways bytes: 4 KB by default) share a set.
constexpr uint32_t kSetStride = ICacheConfig{}.size_bytes / ICacheConfig{}.ways;

// The default cache with L2 cacheable (built in place: a cache is not copied, its fetchers point into it).
struct TestCache : ICache {
  TestCache() : ICache("test icache", ICacheConfig{}) { add_cacheable(kL2, 512 * 1024); }
};

TEST(ICache, MissThenHitAndRefillWait) {
  TestCache c;
  const uint32_t penalty = c.config().miss_penalty;
  EXPECT_EQ(c.fetch(kL2, 100), penalty);
  // Another core hitting the line while it is refilled waits for the refill.
  EXPECT_EQ(c.fetch(kL2 + 4, 105), penalty - 5);
  EXPECT_EQ(c.fetch(kL2 + 8, 100 + penalty), 0u);
  EXPECT_EQ(c.stats().misses, 1u);
  EXPECT_EQ(c.stats().refill_waits, 1u);
  EXPECT_EQ(c.stats().lookups, 3u);
}

TEST(ICache, UncachedRangeAndDisabledCache) {
  TestCache c;
  EXPECT_EQ(c.fetch(0x10000000, 0), 0u);  // the TCDM: not cached, no lookup
  EXPECT_EQ(c.stats().lookups, 0u);
  c.set_enabled(false);
  EXPECT_EQ(c.fetch(kL2, 0), c.config().miss_penalty);
  EXPECT_EQ(c.fetch(kL2, 100), c.config().miss_penalty);  // every fetch goes to L2
}

// Four lines fill a set; A and B are then hit at cycles 1000 and 900, C and D later. A miss evicts
// the line whose last lookup is oldest in simulated time: B, whichever order the hits came in.
void fill_and_touch(ICache& c, bool a_first) {
  const uint32_t a = kL2, b = kL2 + kSetStride, cc = kL2 + 2 * kSetStride, d = kL2 + 3 * kSetStride;
  c.fetch(a, 0);
  c.fetch(b, 100);
  c.fetch(cc, 200);
  c.fetch(d, 300);
  if (a_first) {
    EXPECT_EQ(c.fetch(a, 1000), 0u);
    EXPECT_EQ(c.fetch(b, 900), 0u);
  } else {
    EXPECT_EQ(c.fetch(b, 900), 0u);
    EXPECT_EQ(c.fetch(a, 1000), 0u);
  }
  c.fetch(cc, 1100);
  c.fetch(d, 1200);
  EXPECT_EQ(c.fetch(kL2 + 4 * kSetStride, 2000), c.config().miss_penalty);  // E evicts one
}

TEST(ICache, LruIsInSimulatedTimeNotLookupOrder) {
  for (bool a_first : {true, false}) {
    TestCache c;
    fill_and_touch(c, a_first);
    EXPECT_EQ(c.fetch(kL2, 3000), 0u) << "A (last looked up at 1000) stays";
    EXPECT_EQ(c.fetch(kL2 + kSetStride, 3001), c.config().miss_penalty) << "B (900) was evicted";
  }
}

TEST(ICache, FlushInvalidatesEveryLine) {
  TestCache c;
  c.fetch(kL2, 0);
  c.flush();
  EXPECT_EQ(c.fetch(kL2, 100), c.config().miss_penalty);
}

// The fetchers' shortcut tables (Core keeps one): last_hit() names the line a fetch hit when it was
// ready; a hit through a table is the same lookup as fetch() of that line, its age applied when a
// victim is picked; a refill, a flush and an enable change empty every table.
TEST(ICache, FetcherShortcutTables) {
  TestCache c;
  ICache::ShortcutTable& mine = c.attach_fetcher();
  ICache::ShortcutTable& other = c.attach_fetcher();
  EXPECT_EQ(c.fetch(kL2, 0), c.config().miss_penalty);
  EXPECT_EQ(c.last_hit(), nullptr) << "a miss is no hit";
  EXPECT_EQ(c.fetch(kL2 + 4, 5), c.config().miss_penalty - 5);
  EXPECT_EQ(c.last_hit(), nullptr) << "a refill wait is no hit on a ready line";
  EXPECT_EQ(c.fetch(kL2, 100), 0u);
  uint64_t* age = c.last_hit();
  ASSERT_NE(age, nullptr);
  const uint32_t line_a = kL2 >> c.line_shift();
  mine[0] = {line_a, age, 0};
  other[0] = {line_a, age, 0};
  // A hit through the table at 1000 counts as a lookup and ages A, but only when a victim is picked:
  // B..E fill the set at 201..204, and the first miss applies A's 1000, so A, the newest, stays
  // (aged 100, it would be E's victim).
  c.hit_shortcut(mine[0], 1000);
  EXPECT_EQ(c.stats().lookups, 4u);
  EXPECT_EQ(*age, 100u) << "held back until a victim is picked";
  c.fetch(kL2 + kSetStride, 201);
  EXPECT_EQ(*age, 1000u);
  EXPECT_EQ(mine[0].line, ~0u) << "a refill empties every table";
  EXPECT_EQ(other[0].line, ~0u);
  for (uint32_t i = 2; i <= 4; ++i) c.fetch(kL2 + i * kSetStride, 200 + i);
  EXPECT_EQ(c.fetch(kL2, 2000), 0u) << "A was aged by its hit through the table";
  EXPECT_EQ(c.fetch(kL2 + kSetStride, 2001), c.config().miss_penalty) << "B was the victim";
  // A flush and an enable change empty the tables, after applying what they held back.
  EXPECT_EQ(c.fetch(kL2, 5000), 0u);
  mine[0] = {line_a, c.last_hit(), 0};
  c.hit_shortcut(mine[0], 6000);
  uint64_t* const age_a = mine[0].age;
  c.flush();
  EXPECT_EQ(mine[0].line, ~0u);
  EXPECT_EQ(*age_a, 6000u);
  mine[1] = {line_a, age_a, 0};
  c.set_enabled(false);
  EXPECT_EQ(mine[1].line, ~0u);
  c.set_enabled(true);
  EXPECT_EQ(c.fetch(0x10000000, 0), 0u);
  EXPECT_EQ(c.last_hit(), nullptr) << "an uncached fetch is no lookup";
}

}  // namespace
}  // namespace gap8::memory
