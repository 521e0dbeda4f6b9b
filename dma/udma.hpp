// The micro-DMA (GAP SDK archi/udma/udma_v2.h, udma_hyper_v1.h, chips/gap/properties.h): the SoC's
// peripheral DMA at 0x1A102000, with the peripherals gap8sim models behind it.
//
// Layout: peripheral p has 0x80 bytes at +0x80 p: RX channel +0x00, TX channel +0x10, its own
// registers from +0x20. A channel is SADDR +0x0 (L2 address), SIZE +0x4 (bytes), CFG +0x8 (bit 0
// continuous, [2:1] data size, 4 EN on write / pending on read, 5 CLEAR on write / shadow busy on
// read). Writing CFG with EN queues SADDR/SIZE: one transfer runs and one more waits in the shadow
// registers; a third is a queue overflow. 0x780 is the clock gate (bit p enables peripheral p,
// required before use), 0x784 the event-in register (stored, no effect).
//
// Peripherals:
//   3 HyperBus: EXT_ADDR +0x20, EXT_CFG +0x24, MEM_CFG0..7 +0x28..+0x44 (stored). EXT_ADDR is read
//     when a transfer is queued. Below 0x01000000 it addresses the 8 MB HyperRAM (chip select 0);
//     from 0x01000000 (the SDK's REG_MBR1, programmed as MEM_CFG4 MBR1 = REG_MBR1 >> 24) the 64 MB
//     HyperFlash (chip select 1). The decode is fixed at that boundary: MBR0/MBR1 are stored, not
//     used [U: the SDK always programs MBR1 = 1; pmsis's swapped chip-select setting for a flash
//     opened on CS0 is not modelled]. RX reads the device into L2, TX writes L2 to it.
//     Register space: "REG_ACCESS" is not an address bit (not bit 24). udma_hyper_v1.h defines
//     REG_ACCESS = 1 / MEM_ACCESS = 0 as values of the CRT bits, MEM_CFG3 bit 3 (CRT0, "HyperRAM
//     memory access 0, for register access 1") and MEM_CFG7 bit 3 (CRT1, the same for the flash);
//     REG_MBR_WIDTH 24 is the width of the address below an MBR: bit 24 is the flash base, not a
//     register-space select (GVSoC's udma_hyper_v1 model likewise takes the CA's address-space bit
//     from CRT0 and the chip select from EXT_ADDR >= MBR1 << 24). The bit is captured when a
//     transfer is queued. With CRT0 = 1 a HyperRAM transfer reaches its registers by word address
//     EXT_ADDR / 2: ID0 0x0, ID1 0x1, CR0 0x800, CR1 0x801 (dma/hyperbus_memories.hpp; sizes must be
//     even; a read fills consecutive words, words past the registers read 0 [U]); writes store CR0/CR1
//     (an ID register, an unknown address or a reserved latency code is a fault). CRT1 = 1 for the
//     flash is a fault (the SDK: "When using flash, this bit should set to 0, always memory access").
//     The flash is driven by command cycles in memory space: 2-byte TX writes of 16-bit values at
//     word address << 1 (status read 70, program AA 55 A0 + data, sector/chip erase, VCR, reset F0;
//     dma/hyperbus_memories.hpp). A TX write that is not part of a valid sequence, a read of the
//     array while the flash is busy programming or erasing, a program burst crossing a 512-byte line:
//     a fault with the transfer's parameters; the flash is not modified. --flash FILE and ELF segments
//     at 0x81000000 still load the flash directly.
//   4 UART: TX bytes go to a sink (stdout or a file); SETUP +0x24 ([31:16] clock divider) sets
//     the bit time to (div + 1) SoC cycles, 10 bits per byte; STATUS +0x20 reads 0. RX transfers
//     receive the bytes of --uart-in FILE in order (set_uart_input), SIZE bytes taking SIZE x 10 bit
//     times from the transfer's start [U: the sender is taken to send when the receiver is armed],
//     then SoC event 8 (2 x 4). When fewer bytes are left than SIZE (or there is no input), the
//     transfer never completes; stalled_transfers() names it for the deadlock report. RX and TX are
//     independent lines.
//   1, 2 SPIM0/1: the TX channel carries the SPI command stream (dma/udma_streams.hpp); payload bytes
//     go to the SPIM sink (--spim FILE), an EOT command with its event bit raises SoC event 22 + n;
//     RX_DATA bits come back as zeros on the RX channel. TX time: 8 bits per byte at spim_mhz.
//   5, 6 I2C0/1: the TX channel carries I2C commands to the HiMax register file at 0x48 (the bytes
//     it reads come back on the RX channel; other addresses read 0xFF, dma/udma_streams.hpp);
//     STATUS (+0x20) reads 0 (idle). TX time: 9 bits per byte at i2c_khz.
//   9 CPI camera: CFG_GLOB +0x20 (bit 31 enables the interface), CFG_LL/UR/SIZE/FILTER +0x24..+0x30
//     (format, slice window, filter: dma/udma_streams.hpp CameraFrames). The frames come from the
//     HiMax HM01B0 on the I2C bus (HimaxSensor; the one on I2C1, the AI-deck's and the SDK's
//     CONFIG_HIMAX_I2C_ITF, unless only the one on I2C0 streams), at its own rate: an RX transfer
//     armed while the interface is enabled and the sensor streams takes the first frame that starts
//     at or after that moment, receives the CPI's output for it (the next --camera FRAME.pgm, 324 x
//     244; SIZE bytes of it) and ends when the last pixel it stores has left the sensor (its row x
//     LINE_LENGTH_PCK + column + 1 pixel clocks after the frame's start), then raises SoC event 18
//     (2 x 9). A transfer armed in standby, before the interface is enabled or after the last
//     --camera frame waits; a sensor that starts streaming, or an interface enabled, lets it take
//     the next frame. Frame drop skips sensor frames (and --camera files). A configuration the frame
//     does not fit (CameraFrames::config_error, or timing registers whose frame is smaller than 324
//     x 244) is a fault with the transfer's parameters.
//   7 L2 <-> L2 copy [U: gap8sim's layout]: DST_ADDR +0x20, SRC_ADDR +0x24. A TX transfer copies
//     SIZE bytes from SADDR to DST_ADDR, an RX transfer from SRC_ADDR to SADDR.
//
// Time: the uDMA runs on the SoC clock; every transfer's end time (ps) is known when it starts,
// so the engine is a list of pending ends: next_event_ps() tells the SoC run loop when to call
// advance(). A transfer's data moves at its end. Channels of one peripheral share its bus (the
// HyperBus is half duplex); transfers start in queue order.
//   HyperBus: duration = (hyper_latency_clk + ceil(size / hyper_bytes_per_clk)) bus clocks, the bus
//   clock being min(SoC clock / hyper_clk_div, hyper_max_mhz). Defaults: 8-bit DDR = 2 B per clock,
//   at most 125 MHz = 250 MB/s (gap_sdk #364); 12 clocks of initial latency per
//   transfer (HyperRAM's default 6-clock latency, doubled, as the SDK configures LATENCY0/1 = 6) [U].
//   HyperRAM after a CR0 write: the latency scales with CR0's (initial latency, doubled when fixed)
//   against its reset value: hyper_latency_clk x latency(CR0) / latency(reset CR0), rounded up (CR0
//   = 0x8FEF, 3 clocks fixed: 6). HyperRAM register writes have no latency (the datasheet's zero-
//   latency register writes). Flash programming and erase keep the flash busy afterwards for
//   UdmaConfig::flash (475 us per program burst, 930 ms per sector; the bus is free meanwhile).
//   L2 copy: memcpy_bytes_per_cycle per SoC cycle (4: one 32-bit L2 access per cycle) [U].
//
// End of a transfer: SoC event 2p (RX) or 2p + 1 (TX) goes to the SoC event callback (the SoC
// raises event 27 in the FC's event unit).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dma/hyperbus_memories.hpp"
#include "dma/udma_streams.hpp"
#include "memory/device.hpp"
#include "memory/ram.hpp"
#include "memory/zeroed_array.hpp"

