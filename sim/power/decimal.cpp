// %.9g and %.6f by exact integer arithmetic: a finite double is m * 2^k (m < 2^53), so v * 10^p for
// p <= 19 is an integer of at most 117 bits shifted right by -k, which a 128-bit integer holds
// exactly; rounded half to even, as printf rounds the exact binary value, it gives the digits. The
// numbers of a power waveform (milliwatts, microseconds) all take that path; any other (below about
// 1e-11, at or above 1e9 for %.9g, 2^64 millionths for %.6f, not finite) goes to std::to_chars.
#include "sim/power/decimal.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace gap8::power {
namespace {

// 10^0 to 10^19.
constexpr auto kPow10 = [] {
  std::array<uint64_t, 20> t{};
  for (uint64_t i = 0, v = 1; i < t.size(); ++i, v *= 10) t[i] = v;  // (the last product wraps, unused)
  return t;
}();

// A finite, non-negative double as m * 2^k.
struct Binary {
  uint64_t m;
  int k;
};
Binary split(double v) {
  const uint64_t bits = std::bit_cast<uint64_t>(v);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const uint64_t fraction = bits & ((uint64_t{1} << 52) - 1);
  if (biased == 0) return {fraction, -1074};  // subnormal (or zero)
  return {fraction | (uint64_t{1} << 52), biased - 1075};
}

// round(m * 2^k * 10^p), half to even, into q; false where it does not fit 64 bits.
bool scaled(Binary b, int p, uint64_t& q) {
  using u128 = unsigned __int128;
  u128 n = static_cast<u128>(b.m) * kPow10[p];  // < 2^117
  if (b.k >= 0) {
    if (b.k >= 64 || (n >> (64 - b.k)) != 0) return false;
    q = static_cast<uint64_t>(n << b.k);
    return true;
  }
  const unsigned s = static_cast<unsigned>(-b.k);
  if (s >= 118) {  // n / 2^s < 1/2: rounds to 0
    q = 0;
    return true;
  }
  u128 whole = n >> s;
  const u128 rest = n - (whole << s), half = u128{1} << (s - 1);
  if (rest > half || (rest == half && (whole & 1) != 0)) ++whole;
  if ((whole >> 64) != 0) return false;
  q = static_cast<uint64_t>(whole);
  return true;
}

// "00" to "99".
constexpr auto kPairs = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();
void put_pair(char* out, uint32_t v) { std::memcpy(out, &kPairs[2 * v], 2); }

// The nine digits of v < 10^9, leading zeros included.
void nine_digits(char* out, uint32_t v) {
  const uint32_t hi = v / 10000, lo = v % 10000;  // hi < 100000
  out[0] = static_cast<char>('0' + hi / 10000);
  put_pair(out + 1, hi % 10000 / 100);
  put_pair(out + 3, hi % 100);
  put_pair(out + 5, lo / 100);
  put_pair(out + 7, lo % 100);
}

// The decimal digits of v without leading zeros (written with a whole-word copy: `out` has room for
// 20 characters).
char* write_uint(char* out, uint64_t v) {
  char b[40] = {};
  char* p = b + 20;
  while (v >= 100) {
    p -= 2;
    put_pair(p, static_cast<uint32_t>(v % 100));
    v /= 100;
  }
  if (v >= 10) {
    p -= 2;
    put_pair(p, static_cast<uint32_t>(v));
  } else {
    *--p = static_cast<char>('0' + v);
  }
  std::memcpy(out, p, 20);
  return out + (b + 20 - p);
}

}  // namespace

char* write_general9(char* out, double v) {
  char* const start = out;
  if (!std::isfinite(v)) return std::to_chars(start, start + kDecimalChars, v, std::chars_format::general, 9).ptr;
  const bool negative = std::signbit(v);
  const double a = std::fabs(v);
  if (a == 0) {
    if (negative) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const Binary b = split(a);
  // v lies in [2^e2, 2^(e2 + 1)): its decimal exponent is floor(e2 log10 2) or one more
  // (78913 / 2^18 is log10 2 to within what keeps the floor exact for |e2| < 1650).
  const int e2 = b.k + 63 - std::countl_zero(b.m);
  int e = (e2 * 78913) >> 18;
  uint64_t q = 0;
  bool found = false;
  for (int tries = 0; tries < 3 && !found; ++tries) {
    const int p = 8 - e;  // q = v * 10^p, rounded, has nine digits when e is v's exponent
    if (p < 0 || p > 19 || !scaled(b, p, q)) break;
    if (q >= 1000000000u)
      ++e;  // (also when rounding carries to 10^9: then %e's exponent is one more too)
    else if (q < 100000000u)
      --e;
    else
      found = true;
  }
  if (!found) return std::to_chars(start, start + kDecimalChars, v, std::chars_format::general, 9).ptr;
  // %g: the digits without trailing zeros, in %e's form if the exponent is below -4 or at least
  // the precision, else in %f's. The fixed forms are written with whole-word copies: `out` has room
  // beyond the end they return.
  char digits[24] = {};
  nine_digits(digits, static_cast<uint32_t>(q));
  int n = 9;
  while (digits[n - 1] == '0') --n;
  if (negative) *out++ = '-';
  if (e >= 0 && e < 9) {  // d...d[.d...d]
    std::memcpy(out, digits, 16);
    if (n <= e + 1) return out + e + 1;
    out[e + 1] = '.';
    std::memcpy(out + e + 2, digits + e + 1, 8);
    return out + n + 1;
  }
  if (e < 0 && e >= -4) {  // 0.[0...0]d...d
    std::memcpy(out, "0.000", 5);
    std::memcpy(out + 1 - e, digits, 16);
    return out + 1 - e + n;
  }
  *out++ = digits[0];
  if (n > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, 8);
    out += n - 1;
  }
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  const int x = e < 0 ? -e : e;
  if (x < 10) *out++ = '0';
  return write_uint(out, static_cast<uint64_t>(x));
}

char* write_fixed6(char* out, double v) {
  char* const start = out;
  uint64_t q = 0;
  if (!std::isfinite(v) || !scaled(split(std::fabs(v)), 6, q))
    return std::to_chars(start, start + kDecimalChars, v, std::chars_format::fixed, 6).ptr;
  if (std::signbit(v)) *out++ = '-';
  out = write_uint(out, q / 1000000);
  *out++ = '.';
  const auto frac = static_cast<uint32_t>(q % 1000000);
  put_pair(out, frac / 10000);
  put_pair(out + 2, frac / 100 % 100);
  put_pair(out + 4, frac % 100);
  return out + 6;
}

}  // namespace gap8::power
