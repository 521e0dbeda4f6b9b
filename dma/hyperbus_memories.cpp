#include "dma/hyperbus_memories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace gap8::dma {

namespace {
constexpr uint32_t kWord555 = 0x555, kWord2AA = 0x2AA;
}  // namespace

// ---------------------------------------------------------------------------------------------
// HyperRAM registers

unsigned HyperRamRegisters::initial_latency(uint16_t cr0) {
  switch ((cr0 >> 4) & 0xF) {
    case 0x0: return 5;
    case 0x1: return 6;
    case 0x2: return 7;
    case 0xE: return 3;
    case 0xF: return 4;
    default: return 0;  // reserved
  }
}

HyperRamRegisters::HyperRamRegisters(uint16_t id0, uint16_t id1, uint16_t cr0, uint16_t cr1)
    : id0_(id0), id1_(id1), cr0_(cr0), cr1_(cr1) {
  if (initial_latency(cr0) == 0)
    throw std::invalid_argument(fmt::format("HyperRAM CR0 0x{:04x}: reserved initial latency code", cr0));
}

std::optional<uint16_t> HyperRamRegisters::read(uint32_t word) const {
  switch (word) {
    case kId0: return id0_;
    case kId1: return id1_;
    case kCr0: return cr0_;
    case kCr1: return cr1_;
    default: return std::nullopt;
  }
}

std::string HyperRamRegisters::write(uint32_t word, uint16_t value) {
  switch (word) {
    case kId0: case kId1:
      return fmt::format("HyperRAM register ID{} (word 0x{:03x}) is read only", word, word);
    case kCr0:
      if (initial_latency(value) == 0)
        return fmt::format("HyperRAM CR0 value 0x{:04x} has a reserved initial latency code {:x}", value,
                           (value >> 4) & 0xF);
      cr0_ = value;
      return "";
    case kCr1: cr1_ = value; return "";
    default: return no_register(word);
  }
}

std::string HyperRamRegisters::no_register(uint32_t word) {
  return fmt::format("no HyperRAM register at word address 0x{:x} (ID0 0x0, ID1 0x1, CR0 0x800, CR1 0x801)", word);
}

// ---------------------------------------------------------------------------------------------
// HyperFlash

HyperFlash::HyperFlash(uint32_t size, const FlashTiming& timing)
    : size_(size), timing_(timing), inverted_(size), vcr_(timing.vcr) {
  inverted_.only_written(0, 0);  // nothing yet: each write widens the range
}

bool HyperFlash::copy_out(uint64_t off, uint8_t* dst, uint64_t n) const {
  if (!contains(off, n)) return false;
  const uint8_t* src = inverted_.data() + off;
  for (uint64_t i = 0; i < n; ++i) dst[i] = static_cast<uint8_t>(~src[i]);
  return true;
}

bool HyperFlash::store(uint64_t off, const uint8_t* src, uint64_t n) {
  if (!contains(off, n)) return false;
  inverted_.widen_written(off, off + n);
  uint8_t* dst = inverted_.data() + off;
  for (uint64_t i = 0; i < n; ++i) dst[i] = static_cast<uint8_t>(~src[i]);
  return true;
}

bool HyperFlash::fill(uint64_t off, uint8_t value, uint64_t n) {
  if (!contains(off, n)) return false;
  if (value == 0xFF) {
    erase(off, n);
    return true;
  }
  inverted_.widen_written(off, off + n);
  std::memset(inverted_.data() + off, static_cast<uint8_t>(~value), n);
  return true;
}

const char* HyperFlash::state_name() const {
  switch (state_) {
    case State::kArray: return "reading the array";
    case State::kUnlock1: return "after AA@555";
    case State::kUnlock2: return "after AA@555 55@2AA";
    case State::kProgram: return "after the program command (AA 55 A0): waiting for the data burst";
    case State::kErase1: return "after AA 55 80";
    case State::kErase2: return "after AA 55 80 AA";
    case State::kErase3: return "after AA 55 80 AA 55";
    case State::kLoadVcr: return "after AA 55 38: waiting for the VCR value";
  }
  return "?";
}

void HyperFlash::erase(uint64_t off, uint64_t n) {
  // Only the bytes that may have been written are not erased already.
  uint64_t lo = std::max<uint64_t>(off, inverted_.written_first()), hi = std::min<uint64_t>(off + n, inverted_.written_last());
  if (lo < hi) std::memset(inverted_.data() + lo, 0, hi - lo);
}

