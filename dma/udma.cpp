#include "dma/udma.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sim/error.hpp"
#include "sim/file_io.hpp"

namespace gap8::dma {

namespace {
constexpr uint32_t kPeriphSize = 0x80, kClockGate = 0x780, kEventIn = 0x784;
constexpr uint32_t kCfgContinuous = 1u << 0, kCfgEn = 1u << 4, kCfgClear = 1u << 5;
constexpr const char* kPeriphNames[] = {"LVDS", "SPIM0", "SPIM1", "HyperBus", "UART", "I2C0", "I2C1",
                                        "L2 copy", "I2S", "CPI"};
bool modelled(unsigned p) { return p != 0 && p != 8; }  // all but LVDS and I2S
constexpr uint32_t kCpiEnable = 1u << 31;
// HyperBus custom registers (index from +0x20): EXT_ADDR 0, MEM_CFG3 5 (HyperRAM, CS0), MEM_CFG7 9
// (HyperFlash, CS1); bit 3 of MEM_CFG3/7 (CRT0/CRT1) selects the register space (udma_hyper_v1.h).
constexpr unsigned kMemCfg3 = 5, kMemCfg7 = 9;
constexpr uint32_t kCrt = 1u << 3;
uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }
}  // namespace

const std::vector<UdmaConfig::TimingEntry>& UdmaConfig::timing_entries() {
  static const std::vector<TimingEntry> entries = {
      {"himax_mclk_khz", &UdmaConfig::himax_mclk_khz,
       "HM01B0 input clock MCLK, kHz [U: not documented for the AI-deck; the datasheet's QVGA maximum, 60 frames/s "
       "at 260 lines x 376 clocks, needs 5.9 MHz]; the frame rate follows from it and the sensor's registers: "
       "29.88 frames/s at 6000 kHz with the GAP SDK himax driver's (534 lines x 376 pixel clocks, OSC_CLK_DIV / 1)",
       1},
  };
  return entries;
}

bool UdmaConfig::set_timing(const std::string& name, uint32_t value) {
  for (const TimingEntry& e : timing_entries())
    if (name == e.name && value >= e.min) {
      this->*e.field = value;
      return true;
    }
  return false;
}

Udma::Udma(const UdmaConfig& config, memory::Ram& l2, uint32_t l2_base, double soc_mhz)
    : config_(config),
      l2_(l2),
      l2_base_(l2_base),
      hyperram_(config.hyperram_size),
      ram_regs_(config.hyperram_id0, config.hyperram_id1, config.hyperram_cr0, config.hyperram_cr1),
      ram_reset_latency_clk_(HyperRamRegisters::latency_of(config.hyperram_cr0)),
      flash_(config.hyperflash_size, config.flash),
      i2c_{I2cStream(config.himax_mclk_khz), I2cStream(config.himax_mclk_khz)} {
  hyperram_.only_written(0, 0);  // nothing yet: each write widens the range
  if (config_.hyper_bytes_per_clk == 0 || config_.hyper_clk_div == 0 || config_.memcpy_bytes_per_cycle == 0 ||
      !(config_.hyper_max_mhz > 0))
    throw std::invalid_argument("UdmaConfig: bandwidths, divider and clocks must be positive");
  set_soc_mhz(soc_mhz);  // checks the SoC clock
}

void Udma::set_soc_mhz(double soc_mhz) {
  if (!(soc_mhz > 0)) throw std::invalid_argument("Udma: the SoC clock must be positive");
  soc_period_ps_ = static_cast<uint64_t>(std::llround(1e6 / soc_mhz));
  double bus_mhz = std::min(soc_mhz / config_.hyper_clk_div, config_.hyper_max_mhz);
  hyper_period_ps_ = static_cast<uint64_t>(std::llround(1e6 / bus_mhz));
}

void Udma::load_uart_input(const std::string& path) {
  std::string bytes = sim::read_file(path, "UART input");
  set_uart_input(std::vector<uint8_t>(bytes.begin(), bytes.end()), path);
}

void Udma::set_uart_input(std::vector<uint8_t> bytes, std::string name) {
  uart_in_ = std::move(bytes);
  uart_in_name_ = std::move(name);
  uart_in_given_ = true;
  uart_in_next_ = 0;
}

