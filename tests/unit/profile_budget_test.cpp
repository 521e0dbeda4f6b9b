// The profiler's JSON parser and budget files: errors name the line, column and problem.
#include <gtest/gtest.h>

#include "sim/profile/budget.hpp"
#include "sim/profile/json.hpp"
#include "sim/profile/profiler.hpp"

using namespace gap8::profile;

TEST(ProfileJson, RoundTripKeepsIntegersAndOrder) {
  Json j = Json::parse(R"({"b": 18446744073709, "a": [1, 2.5, "x\n"], "c": null})");
  EXPECT_EQ(j.find("b")->as_int(), 18446744073709);
  EXPECT_EQ(j.dump(0), R"({"b":18446744073709,"a":[1,2.5,"x\n"],"c":null})");
}

TEST(ProfileJson, ErrorNamesLineAndColumn) {
  try {
    Json::parse("{\n  \"a\": 1,\n  \"a\": 2\n}");
    FAIL();
  } catch (const JsonError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("duplicate key"), std::string::npos);
  }
}

TEST(ProfileBudget, ParsesRegionsTotalsAndTolerance) {
  auto b = parse_budgets(R"({"version": 1, "tolerance_percent": 2, "total": {"fc_cycles": 500},
                             "regions": {"conv1": 100, "conv2": {"cycles": 200, "tolerance_percent": 5}}})",
                         "b.json");
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].name, "total.fc_cycles");
  EXPECT_DOUBLE_EQ(b[1].tolerance_percent, 2);
  EXPECT_EQ(b[2].cycles, 200u);
  EXPECT_DOUBLE_EQ(b[2].tolerance_percent, 5);
}

TEST(ProfileBudget, BadValuesNameTheirPlace) {
  try {
    parse_budgets("{\"version\": 1,\n \"regions\": {\"conv1\": -3}}", "b.json");
    FAIL();
  } catch (const BudgetError& e) {
    EXPECT_STREQ(e.what(), "b.json:2:23: region \"conv1\" must be a positive integer number of cycles");
  }
  EXPECT_THROW(parse_budgets(R"({"version": 2, "regions": {"a": 1}})", "b.json"), BudgetError);
  EXPECT_THROW(parse_budgets(R"({"version": 1, "region": {"a": 1}})", "b.json"), BudgetError);
}

TEST(ProfileBreakdown, BucketsAddUpToCoreCycles) {
  gap8::sim::CoreStats s;
  s.instructions = 10; s.load_use = 1; s.branch = 2; s.jump = 3; s.multicycle = 4; s.misaligned = 5;
  s.memory = 6; s.sleep = 7; s.tcdm_conflict = 8; s.elw = 9; s.imiss = 11; s.dma_wait = 12;
  EXPECT_EQ(Breakdown::of(s).cycles(), s.cycles());
  EXPECT_EQ(Breakdown::of(s).dma_wait, 12u);
  EXPECT_EQ(kBuckets.size(), 12u);
}