std::string HyperFlash::program(uint32_t off, const uint8_t* data, uint32_t n, uint64_t ps) {
  uint32_t line = timing_.line_bytes;
  if (n > line || off / line != (off + n - 1) / line)
    return fmt::format("program burst of {} bytes at flash offset 0x{:x} crosses a {}-byte line (the SDK splits "
                       "programming at {}-byte boundaries)", n, off, line, line);
  if (!contains(off, n)) return fmt::format("program burst beyond the {} MB HyperFlash", size_ >> 20);
  inverted_.widen_written(off, off + n);
  uint8_t* dst = inverted_.data() + off;  // ~value
  bool raise = false;
  for (uint32_t i = 0; i < n; ++i) {
    raise |= (data[i] & dst[i]) != 0;  // a bit asked to go 0 -> 1
    dst[i] |= static_cast<uint8_t>(~data[i]);  // programming only clears bits: new = old AND data
  }
  if (raise) errors_ |= kProgramError;
  busy_until_ = ps + timing_.program_ps;
  state_ = State::kArray;
  ++programs_;
  return "";
}

std::string HyperFlash::write(uint32_t off, const uint8_t* data, uint32_t n, uint64_t ps) {
  if (n == 0) return "empty write";
  if (state_ == State::kProgram) {
    if (busy(ps)) return "program data while the flash is busy";
    return program(off, data, n, ps);
  }
  uint32_t word = off >> 1;
  if (n != 2 || (off & 1))
    return fmt::format("write burst of {} bytes at flash offset 0x{:x} outside a program command (state: {}): "
                       "a command cycle is one 16-bit word", n, off, state_name());
  uint16_t v = static_cast<uint16_t>(data[0] | (data[1] << 8));
  auto bad = [&] {
    return fmt::format("0x{:04x} at word address 0x{:x} is not a valid HyperFlash command (state: {})", v, word,
                       state_name());
  };
  if (busy(ps)) {
    if (v == 0x70 && word == kWord555 && state_ == State::kArray) {
      read_mode_ = ReadMode::kStatus;
      return "";
    }
    return fmt::format("0x{:04x} at word address 0x{:x} while the flash is busy (program/erase until {} ps): only "
                       "the status read 70@555 is accepted", v, word, busy_until_);
  }
  if (v == 0xF0) {  // reset / ASO exit, at any address and any point of a sequence
    state_ = State::kArray;
    read_mode_ = ReadMode::kArray;
    return "";
  }
  switch (state_) {
    case State::kArray:
      if (word == kWord555 && v == 0x70) read_mode_ = ReadMode::kStatus;
      else if (word == kWord555 && v == 0x71) errors_ = 0;
      else if (word == kWord555 && v == 0xAA) state_ = State::kUnlock1;
      else return bad();
      return "";
    case State::kUnlock1:
      if (word != kWord2AA || v != 0x55) return bad();
      state_ = State::kUnlock2;
      return "";
    case State::kUnlock2:
      if (word != kWord555) return bad();
      switch (v) {
        case 0xA0: state_ = State::kProgram; return "";
        case 0x80: state_ = State::kErase1; return "";
        case 0x38: state_ = State::kLoadVcr; return "";
        case 0xC7:
          state_ = State::kArray;
          read_mode_ = ReadMode::kVcr;
          return "";
        default: return bad();
      }
    case State::kErase1:
      if (word != kWord555 || v != 0xAA) return bad();
      state_ = State::kErase2;
      return "";
    case State::kErase2:
      if (word != kWord2AA || v != 0x55) return bad();
      state_ = State::kErase3;
      return "";
    case State::kErase3:
      if (word == kWord555 && v == 0x10) {
        erase(0, size_);
        busy_until_ = ps + timing_.chip_erase_ps;
      } else if (v == 0x30) {
        uint64_t sector = off / timing_.sector_bytes * timing_.sector_bytes;
        erase(sector, timing_.sector_bytes);
        busy_until_ = ps + timing_.sector_erase_ps;
      } else {
        return bad();
      }
      state_ = State::kArray;
      ++erases_;
      return "";
    case State::kLoadVcr:
      vcr_ = v;
      state_ = State::kArray;
      return "";
    case State::kProgram: break;  // handled above
  }
  return bad();
}

std::string HyperFlash::read(uint32_t off, uint8_t* dst, uint32_t n, uint64_t ps) {
  if (read_mode_ != ReadMode::kArray) {
    uint16_t w = read_mode_ == ReadMode::kStatus ? status(ps) : vcr_;
    for (uint32_t i = 0; i < n; ++i) dst[i] = static_cast<uint8_t>(w >> (8 * ((off + i) & 1)));
    read_mode_ = ReadMode::kArray;  // one read, then the array again
    return "";
  }
  if (busy(ps))
    return fmt::format("read of the flash array while it is busy (program/erase until {} ps): poll the status "
                       "register (70@555, then a read) until DRB (bit 7) is 1", busy_until_);
  if (!copy_out(off, dst, n)) return fmt::format("read beyond the {} MB HyperFlash", size_ >> 20);
  return "";
}

}  // namespace gap8::dma
