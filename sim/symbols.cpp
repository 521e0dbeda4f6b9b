#include "sim/symbols.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace gap8::sim {

void SymbolTable::add(Symbol s) { by_addr_.push_back(std::move(s)); }

void SymbolTable::finish() {
  // Functions before other symbols at the same address, so that describe() prefers them.
  std::stable_sort(by_addr_.begin(), by_addr_.end(), [](const Symbol& a, const Symbol& b) {
    if (a.addr != b.addr) return a.addr < b.addr;
    return a.is_function > b.is_function;
  });
}

const Symbol* SymbolTable::find(uint32_t addr) const {
  auto it = std::upper_bound(by_addr_.begin(), by_addr_.end(), addr,
                             [](uint32_t a, const Symbol& s) { return a < s.addr; });
  // Walk back over symbols at or below addr: the first that contains it, else the nearest.
  const Symbol* nearest = nullptr;
  while (it != by_addr_.begin()) {
    --it;
    if (nearest == nullptr) nearest = &*it;
    if (it->size != 0 && addr - it->addr < it->size) return &*it;
    if (it->addr != nearest->addr) break;
  }
  if (nearest != nullptr && nearest->size != 0 && addr - nearest->addr >= nearest->size) return nullptr;
  return nearest;
}

std::optional<uint32_t> SymbolTable::lookup(const std::string& name) const {
  for (const Symbol& s : by_addr_)
    if (s.name == name) return s.addr;
  return std::nullopt;
}

std::string SymbolTable::describe(uint32_t addr) const {
  const Symbol* s = find(addr);
  if (s == nullptr) return {};
  if (addr == s->addr) return s->name;
  return fmt::format("{}+0x{:x}", s->name, addr - s->addr);
}

}  // namespace gap8::sim