namespace gap8::dma {

struct UdmaConfig {
  uint32_t hyper_bytes_per_clk = 2;     ///< 8-bit DDR (S27KS0641 datasheet)
  uint32_t hyper_clk_div = 1;           ///< HyperBus clock = SoC clock / div ...
  double hyper_max_mhz = 125.0;         ///< ... at most 125 MHz (gap_sdk #364: fixed /2 divider, 250 MB/s)
  uint32_t hyper_latency_clk = 12;      ///< initial access latency per transfer, bus clocks [U]
  uint32_t memcpy_bytes_per_cycle = 4;  ///< L2 <-> L2 copy [U]
  double spim_mhz = 2.0;    ///< SPI clock, 1 bit per clock (PULP-Dronet V1 binary: the Crazyflie link at 2 MHz)
  double i2c_khz = 100.0;   ///< I2C clock, 9 bits per byte (standard mode) [U: the runtime's divider is not decoded]
  /// The HM01B0's input clock MCLK in kHz (a timing parameter: --timing himax_mclk_khz=N). [U: the
  /// AI-deck's clock to the sensor is not documented here; 6 MHz is the clock at which the
  /// datasheet's QVGA maximum of 60 frames/s fits its minimum frame of 260 lines x 376 pixel clocks
  /// (5.9 MHz); with the GAP SDK driver's registers it gives 29.88 frames/s (HimaxSensor).]
  uint32_t himax_mclk_khz = 6000;
  uint32_t hyperram_size = 8u << 20;
  uint32_t hyperflash_size = 64u << 20;
  /// HyperRAM register reset values (S27KS0641, dma/hyperbus_memories.hpp): ID0, ID1 [U], CR0, CR1 [U].
  uint16_t hyperram_id0 = 0x0C81, hyperram_id1 = 0x0000, hyperram_cr0 = 0x8F1F, hyperram_cr1 = 0xFF02;
  FlashTiming flash;  ///< HyperFlash busy times, sector and line sizes (dma/hyperbus_memories.hpp)

