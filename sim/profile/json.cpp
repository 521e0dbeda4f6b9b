#include "sim/profile/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace gap8::profile {

namespace {

/// Deeper nesting than this is an error, not a stack overflow in the position walk.
constexpr std::size_t kMaxDepth = 512;

bool number_char(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E'; }

/// A pointer into the text that counts the bytes nlohmann's lexer pulls through it.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, std::size_t* pulled) : p_(p), pulled_(pulled) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*pulled_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }

 private:
  const char* p_;
  std::size_t* pulled_;
};

/// Byte offsets to lines and columns.
class Lines {
 public:
  explicit Lines(std::string_view t) {
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] == '\n') starts_.push_back(i + 1);
  }
  TextPosition at(std::size_t offset) const {
    auto line = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), offset) - starts_.begin());
    return {static_cast<unsigned>(line), static_cast<unsigned>(offset - starts_[line - 1] + 1)};
  }

 private:
  std::vector<std::size_t> starts_{0};
};

/// Builds the tree from nlohmann's SAX events (the interface nlohmann::json::sax_parse calls) and
/// records the offset where each value starts, in document order.
///
/// At each event the lexer has pulled the bytes of the token the event ends, and for a number one
/// byte more (it reads the byte after a number to see that the number ended): so a '{' or '[' is
/// the last byte pulled, a literal starts its length back, a string at the unescaped quote before its
/// closing one, and a number at the first of the number bytes before the last byte pulled.
class Builder {
 public:
  Builder(std::string_view text, const std::size_t& pulled, Json& root)
      : text_(text), lines_(text), pulled_(pulled), root_(root) {}

  bool null() { return add(nullptr, back(4)); }
  bool boolean(bool b) { return add(b, back(b ? 4 : 5)); }
  bool number_integer(Json::number_integer_t v) { return add(v, number_start()); }
  bool number_unsigned(Json::number_unsigned_t v) { return add(v, number_start()); }
  bool number_float(Json::number_float_t v, const std::string&) {
    // An integer that does not fit in 64 bits comes as a float: it is an error. (The string
    // nlohmann passes has the C locale's decimal point; the text has the JSON one.)
    std::size_t at = number_start();
    std::string_view literal = number_at(at);
    if (literal.find_first_of(".eE") == std::string_view::npos)
      fail(at, fmt::format("integer {} out of range (from -9223372036854775808 to 18446744073709551615)", literal));
    return add(v, at);
  }
  bool string(std::string& s) { return add(std::move(s), string_start()); }
  bool binary(Json::binary_t&) { return false; }  // only in binary formats, never in JSON text
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    Json& object = *stack_.back();
    if (object.contains(k)) fail(string_start(), fmt::format("duplicate key \"{}\"", k));
    member_ = &object[k];
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const Json::exception& e) {
    // position counts the bytes read up to and including the one the parser stopped at; token is
    // the token it stopped in.
    if (e.id == 406) fail(number_start(), fmt::format("number {} out of range", number_at(number_start())));
    std::size_t stop = position > 0 ? position - 1 : 0;
    // A number with a leading zero ("007") is read as "0" and then a second number: say so.
    bool number = !token.empty() && token[0] >= '0' && token[0] <= '9';
    std::size_t second = position >= token.size() ? position - token.size() : 0;
    if (!number || second == 0 || text_[second - 1] != '0') fail(stop, message(e));
    std::size_t begin = second - 1;
    while (begin > 0 && number_char(text_[begin - 1])) --begin;
    fail(begin, fmt::format("number {} has a leading zero", number_at(begin)));
  }

  const std::vector<std::size_t>& starts() const { return starts_; }
  const Lines& lines() const { return lines_; }

 private:
  /// e.what() without its "[json.exception.parse_error.N] parse error at line L, column C: ".
  static std::string message(const Json::exception& e) {
    std::string what = e.what();
    std::size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
  }
  [[noreturn]] void fail(std::size_t offset, const std::string& problem) const {
    throw JsonError(lines_.at(std::min(offset, text_.size())), problem);
  }
  std::size_t back(std::size_t n) const { return pulled_ >= n ? pulled_ - n : 0; }
  std::size_t number_start() const {
    std::size_t i = back(1);
    if (i > 0 && !number_char(text_[i])) --i;  // the byte after the number
    while (i > 0 && number_char(text_[i - 1])) --i;
    return i;
  }
  std::string_view number_at(std::size_t begin) const {
    std::size_t end = begin;
    while (end < text_.size() && number_char(text_[end])) ++end;
    return text_.substr(begin, end - begin);
  }
  std::size_t string_start() const {
    for (std::size_t i = back(1); i-- > 0;) {
      if (text_[i] != '"') continue;
      std::size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }
  Json* place(Json v, std::size_t at) {
    starts_.push_back(at);
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    *member_ = std::move(v);
    return member_;
  }
  template <typename V>
  bool add(V&& v, std::size_t at) {
    place(Json(std::forward<V>(v)), at);
    return true;
  }
  bool open(Json container) {
    std::size_t at = back(1);
    if (stack_.size() >= kMaxDepth) fail(at, fmt::format("nested deeper than {} levels", kMaxDepth));
    stack_.push_back(place(std::move(container), at));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::string_view text_;
  Lines lines_;
  const std::size_t& pulled_;
  Json& root_;
  std::vector<Json*> stack_;  // the open containers; a child is finished before its next sibling is added
  Json* member_ = nullptr;    // the member the next value of the innermost object goes to
  std::vector<std::size_t> starts_;
};

}  // namespace

