#include "sim/soc/stdout_device.hpp"

namespace gap8::soc {

void StdoutDevice::write(uint32_t offset, uint32_t value, unsigned, const memory::Initiator&) {
  std::string& line = lines_[offset >> 3];
  char c = static_cast<char>(value & 0xFF);
  line += c;
  if (c == '\n') {
    sink_(line);
    line.clear();
  }
}

void StdoutDevice::flush() {
  for (auto& [slot, line] : lines_) {
    if (!line.empty()) sink_(line);
    line.clear();
  }
}

}  // namespace gap8::soc
