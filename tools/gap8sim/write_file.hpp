// gap8sim's CLI: writes a report or waveform file, with one diagnostic when it cannot.
#pragma once

#include <spdlog/spdlog.h>

#include <cstdio>
#include <string>

namespace gap8::cli {

/// Writes text to path; on failure logs "cannot write <what> <path>" and returns false.
inline bool write_file(const std::string& path, const std::string& text, const char* what) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f != nullptr && std::fclose(f) != 0) ok = false;
  if (!ok) spdlog::error("cannot write {} {}", what, path);
  return ok;
}

}  // namespace gap8::cli
