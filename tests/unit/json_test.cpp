// The JSON reader and writer (sim/profile/json.hpp): strict reading, with the line, column and problem
// of each error and the position of each value; exact 64-bit integers; the same text in any C locale.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "comma_locale.hpp"
#include "sim/profile/json.hpp"

using namespace gap8::profile;

namespace {

/// The error reading text: "L:C: problem", or "" when it reads.
std::string error_of(const std::string& text) {
  try {
    JsonDocument doc(text);
  } catch (const JsonError& e) {
    return std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.problem();
  }
  return "";
}

}  // namespace

TEST(Json, KeepsIntegersExactAndKeysInOrder) {
  JsonDocument doc(R"({"b": 18446744073709551615, "a": [1, 2.5, "x\n"], "c": null, "d": -9223372036854775808})");
  EXPECT_EQ(doc.root()["b"].get<uint64_t>(), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(doc.root()["d"].get<int64_t>(), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(json_text(doc.root(), 0),
            R"({"b":18446744073709551615,"a":[1,2.5,"x\n"],"c":null,"d":-9223372036854775808})");
}

TEST(Json, WritesUint64MaxAsItsDigits) {
  Json j = Json::object();
  j["cycles"] = std::numeric_limits<uint64_t>::max();
  j["instructions"] = uint64_t{1} << 63;
  EXPECT_EQ(json_text(j, 0), R"({"cycles":18446744073709551615,"instructions":9223372036854775808})");
}

TEST(Json, TextIsIndentedOrOnOneLine) {
  Json j = Json::object();
  j["name"] = "conv1";
  j["calls"] = 3u;
  j["ipc"] = 0.75;
  j["cores"] = Json::array();
  j["stalls"] = Json::object();
  j["stalls"]["load_use"] = 2;
  EXPECT_EQ(json_text(j), "{\n  \"name\": \"conv1\",\n  \"calls\": 3,\n  \"ipc\": 0.75,\n  \"cores\": [],\n"
                          "  \"stalls\": {\n    \"load_use\": 2\n  }\n}");
  EXPECT_EQ(json_text(j, 0), R"({"name":"conv1","calls":3,"ipc":0.75,"cores":[],"stalls":{"load_use":2}})");
  // A symbol name that is not UTF-8 does not stop the report.
  EXPECT_EQ(json_text(Json("f\xff")), "\"f\xEF\xBF\xBD\"");
}

TEST(Json, EveryValueKnowsWhereItStarts) {
  JsonDocument doc("{\"version\": 1,\n \"regions\": {\"conv1\": -3, \"s\": \"a\\\"b\",\n\t\"t\": [true, null, 2.5e1]}}");
  const Json& r = doc.root();
  auto at = [&](const Json& v) {
    TextPosition p = doc.where(v);
    return std::to_string(p.line) + ":" + std::to_string(p.column);
  };
  EXPECT_EQ(at(r), "1:1");
  EXPECT_EQ(at(r["version"]), "1:13");
  EXPECT_EQ(at(r["regions"]), "2:13");
  EXPECT_EQ(at(r["regions"]["conv1"]), "2:23");
  EXPECT_EQ(at(r["regions"]["s"]), "2:32");
  EXPECT_EQ(at(r["regions"]["t"]), "3:7");
  EXPECT_EQ(at(r["regions"]["t"][0]), "3:8");
  EXPECT_EQ(at(r["regions"]["t"][1]), "3:14");
  EXPECT_EQ(at(r["regions"]["t"][2]), "3:20");
  Json other = 1;
  EXPECT_EQ(at(other), "0:0");
  // A moved document keeps its positions.
  JsonDocument moved = std::move(doc);
  EXPECT_EQ(moved.where(moved.root()["regions"]["conv1"]).column, 23u);
}

TEST(Json, MalformedTextNamesLineColumnAndProblem) {
  EXPECT_EQ(error_of("{\n  \"version\": 1,\n  \"regions\": {\"warm\": 100,}\n}"),
            "3:27: syntax error while parsing object key - unexpected '}'; expected string literal");
  EXPECT_EQ(error_of("{\"schema\": 1,,}"),
            "1:14: syntax error while parsing object key - unexpected ','; expected string literal");
  EXPECT_EQ(error_of("{\n  \"a\": 1,\n  \"a\": 2\n}"), "3:3: duplicate key \"a\"");
  EXPECT_EQ(error_of("[1, 2"), "1:6: syntax error while parsing array - unexpected end of input; expected ']'");
  EXPECT_EQ(error_of(""), "1:1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(error_of("{\"a\": 1} x").find("1:10: syntax error while parsing value - invalid literal"), 0u);
  EXPECT_NE(error_of("[\"tab\tinside\"]").find("1:6: "), std::string::npos);
  EXPECT_NE(error_of("{\"a\": 1, // comment\n}").find("1:10: "), std::string::npos);
  EXPECT_NE(error_of("\"\xff\"").find("1:2: "), std::string::npos);  // not UTF-8
}

TEST(Json, BadUnicodeEscapeIsAnError) {
  EXPECT_EQ(error_of(R"(["ok", "\uZZZZ"])"),
            R"(1:11: syntax error while parsing value - invalid string: '\u' must be followed by 4 hex digits; last read: '"\uZ')");
  EXPECT_NE(error_of(R"("\uD800")").find("surrogate"), std::string::npos);
  EXPECT_EQ(JsonDocument(R"("\u00e9\u20AC")").root().get<std::string>(), "\xC3\xA9\xE2\x82\xAC");
}

TEST(Json, NumbersOutOfRangeAreErrors) {
  const std::string range = " out of range (from -9223372036854775808 to 18446744073709551615)";
  for (auto [text, error] : {std::pair{"{\"cycles\": 99999999999999999999}", "1:12: integer 99999999999999999999"},
                             std::pair{"[18446744073709551616]", "1:2: integer 18446744073709551616"},
                             std::pair{"[-9223372036854775809]", "1:2: integer -9223372036854775809"}})
    EXPECT_EQ(error_of(text), error + range);
  EXPECT_EQ(error_of("[1, 1e999]"), "1:5: number 1e999 out of range");
  EXPECT_EQ(error_of("-1E400"), "1:1: number -1E400 out of range");
  EXPECT_EQ(JsonDocument("1e308").root().get<double>(), 1e308);
  EXPECT_EQ(JsonDocument("1e-400").root().get<double>(), 0.0);  // underflow is zero, not an error
}

TEST(Json, LeadingZerosAreErrors) {
  EXPECT_EQ(error_of("007"), "1:1: number 007 has a leading zero");
  EXPECT_EQ(error_of("{\"cycles\": 0100}"), "1:12: number 0100 has a leading zero");
  EXPECT_EQ(error_of("[1, -01.5]"), "1:5: number -01.5 has a leading zero");
  EXPECT_EQ(error_of("[0 12]"), "1:5: syntax error while parsing array - unexpected number literal; expected ']'");
  EXPECT_EQ(json_text(JsonDocument("[0, -0, 0.5, 0e01, 10]").root(), 0), "[0,0,0.5,0.0,10]");
}

TEST(Json, DeepNestingIsAnErrorNotACrash) {
  EXPECT_EQ(error_of(std::string(100000, '[')), "1:513: nested deeper than 512 levels");
  EXPECT_EQ(error_of(std::string(512, '[') + std::string(512, ']')), "");
}

TEST(Json, ReadsAndWritesTheSameInACommaDecimalLocale) {
  CommaDecimalLocale comma;
  ASSERT_TRUE(comma.ok()) << "localedef could not make a locale with a decimal comma";
  JsonDocument doc(R"({"tolerance_percent": 2.5, "vdd": 1.25e0})");
  EXPECT_EQ(doc.root()["tolerance_percent"].get<double>(), 2.5);
  EXPECT_EQ(doc.root()["vdd"].get<double>(), 1.25);
  EXPECT_EQ(json_text(doc.root(), 0), R"({"tolerance_percent":2.5,"vdd":1.25})");
  EXPECT_EQ(error_of("[99999999999999999999, 1.5]"),
            "1:2: integer 99999999999999999999 out of range (from -9223372036854775808 to 18446744073709551615)");
  EXPECT_EQ(error_of("[1e999]"), "1:2: number 1e999 out of range");
}

// Documents written piece by piece (the timeline) read as json_text writes them: a decimal point in
// whole numbers, the shortest form, exponents where nlohmann uses them; strings escaped, bytes that
// are not UTF-8 replaced.
TEST(Json, AppendedScalarsReadAsJsonTextWritesThem) {
  for (double v : {0.0, -0.0, 1.0, 50.0, 0.01, 26.62, 1.0 / 3.0, 1e-4, 9.9999e-5, 1e-5, 123456.789, 1e14,
                   999999999999999.9, 1e15, 1e16, 2.5e300, -3.75, -1e-7, 4.35599356e-3,
                   std::numeric_limits<double>::min(), std::numeric_limits<double>::max()}) {
    std::string out = "x", want = "x";
    append_json(out, v);
    want += json_text(Json(v), 0);
    EXPECT_EQ(out, want) << v;
  }
  for (std::string v : {"", "L2->L1 32 B (CL0)", "say \"hi\"", "back\\slash", "tab\there", "\x01", "caf\xc3\xa9",
                        "bad \xff byte", "~\x7f"}) {
    std::string out;
    append_json(out, v);
    EXPECT_EQ(out, json_text(Json(v), 0)) << v;
  }
}
