#include "sim/profile/json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace gap8::profile {

JsonError::JsonError(unsigned line, unsigned column, const std::string& what)
    : std::runtime_error(fmt::format("line {}, column {}: {}", line, column, what)),
      line_(line),
      column_(column) {}

Json& Json::set(const std::string& key, Json v) {
  for (auto& [k, old] : o_)
    if (k == key) return old = std::move(v);
  o_.emplace_back(key, std::move(v));
  return o_.back().second;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& [k, v] : o_)
    if (k == key) return &v;
  return nullptr;
}

std::string json_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  return out;
}

std::string xml_escape(std::string_view s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

void Json::dump_to(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<size_t>(indent * d), ' ');
  };
  switch (type_) {
    case Type::kNull: out += "null"; break;
    case Type::kBool: out += b_ ? "true" : "false"; break;
    case Type::kInt: out += fmt::format("{}", i_); break;
    case Type::kDouble:
      out += std::isfinite(d_) ? fmt::format("{}", d_) : "null";
      break;
    case Type::kString: out += '"' + json_escape(s_) + '"'; break;
    case Type::kArray:
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        if (i) out += ',';
        newline(depth + 1);
        a_[i].dump_to(out, indent, depth + 1);
      }
      if (!a_.empty()) newline(depth);
      out += ']';
      break;
    case Type::kObject:
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        if (i) out += ',';
        newline(depth + 1);
        out += '"' + json_escape(o_[i].first) + (indent > 0 ? "\": " : "\":");
        o_[i].second.dump_to(out, indent, depth + 1);
      }
      if (!o_.empty()) newline(depth);
      out += '}';
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

class JsonParser {
 public:
  explicit JsonParser(std::string_view t) : t_(t) {}

  Json document() {
    Json v = value();
    ws();
    if (p_ < t_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    unsigned line = 1, col = 1;
    for (size_t i = 0; i < p_ && i < t_.size(); ++i) {
      if (t_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    throw JsonError(line, col, what);
  }
  void ws() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r')) ++p_;
  }
  void here(Json& j) const {
    unsigned line = 1, col = 1;
    for (size_t i = 0; i < p_; ++i) {
      if (t_[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    j.line_ = line;
    j.col_ = col;
  }
  bool literal(std::string_view w) {
    if (t_.substr(p_, w.size()) != w) return false;
    p_ += w.size();
    return true;
  }
  Json value() {
    ws();
    if (p_ >= t_.size()) fail("unexpected end of file, expected a value");
    Json j;
    here(j);
    char c = t_[p_];
    if (c == '{') {
      ++p_;
      j.type_ = Json::Type::kObject;
      ws();
      if (p_ < t_.size() && t_[p_] == '}') { ++p_; return j; }
      for (;;) {
        ws();
        if (p_ >= t_.size() || t_[p_] != '"') fail("expected a key in double quotes");
        std::string k = string();
        if (j.find(k) != nullptr) fail(fmt::format("duplicate key \"{}\"", k));
        ws();
        if (p_ >= t_.size() || t_[p_] != ':') fail(fmt::format("expected ':' after key \"{}\"", k));
        ++p_;
        Json v = value();
        j.o_.emplace_back(std::move(k), std::move(v));
        ws();
        if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
        if (p_ < t_.size() && t_[p_] == '}') { ++p_; return j; }
        fail("expected ',' or '}' in object");
      }
    }
    if (c == '[') {
      ++p_;
      j.type_ = Json::Type::kArray;
      ws();
      if (p_ < t_.size() && t_[p_] == ']') { ++p_; return j; }
      for (;;) {
        j.a_.push_back(value());
        ws();
        if (p_ < t_.size() && t_[p_] == ',') { ++p_; continue; }
        if (p_ < t_.size() && t_[p_] == ']') { ++p_; return j; }
        fail("expected ',' or ']' in array");
      }
    }
    if (c == '"') {
      j.type_ = Json::Type::kString;
      j.s_ = string();
      return j;
    }
    if (literal("true")) { j.type_ = Json::Type::kBool; j.b_ = true; return j; }
    if (literal("false")) { j.type_ = Json::Type::kBool; return j; }
    if (literal("null")) return j;
    if (c == '-' || (c >= '0' && c <= '9')) {
      size_t start = p_;
      bool is_double = false;
      if (t_[p_] == '-') ++p_;
      while (p_ < t_.size()) {
        char d = t_[p_];
        if (d >= '0' && d <= '9') { ++p_; continue; }
        if (d == '.' || d == 'e' || d == 'E' || d == '+' || d == '-') { is_double = true; ++p_; continue; }
        break;
      }
      std::string num(t_.substr(start, p_ - start));
      char* end = nullptr;
      if (is_double) {
        j.type_ = Json::Type::kDouble;
        j.d_ = std::strtod(num.c_str(), &end);
      } else {
        j.type_ = Json::Type::kInt;
        j.i_ = std::strtoll(num.c_str(), &end, 10);
      }
      if (end == nullptr || *end != '\0' || num == "-") {
        p_ = start;
        fail(fmt::format("bad number '{}'", num));
      }
      return j;
    }
    fail(fmt::format("unexpected character '{}'", c));
  }
  std::string string() {
    ++p_;  // opening quote
    std::string s;
    while (p_ < t_.size() && t_[p_] != '"') {
      char c = t_[p_++];
      if (c == '\n') fail("newline inside a string");
      if (c != '\\') { s += c; continue; }
      if (p_ >= t_.size()) break;
      char e = t_[p_++];
      switch (e) {
        case '"': s += '"'; break;
        case '\\': s += '\\'; break;
        case '/': s += '/'; break;
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': {
          if (p_ + 4 > t_.size()) fail("short \\u escape");
          unsigned v = static_cast<unsigned>(std::strtoul(std::string(t_.substr(p_, 4)).c_str(), nullptr, 16));
          p_ += 4;
          if (v < 0x80) s += static_cast<char>(v);
          else if (v < 0x800) { s += static_cast<char>(0xC0 | (v >> 6)); s += static_cast<char>(0x80 | (v & 0x3F)); }
          else { s += static_cast<char>(0xE0 | (v >> 12)); s += static_cast<char>(0x80 | ((v >> 6) & 0x3F)); s += static_cast<char>(0x80 | (v & 0x3F)); }
          break;
        }
        default: --p_; fail(fmt::format("bad escape '\\{}'", e));
      }
    }
    if (p_ >= t_.size()) fail("unterminated string");
    ++p_;
    return s;
  }

  std::string_view t_;
  size_t p_ = 0;
};

Json Json::parse(std::string_view text) { return JsonParser(text).document(); }

}  // namespace gap8::profile
