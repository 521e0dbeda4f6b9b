#include "dma/mchan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "cluster/tcdm_interconnect.hpp"
#include "sim/error.hpp"

namespace gap8::dma {

namespace {
constexpr uint32_t kRegQueue = 0x0, kRegStatus = 0x4;
constexpr unsigned kEventDone = 8, kEventIrq = 9;  // cluster/FC event-unit lines (GAP SDK properties.h)
constexpr uint32_t kCmdType = 1u << 16, kCmd2d = 1u << 18, kCmdEle = 1u << 19, kCmdIle = 1u << 20,
                   kCmdBle = 1u << 21;
uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }
[[noreturn]] void unmodelled(uint32_t offset, unsigned size, bool write) {
  throw GuestFault(fmt::format("{} of {} bytes at cluster DMA offset 0x{:03x}: register not modelled",
                               write ? "store" : "load", size, offset));
}
}  // namespace

Mchan::Mchan(const MchanConfig& config, memory::AddressSpace& ext_view, memory::Ram& tcdm, uint32_t tcdm_base)
    : config_(config), ext_(ext_view), tcdm_(tcdm), tcdm_base_(tcdm_base), channels_(kChannels) {
  if (config_.l2_bytes_per_cycle == 0 || config_.burst_bytes == 0 || config_.tcdm_ports == 0 ||
      config_.tcdm_ports > 8 || config_.counters == 0 || config_.counters > 32 || config_.queue_per_core == 0 ||
      config_.queue_global == 0)
    throw std::invalid_argument("MchanConfig: bandwidth, burst, ports (1..8), counters (1..32) and queues must be > 0");
}

std::string Mchan::describe(const MchanCommand& c) const {
  std::string s = fmt::format("{} of {} bytes, L1 0x{:08x}, external 0x{:08x}", c.ext2loc ? "EXT2LOC" : "LOC2EXT",
                              c.size, c.loc, c.ext);
  if (c.two_d) s += fmt::format(", 2D stride {} length {}", c.stride, c.len);
  return s;
}

void Mchan::fault(unsigned ch, const MchanCommand& cmd, uint64_t now, const std::string& why) const {
  std::string who = ch == kFcChannel ? "the FC" : fmt::format("core CL{}", ch);
  throw GuestFault(fmt::format("cluster DMA: {}: {} (queued by {} at cluster cycle {})", why, describe(cmd), who, now));
}

unsigned Mchan::channel_of(const memory::Initiator& who, bool fc) const {
  if (fc) return kFcChannel;
  if (who.core_index < 1 || who.core_index > 8)
    throw GuestFault("cluster DMA: the per-core window is only reachable from cluster cores");
  return static_cast<unsigned>(who.core_index - 1);
}

uint32_t Mchan::Window::read(uint32_t offset, unsigned size, const memory::Initiator& who) {
  return m_.reg_read(m_.channel_of(who, fc_), offset, size);
}
void Mchan::Window::write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) {
  m_.reg_write(m_.channel_of(who, fc_), offset, value, size);
}

uint32_t Mchan::reg_read(unsigned ch, uint32_t offset, unsigned size) {
  if (size != 4) unmodelled(offset, size, false);
  Channel& c = channels_[ch];
  if (offset == kRegQueue) {
    uint32_t free = ~allocated_ & (config_.counters >= 32 ? ~0u : (1u << config_.counters) - 1u);
    if (free == 0)
      throw GuestFault(fmt::format("cluster DMA: no free transfer counter for {} (all {} allocated: "
                                   "free them by writing STATUS) at cluster cycle {}",
                                   ch == kFcChannel ? "the FC" : fmt::format("core CL{}", ch), config_.counters,
                                   now_of_ ? now_of_(ch) : 0));
    unsigned id = static_cast<unsigned>(std::countr_zero(free));
    allocated_ |= 1u << id;
    c.counter = static_cast<int>(id);
    c.words = 0;
    return id;
  }
  if (offset == kRegStatus) return busy_counters_;
  unmodelled(offset, size, false);
}

