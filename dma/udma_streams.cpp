#include "dma/udma_streams.hpp"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <iterator>

#include "sim/error.hpp"

namespace gap8::dma {

uint64_t SpimStream::feed(const uint8_t* p, size_t n) {
  uint64_t rx = 0;
  size_t i = 0;
  while (i < n) {
    if (data_left_ > 0) {
      size_t k = static_cast<size_t>(std::min<uint64_t>(data_left_, n - i));
      if (data_) data_(p + i, k);
      data_left_ -= k;
      i += k;
      continue;
    }
    if (pad_left_ > 0) {
      --pad_left_;
      ++i;
      continue;
    }
    word_ |= uint32_t{p[i++]} << (8 * word_bytes_);
    if (++word_bytes_ < 4) continue;
    uint32_t w = word_;
    word_ = 0;
    word_bytes_ = 0;
    if (skip_word_) {
      skip_word_ = false;
      continue;
    }
    ++commands_;
    uint64_t bytes = ((w & 0xFFFF) + 1 + 7) / 8;
    switch (w >> 28) {
      case 0x3: case 0xB: skip_word_ = true; break;  // SEND_ADDR / RX_CHECK: an operand word
      case 0x6:                                      // TX_DATA
      case 0xC:                                      // FULL_DUPLEX
        data_left_ = bytes;
        pad_left_ = static_cast<uint32_t>((4 - bytes % 4) % 4);
        if ((w >> 28) == 0xC) rx += bytes;
        break;
      case 0x7: rx += bytes; break;  // RX_DATA
      case 0x9:
        if ((w & 1) && eot_) eot_();
        break;
      default: break;  // CFG, SOT, SEND_CMD, DUMMY, WAIT, RPT, RPT_END
    }
  }
  return rx;
}

uint64_t I2cStream::feed(const uint8_t* p, size_t n) {
  uint64_t reads = 0;
  for (size_t i = 0; i < n; ++i) {
    uint8_t b = p[i];
    if (write_next_) {
      write_next_ = false;
      writes_ += repeat_;
      repeat_ = 1;
      continue;
    }
    if (repeat_next_) {
      repeat_next_ = false;
      repeat_ = b == 0 ? 1 : b;
      continue;
    }
    if (operands_ > 0) {
      --operands_;
      continue;
    }
    switch (b & 0xF0) {
      case 0x40: case 0x60: reads += repeat_; repeat_ = 1; break;  // RD_ACK, RD_NACK
      case 0x80:
        if (repeat_ > 1) {  // a repeated write: the next repeat_ bytes are data
          operands_ = repeat_ - 1;
          writes_ += 1;
          repeat_ = 1;
        }
        write_next_ = true;
        break;
      case 0xA0: case 0x10: operands_ = 1; break;  // WAIT, WAIT_EV
      case 0xC0: repeat_next_ = true; break;       // RPT
      case 0xE0: operands_ = 2; break;             // CFG
      default: repeat_ = 1; break;                 // START, STOP
    }
  }
  return reads;
}

void CameraFrames::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw NoInputError(fmt::format("cannot open camera frame {}", path));
  std::vector<uint8_t> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  size_t i = 0;
  auto token = [&]() -> std::string {
    for (;;) {
      while (i < b.size() && std::isspace(b[i])) ++i;
      if (i < b.size() && b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
        continue;
      }
      break;
    }
    std::string t;
    while (i < b.size() && !std::isspace(b[i])) t += static_cast<char>(b[i++]);
    return t;
  };
  auto bad = [&](const std::string& why) {
    return BadInputError(fmt::format("camera frame {}: {} (need an 8-bit binary PGM, P5, {} x {})", path, why,
                                     kWidth, kHeight));
  };
  if (token() != "P5") throw bad("not a binary PGM (no P5 header)");
  unsigned long w = 0, h = 0, maxval = 0;
  try {
    w = std::stoul(token());
    h = std::stoul(token());
    maxval = std::stoul(token());
  } catch (const std::exception&) {
    throw bad("malformed header");
  }
  ++i;  // the single whitespace after maxval
  if (maxval == 0 || maxval > 255) throw bad(fmt::format("maxval {} is not 8-bit", maxval));
  if (w != kWidth || h != kHeight) throw bad(fmt::format("{} x {} pixels", w, h));
  if (b.size() < i + w * h) throw bad(fmt::format("{} bytes of pixels, {} needed", b.size() - std::min(i, b.size()), w * h));
  frames.emplace_back(b.begin() + static_cast<long>(i), b.begin() + static_cast<long>(i + w * h));
  paths.push_back(path);
}

}  // namespace gap8::dma