const std::vector<std::pair<uint32_t, const char*>>& Udma::register_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (unsigned p = 0; p < kPeriphs; ++p)
      for (const char* ch : {"RX", "TX"})
        for (const char* r : {"SADDR", "SIZE", "CFG", "INTCFG"}) n.push_back(fmt::format("{}_{}_{}", kPeriphNames[p], ch, r));
    return n;
  }();
  static const std::vector<std::pair<uint32_t, const char*>> table = [] {
    std::vector<std::pair<uint32_t, const char*>> t;
    for (unsigned i = 0; i < names.size(); ++i)
      t.emplace_back((i / 8) * kPeriphSize + (i % 8) * 4, names[i].c_str());
    t.emplace_back(kClockGate, "CG");
    t.emplace_back(kEventIn, "EVENT_IN");
    return t;
  }();
  return table;
}

std::string Udma::stalled_transfers() const {
  std::string out;
  for (unsigned p = 0; p < kPeriphs; ++p)
    for (unsigned c = 0; c < 2; ++c) {
      const auto& a = periph_[p].ch[c].active;
      if (!a || a->end_ps != UINT64_MAX) continue;
      std::string why;
      if (p == kUart && !uart_in_given_)
        why = "waits for UART input, and there is none (give it with --uart-in FILE)";
      else if (p == kUart)
        why = fmt::format("waits for {} bytes of UART input; {} has {} left of its {}", a->size, uart_in_name_,
                          uart_in_.size() - uart_in_next_, uart_in_.size());
      else if (p == kCpi && !(periph_[p].regs[0] & kCpiEnable))
        why = "waits for the camera interface to be enabled (CFG_GLOB bit 31)";
      else if (p == kCpi && camera_.exhausted())
        why = fmt::format("waits for a camera frame, and the {} frame{} given with --camera {} all been delivered",
                          camera_.frames.size(), camera_.frames.size() == 1 ? "" : "s",
                          camera_.frames.size() == 1 ? "has" : "have");
      else if (p == kCpi && !camera_sensor().streaming())
        why = "waits for a camera frame, and the HM01B0 is in standby (a program starts it streaming with MODE_SELECT "
              "0x0100 = 1 over I2C)";
      else if (p == kCpi)
        why = "waits for a camera frame, and the HM01B0's frame lasts 0 clocks (FRAME_LENGTH_LINES or "
              "LINE_LENGTH_PCK is 0)";
      else
        why = fmt::format("waits for {} bytes its TX command stream has not asked to read ({} so far)", a->size,
                          rx_avail_[p]);
      if (!out.empty()) out += "; ";
      out += fmt::format("uDMA {} {} channel (SADDR 0x{:08x}, SIZE {}) {}", kPeriphNames[p], c ? "TX" : "RX",
                         a->saddr, a->size, why);
    }
  return out;
}

void Udma::load_flash(const std::string& path) {
  std::string bytes = sim::read_file(path, "flash image");
  if (!flash_.store(0, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()))
    throw BadInputError(fmt::format("flash image {} has {} bytes; the HyperFlash holds {}", path, bytes.size(),
                                         config_.hyperflash_size));
}

bool Udma::load_segment(uint32_t paddr, const uint8_t* data, uint32_t filesz, uint32_t memsz) {
  if (paddr < kL3LoadBase) return false;
  uint64_t ext = paddr - kL3LoadBase;
  if (ext + memsz <= config_.hyperram_size) {
    hyperram_.widen_written(ext, ext + memsz);
    std::memcpy(hyperram_.data() + ext, data, filesz);
    std::memset(hyperram_.data() + ext + filesz, 0, memsz - filesz);
    return true;
  }
  if (ext < kFlashBase || !flash_.contains(ext - kFlashBase, memsz)) return false;
  flash_.store(ext - kFlashBase, data, filesz);
  flash_.fill(ext - kFlashBase + filesz, 0, memsz - filesz);
  return true;
}

void Udma::unmodelled(uint32_t offset, unsigned size, bool write) const {
  throw GuestFault(fmt::format("{} of {} bytes at uDMA offset 0x{:03x}: register not modelled",
                               write ? "store" : "load", size, offset));
}

