// An array of trivial values that starts all zero and costs nothing until it is touched: its pages
// come from an anonymous mapping, which the OS zeroes when they are first read or written, so only
// the pages a program touches are ever faulted in. A SoC's RAMs, its memories' decode slots and its
// address spaces' chunk tables are such arrays: a SoC built to run a few instructions (a test, a
// fuzz input) touches a handful of their pages. (A heap block is no better: once a block that large
// is freed, glibc serves the next one from its heap and clears it with memset, and under
// AddressSanitizer every large block is a fresh mapping whose pages fault in as the memset runs.)
//
// The mappings are kept for the next array of the same size (ZeroedPages): an array clears what was
// written before its pages go back, the part its owner says may be non-zero (only_written(); all of
// it by default), so that a process that builds SoC after SoC (a benchmark, a fuzzer, a sweep)
// neither maps nor unmaps nor faults in pages again, and pays for clearing what it used.
//
// A page without access sits on each side of the array, and under AddressSanitizer the bytes from
// the end of the array to the end of its last page are poisoned: an access past either end is a
// fault or a sanitizer report, as it would be for a heap block.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace gap8::memory {

/// The page-aligned, all-zero blocks behind ZeroedArray, each between two pages without access.
class ZeroedPages {
 public:
  /// A block of at least `bytes` bytes (bytes > 0), all zero; `body` gets its size (whole pages).
  /// Throws std::bad_alloc.
  static void* acquire(size_t bytes, size_t& body);
  /// Gives back a block that acquire() returned, all zero again.
  static void release(void* p, size_t body);
  /// The blocks kept for reuse, and the most that are kept (beyond it, a block is unmapped).
  static size_t kept();
  static constexpr size_t kMaxKept = 64;
};

template <typename T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "all-zero bytes must be a value of T (an implicit-lifetime type)");

 public:
  /// n values, all zero (all bits clear: 0, nullptr).
  explicit ZeroedArray(size_t n) : size_(n), written_last_(n) {
    if (n == 0) return;
    // The block's pages; the objects begin to exist there (implicit-lifetime type).
    data_ = static_cast<T*>(ZeroedPages::acquire(n * sizeof(T), body_));
  }
  ~ZeroedArray() {
    if (data_ == nullptr) return;
    if (written_first_ < written_last_)
      std::memset(static_cast<void*>(data_ + written_first_), 0, (written_last_ - written_first_) * sizeof(T));
    ZeroedPages::release(data_, body_);
  }
  // Others keep pointers into the array: it stays where it was built.
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;

  /// The owner's word that only values in [first, last) may have been made non-zero: the
  /// destructor clears them alone (by default, all n).
  void only_written(size_t first, size_t last) {
    written_first_ = first < size_ ? first : size_;
    written_last_ = last < size_ ? last : size_;
  }

  /// Widens the range only_written() gave to take in [first, last) too (an empty range is replaced).
  void widen_written(size_t first, size_t last) {
    if (first >= last) return;
    if (written_first_ >= written_last_) {
      only_written(first, last);
    } else {
      only_written(first < written_first_ ? first : written_first_, last > written_last_ ? last : written_last_);
    }
  }
  /// The range that may be non-zero.
  size_t written_first() const { return written_first_; }
  size_t written_last() const { return written_last_; }

  size_t size() const { return size_; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }

 private:
  size_t size_;
  size_t body_ = 0;  ///< bytes between the two guard pages
  size_t written_first_ = 0, written_last_;
  T* data_ = nullptr;  ///< nullptr when size is 0
};

}  // namespace gap8::memory
