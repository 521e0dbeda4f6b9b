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

// The fetchers' shortcut tables (Core keeps one): fetch_and_file() files a line a fetch hit when it
// was ready; a hit through a table is the same lookup as fetch() of that line, its age applied when
// a victim is picked or the entry is reused; a refill, a flush and an enable change empty every table.
// The table keeps a mask of the entries it filled, and emptying it goes over those: the first and
// the last entry are both emptied by a flush, each after applying the age it held back.
TEST(ICache, EmptyingATableReachesEveryEntryItFilled) {
  TestCache c;
  ICache::ShortcutTable& t = c.attach_fetcher();
  const unsigned last = ICache::kShortcutLines - 1;
  const uint32_t pc_last = kL2 + last * c.config().line_bytes;
  c.fetch(kL2, 0);
  c.fetch(pc_last, 0);
  ASSERT_EQ(c.fetch_and_file(t, 0, kL2, 1000), 0u);
  ASSERT_EQ(c.fetch_and_file(t, last, pc_last, 1000), 0u);
  ASSERT_EQ(t[last].line, pc_last >> c.line_shift());
  uint64_t* const age_first = t[0].age;
  uint64_t* const age_last = t[last].age;
  c.hit_shortcut(t[0], 4000);
  c.hit_shortcut(t[last], 5000);
  c.flush();
  EXPECT_EQ(t[0].line, ~0u);
  EXPECT_EQ(t[last].line, ~0u);
  EXPECT_EQ(*age_first, 4000u);
  EXPECT_EQ(*age_last, 5000u);
  EXPECT_EQ(t.filled, 0u);
}

TEST(ICache, FetcherShortcutTables) {
  TestCache c;
  ICache::ShortcutTable& mine = c.attach_fetcher();
  ICache::ShortcutTable& other = c.attach_fetcher();
  const uint32_t line_a = kL2 >> c.line_shift();  // entry 0 of a table
  const uint32_t penalty = c.config().miss_penalty;
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2, 0), penalty);
  EXPECT_EQ(mine[0].line, ~0u) << "a miss files nothing";
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2 + 4, 5), penalty - 5);
  EXPECT_EQ(mine[0].line, ~0u) << "a refill wait files nothing";
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2, 100), 0u);
  ASSERT_EQ(mine[0].line, line_a) << "a hit on a ready line is filed";
  uint64_t* const age = mine[0].age;
  ASSERT_NE(age, nullptr);
  EXPECT_EQ(c.fetch_and_file(other, 0, kL2, 100), 0u);
  EXPECT_EQ(other[0].line, line_a);
  // A hit through the table at 1000 counts as a lookup and ages A, but only when a victim is picked:
  // B..E fill the set at 201..204, and the first miss applies A's 1000, so A, the newest, stays
  // (aged 100, it would be E's victim).
  c.hit_shortcut(mine[0], 1000);
  EXPECT_EQ(c.stats().lookups, 5u);
  EXPECT_EQ(*age, 100u) << "held back until a victim is picked";
  c.fetch(kL2 + kSetStride, 201);
  EXPECT_EQ(*age, 1000u);
  EXPECT_EQ(mine[0].line, ~0u) << "a refill empties every table";
  EXPECT_EQ(other[0].line, ~0u);
  for (uint32_t i = 2; i <= 4; ++i) c.fetch(kL2 + i * kSetStride, 200 + i);
  EXPECT_EQ(c.fetch(kL2, 2000), 0u) << "A was aged by its hit through the table";
  EXPECT_EQ(c.fetch(kL2 + kSetStride, 2001), penalty) << "B was the victim";
  // The entry reused by another line applies what it held back first.
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2, 3000), 0u);
  c.hit_shortcut(mine[0], 4000);
  const uint32_t line_f = kL2 + ICache::kShortcutLines * c.config().line_bytes;  // also entry 0
  c.fetch_and_file(mine, 0, line_f, 4001);
  EXPECT_EQ(*age, 4000u);
  // A flush and an enable change empty the tables, after applying what they held back.
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2, 5000), 0u);
  c.hit_shortcut(mine[0], 6000);
  c.flush();
  EXPECT_EQ(mine[0].line, ~0u);
  EXPECT_EQ(*age, 6000u);
  c.fetch_and_file(mine, 0, kL2, 6001);  // a miss: the flush emptied the cache
  EXPECT_EQ(c.fetch_and_file(mine, 0, kL2, 7000), 0u);
  ASSERT_EQ(mine[0].line, line_a);
  uint64_t* const age_refilled = mine[0].age;  // (the flush emptied A's way)
  c.hit_shortcut(mine[0], 8000);
  c.set_enabled(false);
  EXPECT_EQ(mine[0].line, ~0u);
  EXPECT_EQ(*age_refilled, 8000u);
  c.set_enabled(true);
  EXPECT_EQ(c.fetch(0x10000000, 0), 0u);
  EXPECT_EQ(c.last_hit(), nullptr) << "an uncached fetch is no lookup";
}

}  // namespace
}  // namespace gap8::memory
