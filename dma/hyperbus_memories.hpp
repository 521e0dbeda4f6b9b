// The two memories behind GAP8's HyperBus (uDMA peripheral 3, dma/udma.hpp): the register space
// of the 8 MB HyperRAM and the command set of the 64 MB HyperFlash, as the GAP SDK drives them.
//
// HyperRAM (Cypress/Infineon S27KS0641, datasheet 001-97964 "HyperRAM Self-Refresh DRAM"): with
// the register-space bit of the transaction set (GAP8: MEM_CFG3 bit 3, CRT0, dma/udma.hpp) a
// transfer addresses the registers by 16-bit word address (EXT_ADDR / 2):
//   0x000 ID0 (read only): [13:8] row address bits - 1, [7:4] column address bits - 1,
//         [3:0] manufacturer (1 = Cypress). 64 Mb = 13 row + 9 column bits: 0x0C81.
//   0x001 ID1 (read only): [3:0] device type, 0 = HyperRAM [U: 0x0000; HyperRAM 2.0 parts read 1].
//   0x800 CR0: [15] deep power down (1 = normal), [14:12] drive strength, [11:8] reserved (1),
//         [7:4] initial latency (0000 5, 0001 6, 0010 7, 1110 3, 1111 4 clocks; others reserved),
//         [3] fixed latency (1: always twice the initial latency), [2] hybrid burst, [1:0] burst
//         length. Reset 0x8F1F (6 clocks, fixed; GVSoC's hyperchip model resets CR0 to 0x8F1F).
//   0x801 CR1: [1:0] distributed refresh interval, other bits reserved [U: reset 0xFF02].
// (Register addresses 0x800/0x801: the datasheet's register map, also the CR0/CR1 addresses of
// HyperRAM controllers such as Efinix's.) CR writes are stored; CR0's latency feeds the transfer
// latency (dma/udma.hpp). Writing an ID register, a register address that does not exist or a
// reserved latency code is an error. Deep power down, drive strength and wrapped bursts: stored only.
//
// HyperFlash (Cypress/Infineon S26KS512S, 256 KB uniform sectors; the GAP SDK's drivers
// pmsis_bsp/flash/hyperflash/hyperflash.c and pulp-os drivers_deprecated/hyper/hyperflash-v1.c).
// A command cycle is a 2-byte write (TX transfer of 2 bytes) of a 16-bit value at byte address
// 2 x word address; the SDK issues, with word addresses:
//   status read   70@555, then a read: every word of it is the status register, then array reads
//                 again. Bits: 7 DRB device ready, 5 ESB erase error, 4 PSB program error.
//   program       AA@555 55@2AA A0@555, then one write burst of up to 512 bytes that does not
//                 cross a 512-byte line (the SDK splits at 512-byte boundaries); busy afterwards.
//   chip erase    AA@555 55@2AA 80@555 AA@555 55@2AA 10@555.
//   sector erase  AA@555 55@2AA 80@555 AA@555 55@2AA 30@(any address in the sector).
//   load VCR      AA@555 55@2AA 38@555, then the value written at any address (the GAP8 boot ROM).
// gap8sim also accepts: 71@555 clear status register, AA/55/C7@555 then a read: the volatile
// configuration register, F0 at any address: reset / ASO exit (back to array reads, from any point
// of a sequence). Programming can only clear bits (new = old AND data); a bit asked to go 0 -> 1
// stays 0 and sets PSB [U: the datasheet's program-failure report]. Erase sets the sector (or the
// whole flash) to 0xFF. While busy, only 70 is accepted and the status read reports DRB = 0.
// Anything else (another value or address, a burst outside a program command, a read of the
// array while busy, a write during a program/erase) is an error: nothing is modified and the
// uDMA reports a fault with the transfer's parameters. ID/CFI entry (90, 98), write buffer
// programming (25/29), suspend/resume and sector protection are not modelled (errors too).
// Busy times (FlashTiming, UdmaConfig): program 475 us and sector erase 930 ms are the typical
// figures the SDK driver quotes ("Typical buffer programming time is 475us", "Typical sector erase
// time is 930ms"); chip erase 256 x 930 ms [U].
//
// The array is kept inverted (stored byte = ~value) in a memory::ZeroedArray: its untouched pages
// read as zero, that is as erased 0xFF, so a 64 MB flash costs only the pages a program loads,
// programs or reads (memory/zeroed_array.hpp), and the array clears only the range that was written
// when it goes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "memory/zeroed_array.hpp"

