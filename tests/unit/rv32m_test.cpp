// RV32M on one core: products, quotients and remainders, with the spec's results for division by
// zero and for INT_MIN / -1 (unprivileged spec, "M" chapter, table of division special cases).
// Convention: x3 = op(x1, x2).
#include <gtest/gtest.h>

#include "core_harness.hpp"

namespace gap8::test {
namespace {

constexpr uint32_t kIntMin = 0x80000000u;
constexpr uint32_t kMinus1 = 0xFFFFFFFFu;
uint32_t neg(uint32_t v) { return 0u - v; }

uint32_t run(uint32_t word, uint32_t a, uint32_t b) { return CoreHarness::exec1(word, a, b); }

TEST(Rv32mMul, LowWord) {
  const uint32_t mul = rv::mul(3, 1, 2);
  EXPECT_EQ(run(mul, 0x12345678, 0x9ABCDEF0), 0x242D2080u);
  EXPECT_EQ(run(mul, 0x7FFFFFFF, 2), 0xFFFFFFFEu);    // overflow wraps
  EXPECT_EQ(run(mul, kMinus1, kMinus1), 1u);
  EXPECT_EQ(run(mul, kIntMin, kMinus1), kIntMin);
  EXPECT_EQ(run(mul, neg(3), 5), neg(15));
  EXPECT_EQ(run(mul, 0xFFFF, 0), 0u);
}

TEST(Rv32mMul, MulhIsSignedTimesSigned) {
  const uint32_t mulh = rv::mulh(3, 1, 2);
  EXPECT_EQ(run(mulh, kMinus1, kMinus1), 0u);           // (-1)(-1) = 1
  EXPECT_EQ(run(mulh, kIntMin, kIntMin), 0x40000000u);  // 2^62
  EXPECT_EQ(run(mulh, neg(2), 3), kMinus1);             // -6: high word all ones
  EXPECT_EQ(run(mulh, 0x7FFFFFFF, 0x7FFFFFFF), 0x3FFFFFFFu);
  EXPECT_EQ(run(mulh, 0x12345678, 0x9ABCDEF0), 0xF8CC93D6u);
  EXPECT_EQ(run(mulh, neg(0x10000), neg(0x10000)), 1u); // 2^32
}

TEST(Rv32mMul, MulhsuIsSignedTimesUnsigned) {
  const uint32_t mulhsu = rv::mulhsu(3, 1, 2);
  EXPECT_EQ(run(mulhsu, kMinus1, 0xFFFFFFFF), 0xFFFFFFFFu);  // -(2^32 - 1)
  EXPECT_EQ(run(mulhsu, kIntMin, 0xFFFFFFFF), 0x80000000u);  // -2^63 + 2^31
  EXPECT_EQ(run(mulhsu, 2, 0x80000000), 1u);                 // rs2 is not negative
  EXPECT_EQ(run(mulhsu, neg(2), 0x80000000), kMinus1);       // -2^32
  EXPECT_EQ(run(mulhsu, neg(0x12345678), 0x9ABCDEF0), 0xF4FF15B1u);
  EXPECT_EQ(run(mulhsu, kMinus1, 1), kMinus1);
  EXPECT_EQ(run(mulhsu, 0, 0xFFFFFFFF), 0u);
}

TEST(Rv32mMul, MulhuIsUnsignedTimesUnsigned) {
  const uint32_t mulhu = rv::mulhu(3, 1, 2);
  EXPECT_EQ(run(mulhu, 0xFFFFFFFF, 0xFFFFFFFF), 0xFFFFFFFEu);
  EXPECT_EQ(run(mulhu, 0x80000000, 2), 1u);
  EXPECT_EQ(run(mulhu, 0x12345678, 0x9ABCDEF0), 0x0B00EA4Eu);
  EXPECT_EQ(run(mulhu, 0xFFFFFFFF, 1), 0u);
}

TEST(Rv32mDiv, SignedDivisionTruncatesTowardZero) {
  const uint32_t div = rv::div(3, 1, 2);
  EXPECT_EQ(run(div, 7, 2), 3u);
  EXPECT_EQ(run(div, neg(7), 2), neg(3));
  EXPECT_EQ(run(div, 7, neg(2)), neg(3));
  EXPECT_EQ(run(div, neg(7), neg(2)), 3u);
  EXPECT_EQ(run(div, kIntMin, 2), 0xC0000000u);
}

TEST(Rv32mDiv, DivisionByZeroAndOverflow) {
  EXPECT_EQ(run(rv::div(3, 1, 2), 7, 0), kMinus1);
  EXPECT_EQ(run(rv::div(3, 1, 2), neg(7), 0), kMinus1);
  EXPECT_EQ(run(rv::div(3, 1, 2), kIntMin, kMinus1), kIntMin);
  EXPECT_EQ(run(rv::divu(3, 1, 2), 7, 0), 0xFFFFFFFFu);
  EXPECT_EQ(run(rv::rem(3, 1, 2), neg(7), 0), neg(7));  // remainder = dividend
  EXPECT_EQ(run(rv::rem(3, 1, 2), kIntMin, kMinus1), 0u);
  EXPECT_EQ(run(rv::remu(3, 1, 2), 0xFFFFFFF9, 0), 0xFFFFFFF9u);
}

TEST(Rv32mDiv, UnsignedDivision) {
  const uint32_t divu = rv::divu(3, 1, 2);
  EXPECT_EQ(run(divu, 0xFFFFFFFF, 2), 0x7FFFFFFFu);
  EXPECT_EQ(run(divu, kIntMin, kMinus1), 0u);  // no overflow case when unsigned
  EXPECT_EQ(run(divu, 100, 7), 14u);
  EXPECT_EQ(run(divu, neg(7), 2), 0x7FFFFFFCu);
}

TEST(Rv32mRem, RemainderTakesTheDividendsSign) {
  const uint32_t rem = rv::rem(3, 1, 2);
  EXPECT_EQ(run(rem, 7, 2), 1u);
  EXPECT_EQ(run(rem, neg(7), 2), neg(1));
  EXPECT_EQ(run(rem, 7, neg(2)), 1u);
  EXPECT_EQ(run(rem, neg(7), neg(2)), neg(1));
  EXPECT_EQ(run(rem, 6, 3), 0u);
}

TEST(Rv32mRem, UnsignedRemainder) {
  const uint32_t remu = rv::remu(3, 1, 2);
  EXPECT_EQ(run(remu, 0xFFFFFFFF, 10), 5u);
  EXPECT_EQ(run(remu, neg(7), 2), 1u);
  EXPECT_EQ(run(remu, 5, 0xFFFFFFFF), 5u);
}

TEST(Rv32m, ResultToX0IsDiscardedAndSourcesMayAlias) {
  CoreHarness h;
  h.set(1, 6);
  h.program({rv::mul(0, 1, 1), rv::div(0, 1, 0), rv::mul(1, 1, 1), rv::rem(4, 1, 1), rv::kEbreak});
  h.run();
  EXPECT_EQ(h.x(0), 0u);
  EXPECT_EQ(h.x(1), 36u);  // rd == rs1 == rs2
  EXPECT_EQ(h.x(4), 0u);
}

}  // namespace
}  // namespace gap8::test