void Udma::fault(unsigned p, unsigned rx_tx, const Transfer& t, uint64_t now, const std::string& why) const {
  throw GuestFault(fmt::format("uDMA {} {} channel: {}: SADDR 0x{:08x}, SIZE {}, CFG 0x{:x}{} (at {} ps)",
                               kPeriphNames[p], rx_tx ? "TX" : "RX", why, t.saddr, t.size, t.cfg,
                               p == kHyper ? fmt::format(", EXT_ADDR 0x{:08x}", t.ext)
                               : p == kMemcpy ? fmt::format(", {} 0x{:08x}", rx_tx ? "DST_ADDR" : "SRC_ADDR", t.ext)
                                              : std::string(),
                               now));
}

uint32_t Udma::read(uint32_t offset, unsigned size, const memory::Initiator&) {
  if (size != 4 || (offset & 3)) unmodelled(offset, size, false);
  if (offset == kClockGate) return clock_gate_;
  if (offset == kEventIn) return event_in_;
  unsigned p = offset / kPeriphSize;
  uint32_t r = offset % kPeriphSize;
  if (p >= kPeriphs || !modelled(p)) unmodelled(offset, size, false);
  Periph& ph = periph_[p];
  if (r < 0x20) {
    const Channel& c = ph.ch[r / 0x10];
    switch (r % 0x10) {
      case 0x0: return c.active ? c.active->saddr : c.saddr;
      case 0x4: return c.active ? c.active->size : 0;  // bytes left: the data moves at the end
      case 0x8:
        return (c.cfg & 0x7u) | (c.active ? kCfgEn : 0u) | (c.shadow ? kCfgClear : 0u);
      default: return c.intcfg;  // INTCFG: stored [U: its effect on GAP8 is not documented]
    }
  }
  unsigned idx = (r - 0x20) / 4;
  if (idx >= ph.regs.size()) unmodelled(offset, size, false);
  if ((p == kUart || p == kI2c0 || p == kI2c1) && r == 0x20) return 0;  // STATUS: never busy
  return ph.regs[idx];
}

void Udma::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  if (size != 4 || (offset & 3)) unmodelled(offset, size, true);
  if (offset == kClockGate) {
    clock_gate_ = value;
    return;
  }
  if (offset == kEventIn) {
    event_in_ = value;
    return;
  }
  unsigned p = offset / kPeriphSize;
  uint32_t r = offset % kPeriphSize;
  if (p >= kPeriphs || !modelled(p)) unmodelled(offset, size, true);
  Periph& ph = periph_[p];
  if (r < 0x20) {
    unsigned rx_tx = r / 0x10;
    Channel& c = ph.ch[rx_tx];
    switch (r % 0x10) {
      case 0x0: c.saddr = value; return;
      case 0x4: c.size = value; return;
      case 0x8: {
        c.cfg = value & 0x7u;
        uint64_t now = now_ps_ ? now_ps_(who) : 0;
        if (value & kCfgClear) {
          c.active.reset();
          c.shadow.reset();
        }
        if (value & kCfgEn) enqueue(p, rx_tx, now);
        return;
      }
      default: c.intcfg = value; return;  // INTCFG: stored; interrupts come through the SoC events
    }
  }
  unsigned idx = (r - 0x20) / 4;
  if (idx >= ph.regs.size()) unmodelled(offset, size, true);
  uint32_t old = ph.regs[idx];
  ph.regs[idx] = value;
  if (p == kCpi && idx == 0 && ((value ^ old) & kCpiEnable) && ph.ch[0].active) {
    camera_changed(now_ps_ ? now_ps_(who) : 0);  // the interface starts (an armed frame comes) or stops
    if (on_activity_) on_activity_();
  }
}

void Udma::spim_data(unsigned i, const uint8_t* p, size_t n) {
  if (spim_sink_) spim_sink_(std::string_view(reinterpret_cast<const char*>(p), n));
  (void)i;
}