void Mchan::reg_write(unsigned ch, uint32_t offset, uint32_t value, unsigned size) {
  if (size != 4) unmodelled(offset, size, true);
  Channel& c = channels_[ch];
  if (offset == kRegStatus) {
    allocated_ &= ~value;
    busy_counters_ &= ~value;
    return;
  }
  if (offset != kRegQueue) unmodelled(offset, size, true);
  switch (c.words) {
    case 0:
      c.cmd = MchanCommand{};
      c.cmd.size = value & 0xFFFF;
      c.cmd.ext2loc = (value & kCmdType) != 0;
      c.cmd.two_d = (value & kCmd2d) != 0;
      c.cmd.event = (value & kCmdEle) != 0;
      c.cmd.irq = (value & kCmdIle) != 0;
      c.cmd.broadcast = (value & kCmdBle) != 0;
      c.words = 1;
      return;
    case 1: c.cmd.loc = value; c.words = 2; return;
    case 2:
      c.cmd.ext = value;
      if (c.cmd.two_d) {
        c.words = 3;
        return;
      }
      break;
    default:
      c.cmd.stride = (value >> 16) & 0x7FFF;
      c.cmd.len = value & 0x7FFF;
      break;
  }
  // The command is complete. A full queue back-pressures the store: the core sleeps and replays it
  // when a transfer ends.
  uint64_t now = now_of_ ? now_of_(ch) : 0;
  if (c.queued >= config_.queue_per_core || queue_.size() >= config_.queue_global) {
    if (block_) {
      block_(ch);
      waiting_ |= 1u << ch;
      return;
    }
    fault(ch, c.cmd, now, "queue overflow");
  }
  unsigned counter = c.counter < 0 ? 0 : static_cast<unsigned>(c.counter);
  c.words = 0;
  push(ch, counter, c.cmd, now);
}

void Mchan::push(unsigned ch, unsigned counter, const MchanCommand& cmd, uint64_t now) {
  if (cmd.size == 0) fault(ch, cmd, now, "size 0");
  uint32_t loc = cmd.loc;
  if (loc < tcdm_.size()) loc += tcdm_base_;  // the L1 alias at 0x0
  if (loc < tcdm_base_ || uint64_t{loc - tcdm_base_} + cmd.size > tcdm_.size())
    fault(ch, cmd, now, "the L1 range is outside the cluster TCDM");
  uint32_t line = cmd.size, stride = cmd.size;
  if (cmd.two_d) {
    if (cmd.len == 0 || cmd.stride < cmd.len) fault(ch, cmd, now, "bad 2D shape (length 0 or stride < length)");
    line = cmd.len;
    stride = cmd.stride;
  }
  uint32_t lines = static_cast<uint32_t>(ceil_div(cmd.size, line));
  uint64_t ext_last = uint64_t{cmd.ext} + uint64_t{lines - 1} * stride + (cmd.size - uint64_t{lines - 1} * line);
  const memory::Window* ext_window =
      ext_last > (uint64_t{1} << 32) ? nullptr : ext_.find_ram(cmd.ext, static_cast<uint32_t>(ext_last - cmd.ext));
  if (ext_window == nullptr) fault(ch, cmd, now, "the external range is not in L2 or another memory the DMA reaches");
  Channel& c = channels_[ch];
  if (c.queued >= config_.queue_per_core || queue_.size() >= config_.queue_global)
    fault(ch, cmd, now, "queue overflow");
  ++c.queued;

  Transfer t;
  t.cmd = cmd;
  t.cmd.loc = loc;
  t.channel = ch;
  t.counter = counter;
  ++outstanding_[counter];
  busy_counters_ |= 1u << counter;
  t.queued_at = now;
  t.ext_host = ext_window->host + (cmd.ext - ext_window->base);
  t.ext_ram = ext_window->ram;
  t.ext_ram_offset = ext_window->ram_offset + (cmd.ext - ext_window->base);
  t.line = line;
  t.stride = stride;
  t.start = std::max(now, l2_free_);
  // Bursts: each external line is cut into bursts of burst_bytes; each one holds the L2 side
  // ceil(len / B) cycles, and its data flows l2_latency cycles after its issue.
  uint64_t issue = t.start;
  for (uint32_t off = 0; off < cmd.size;) {
    uint32_t line_left = line - off % line;
    uint32_t len = std::min({config_.burst_bytes, line_left, cmd.size - off});
    off += len;
    t.bursts.push_back({off - len, off, issue});
    issue += ceil_div(len, config_.l2_bytes_per_cycle);
  }
  t.l2_done = issue;
  l2_free_ = issue;
  t.first_word = (loc - tcdm_base_) >> 2;
  t.head = (loc - tcdm_base_) & 3;
  t.beats = ((loc - tcdm_base_ + cmd.size - 1) >> 2) - t.first_word + 1;
  seek(t, t.next, 0);
  t.front = t.next;
  queue_.push_back(std::move(t));
  refresh();
  ++stats_.transfers;
  stats_.bytes += cmd.size;
  (cmd.ext2loc ? stats_.bytes_to_l1 : stats_.bytes_to_l2) += cmd.size;
  if (functional_) {
    move_all(queue_.back());
    end_transfer(queue_.size() - 1, now);
    return;
  }
  if (on_activity_) on_activity_();
}