namespace gap8::dma {

class HyperRamRegisters {
 public:
  static constexpr uint32_t kId0 = 0x000, kId1 = 0x001, kCr0 = 0x800, kCr1 = 0x801;
  /// Reset values; throws std::invalid_argument if cr0 has a reserved latency code.
  HyperRamRegisters(uint16_t id0, uint16_t id1, uint16_t cr0, uint16_t cr1);
  /// The register at 16-bit word address `word`, or nullopt if none is there.
  std::optional<uint16_t> read(uint32_t word) const;
  /// Writes a register; returns why it is not possible ("" when done).
  std::string write(uint32_t word, uint16_t value);
  /// The error for a word address where no register is.
  static std::string no_register(uint32_t word);
  uint16_t cr0() const { return cr0_; }
  uint16_t cr1() const { return cr1_; }
  /// Initial access latency in bus clocks under CR0: the initial latency, doubled when fixed.
  unsigned latency_clk() const { return latency_of(cr0_); }
  /// Initial latency (clocks) of a CR0 value's code, 0 for a reserved code.
  static unsigned initial_latency(uint16_t cr0);
  static unsigned latency_of(uint16_t cr0) { return initial_latency(cr0) * ((cr0 & 0x8) ? 2 : 1); }

 private:
  uint16_t id0_, id1_, cr0_, cr1_;
};

struct FlashTiming {
  uint64_t program_ps = 475'000'000;             ///< one program burst (SDK: typical 475 us)
  uint64_t sector_erase_ps = 930'000'000'000;    ///< one sector (SDK: typical 930 ms)
  uint64_t chip_erase_ps = 256 * 930'000'000'000ull;  ///< [U]: every sector's typical time
  uint32_t sector_bytes = 256 * 1024;            ///< S26KS512S uniform sectors (SDK: 1 << 18)
  uint32_t line_bytes = 512;                     ///< program burst limit (SDK: 512, no line crossing)
  uint16_t vcr = 0x8EBB;                         ///< volatile configuration register at reset [U]
};

class HyperFlash {
 public:
  static constexpr uint16_t kReady = 0x80, kEraseError = 0x20, kProgramError = 0x10;
  HyperFlash(uint32_t size, const FlashTiming& timing);

  uint32_t size() const { return size_; }
  /// Whether [off, off + n) lies in the array.
  bool contains(uint64_t off, uint64_t n) const { return off + n <= size_ && off + n >= off; }
  /// The array byte at off (off < size()).
  uint8_t byte(uint64_t off) const { return static_cast<uint8_t>(~inverted_[off]); }
  /// Copies the array bytes [off, off + n) to dst; false (dst untouched) beyond the flash.
  bool copy_out(uint64_t off, uint8_t* dst, uint64_t n) const;
  /// Sets the array bytes [off, off + n) to src's, as a flash programmer or the loader does (no
  /// command, no busy time, bits may go 0 -> 1); false (nothing changed) beyond the flash.
  bool store(uint64_t off, const uint8_t* src, uint64_t n);
  /// Sets the array bytes [off, off + n) to value; false (nothing changed) beyond the flash.
  bool fill(uint64_t off, uint8_t value, uint64_t n);

  /// A write burst of n bytes at byte offset off, ending at time ps: a command cycle or the data of
  /// a program command. Returns "" or why it is not a valid operation (then nothing changes).
  std::string write(uint32_t off, const uint8_t* data, uint32_t n, uint64_t ps);
  /// A read burst into dst: array bytes, or the status / configuration register words after their
  /// command. Returns "" or why the read is not possible (dst untouched).
  std::string read(uint32_t off, uint8_t* dst, uint32_t n, uint64_t ps);

  uint16_t status(uint64_t ps) const { return static_cast<uint16_t>((busy(ps) ? 0 : kReady) | errors_); }
  bool busy(uint64_t ps) const { return ps < busy_until_; }
  uint64_t busy_until() const { return busy_until_; }
  uint16_t vcr() const { return vcr_; }
  /// Where the command state machine is (for messages and tests).
  const char* state_name() const;
  uint64_t programs() const { return programs_; }
  uint64_t erases() const { return erases_; }

 private:
  enum class State { kArray, kUnlock1, kUnlock2, kProgram, kErase1, kErase2, kErase3, kLoadVcr };
  enum class ReadMode { kArray, kStatus, kVcr };
  std::string program(uint32_t off, const uint8_t* data, uint32_t n, uint64_t ps);
  void erase(uint64_t off, uint64_t n);

  uint32_t size_;
  FlashTiming timing_;
  /// ~value per byte: all zero is all erased (0xFF); its written range: the bytes that may be non-erased
  memory::ZeroedArray<uint8_t> inverted_;
  State state_ = State::kArray;
  ReadMode read_mode_ = ReadMode::kArray;
  uint64_t busy_until_ = 0;
  uint16_t errors_ = 0;
  uint16_t vcr_;
  uint64_t programs_ = 0, erases_ = 0;
};

}  // namespace gap8::dma
