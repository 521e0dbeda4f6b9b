// One core's view of the GAP8 address space: which RAM or device answers each address.
//
// GAP8 gives each core its own view: 0x00000000-0x003FFFFF is the FC's TCDM and FC peripherals on the
// FC, and the cluster L1 and cluster peripherals on a cluster core (GAP SDK memory_map.h). So every core
// holds a pointer to an AddressSpace, and the SoC builds one per kind of core.
//
// Lookup is not a search: the 4 GB space is cut into 4096 chunks of 1 MB, each pointing at the first
// window that overlaps it (or at none). The inlined fast path serves aligned accesses to the RAM
// window of the last access (a copy of its fields kept first in the object, so no table or Window is
// read): "subtract, compare, memcpy".
// Another RAM window takes the out-of-line slow path once (one table load), which makes it the last
// one. Devices and chunks that hold several windows (the SoC peripherals) always take the slow path.
//
// Each window carries an access latency in cycles for this view (1 = single-cycle, as the FC's own
// TCDM). The latency beyond one cycle accumulates until the core's timing takes it
// (take_stall_cycles()); the numbers themselves come from the SoC's timing table, not from here.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "memory/device.hpp"
#include "memory/ram.hpp"
#include "memory/zeroed_array.hpp"

namespace gap8::memory {

struct Window {
  uint32_t base = 0;
  uint32_t size = 0;       ///< bytes; base+size-1 is the last address
  uint8_t* host = nullptr; ///< RAM storage at base, or nullptr for a device
  Ram* ram = nullptr;
  uint32_t ram_offset = 0; ///< offset of base inside ram (aliases map part of a RAM)
  Device* device = nullptr;
  uint32_t latency = 1;    ///< cycles per access from this view
  /// The window's name, kept once per process for every window of that name (window_name()).
  std::string_view name;
  const Window* next = nullptr;  ///< the next window starting in the same chunk, by base
  /// Per-bank access counters (word-interleaved banks, bank = (offset >> 2) & 15): the cluster
  /// counts each core's accesses to each TCDM bank here. A RAM window mapped without them counts
  /// into its address space's spare counters, which nobody reads (so the inline paths need no
  /// test); nullptr for a device.
  uint64_t* bank_counts = nullptr;
  /// The inline path serves accesses inside [base, base + fast_size): `size` for plain RAM, 0 for a
  /// device and for RAM behind a timed port.
  uint32_t fast_size = 0;
  /// RAM whose timed accesses (a core's loads and stores, not the loader's or the debugger's) go
  /// through this device first: the FC's port into the cluster's TCDM interconnect.
  Device* timed = nullptr;
};

/// The process's one copy of a window name: every SoC names the same few hundred windows, and a
/// window holds a view of that copy instead of a string of its own. (The names are never freed.)
std::string_view window_name(std::string_view name);

class AddressSpace {
 public:
  static constexpr unsigned kChunkBits = 20;
  static constexpr unsigned kChunks = 1u << (32 - kChunkBits);

  explicit AddressSpace(std::string name);
  ~AddressSpace();
  AddressSpace(const AddressSpace&) = delete;
  AddressSpace& operator=(const AddressSpace&) = delete;

  const std::string& name() const { return name_; }

  /// Maps [base, base+size) to ram[offset...]. Windows must not overlap.
  void map_ram(uint32_t base, uint32_t size, Ram& ram, uint32_t offset, uint32_t latency,
               std::string_view name, uint64_t* bank_counts = nullptr);
  void map_device(uint32_t base, uint32_t size, Device& dev, uint32_t latency, std::string_view name);
  /// Maps RAM like map_ram, but the owner's timed accesses go through `port` (Window::timed), which
  /// performs them; the loader, find_ram and the debugger see plain RAM.
  void map_ram_timed(uint32_t base, uint32_t size, Ram& ram, uint32_t offset, uint32_t latency,
                     std::string_view name, Device& port);

  /// The window holding addr, or nullptr.
  const Window* find(uint32_t addr) const;
  /// The RAM window holding [addr, addr+size), or nullptr (used by the loader and the fetch path).
  const Window* find_ram(uint32_t addr, uint32_t size) const;

  void set_initiator(const Initiator& who) { who_ = who; }
  const Initiator& initiator() const { return who_; }

  /// Whether an access of `size` bytes at addr crosses a word boundary: two bus accesses on GAP8,
  /// which the core charges (the inline paths leave such accesses to the slow path).
  static constexpr bool crosses_word(uint32_t addr, unsigned size) { return (addr & 3) + size > 4; }

  /// Cycles beyond one that accesses since the last take_stall_cycles() cost.
  uint32_t take_stall_cycles() { return take_access_record() & ~(kSlowAccess | kCrossesWord); }
  /// The same cycles, with kSlowAccess set if an access since took the slow path, and kCrossesWord
  /// too if that access crossed a word boundary: only those can be misaligned (the inline path
  /// serves aligned accesses alone), so a core tests one word when its access cost nothing extra.
  static constexpr uint32_t kSlowAccess = 0x80000000u;
  static constexpr uint32_t kCrossesWord = 0x40000000u;
  uint32_t take_access_record() {
    uint32_t s = stall_;
    stall_ = 0;
    return s;
  }
  /// The record, left in place.
  uint32_t access_record() const { return stall_; }