JsonError::JsonError(TextPosition at, const std::string& problem)
    : std::runtime_error(fmt::format("line {}, column {}: {}", at.line, at.column, problem)),
      at_(at),
      problem_(problem) {}

JsonDocument::JsonDocument(std::string_view text) : root_(std::make_unique<Json>()) {
  std::size_t pulled = 0;
  Builder b(text, pulled, *root_);
  CountingIterator begin(text.data(), &pulled), end(text.data() + text.size(), &pulled);
  if (!Json::sax_parse(begin, end, &b)) throw JsonError({}, "not a JSON text");
  // The tree is complete and no longer changes: its values' addresses are final. Document order is
  // the order of the starts.
  std::size_t next = 0;
  auto index = [&](auto& self, const Json& v) -> void {
    where_[&v] = b.lines().at(b.starts()[next++]);
    if (v.is_structured())
      for (const Json& child : v) self(self, child);
  };
  index(index, *root_);
}

JsonDocument::JsonDocument(JsonDocument&&) noexcept = default;
JsonDocument& JsonDocument::operator=(JsonDocument&&) noexcept = default;
JsonDocument::~JsonDocument() = default;

TextPosition JsonDocument::where(const Json& v) const {
  auto it = where_.find(&v);
  return it == where_.end() ? TextPosition{} : it->second;
}

std::string located(std::string_view file, TextPosition at, std::string_view problem) {
  return fmt::format("{}:{}:{}: {}", file, at.line, at.column, problem);
}

const Json* find_member(const Json& object, const std::string& key) {
  if (!object.is_object()) return nullptr;
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::string json_text(const Json& j, int indent) {
  return j.dump(indent > 0 ? indent : -1, ' ', false, Json::error_handler_t::replace);
}

void append_json(std::string& out, double v) {
  // Where fmt's shortest form is nlohmann's (fixed notation, 1e-4 <= |v| < 1e15, or zero) with
  // ".0" for a whole number; anything else through the serializer itself.
  const double a = std::fabs(v);
  if (!(a == 0.0 || (a >= 1e-4 && a < 1e15)) || std::signbit(v)) {
    out += json_text(Json(v), 0);
    return;
  }
  const size_t start = out.size();
  fmt::format_to(std::back_inserter(out), "{}", v);
  if (out.find_first_of(".e", start) == std::string::npos) out += ".0";
}

void append_json(std::string& out, const std::string& s) {
  for (unsigned char c : s) {
    if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') {  // escapes, or bytes that may not be UTF-8
      out += json_text(Json(s), 0);
      return;
    }
  }
  out += '"';
  out += s;
  out += '"';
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

}  // namespace gap8::profile