  /// The peripherals' timing parameters of --timing / --list-timing (name, field, source, minimum).
  struct TimingEntry {
    const char* name;
    uint32_t UdmaConfig::*field;
    const char* source;
    uint32_t min;
  };
  static const std::vector<TimingEntry>& timing_entries();
  /// Sets one by name; false if there is none or the value is below its minimum.
  bool set_timing(const std::string& name, uint32_t value);
};

class Udma final : public memory::Device {
 public:
  static constexpr unsigned kPeriphs = 10;
  static constexpr unsigned kSpim0 = 1, kSpim1 = 2, kHyper = 3, kUart = 4, kI2c0 = 5, kI2c1 = 6, kMemcpy = 7,
                            kCpi = 9;
  static constexpr unsigned kSpimEotEvent = 22;  ///< SPIM n's end of transfer: SoC event 22 + n (GAP SDK properties.h)
  static constexpr uint32_t kFlashBase = 0x01000000;  ///< EXT_ADDR of the HyperFlash (SDK REG_MBR1)
  using Sink = std::function<void(std::string_view)>;

  /// l2 at l2_base: the only memory the uDMA reaches. soc_mhz: the SoC (uDMA) clock.
  Udma(const UdmaConfig& config, memory::Ram& l2, uint32_t l2_base, double soc_mhz);
  /// The SoC clock changed (an FLL, sim/soc/fll.hpp): transfers started from now on take their
  /// time at the new SoC and HyperBus clocks; those already running keep their end.
  void set_soc_mhz(double soc_mhz);

  const char* name() const override { return "uDMA"; }
  uint32_t read(uint32_t offset, unsigned size, const memory::Initiator& who) override;
  void write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) override;

  /// The time of the master that touches a register, in ps.
  void set_clock(std::function<uint64_t(const memory::Initiator&)> now_ps) { now_ps_ = std::move(now_ps); }
  /// A transfer ended: SoC event `id` at time ps.
  void set_soc_event(std::function<void(unsigned id, uint64_t ps)> f) { soc_event_ = std::move(f); }
  /// Called when a transfer is queued (the run loop must not sleep past its end).
  void set_on_activity(std::function<void()> f) { on_activity_ = std::move(f); }
  /// A note for the user, once per key (the sensor's timing raised to its minimum).
  void set_note(std::function<void(const std::string& key, const std::string& message)> f) { note_ = std::move(f); }
  void set_uart_sink(Sink s) { uart_ = std::move(s); }
  /// Observer of every transfer's end (the profiler's timeline): peripheral, start and end (ps),
  /// bytes, RX (to L2) or TX.
  using TransferObserver = std::function<void(unsigned periph, uint64_t start_ps, uint64_t end_ps, uint32_t bytes, bool rx)>;
  void set_transfer_observer(TransferObserver f) { on_transfer_ = std::move(f); }
  /// Where the SPIM masters' TX payload bytes go (the Crazyflie link of SDK programs).
  void set_spim_sink(Sink s) { spim_sink_ = std::move(s); }
  /// The frames the CPI camera delivers, one per RX transfer, in order, the last one repeated.
  void set_camera(CameraFrames frames) { camera_ = std::move(frames); }
  const CameraFrames& camera() const { return camera_; }
  uint64_t frames_delivered() const { return frames_delivered_; }
  uint64_t i2c_writes(unsigned i) const { return i2c_[i].writes(); }
  I2cStream& i2c(unsigned i) { return i2c_[i]; }
  /// The HiMax the CPI's frames come from: the one on I2C1 unless only the one on I2C0 streams.
  const HimaxSensor& camera_sensor() const;

