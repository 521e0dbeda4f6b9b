// A small JSON value for the profiler's reports and budget files: build, dump, parse.
//
// Integers are kept exactly (cycle counts exceed a double's 53 bits only after days of simulated
// time, but a report should never round them). parse() reports the line, the column and the problem
// of the first error (JsonError), so a malformed budget file is easy to fix. Objects keep their key
// order, so reports diff cleanly.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gap8::profile {

class JsonError : public std::runtime_error {
 public:
  JsonError(unsigned line, unsigned column, const std::string& what);
  unsigned line() const { return line_; }
  unsigned column() const { return column_; }

 private:
  unsigned line_, column_;
};

class Json {
 public:
  enum class Type { kNull, kBool, kInt, kDouble, kString, kArray, kObject };

  Json() = default;
  Json(bool b) : type_(Type::kBool), b_(b) {}
  Json(int v) : type_(Type::kInt), i_(v) {}
  Json(unsigned v) : type_(Type::kInt), i_(v) {}
  Json(int64_t v) : type_(Type::kInt), i_(v) {}
  Json(uint64_t v) : type_(Type::kInt), i_(static_cast<int64_t>(v)) {}
  Json(double v) : type_(Type::kDouble), d_(v) {}
  Json(const char* s) : type_(Type::kString), s_(s) {}
  Json(std::string s) : type_(Type::kString), s_(std::move(s)) {}
  static Json array() { Json j; j.type_ = Type::kArray; return j; }
  static Json object() { Json j; j.type_ = Type::kObject; return j; }

  Type type() const { return type_; }
  bool is_number() const { return type_ == Type::kInt || type_ == Type::kDouble; }
  bool is_object() const { return type_ == Type::kObject; }
  bool is_string() const { return type_ == Type::kString; }
  int64_t as_int() const { return type_ == Type::kInt ? i_ : static_cast<int64_t>(d_); }
  double as_double() const { return type_ == Type::kInt ? static_cast<double>(i_) : d_; }
  bool as_bool() const { return b_; }
  const std::string& as_string() const { return s_; }

  /// Arrays.
  Json& push(Json v) { a_.push_back(std::move(v)); return a_.back(); }
  const std::vector<Json>& items() const { return a_; }
  /// Objects: set() appends (or replaces) a key; find() returns nullptr when absent.
  Json& set(const std::string& key, Json v);
  const Json* find(const std::string& key) const;
  const std::vector<std::pair<std::string, Json>>& members() const { return o_; }

  /// Where this value started in the parsed text (1-based; 0 when built, not parsed).
  unsigned line() const { return line_; }
  unsigned column() const { return col_; }

  std::string dump(int indent = 2) const;
  static Json parse(std::string_view text);

 private:
  friend class JsonParser;
  void dump_to(std::string& out, int indent, int depth) const;

  Type type_ = Type::kNull;
  bool b_ = false;
  int64_t i_ = 0;
  double d_ = 0;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
  unsigned line_ = 0, col_ = 0;
};

/// s with JSON string escapes, without the quotes.
std::string json_escape(std::string_view s);
/// s with XML/HTML escapes (& < > " '), for the JUnit file and the power page.
std::string xml_escape(std::string_view s);

}  // namespace gap8::profile