uint8_t* Udma::ext_memory(unsigned p, unsigned rx_tx, const Transfer& t) {
  if (p == kHyper) {
    if (t.ext >= kFlashBase) {  // checked only: the flash's bytes go through HyperFlash::read / write
      if (!flash_.contains(t.ext - kFlashBase, t.size))
        fault(p, rx_tx, t, t.start_ps, fmt::format("beyond the {} MB HyperFlash", config_.hyperflash_size >> 20));
      return nullptr;
    }
    if (uint64_t{t.ext} + t.size > hyperram_.size())
      fault(p, rx_tx, t, t.start_ps, fmt::format("beyond the {} MB HyperRAM", hyperram_.size() >> 20));
    return hyperram_.data() + t.ext;
  }
  // L2 copy: the other end is also in L2.
  if (t.ext < l2_base_ || uint64_t{t.ext - l2_base_} + t.size > l2_.size())
    fault(p, rx_tx, t, t.start_ps, "the other address is not in L2");
  return l2_.data() + (t.ext - l2_base_);
}

void Udma::enqueue(unsigned p, unsigned rx_tx, uint64_t now) {
  Periph& ph = periph_[p];
  Channel& c = ph.ch[rx_tx];
  Transfer t;
  t.saddr = c.saddr;
  t.size = c.size;
  t.cfg = c.cfg;
  if (p == kHyper) {
    t.ext = ph.regs[0];
    t.reg = (ph.regs[t.ext >= kFlashBase ? kMemCfg7 : kMemCfg3] & kCrt) != 0;
  }
  if (p == kMemcpy) t.ext = rx_tx ? ph.regs[0] : ph.regs[1];
  t.start_ps = now;
  if (!(clock_gate_ & (1u << p))) fault(p, rx_tx, t, now, "peripheral clock-gated (set its bit in 0x1A102780)");
  if (t.size == 0) fault(p, rx_tx, t, now, "size 0");
  if (t.size >= (1u << 20)) fault(p, rx_tx, t, now, "size beyond the 1 MB limit of the SIZE register");
  if (t.saddr < l2_base_ || uint64_t{t.saddr - l2_base_} + t.size > l2_.size())
    fault(p, rx_tx, t, now, "SADDR range is not in L2");
  if (p == kHyper && t.reg && t.ext >= kFlashBase)
    fault(p, rx_tx, t, now,
          "HyperFlash register space (MEM_CFG7 bit 3, CRT1 = 1) is not modelled: the SDK keeps CRT1 = 0 and reaches "
          "the flash's status and configuration registers through command cycles in memory space");
  if (p == kHyper && t.reg && (t.size & 1))
    fault(p, rx_tx, t, now, "HyperRAM register access (MEM_CFG3 bit 3) of an odd size: registers are 16-bit words");
  if ((p == kHyper && !t.reg) || p == kMemcpy) ext_memory(p, rx_tx, t);  // checks the far end now, not at the end
  if (p == kCpi && rx_tx == 1) fault(p, rx_tx, t, now, "the CPI camera interface has no TX channel");
  if (p == kCpi && camera_.frames.empty())
    fault(p, rx_tx, t, now, "no camera frames: give them with --camera FRAME.pgm ...");
  if (c.active && c.shadow) fault(p, rx_tx, t, now, "queue overflow (a transfer runs and one waits)");
  if (c.active) {
    c.shadow = t;
  } else {
    c.active = t;
    schedule(p, rx_tx, now);
  }
  if (on_activity_) on_activity_();
}

uint64_t Udma::duration_ps(unsigned p, unsigned rx_tx, const Transfer& t) const {
  switch (p) {
    case kHyper: {
      // The flash and the HyperRAM at its reset CR0: hyper_latency_clk. The HyperRAM after a CR0
      // write: scaled by its latency against the reset one. Register writes have no latency
      // (S27KS0641: "zero latency" register writes).
      uint64_t latency = config_.hyper_latency_clk;
      if (t.ext < kFlashBase && t.reg && rx_tx == 1)
        latency = 0;
      else if (t.ext < kFlashBase && ram_regs_.latency_clk() != ram_reset_latency_clk_)
        latency = ceil_div(uint64_t{config_.hyper_latency_clk} * ram_regs_.latency_clk(), ram_reset_latency_clk_);
      return (latency + ceil_div(t.size, config_.hyper_bytes_per_clk)) * hyper_period_ps_;
    }
    case kUart: {
      uint64_t div = (periph_[p].regs[1] >> 16) + 1;
      return uint64_t{t.size} * 10 * div * soc_period_ps_;
    }
    case kSpim0: case kSpim1: return static_cast<uint64_t>(std::llround(t.size * 8 * 1e6 / config_.spim_mhz));
    case kI2c0: case kI2c1: return static_cast<uint64_t>(std::llround(t.size * 9 * 1e9 / config_.i2c_khz));
    default: return ceil_div(t.size, config_.memcpy_bytes_per_cycle) * soc_period_ps_;
  }
}