  template <typename T>
  T load(uint32_t addr) {
    T v;
    if (load_fast(addr, v)) [[likely]]
      return v;
    return static_cast<T>(slow_load(addr, sizeof(T)));
  }

  template <typename T>
  void store(uint32_t addr, T value) {
    if (store_fast(addr, value)) [[likely]]
      return;
    slow_store(addr, static_cast<uint32_t>(value), sizeof(T));
  }

  /// The fast paths of load() and store() alone (RAM in the window's fast range): false, and
  /// nothing done, where load() or store() would take their slow path. For callers that make the
  /// slow case a tail call, so that the fast one saves no registers.
  template <typename T>
  bool load_fast(uint32_t addr, T& v) {
    const uint32_t off = addr - mru_.base;
    if (off >= mru_.limit<T>() || (sizeof(T) > 1 && crosses_word(addr, sizeof(T)))) [[unlikely]]
      return false;
    std::memcpy(&v, mru_.host + off, sizeof(T));
    stall_ += mru_.extra_latency;
    ++mru_.bank_counts[(off >> 2) & 15];
    return true;
  }
  template <typename T>
  bool store_fast(uint32_t addr, T value) {
    const uint32_t off = addr - mru_.base;
    if (off >= mru_.limit<T>() || (sizeof(T) > 1 && crosses_word(addr, sizeof(T)))) [[unlikely]]
      return false;
    std::memcpy(mru_.host + off, &value, sizeof(T));
    stall_ += mru_.extra_latency;
    ++mru_.bank_counts[(off >> 2) & 15];
    // A store into decoded code marks the record as the slow path does: the core then leaves the
    // superblock it runs (whose code the store may have changed). Out of line and last, so that the
    // common store saves no registers for it.
    if (mru_.ram->may_hold_code(mru_.ram_offset + off, sizeof(T))) [[unlikely]]
      note_code_store(mru_.ram_offset + off, sizeof(T));
    return true;
  }

  /// Whether an access of up to 4 bytes at addr lies in the RAM window the inline paths serve (so
  /// that it reaches no device, whatever its size and alignment).
  bool in_fast_ram(uint32_t addr) const { return addr - mru_.base < mru_.limit<uint32_t>(); }

  /// Debugger/loader access: no latency, no device side effects beyond the device's own read/write.
  uint32_t debug_read(uint32_t addr, unsigned size);
  void debug_write(uint32_t addr, uint32_t value, unsigned size);

 private:
  /// Keeps the window and links it (throws, keeping nothing, if it overlaps one already mapped).
  void add(Window&& w);
  /// Adds a window to the chunk table (throws if it overlaps a window already mapped).
  void link(Window* w);
  uint32_t slow_load(uint32_t addr, unsigned size);
  /// store_fast's store into the range of decoded code: the observer is told, the record marked.
  [[gnu::noinline, gnu::cold]] void note_code_store(uint32_t ram_offset, unsigned size);
  void slow_store(uint32_t addr, uint32_t value, unsigned size);
  uint32_t access(uint32_t addr, uint32_t value, unsigned size, bool write, bool count_latency);

  /// The fast fields of the RAM window that served the last access (a one-entry cache in front of
  /// the chunk table, first in the object): the inline paths serve an access to it without reading
  /// the table or the Window. The slow path refills it; with `end` all 0 (no window yet) it serves
  /// nothing.
  struct Mru {
    uint32_t base = 0;
    /// An access of N bytes at offset off is served when off < end[N / 2]: end = fast_size - N + 1,
    /// so that the test needs no 64-bit sum (0 where the window is smaller than N).
    uint32_t end[3] = {};
    template <typename T>
    uint32_t limit() const {
      static_assert(sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4);
      return end[sizeof(T) / 2];
    }
    uint8_t* host = nullptr;
    uint64_t* bank_counts = nullptr;
    Ram* ram = nullptr;
    uint32_t ram_offset = 0;
    uint32_t extra_latency = 0;  ///< the window's latency - 1: what an access adds to the stall
  };
  /// Makes the window holding [addr, addr + size) the MRU one if the inline path may serve it there.
  void remember(uint32_t addr, unsigned size);

  Mru mru_;
  uint32_t stall_ = 0;
  std::string name_;
  /// The windows in the order they were mapped: a deque, so that they stay where they are, a few to
  /// an allocation.
  std::deque<Window> windows_;
  std::vector<Window*> by_base_;  ///< the same windows, sorted by base (room for kWindowsReserved)
  static constexpr size_t kWindowsReserved = 64;  ///< a GAP8 view has fewer: one allocation
  uint64_t unbanked_counts_[16] = {};  ///< the spare bank counters (Window::bank_counts)
  /// Per chunk, the first window by base that overlaps it; nullptr: none. A ZeroedArray: the
  /// table costs nothing until mapped, and GAP8's windows all lie in its first page.
  ZeroedArray<const Window*> chunks_{kChunks};
  uint32_t first_chunk_ = kChunks, last_chunk_ = 0;  ///< the chunks written (none if first > last)
  Initiator who_;
};

}  // namespace gap8::memory
