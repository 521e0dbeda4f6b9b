// JSON for the profiler's report, the timeline, the power report, and the budget and power-parameter
// files: nlohmann::ordered_json, and a strict reader that remembers where each value starts.
//
// Objects keep their key order, so reports diff cleanly; integers stay exact 64-bit values (a cycle
// count is never rounded through a double); numbers are read and written the same way whatever the C
// locale. JsonDocument reads a text strictly (RFC 8259 with no duplicate keys, integers that fit in
// 64 bits, finite numbers) and keeps the line and column where every value starts, so a file with a
// malformed text or a value of the wrong kind gets an error that points at it: FILE:LINE:COLUMN: problem.
//
// nlohmann's SAX interface has no positions (3.11), so JsonDocument counts the bytes its parser has
// pulled from the text at each event and steps back over the token that event ends (json.cpp).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

namespace gap8::profile {

using Json = nlohmann::ordered_json;

/// A place in a text: line and column from 1 (the column counts bytes); 0, 0 when unknown.
struct TextPosition {
  unsigned line = 0;
  unsigned column = 0;
};

/// A JSON text that cannot be read: where and what. what() is "line L, column C: problem".
class JsonError : public std::runtime_error {
 public:
  JsonError(TextPosition at, const std::string& problem);
  TextPosition position() const { return at_; }
  unsigned line() const { return at_.line; }
  unsigned column() const { return at_.column; }
  const std::string& problem() const { return problem_; }

 private:
  TextPosition at_;
  std::string problem_;
};

/// A JSON text read strictly, with the position of each of its values.
class JsonDocument {
 public:
  /// Throws JsonError for malformed text, a duplicate key, or a number out of range.
  explicit JsonDocument(std::string_view text);
  JsonDocument(JsonDocument&&) noexcept;
  JsonDocument& operator=(JsonDocument&&) noexcept;
  ~JsonDocument();

  const Json& root() const { return *root_; }
  /// Where v starts in the text; v is root() or a value inside it (0, 0 for any other value).
  TextPosition where(const Json& v) const;

 private:
  std::unique_ptr<Json> root_;  // on the heap: moving the document keeps every value's address
  std::unordered_map<const Json*, TextPosition> where_;
};

/// "FILE:LINE:COLUMN: problem", the form of every error about a JSON file.
std::string located(std::string_view file, TextPosition at, std::string_view problem);

/// The value of key in object, or nullptr when object has no such key (or is not an object).
const Json* find_member(const Json& object, const std::string& key);

/// j as JSON text: indent > 0 puts each member and element on its own line, indented by that many
/// spaces a level; indent 0 writes it all on one line. Bytes that are not UTF-8 become U+FFFD.
std::string json_text(const Json& j, int indent = 2);

/// Appends v as json_text writes it (a decimal point even when whole, the shortest form that reads
/// back), or s as a JSON string, to out: for documents written piece by piece.
void append_json(std::string& out, double v);
void append_json(std::string& out, const std::string& s);

/// s with XML/HTML escapes (& < > " '), for the JUnit file and the power page.
std::string xml_escape(std::string_view s);

}  // namespace gap8::profile
