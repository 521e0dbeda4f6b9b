#include "sim/debug/rsp.hpp"

#include <fmt/format.h>

namespace gap8::debug {

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
bool needs_escape(char c) { return c == '$' || c == '#' || c == '}' || c == '*'; }
}  // namespace

void RspDecoder::feed(std::string_view bytes) {
  for (char c : bytes) {
    switch (state_) {
      case State::kIdle:
        if (c == '$') {
          raw_.clear();
          payload_.clear();
          too_long_ = false;
          state_ = State::kPayload;
        } else if (c == '+') {
          ready_.push_back({RspEvent::kAck, {}});
        } else if (c == '-') {
          ready_.push_back({RspEvent::kNack, {}});
        } else if (c == '\x03') {
          ready_.push_back({RspEvent::kInterrupt, {}});
        }  // anything else between packets is noise: skipped
        break;
      case State::kPayload:
      case State::kEscape:
        if (c == '#') {
          state_ = State::kCheck1;
          break;
        }
        if (c == '$') {  // a new packet starts inside this one: the first was cut short
          ready_.push_back({RspEvent::kBad, {}});
          raw_.clear();
          payload_.clear();
          too_long_ = false;
          state_ = State::kPayload;
          break;
        }
        if (raw_.size() >= kMaxPacket) {
          too_long_ = true;
        } else {
          raw_ += c;
          if (state_ == State::kEscape) {
            payload_ += static_cast<char>(c ^ 0x20);
            state_ = State::kPayload;
          } else if (c == '}') {
            state_ = State::kEscape;
          } else {
            payload_ += c;
          }
        }
        break;
      case State::kCheck1:
        check_[0] = c;
        state_ = State::kCheck2;
        break;
      case State::kCheck2:
        check_[1] = c;
        finish();
        state_ = State::kIdle;
        break;
    }
  }
}

void RspDecoder::finish() {
  int hi = hex_digit(check_[0]), lo = hex_digit(check_[1]);
  unsigned sum = 0;
  for (char c : raw_) sum += static_cast<unsigned char>(c);
  if (too_long_ || hi < 0 || lo < 0 || static_cast<unsigned>(hi * 16 + lo) != (sum & 0xFF)) {
    ready_.push_back({RspEvent::kBad, {}});
    return;
  }
  ready_.push_back({RspEvent::kPacket, std::move(payload_)});
  payload_.clear();
}

std::optional<RspEvent> RspDecoder::next() {
  if (ready_pos_ >= ready_.size()) {
    ready_.clear();
    ready_pos_ = 0;
    return std::nullopt;
  }
  return std::move(ready_[ready_pos_++]);
}

std::string rsp_escape_binary(std::string_view data) {
  std::string out;
  out.reserve(data.size());
  for (char c : data) {
    if (needs_escape(c)) {
      out += '}';
      out += static_cast<char>(c ^ 0x20);
    } else {
      out += c;
    }
  }
  return out;
}

std::string rsp_frame(std::string_view payload) {
  std::string body = rsp_escape_binary(payload);
  unsigned sum = 0;
  for (char c : body) sum += static_cast<unsigned char>(c);
  return fmt::format("${}#{:02x}", body, sum & 0xFF);
}

std::string to_hex(std::string_view bytes) {
  std::string out;
  out.reserve(bytes.size() * 2);
  for (char c : bytes) fmt::format_to(std::back_inserter(out), "{:02x}", static_cast<unsigned char>(c));
  return out;
}

std::optional<uint64_t> parse_hex(std::string_view s) {
  if (s.empty() || s.size() > 16) return std::nullopt;
  uint64_t v = 0;
  for (char c : s) {
    int d = hex_digit(c);
    if (d < 0) return std::nullopt;
    v = (v << 4) | static_cast<uint64_t>(d);
  }
  return v;
}

std::optional<std::string> from_hex(std::string_view s) {
  if (s.size() % 2 != 0) return std::nullopt;
  std::string out;
  out.reserve(s.size() / 2);
  for (size_t i = 0; i < s.size(); i += 2) {
    int hi = hex_digit(s[i]), lo = hex_digit(s[i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
  }
  return out;
}

std::string le32_hex(uint32_t v) {
  return fmt::format("{:02x}{:02x}{:02x}{:02x}", v & 0xFF, (v >> 8) & 0xFF, (v >> 16) & 0xFF, v >> 24);
}

std::optional<uint32_t> parse_le32_hex(std::string_view s) {
  if (s.size() != 8) return std::nullopt;
  auto bytes = from_hex(s);
  if (!bytes) return std::nullopt;
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>((*bytes)[static_cast<size_t>(i)]);
  return v;
}

}  // namespace gap8::debug
