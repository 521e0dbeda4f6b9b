// The ELF symbol table of the loaded program: address -> "name+offset", name -> address.
// Kept for traces, profiles (function attribution) and the debugger.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gap8::sim {

struct Symbol {
  std::string name;
  uint32_t addr = 0;
  uint32_t size = 0;
  bool is_function = false;
};

class SymbolTable {
 public:
  void add(Symbol s);
  /// Sorts and indexes; call once after the last add().
  void finish();

  /// The symbol containing addr (or the nearest one below it, for symbols of size 0).
  const Symbol* find(uint32_t addr) const;
  std::optional<uint32_t> lookup(const std::string& name) const;
  /// "main+0x1c", or "" when no symbol is below addr.
  std::string describe(uint32_t addr) const;
  const std::vector<Symbol>& symbols() const { return by_addr_; }
  bool empty() const { return by_addr_.empty(); }

 private:
  std::vector<Symbol> by_addr_;
};

}  // namespace gap8::sim
