// The command streams of the uDMA's serial peripherals, as their TX channels carry them (gap8/
// SDK_RUNTIME.md 5 item 9; SDK archi udma/spim/udma_spim_v2.h, udma/i2c/udma_i2c_v2.h), and the
// camera frames the CPI interface delivers.
//
// SPIM (v2): 32-bit command words, the command in [31:28]: 0 CFG, 1 SOT, 2 SEND_CMD, 3 SEND_ADDR
// (the address is the next word), 4 DUMMY, 5 WAIT, 6 TX_DATA ([15:0] = bits - 1; the data follows
// in the stream, padded to a word), 7 RX_DATA ([15:0] = bits - 1: that many bits come back on the
// RX channel), 8 RPT, 9 EOT (bit 0: raise the SPIM's end-of-transfer SoC event 22 + id),
// 10 RPT_END, 11 RX_CHECK (a word follows), 12 FULL_DUPLEX ([15:0] = bits - 1, data follows; as
// many bits come back). A stream may be split across TX transfers (commands in one buffer, data in
// the next): the parser keeps its state. Repeats are not unrolled [U: RPT is parsed, its body runs once].
//
// I2C (v2): one byte per command: 0x00 START, 0x20 STOP, 0x40 RD_ACK, 0x60 RD_NACK (one byte read
// each), 0x80 WR (the next byte is written), 0xA0 WAIT (next byte: cycles), 0xC0 RPT (next byte:
// the following command runs that many times), 0xE0 CFG (two bytes follow: clock divider), 0x10
// WAIT_EV (next byte). Reads return 0 (the camera's registers read 0, which is what the runtime's
// polling loops wait for: _himaxReset spins until register 0x0100 reads 0).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gap8::dma {

class SpimStream {
 public:
  /// data: bytes sent on the bus (TX_DATA and FULL_DUPLEX payloads); eot(): an EOT with event.
  SpimStream(std::function<void(const uint8_t*, size_t)> data, std::function<void()> eot)
      : data_(std::move(data)), eot_(std::move(eot)) {}
  /// Feeds the bytes of one TX transfer; returns the number of bytes the RX channel receives.
  uint64_t feed(const uint8_t* p, size_t n);
  uint64_t commands() const { return commands_; }

 private:
  std::function<void(const uint8_t*, size_t)> data_;
  std::function<void()> eot_;
  uint32_t word_ = 0;
  unsigned word_bytes_ = 0;
  uint64_t data_left_ = 0;  ///< payload bytes still to come
  uint32_t pad_left_ = 0;   ///< padding bytes after the payload, to the next word
  bool skip_word_ = false;  ///< the next word is an operand (SEND_ADDR, RX_CHECK)
  uint64_t commands_ = 0;
};

class I2cStream {
 public:
  /// Feeds one TX transfer; returns the number of bytes read (they come back on the RX channel).
  uint64_t feed(const uint8_t* p, size_t n);
  uint64_t writes() const { return writes_; }

 private:
  unsigned operands_ = 0;  ///< operand bytes still to skip
  bool write_next_ = false;
  uint32_t repeat_ = 1;
  bool repeat_next_ = false;
  uint64_t writes_ = 0;
};

/// Camera frames for the CPI: 8-bit PGM (P5) images of 324 x 244 (the HiMax HM01B0 at QVGA,
/// SDK_RUNTIME.md 1 "Camera").
struct CameraFrames {
  static constexpr uint32_t kWidth = 324, kHeight = 244;
  std::vector<std::vector<uint8_t>> frames;
  std::vector<std::string> paths;
  /// Loads a PGM file; throws NoInputError / BadInputError with the reason.
  void load(const std::string& path);
};

}  // namespace gap8::dma