[[gnu::always_inline]] inline void Mchan::seek(const Transfer& t, BeatClock& c, uint32_t beat) const {
  c.beat = beat;
  if (!t.cmd.ext2loc) {
    c.ready = t.start;
    return;
  }
  // The beat's last byte, as an offset from the transfer's first byte.
  const uint32_t last = std::min((beat + 1) * 4 - t.head, t.cmd.size) - 1;
  while (t.bursts[c.burst].loc_end <= last) ++c.burst;
  const Burst& b = t.bursts[c.burst];
  c.ready = b.data_at + config_.l2_latency + (last - b.loc_begin) / config_.l2_bytes_per_cycle;
}

uint64_t Mchan::end_cycle(const Transfer& t) const {
  if (t.cmd.ext2loc) return t.last_beat_cycle + 1;
  return std::max(t.last_beat_cycle + 1, t.l2_done) + config_.l2_latency;
}

uint64_t Mchan::next_cycle(uint64_t now) const { return queue_.empty() ? UINT64_MAX : std::max(next_at_, now); }

void Mchan::refresh(bool ends) {
  uint64_t r = UINT64_MAX;
  for (size_t i = queue_.size(); i-- > 0;) {
    Transfer& t = queue_[i];
    if (t.next.beat < t.beats) r = std::min(r, t.next.ready);
    t.rest_ready = r;
  }
  if (ends) {
    end_at_ = UINT64_MAX;
    for (const Transfer& t : queue_)
      if (t.next.beat == t.beats) end_at_ = std::min(end_at_, end_cycle(t));
  }
  next_at_ = std::min(r, end_at_);
}

// n bytes of t between the TCDM at offset l1 and its external range at offset ext, in the
// transfer's direction, the destination told of the store (decoded code there is dropped).
[[gnu::always_inline]] inline void Mchan::copy(const Transfer& t, uint32_t l1, uint32_t ext, uint32_t n) {
  if (t.cmd.ext2loc) {
    std::memcpy(tcdm_.data() + l1, t.ext_host + ext, n);
    tcdm_.note_store(l1, n);
  } else {
    std::memcpy(t.ext_host + ext, tcdm_.data() + l1, n);
    t.ext_ram->note_store(t.ext_ram_offset + ext, n);
  }
}

