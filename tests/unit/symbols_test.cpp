// SymbolTable: address -> symbol+offset lookups used by traces and profiles.
#include <gtest/gtest.h>

#include "sim/symbols.hpp"

using gap8::sim::SymbolTable;

namespace {
SymbolTable make() {
  SymbolTable t;
  t.add({"main", 0x1C000100, 0x40, true});
  t.add({"helper", 0x1C000140, 0x10, true});
  t.add({"label_at_main", 0x1C000100, 0, false});
  t.add({"table", 0x1C001000, 0x100, false});
  t.finish();
  return t;
}
}  // namespace

TEST(SymbolTable, DescribesInsideAndAtSymbols) {
  SymbolTable t = make();
  EXPECT_EQ(t.describe(0x1C000100), "main");  // the function wins over a label at its address
  EXPECT_EQ(t.describe(0x1C00011C), "main+0x1c");
  EXPECT_EQ(t.describe(0x1C000144), "helper+0x4");
  EXPECT_EQ(t.describe(0x1C0010FF), "table+0xff");
}

TEST(SymbolTable, NothingOutsideSizedSymbols) {
  SymbolTable t = make();
  EXPECT_EQ(t.describe(0x1C000000), "");   // below every symbol
  EXPECT_EQ(t.describe(0x1C000150), "");   // past helper's end, before table
  EXPECT_EQ(t.describe(0x1C001100), "");   // past table's end
}

TEST(SymbolTable, LookupByName) {
  SymbolTable t = make();
  ASSERT_TRUE(t.lookup("helper").has_value());
  EXPECT_EQ(*t.lookup("helper"), 0x1C000140u);
  EXPECT_FALSE(t.lookup("nope").has_value());
}
