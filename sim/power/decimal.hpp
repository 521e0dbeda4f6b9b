// The decimal text of the power waveforms' numbers: printf's %.9g and %.6f, character for character,
// without the general conversion's cost per number (a waveform holds millions of them).
#pragma once

#include <string>

namespace gap8::power {

/// Room enough for either conversion of any double (a fixed one has up to 309 whole digits).
inline constexpr int kDecimalChars = 400;

/// Writes v as printf("%.9g", v) does in the "C" locale (std::to_chars with chars_format::general
/// and precision 9) at `out`, which has kDecimalChars of room; returns the end.
char* write_general9(char* out, double v);
/// Writes v as printf("%.6f", v) does (std::to_chars with chars_format::fixed and precision 6).
char* write_fixed6(char* out, double v);

inline void append_general9(std::string& s, double v) {
  char b[kDecimalChars];
  s.append(b, write_general9(b, v));
}
inline void append_fixed6(std::string& s, double v) {
  char b[kDecimalChars];
  s.append(b, write_fixed6(b, v));
}

}  // namespace gap8::power