  /// The earliest pending transfer end in ps, or UINT64_MAX.
  uint64_t next_event_ps() const;
  /// Ends every transfer whose end is <= ps (moves its data, raises its event, starts the next).
  void advance(uint64_t ps);

  /// The HyperRAM's bytes (config hyperram_size of them; untouched ones are 0).
  const uint8_t* hyperram() const { return hyperram_.data(); }
  HyperFlash& flash() { return flash_; }
  const HyperFlash& flash() const { return flash_; }
  const HyperRamRegisters& hyperram_registers() const { return ram_regs_; }
  /// Loads a file at the start of the HyperFlash; throws NoInputError if it cannot be read,
  /// BadInputError if it is larger than the flash.
  void load_flash(const std::string& path);
  /// The bytes the UART's RX line receives, in order (--uart-in); throws NoInputError if the file
  /// cannot be read. Without it an RX transfer never completes.
  void load_uart_input(const std::string& path);
  void set_uart_input(std::vector<uint8_t> bytes, std::string name);
  /// The transfers that wait for something that will never come (a UART RX with its input
  /// exhausted, ...), one clause each, "" if none: the deadlock report names them.
  std::string stalled_transfers() const;
  /// Names of the channel registers (offset from 0x1A102000, name), for diagnostics.
  static const std::vector<std::pair<uint32_t, const char*>>& register_names();

  /// Load-only L3 window of the ELF loader: GAP8 has no memory-mapped L3, so a program that wants
  /// data in HyperRAM or HyperFlash at start-up (as the SDK's flasher and readfs put it there)
  /// links it at kL3LoadBase + the HyperBus EXT_ADDR: [0x80000000, +8 MB) is the HyperRAM,
  /// [0x81000000, +64 MB) the HyperFlash. No core can address this window (an access is an
  /// unmapped-address fault); only the loader writes it, after --flash, so a segment wins over it.
  static constexpr uint32_t kL3LoadBase = 0x80000000;
  /// Places an ELF segment at [paddr, paddr + memsz) of that window (bytes past filesz are zero);
  /// false if the range is not inside one of the two memories.
  bool load_segment(uint32_t paddr, const uint8_t* data, uint32_t filesz, uint32_t memsz);

  struct Stats {
    uint64_t transfers = 0, bytes = 0;
    /// Completed transfers' bytes and bus time by far end (the power model, sim/power/).
    uint64_t hyperram_bytes = 0, hyperram_busy_ps = 0, hyperflash_bytes = 0, hyperflash_busy_ps = 0;
    uint64_t other_bytes = 0;  ///< UART and L2 copy
  };
  const Stats& stats() const { return stats_; }
  /// The stats as of time now_ps: completed transfers plus the running ones pro rata of their
  /// elapsed bus time (a waveform sampled at now_ps sees a long transfer spread over its duration).
  Stats activity(uint64_t now_ps) const;

 private:
  struct Transfer {
    uint32_t saddr = 0, size = 0, cfg = 0;
    uint32_t ext = 0;  ///< HyperBus EXT_ADDR or copy SRC/DST, captured when queued; UART RX: input offset
    bool reg = false;  ///< HyperBus: register space (MEM_CFG3 / MEM_CFG7 bit 3), captured when queued
    uint64_t start_ps = 0, end_ps = UINT64_MAX;
    uint64_t armed_ps = 0;  ///< CPI: when the transfer could start (start_ps: its frame's start)
    uint64_t frame = 0;     ///< CPI: the sensor frame it takes
  };
  struct Channel {
    uint32_t saddr = 0, size = 0, cfg = 0, intcfg = 0;
    std::optional<Transfer> active, shadow;
  };
  struct Periph {
    std::array<Channel, 2> ch;  ///< 0 = RX, 1 = TX
    std::array<uint32_t, 10> regs{};  ///< custom registers from +0x20
    uint64_t bus_free_ps = 0;
  };