void Udma::schedule(unsigned p, unsigned rx_tx, uint64_t now) {
  Periph& ph = periph_[p];
  Transfer& t = *ph.ch[rx_tx].active;
  // The UART's RX and TX are independent lines; the other peripherals have one bus.
  uint64_t start = p == kUart ? now : std::max(now, ph.bus_free_ps);
  t.start_ps = start;
  if (p == kUart && rx_tx == 0) {
    // The line's bytes come from --uart-in, sent as the transfer starts [U: the sender waits for the
    // receiver], at the TX bit time. Not enough input left: the transfer never ends.
    if (uart_in_given_ && uart_in_.size() - uart_in_next_ >= t.size) {
      t.ext = static_cast<uint32_t>(uart_in_next_);
      uart_in_next_ += t.size;
      t.end_ps = start + duration_ps(p, rx_tx, t);
    } else {
      t.end_ps = UINT64_MAX;
    }
    return;
  }
  if (serial(p) && rx_tx == 0) {
    // Bytes come back as the TX stream's reads are sent: ends when enough have (see complete()).
    t.end_ps = rx_avail_[p] >= t.size ? start : UINT64_MAX;
    return;
  }
  if (p == kCpi) {
    t.armed_ps = start;
    schedule_cpi(t, start);
    return;
  }
  t.end_ps = start + duration_ps(p, rx_tx, t);
  if (p != kUart) ph.bus_free_ps = t.end_ps;
}

const HimaxSensor& Udma::camera_sensor() const {
  const HimaxSensor& i2c0 = i2c_[0].himax();
  const HimaxSensor& i2c1 = i2c_[1].himax();
  return i2c0.streaming() && !i2c1.streaming() ? i2c0 : i2c1;
}

void Udma::schedule_cpi(Transfer& t, uint64_t from) {
  Periph& ph = periph_[kCpi];
  t.start_ps = from;
  t.end_ps = UINT64_MAX;  // waits: the interface is off, the sensor in standby or the recording over
  if (!(ph.regs[0] & kCpiEnable) || camera_.exhausted()) return;
  const HimaxSensor& sensor = camera_sensor();
  // A frame after the last one delivered in this streaming period, frame drop's skipped ones after it.
  uint64_t min_frame = 0;
  if (cpi_last_period_ == sensor.streaming_periods())
    min_frame = cpi_last_frame_ + 1 + ((ph.regs[0] & 1) ? (ph.regs[0] >> 1) & 0x3F : 0);
  std::optional<HimaxSensor::Frame> f = sensor.next_frame(from, min_frame);
  if (!f) return;
  const HimaxSensor::Timing& timing = sensor.streaming_timing();
  std::string e = CameraFrames::config_error(ph.regs.data(), t.size);
  if (!e.empty()) fault(kCpi, 0, t, from, e);
  static_assert(HimaxSensor::kMinFrameLines >= CameraFrames::kHeight && HimaxSensor::kMinLinePclk >= CameraFrames::kWidth,
                "the shortest timed frame holds the whole frame");
  if (timing.raised() && note_)
    note_(fmt::format("himax-min-{}x{}", timing.programmed_lines, timing.programmed_pclk),
          fmt::format("HM01B0: FRAME_LENGTH_LINES {} x LINE_LENGTH_PCK {} is below the sensor's shortest frame; timed "
                      "as {} x {} ({:.2f} frames/s)",
                      timing.programmed_lines, timing.programmed_pclk, timing.frame_lines, timing.line_pclk,
                      timing.frames_per_s()));
  CameraFrames::Pixel last = CameraFrames::last_pixel(ph.regs.data(), t.size);
  t.frame = f->index;
  t.start_ps = f->start_ps;
  t.end_ps = f->start_ps + timing.clocks_ps(uint64_t{last.row} * timing.line_pclk + last.col + 1);
  ph.bus_free_ps = t.end_ps;
}