[[gnu::always_inline]] inline void Mchan::move_beat(Transfer& t, uint32_t beat) {
  ++stats_.beats;
  const uint32_t word = (t.first_word + beat) * 4;  // L1 offset of the beat's word
  const uint32_t j = beat * 4 - t.head;             // its first byte, as an offset in the transfer
  if ((beat != 0 || t.head == 0) && j + 4 <= t.cmd.size) {
    // A whole word of the transfer, and (2D) of one external line: one 4-byte copy.
    uint32_t ext_off = j;
    if (t.cmd.two_d) {
      const uint32_t in_line = j % t.line;
      if (in_line + 4 > t.line) return move_piecewise(t, word);
      ext_off = (j / t.line) * t.stride + in_line;
    }
    copy(t, word, ext_off, 4);
    stats_.bytes_moved += 4;
    return;
  }
  move_piecewise(t, word);
}

// The transfer's first or last word, or a word across external lines: piece by piece.
void Mchan::move_piecewise(Transfer& t, uint32_t word) {
  const uint32_t loc_off = t.cmd.loc - tcdm_base_;
  const uint32_t lo = std::max(word, loc_off), hi = std::min(word + 4, loc_off + t.cmd.size);
  for (uint32_t p = lo; p < hi;) {
    const uint32_t jp = p - loc_off;  // offset in the transfer
    const uint32_t in_line = jp % t.line;
    const uint32_t n = std::min(hi - p, t.line - in_line);
    copy(t, p, (jp / t.line) * t.stride + in_line, n);
    p += n;
  }
  stats_.bytes_moved += hi > lo ? hi - lo : 0;
}

// The beats that can go to the TCDM this cycle, one per port, oldest transfer first: fills ports_
// and returns how many. A transfer's beats are ready in order (a later beat's bytes never arrive
// earlier), so its candidates are the beats not done from next.beat up to the first one not ready,
// at most 32 ahead.
unsigned Mchan::select_beats(uint64_t now) {
  unsigned port = 0;
  for (unsigned i = 0; i < queue_.size() && port < config_.tcdm_ports; ++i) {
    Transfer& t = queue_[i];
    if (t.rest_ready > now) break;  // no transfer from here on has a beat ready
    if (t.next.beat == t.beats || t.next.ready > now) continue;
    if (now < t.before_front_ready) {  // an earlier cycle than the last call's: start again
      t.front = t.next;
      t.before_front_ready = 0;
    }
    if (!t.cmd.ext2loc) {
      t.front.beat = t.beats;  // every beat is ready from the start
    } else {
      while (t.front.beat < t.beats && t.front.ready <= now) {
        t.before_front_ready = t.front.ready;
        if (t.front.beat + 1 == t.beats)
          ++t.front.beat;
        else
          seek(t, t.front, t.front.beat + 1);
      }
    }
    const uint32_t n = std::min(t.front.beat - t.next.beat, 32u);
    uint32_t candidates = (n == 32 ? ~0u : (1u << n) - 1u) & ~t.ahead_done;
    for (; candidates != 0 && port < config_.tcdm_ports; candidates &= candidates - 1) {
      ports_[port] = {i, t.next.beat + static_cast<uint32_t>(std::countr_zero(candidates))};
      ++port;
    }
  }
  return port;
}

uint32_t Mchan::post(uint64_t now, cluster::TcdmInterconnect& xbar, unsigned first_id) {
  unsigned ports = select_beats(now);
  for (unsigned p = 0; p < ports; ++p) {
    const Transfer& t = queue_[ports_[p].transfer];
    xbar.post(first_id + p, cluster::TcdmInterconnect::bank_of((t.first_word + ports_[p].beat) * 4));
  }
  return ports == 0 ? 0 : (1u << ports) - 1u;
}

