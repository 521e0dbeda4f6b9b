// The GDB remote serial protocol's framing: packets `$payload#cs` with a two-hex-digit modulo-256
// checksum, acknowledgements `+`/`-`, the interrupt byte 0x03, and the binary escape `}` (x ^ 0x20).
//
// The decoder takes bytes as they arrive from the socket, in any split, and hands out whole
// events. It never throws on bad input: a packet whose checksum is wrong or whose digits are not
// hex is reported as kBad (the server answers `-`, asking GDB to resend), bytes outside a packet
// that are not `+`, `-` or 0x03 are skipped, and a packet longer than kMaxPacket is dropped as kBad.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gap8::debug {

struct RspEvent {
  enum Kind : uint8_t { kPacket, kBad, kAck, kNack, kInterrupt };
  Kind kind;
  std::string payload;  ///< kPacket: the payload, binary escapes undone (GDB never sends run-length encoding)
};

class RspDecoder {
 public:
  static constexpr size_t kMaxPacket = 64 * 1024;

  void feed(std::string_view bytes);
  /// The next complete event, or nothing until more bytes arrive.
  std::optional<RspEvent> next();

 private:
  enum class State : uint8_t { kIdle, kPayload, kEscape, kCheck1, kCheck2 };
  State state_ = State::kIdle;
  std::string raw_;          ///< payload as it came (checksum is over these bytes)
  std::string payload_;      ///< unescaped
  bool too_long_ = false;
  char check_[2] = {0, 0};
  std::vector<RspEvent> ready_;
  size_t ready_pos_ = 0;
  void finish();
};

/// `$payload#cs`, with `$`, `#`, `}` and `*` escaped.
std::string rsp_frame(std::string_view payload);
/// Binary data for qXfer replies: `$`, `#`, `}` and `*` escaped (no framing).
std::string rsp_escape_binary(std::string_view data);

/// Hex helpers. parse_hex returns nothing for an empty string, a non-hex digit or an overflow.
std::string to_hex(std::string_view bytes);
std::optional<uint64_t> parse_hex(std::string_view s);
/// Hex digit pairs to bytes; nothing for an odd length or a non-hex digit.
std::optional<std::string> from_hex(std::string_view s);
/// A 32-bit value as 8 hex digits in target (little-endian) byte order, and back.
std::string le32_hex(uint32_t v);
std::optional<uint32_t> parse_le32_hex(std::string_view s);

}  // namespace gap8::debug
