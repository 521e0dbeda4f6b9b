// AddressSpace: window table construction and the slow (device, unmapped, straddling) path.
#include "memory/address_space.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <mutex>
#include <functional>
#include <unordered_set>
#include <string>

namespace gap8 {

UnmappedAccess::UnmappedAccess(uint32_t addr, unsigned size, bool write)
    : GuestFault(fmt::format("{} of {} byte{} at unmapped address 0x{:08x}", write ? "store" : "load",
                             size, size == 1 ? "" : "s", addr)),
      addr_(addr),
      size_(size),
      write_(write) {}

}  // namespace gap8

namespace gap8::memory {

namespace {
struct NameHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
}  // namespace

std::string_view window_name(std::string_view name) {
  static std::mutex mutex;
  // Never destroyed: windows in static objects may outlive it. Nodes never move.
  static auto* names = new std::unordered_set<std::string, NameHash, std::equal_to<>>(512);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = names->find(name);
  if (it == names->end()) it = names->emplace(name).first;
  return *it;
}

AddressSpace::AddressSpace(std::string name) : name_(std::move(name)) { by_base_.reserve(kWindowsReserved); }

AddressSpace::~AddressSpace() {
  if (first_chunk_ <= last_chunk_)
    chunks_.only_written(first_chunk_, last_chunk_ + 1);
  else
    chunks_.only_written(0, 0);
}

namespace {
bool overlaps(uint32_t a, uint32_t asz, uint32_t b, uint32_t bsz) {
  uint64_t ae = uint64_t{a} + asz, be = uint64_t{b} + bsz;
  return a < be && b < ae;
}
}  // namespace

void AddressSpace::map_ram(uint32_t base, uint32_t size, Ram& ram, uint32_t offset,
                           uint32_t latency, std::string_view name, uint64_t* bank_counts) {
  if (uint64_t{offset} + size > ram.size())
    throw std::logic_error(fmt::format("window {} exceeds RAM {}", name, ram.name()));
  Window w;
  w.base = base;
  w.size = size;
  w.host = ram.data() + offset;
  w.ram = &ram;
  w.ram_offset = offset;
  w.latency = latency;
  w.name = window_name(name);
  w.bank_counts = bank_counts != nullptr ? bank_counts : unbanked_counts_;
  w.fast_size = size;
  add(std::move(w));
}

void AddressSpace::map_ram_timed(uint32_t base, uint32_t size, Ram& ram, uint32_t offset, uint32_t latency,
                                 std::string_view name, Device& port) {
  map_ram(base, size, ram, offset, latency, name);
  Window& w = windows_.back();  // the window just mapped (the chunk table points at it)
  w.fast_size = 0;
  w.timed = &port;
}

void AddressSpace::map_device(uint32_t base, uint32_t size, Device& dev, uint32_t latency,
                              std::string_view name) {
  Window w;
  w.base = base;
  w.size = size;
  w.device = &dev;
  w.latency = latency;
  w.name = window_name(name);
  add(std::move(w));
}

void AddressSpace::add(Window&& w) {
  Window& placed = windows_.emplace_back(std::move(w));
  try {
    link(&placed);
  } catch (...) {
    windows_.pop_back();  // (link checks before it changes anything)
    throw;
  }
}

void AddressSpace::link(Window* w) {
  // Windows are kept sorted by base; a window overlaps another exactly when its neighbours by base
  // reach into it (the windows already linked do not overlap each other).
  auto at = std::upper_bound(by_base_.begin(), by_base_.end(), w->base,
                             [](uint32_t base, const Window* o) { return base < o->base; });
  if (at != by_base_.begin() && overlaps((*(at - 1))->base, (*(at - 1))->size, w->base, w->size))
    throw std::logic_error(fmt::format("windows {} and {} overlap in {}", (*(at - 1))->name, w->name, name_));
  if (at != by_base_.end() && overlaps((*at)->base, (*at)->size, w->base, w->size))
    throw std::logic_error(fmt::format("windows {} and {} overlap in {}", w->name, (*at)->name, name_));
  at = by_base_.insert(at, w);
  mru_ = {};  // (the window it held may have changed: map_ram_timed drops the fast range)
  // The windows of a chunk are chained by `next` in base order: a window's next is its successor by
  // base when that starts in the window's last chunk (only the last chunk can hold later windows).
  auto last_chunk = [](const Window* v) {
    return static_cast<uint32_t>((uint64_t{v->base} + v->size - 1) >> kChunkBits);
  };
  auto chain = [&](Window* v, auto succ) {
    v->next = succ != by_base_.end() && ((*succ)->base >> kChunkBits) <= last_chunk(v) ? *succ : nullptr;
  };
  chain(w, at + 1);
  if (at != by_base_.begin()) chain(*(at - 1), at);
  // Each chunk points at the first window by base that overlaps it.
  first_chunk_ = std::min(first_chunk_, w->base >> kChunkBits);
  last_chunk_ = std::max(last_chunk_, last_chunk(w));
  for (uint32_t c = w->base >> kChunkBits; c <= last_chunk(w); ++c)
    if (chunks_[c] == nullptr || chunks_[c]->base > w->base) chunks_[c] = w;
}

const Window* AddressSpace::find(uint32_t addr) const {
  for (const Window* w = chunks_[addr >> kChunkBits]; w != nullptr; w = w->next)
    if (addr - w->base < w->size) return w;
  return nullptr;
}

const Window* AddressSpace::find_ram(uint32_t addr, uint32_t size) const {
  const Window* w = find(addr);
  if (w == nullptr || w->host == nullptr) return nullptr;
  if (uint64_t{addr - w->base} + size > w->size) return nullptr;
  return w;
}

uint32_t AddressSpace::access(uint32_t addr, uint32_t value, unsigned size, bool write,
                              bool count_latency) {
  const Window* w = find(addr);
  if (w == nullptr) throw UnmappedAccess(addr, size, write);
  uint32_t off = addr - w->base;
  if (uint64_t{off} + size > w->size) {
    // Straddles the end of its window: split into bytes, each of which must be mapped.
    uint32_t v = 0;
    for (unsigned i = 0; i < size; ++i) {
      if (write)
        access(addr + i, (value >> (8 * i)) & 0xFF, 1, true, count_latency);
      else
        v |= access(addr + i, 0, 1, false, count_latency) << (8 * i);
    }
    return v;
  }
  if (count_latency) stall_ += w->latency - 1;
  if (count_latency && w->timed != nullptr) {  // the port performs the access (RAM behind it)
    if (write) {
      w->timed->write(off, value, size, who_);
      return 0;
    }
    return w->timed->read(off, size, who_);
  }
  if (w->host != nullptr) {
    if (count_latency && w->bank_counts != nullptr) ++w->bank_counts[(off >> 2) & 15];
    if (write) {
      std::memcpy(w->host + off, &value, size);
      w->ram->note_store(w->ram_offset + off, size);
      return 0;
    }
    uint32_t v = 0;
    std::memcpy(&v, w->host + off, size);
    return v;
  }
  if (write) {
    w->device->write(off, value, size, who_);
    return 0;
  }
  return w->device->read(off, size, who_);
}

void AddressSpace::remember(uint32_t addr, unsigned size) {
  const Window* w = chunks_[addr >> kChunkBits];
  if (w == nullptr) return;  // unmapped
  const uint32_t off = addr - w->base;
  if (uint64_t{off} + size > w->fast_size) return;  // a device, a timed port, another window
  auto end = [&](uint32_t n) { return w->fast_size >= n ? w->fast_size - n + 1 : 0; };
  mru_ = {w->base, {end(1), end(2), end(4)}, w->host, w->bank_counts, w->ram, w->ram_offset, w->latency - 1};
}

// The slow paths: the access itself (access() counts and moves the data as the inline path does),
// after which an access to the same RAM window takes the inline path.
uint32_t AddressSpace::slow_load(uint32_t addr, unsigned size) {
  remember(addr, size);
  stall_ |= kSlowAccess | (crosses_word(addr, size) ? kCrossesWord : 0);
  return access(addr, 0, size, false, true);
}
void AddressSpace::slow_store(uint32_t addr, uint32_t value, unsigned size) {
  remember(addr, size);
  stall_ |= kSlowAccess | (crosses_word(addr, size) ? kCrossesWord : 0);
  access(addr, value, size, true, true);
}
void AddressSpace::note_code_store(uint32_t ram_offset, unsigned size) {
  if (mru_.ram->note_store(ram_offset, size)) stall_ |= kSlowAccess;
}
uint32_t AddressSpace::debug_read(uint32_t addr, unsigned size) {
  return access(addr, 0, size, false, false);
}
void AddressSpace::debug_write(uint32_t addr, uint32_t value, unsigned size) {
  access(addr, value, size, true, false);
}

}  // namespace gap8::memory