  void enqueue(unsigned p, unsigned rx_tx, uint64_t now);
  void schedule(unsigned p, unsigned rx_tx, uint64_t now);
  /// CPI: the frame a transfer that may start at `from` takes, or none yet (end_ps UINT64_MAX).
  void schedule_cpi(Transfer& t, uint64_t from);
  /// The sensor or the interface changed at `now`: a CPI transfer whose frame has not started
  /// takes the frame the new state gives.
  void camera_changed(uint64_t now);
  uint64_t duration_ps(unsigned p, unsigned rx_tx, const Transfer& t) const;
  /// The end of a HyperBus transfer: memory, HyperRAM registers or HyperFlash commands.
  void hyper_complete(unsigned rx_tx, const Transfer& t, uint8_t* l2);
  void complete(unsigned p, unsigned rx_tx);
  static void account(unsigned p, const Transfer& t, uint64_t bytes, uint64_t busy_ps, Stats& s);
  /// The far end of a HyperRAM or L2-copy transfer (a fault if it is outside the memory); for the
  /// HyperFlash a check only (nullptr): its bytes go through HyperFlash::read / write.
  uint8_t* ext_memory(unsigned p, unsigned rx_tx, const Transfer& t);
  [[noreturn]] void fault(unsigned p, unsigned rx_tx, const Transfer& t, uint64_t now, const std::string& why) const;
  [[noreturn]] void unmodelled(uint32_t offset, unsigned size, bool write) const;

  UdmaConfig config_;
  memory::Ram& l2_;
  uint32_t l2_base_;
  uint64_t soc_period_ps_ = 0;
  uint64_t hyper_period_ps_ = 0;
  std::array<Periph, kPeriphs> periph_{};
  uint32_t clock_gate_ = 0, event_in_ = 0;
  /// A ZeroedArray (memory/zeroed_array.hpp): only the pages a program touches cost anything, and
  /// only the range written is cleared when it goes.
  memory::ZeroedArray<uint8_t> hyperram_;
  HyperRamRegisters ram_regs_;
  unsigned ram_reset_latency_clk_;  ///< CR0's latency at reset: hyper_latency_clk applies to it
  HyperFlash flash_;
  std::vector<uint8_t> uart_in_;
  bool uart_in_given_ = false;
  std::string uart_in_name_;
  uint64_t uart_in_next_ = 0;  ///< input bytes already given to scheduled RX transfers
  Stats stats_;
  std::function<uint64_t(const memory::Initiator&)> now_ps_;
  std::function<void(unsigned, uint64_t)> soc_event_;
  TransferObserver on_transfer_;
  std::function<void()> on_activity_;
  std::function<void(const std::string&, const std::string&)> note_;
  Sink uart_;
  Sink spim_sink_;
  std::array<SpimStream, 2> spim_{SpimStream([this](const uint8_t* p, size_t n) { spim_data(0, p, n); },
                                             [this] { spim_eot_ = 1; }),
                                  SpimStream([this](const uint8_t* p, size_t n) { spim_data(1, p, n); },
                                             [this] { spim_eot_ = 2; })};
  std::array<I2cStream, 2> i2c_;
  std::array<uint64_t, kPeriphs> rx_avail_{};  ///< bytes the serial peripherals' RX channels may receive
  unsigned spim_eot_ = 0;                      ///< set by an EOT during feed: 1 + SPIM index
  CameraFrames camera_;
  uint64_t frames_delivered_ = 0;
  /// The sensor frame the CPI delivered last: its streaming period (0: none yet) and index.
  uint64_t cpi_last_period_ = 0, cpi_last_frame_ = 0;
  void spim_data(unsigned i, const uint8_t* p, size_t n);
  bool serial(unsigned p) const { return p == kSpim0 || p == kSpim1 || p == kI2c0 || p == kI2c1; }
};

}  // namespace gap8::dma