[[gnu::always_inline]] inline void Mchan::settle(Transfer& t) {
  const unsigned done = static_cast<unsigned>(std::countr_one(t.ahead_done));
  if (done == 0) return;
  t.ahead_done = done == 32 ? 0 : t.ahead_done >> done;
  if (t.next.beat + done == t.beats) {
    t.next.beat = t.beats;
    end_at_ = std::min(end_at_, end_cycle(t));
  } else {
    seek(t, t.next, t.next.beat + done);
  }
}

void Mchan::commit(uint64_t now, uint32_t posted, uint32_t lost) {
  const uint32_t granted = posted & ~lost;
  stats_.beat_conflicts += static_cast<unsigned>(std::popcount(posted & lost));
  for (uint32_t p = granted; p != 0; p &= p - 1) {
    const PortBeat& pb = ports_[std::countr_zero(p)];
    Transfer& t = queue_[pb.transfer];
    move_beat(t, pb.beat);
    t.ahead_done |= 1u << (pb.beat - t.next.beat);
    t.last_beat_cycle = now;
  }
  if (granted != 0) {
    for (uint32_t p = granted; p != 0; p &= p - 1) settle(queue_[ports_[std::countr_zero(p)].transfer]);
    refresh();
  }
  // (also with no beat: a LOC2EXT transfer whose write response is due)
  if (end_at_ <= now + 1) finish(now + 1);
}

bool Mchan::finish(uint64_t cycle) {
  if (end_at_ > cycle) return false;
  bool any = false;
  for (size_t i = 0; i < queue_.size();) {
    Transfer& t = queue_[i];
    if (t.next.beat < t.beats || end_cycle(t) > cycle) {
      ++i;
      continue;
    }
    end_transfer(i, end_cycle(t));
    any = true;
  }
  return any;
}

void Mchan::end_transfer(size_t i, uint64_t end) {
  // What the callbacks need, copied first: one of them may queue a command, which may move the
  // queue (a new command goes at its end, so the transfer stays at i).
  const unsigned channel = queue_[i].channel, counter = queue_[i].counter;
  const MchanCommand cmd = queue_[i].cmd;
  const uint64_t start = queue_[i].start;
  if (on_transfer_) on_transfer_(channel, start, end, cmd.size, cmd.ext2loc);
  if (--outstanding_[counter] == 0) busy_counters_ &= ~(1u << counter);
  --channels_[channel].queued;
  if ((cmd.event || cmd.irq) && notify_) {
    uint32_t mask = channel == kFcChannel ? 1u : (cmd.broadcast ? 0xFFu : 1u << channel);
    if (cmd.event) notify_(channel, mask, end, kEventDone);
    if (cmd.irq) notify_(channel, mask, end, kEventIrq);  // ILE: the DMA IRQ line
  }
  queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(i));
  refresh(true);
  // A core whose command was back-pressured replays its store now.
  if (waiting_ != 0 && wake_) {
    uint32_t w = waiting_;
    waiting_ = 0;
    for (; w != 0; w &= w - 1) wake_(static_cast<unsigned>(std::countr_zero(w)), end);
  }
}

void Mchan::move_all(const Transfer& t) {
  const uint32_t loc_off = t.cmd.loc - tcdm_base_;
  for (uint32_t j = 0; j < t.cmd.size; j += t.line) {
    const uint32_t n = std::min(t.line, t.cmd.size - j);
    copy(t, loc_off + j, (j / t.line) * t.stride, n);
  }
  stats_.bytes_moved += t.cmd.size;
}

uint64_t Mchan::run_alone(uint64_t now, uint64_t until) {
  while (now < until && busy()) {
    uint64_t c = next_cycle(now);
    if (c >= until) return until;
    now = c;
    // One cycle with no other requester: every selected beat is granted.
    unsigned port = select_beats(now);
    size_t before = queue_.size();
    commit(now, port == 0 ? 0 : (1u << port) - 1u, 0);
    ++now;
    if (queue_.size() != before) return now;
  }
  return busy() ? now : std::max(now, until);
}

}  // namespace gap8::dma
