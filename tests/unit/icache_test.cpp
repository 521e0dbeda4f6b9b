// The instruction cache model (memory/icache.hpp): misses, refill waits, uncached ranges, the
// disabled cache, LRU in simulated time, flush, and the fetcher's shortcut to a line it hit.
#include <gtest/gtest.h>

#include "memory/icache.hpp"

namespace gap8::memory {
namespace {

constexpr uint32_t kL2 = 0x1C000000;
// Lines one way's size apart (size / ways bytes: 4 KB by default) share a set.
constexpr uint32_t kSetStride = ICacheConfig{}.size_bytes / ICacheConfig{}.ways;

ICache make() {
  ICache c("test icache", ICacheConfig{});
  c.add_cacheable(kL2, 512 * 1024);
  return c;
}

TEST(ICache, MissThenHitAndRefillWait) {
  ICache c = make();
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
  ICache c = make();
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
    ICache c = make();
    fill_and_touch(c, a_first);
    EXPECT_EQ(c.fetch(kL2, 3000), 0u) << "A (last looked up at 1000) stays";
    EXPECT_EQ(c.fetch(kL2 + kSetStride, 3001), c.config().miss_penalty) << "B (900) was evicted";
  }
}

TEST(ICache, FlushInvalidatesEveryLine) {
  ICache c = make();
  c.fetch(kL2, 0);
  c.flush();
  EXPECT_EQ(c.fetch(kL2, 100), c.config().miss_penalty);
}

// The fetcher's shortcut (Core's two-line memo): last_hit() names the line a fetch hit when it was
// ready; hit_again() then does what fetch() of that line would, while generation() has not moved.
TEST(ICache, LastHitAndGeneration) {
  ICache c = make();
  const uint64_t g0 = c.generation();
  EXPECT_EQ(c.fetch(kL2, 0), c.config().miss_penalty);
  EXPECT_EQ(c.last_hit(), nullptr) << "a miss is no hit";
  EXPECT_NE(c.generation(), g0) << "a refill changes the cache";
  EXPECT_EQ(c.fetch(kL2 + 4, 5), c.config().miss_penalty - 5);
  EXPECT_EQ(c.last_hit(), nullptr) << "a refill wait is no hit on a ready line";
  const uint64_t g1 = c.generation();
  EXPECT_EQ(c.fetch(kL2, 100), 0u);
  uint64_t* age = c.last_hit();
  ASSERT_NE(age, nullptr);
  EXPECT_EQ(c.generation(), g1) << "a hit changes nothing a memo depends on";
  // hit_again at 1000 ages the line like fetch() would: B..E fill the set, and A, the newest, stays.
  c.hit_again(age, 1000);
  EXPECT_EQ(c.stats().lookups, 4u);
  for (uint32_t i = 1; i <= 4; ++i) c.fetch(kL2 + i * kSetStride, 200 + i);
  EXPECT_EQ(c.fetch(kL2, 2000), 0u) << "A was aged by hit_again";
  EXPECT_EQ(c.fetch(0x10000000, 0), 0u);
  EXPECT_EQ(c.last_hit(), nullptr) << "an uncached fetch is no lookup";
  const uint64_t g2 = c.generation();
  c.flush();
  EXPECT_NE(c.generation(), g2);
  const uint64_t g3 = c.generation();
  c.set_enabled(false);
  EXPECT_NE(c.generation(), g3);
}

}  // namespace
}  // namespace gap8::memory
