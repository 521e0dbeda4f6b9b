// ZeroedPages: the anonymous mappings behind ZeroedArray, kept for reuse (memory/zeroed_array.hpp).
#include "memory/zeroed_array.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <mutex>
#include <new>
#include <utility>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define GAP8SIM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GAP8SIM_ASAN 1
#endif
#endif
#ifdef GAP8SIM_ASAN
#include <sanitizer/asan_interface.h>
#endif

namespace gap8::memory {

namespace {

size_t page_size() {
  static const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  return page;
}

// The blocks given back, all zero: (body bytes, the block). A few SoCs' worth (one has 17 arrays).
struct Pool {
  Pool() { blocks.reserve(ZeroedPages::kMaxKept); }  // release() allocates nothing
  std::mutex mutex;
  std::vector<std::pair<size_t, void*>> blocks;
};
Pool& pool() {
  static Pool* p = new Pool;  // never destroyed: arrays in static objects may outlive it
  return *p;
}

void unmap(void* p, size_t body) {
  ::munmap(static_cast<unsigned char*>(p) - page_size(), body + 2 * page_size());
}

}  // namespace

void* ZeroedPages::acquire(size_t bytes, size_t& body) {
  const size_t page = page_size();
  body = (bytes + page - 1) / page * page;
  void* block = nullptr;
  {
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    for (size_t i = p.blocks.size(); i-- > 0;)
      if (p.blocks[i].first == body) {
        block = p.blocks[i].second;
        p.blocks.erase(p.blocks.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      }
  }
  if (block == nullptr) {
    void* m = ::mmap(nullptr, body + 2 * page, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    block = static_cast<unsigned char*>(m) + page;
    if (::mprotect(block, body, PROT_READ | PROT_WRITE) != 0) {
      ::munmap(m, body + 2 * page);
      throw std::bad_alloc();
    }
  }
#ifdef GAP8SIM_ASAN
  ASAN_POISON_MEMORY_REGION(static_cast<unsigned char*>(block) + bytes, body - bytes);
#endif
  return block;
}

void ZeroedPages::release(void* block, size_t body) {
#ifdef GAP8SIM_ASAN
  // The shadow of these addresses, for their next use: only the end of the last page is poisoned
  // (acquire), and unpoisoning the whole body would write a shadow byte for every 8 bytes of it.
  ASAN_UNPOISON_MEMORY_REGION(static_cast<unsigned char*>(block) + body - page_size(), page_size());
#endif
  {
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    if (p.blocks.size() < kMaxKept) {
      p.blocks.emplace_back(body, block);
      return;
    }
  }
  unmap(block, body);
}

size_t ZeroedPages::kept() {
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.blocks.size();
}

}  // namespace gap8::memory