void Udma::camera_changed(uint64_t now) {
  std::optional<Transfer>& a = periph_[kCpi].ch[0].active;
  if (!a || (a->end_ps != UINT64_MAX && a->start_ps <= now)) return;  // its frame has started: it completes
  schedule_cpi(*a, std::max(a->armed_ps, now));
}

uint64_t Udma::next_event_ps() const {
  uint64_t n = UINT64_MAX;
  for (const Periph& ph : periph_)
    for (const Channel& c : ph.ch)
      if (c.active) n = std::min(n, c.active->end_ps);
  return n;
}

void Udma::account(unsigned p, const Transfer& t, uint64_t bytes, uint64_t busy_ps, Stats& s) {
  if (p == kHyper && t.ext >= kFlashBase) {
    s.hyperflash_bytes += bytes;
    s.hyperflash_busy_ps += busy_ps;
  } else if (p == kHyper) {
    s.hyperram_bytes += bytes;
    s.hyperram_busy_ps += busy_ps;
  } else {
    s.other_bytes += bytes;
  }
}

Udma::Stats Udma::activity(uint64_t now_ps) const {
  Stats s = stats_;
  for (unsigned p = 0; p < kPeriphs; ++p)
    for (const Channel& c : periph_[p].ch) {
      if (!c.active || c.active->end_ps == UINT64_MAX || now_ps <= c.active->start_ps) continue;
      const Transfer& t = *c.active;
      uint64_t busy = std::min(now_ps, t.end_ps) - t.start_ps, len = t.end_ps - t.start_ps;
      uint64_t bytes = len == 0 ? t.size : static_cast<uint64_t>(static_cast<double>(t.size) * busy / len);
      account(p, t, bytes, busy, s);
    }
  return s;
}

void Udma::complete(unsigned p, unsigned rx_tx) {
  Channel& c = periph_[p].ch[rx_tx];
  Transfer t = *c.active;
  uint8_t* l2 = l2_.data() + (t.saddr - l2_base_);
  unsigned extra_event = 0;
  if (p == kUart && rx_tx == 0) {
    std::memcpy(l2, uart_in_.data() + t.ext, t.size);
    l2_.note_store(t.saddr - l2_base_, t.size);
  } else if (p == kUart) {
    if (uart_) uart_(std::string_view(reinterpret_cast<const char*>(l2), t.size));
  } else if (p == kHyper) {
    hyper_complete(rx_tx, t, l2);
  } else if (serial(p) && rx_tx == 1) {
    spim_eot_ = 0;
    uint64_t rx = (p == kSpim0 || p == kSpim1) ? spim_[p - kSpim0].feed(l2, t.size)
                                               : i2c_[p - kI2c0].feed(l2, t.size, t.end_ps);
    if (spim_eot_ != 0) extra_event = kSpimEotEvent + spim_eot_;  // 1 + index: 23 for SPIM1 is 22 + 1
    rx_avail_[p] += rx;
    Channel& rxc = periph_[p].ch[0];
    if (rxc.active && rxc.active->end_ps == UINT64_MAX && rx_avail_[p] >= rxc.active->size)
      rxc.active->end_ps = t.end_ps;
    if (p == kI2c0 || p == kI2c1) camera_changed(t.end_ps);  // a MODE_SELECT write starts or stops the frames
  } else if (serial(p)) {
    if (p == kI2c0 || p == kI2c1)
      i2c_[p - kI2c0].take_rx(l2, t.size);  // the devices' bytes (udma_streams.hpp)
    else
      std::memset(l2, 0, t.size);  // what the bus returns: zeros
    l2_.note_store(t.saddr - l2_base_, t.size);
    rx_avail_[p] -= t.size;
  } else if (p == kCpi) {
    uint32_t n = camera_.deliver(periph_[p].regs.data(), l2, t.size);  // format, slice (udma_streams.hpp)
    l2_.note_store(t.saddr - l2_base_, n);
    ++frames_delivered_;
    cpi_last_period_ = camera_sensor().streaming_periods();
    cpi_last_frame_ = t.frame;
  } else {
    uint8_t* far = ext_memory(p, rx_tx, t);
    bool to_l2 = rx_tx == 0;
    if (to_l2) {
      std::memmove(l2, far, t.size);
      l2_.note_store(t.saddr - l2_base_, t.size);
    } else {
      std::memmove(far, l2, t.size);
      if (p == kMemcpy) l2_.note_store(t.ext - l2_base_, t.size);
    }
  }
  ++stats_.transfers;
  stats_.bytes += t.size;
  account(p, t, t.size, t.end_ps - t.start_ps, stats_);
  if (on_transfer_) on_transfer_(p, t.start_ps, t.end_ps, t.size, rx_tx == 0);
  c.active.reset();
  if (c.shadow) {
    c.active = c.shadow;
    c.shadow.reset();
    schedule(p, rx_tx, t.end_ps);
  } else if (t.cfg & kCfgContinuous) {
    c.active = t;  // continuous mode: the same buffer again
    schedule(p, rx_tx, t.end_ps);
  }
  if (soc_event_) soc_event_(2 * p + rx_tx, t.end_ps);
  if (extra_event != 0 && soc_event_) soc_event_(extra_event - 1, t.end_ps);
}

