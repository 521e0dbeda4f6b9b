// The waveforms' number text (sim/power/decimal.hpp) against std::to_chars with the same format and
// precision, which is printf's: edge values (ties, the powers of ten on either side, the ends of the
// fast path, zero, the sign, what is not finite) and random doubles across the exponents.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sim/power/decimal.hpp"

using namespace gap8::power;

namespace {

std::string reference(double v, std::chars_format f, int precision) {
  char b[kDecimalChars];
  return std::string(b, std::to_chars(b, b + sizeof b, v, f, precision).ptr);
}
std::string general9(double v) {
  char b[kDecimalChars];
  return std::string(b, write_general9(b, v));
}
std::string fixed6(double v) {
  char b[kDecimalChars];
  return std::string(b, write_fixed6(b, v));
}

// Both conversions of v and of -v; a count of the mismatches, the first few reported.
int check(double v, int& reported) {
  int bad = 0;
  for (double x : {v, -v}) {
    const std::string g = general9(x), rg = reference(x, std::chars_format::general, 9);
    const std::string f = fixed6(x), rf = reference(x, std::chars_format::fixed, 6);
    if (g != rg || f != rf) {
      ++bad;
      if (reported++ < 10)
        ADD_FAILURE() << "value " << std::bit_cast<uint64_t>(x) << " (%.17g " << reference(x, std::chars_format::general, 17)
                      << "): %.9g '" << g << "' expected '" << rg << "', %.6f '" << f << "' expected '" << rf << "'";
    }
  }
  return bad;
}

std::vector<double> edge_values() {
  std::vector<double> v = {0.0,
                           1.0,
                           0.5,
                           0.036,
                           4.35599356,
                           123456789.5,  // ties at the ninth digit, to even either way
                           123456788.5,
                           999999999.5,  // rounds to 1e+09
                           999999999.4,
                           1e9,
                           1e-4,
                           1e-5,
                           9.99999999e-5,
                           9.999999995e-5,
                           0.0000005,  // %.6f's ties
                           0.0000015,
                           0.0000025,
                           2.5e-7,
                           1.5,
                           2.5,
                           145366.999999,
                           18446744073709.551615,  // about 2^64 millionths
                           18446744073709.552,
                           1e15,
                           4503599627370496.0,  // 2^52
                           9007199254740993.0,
                           1e300,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  // The neighbours of every power of ten in the fast path's reach and beyond it.
  for (int e = -14; e <= 16; ++e) {
    const double p = std::pow(10.0, e);
    for (double x : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300)}) v.push_back(x);
    // x.xxxxxxxx5 * 10^e, the halfway points of the ninth digit, and their neighbours.
    const double h = 1.234567885 * p;
    for (double x : {h, std::nextafter(h, 0.0), std::nextafter(h, 1e300)}) v.push_back(x);
  }
  return v;
}

}  // namespace

TEST(PowerDecimal, EdgeValuesAsPrintf) {
  int reported = 0, bad = 0;
  for (double x : edge_values()) bad += check(x, reported);
  EXPECT_EQ(bad, 0);
}

TEST(PowerDecimal, SmallIntegersAndDecimalsAsPrintf) {
  // Numbers a waveform prints: whole microseconds, milliwatts with few decimals.
  int reported = 0, bad = 0;
  for (int i = 0; i < 200000; ++i) {
    bad += check(static_cast<double>(i), reported);
    bad += check(static_cast<double>(i) * 1e-6, reported);
    bad += check(static_cast<double>(i) / 1000.0, reported);
    bad += check(static_cast<double>(i) * 0.1, reported);
  }
  EXPECT_EQ(bad, 0);
}

TEST(PowerDecimal, RandomDoublesAsPrintf) {
  std::mt19937_64 rng(20261221);
  int reported = 0, bad = 0;
  // Random bit patterns (every exponent) and random values in the milliwatt range.
  for (int i = 0; i < 300000; ++i) bad += check(std::bit_cast<double>(rng()), reported);
  std::uniform_real_distribution<double> mw(0.0, 500.0);
  std::uniform_int_distribution<int> exp10(-13, 12);
  for (int i = 0; i < 300000; ++i) bad += check(mw(rng) * std::pow(10.0, exp10(rng) - 2), reported);
  EXPECT_EQ(bad, 0);
}