void Udma::hyper_complete(unsigned rx_tx, const Transfer& t, uint8_t* l2) {
  const uint64_t now = t.end_ps;
  if (t.reg) {  // HyperRAM register space: 16-bit words at word address EXT_ADDR / 2
    uint32_t word = t.ext >> 1, words = t.size / 2;
    if (rx_tx == 0) {
      if (!ram_regs_.read(word))
        fault(kHyper, rx_tx, t, now, HyperRamRegisters::no_register(word));
      for (uint32_t i = 0; i < words; ++i) {  // words past the registers read 0 [U]
        uint16_t v = ram_regs_.read(word + i).value_or(0);
        l2[2 * i] = static_cast<uint8_t>(v);
        l2[2 * i + 1] = static_cast<uint8_t>(v >> 8);
      }
      l2_.note_store(t.saddr - l2_base_, t.size);
    } else {
      HyperRamRegisters next = ram_regs_;  // all words or none
      for (uint32_t i = 0; i < words; ++i)
        if (std::string e = next.write(word + i, static_cast<uint16_t>(l2[2 * i] | (l2[2 * i + 1] << 8))); !e.empty())
          fault(kHyper, rx_tx, t, now, e);
      ram_regs_ = next;
    }
    return;
  }
  if (t.ext >= kFlashBase) {
    uint32_t off = t.ext - kFlashBase;
    std::string e = rx_tx == 0 ? flash_.read(off, l2, t.size, now) : flash_.write(off, l2, t.size, now);
    if (!e.empty()) fault(kHyper, rx_tx, t, now, "HyperFlash: " + e);
    if (rx_tx == 0) l2_.note_store(t.saddr - l2_base_, t.size);
    return;
  }
  uint8_t* far = ext_memory(kHyper, rx_tx, t);
  if (rx_tx == 0) {
    std::memmove(l2, far, t.size);
    l2_.note_store(t.saddr - l2_base_, t.size);
  } else {
    hyperram_.widen_written(t.ext, uint64_t{t.ext} + t.size);
    std::memmove(far, l2, t.size);
  }
}

void Udma::advance(uint64_t ps) {
  for (;;) {
    uint64_t best = UINT64_MAX;
    unsigned bp = 0, bc = 0;
    for (unsigned p = 0; p < kPeriphs; ++p)
      for (unsigned c = 0; c < 2; ++c) {
        const auto& a = periph_[p].ch[c].active;
        if (a && a->end_ps <= ps && a->end_ps < best) {
          best = a->end_ps;
          bp = p;
          bc = c;
        }
      }
    if (best == UINT64_MAX) return;
    complete(bp, bc);
  }
}

}  // namespace gap8::dma
