// The cluster DMA, mchan v6 (GAP SDK archi/dma/mchan_v6.h, hal/dma/mchan_v6.h): L2 <-> L1 copies
// queued by the cluster cores (per-core demux window 0x00204400 / 0x10204400) and by the FC (its
// window at 0x10201800).
//
// Registers (both windows): +0x0 command queue, +0x4 STATUS.
//   - reading +0x0 allocates a transfer counter (0..15) and returns its id;
//   - then four writes to +0x0: the command word (size[15:0], TYPE 16 = EXT2LOC, INC 17, 2D 18,
//     ELE 19, ILE 20, BLE 21), the local (L1) address, the external address, and for 2D
//     (stride << 16) | len (15-bit fields; the 2D pattern applies to the external side only);
//   - STATUS reads one busy bit per counter; writing (1 << id) frees a counter, -1 frees all.
//   Every command a core queues goes on the counter it allocated last; several may share one
//   (DORY allocates once per layer). The counter's busy bit is set while any of its transfers is
//   pending and clears when the last one ends; an allocated counter with nothing queued reads idle
//   [U: inferred from DORY, whose cores all allocate and wait even when a tile gives them no row
//   to move]; software frees the counter (the
//   id stays allocated until then). A transfer's end raises event 8 on the requesting core (or
//   every core with BLE) when ELE is set.
//
// Timing (one cluster cycle = one step; every figure is a field of MchanConfig):
//   - transfers are served in queue order; a transfer starts when it is queued and the L2 side is
//     free; each contiguous external line is split into bursts of burst_bytes, and each burst
//     occupies the L2 side ceil(len / l2_bytes_per_cycle) cycles. Data of a burst reaches the DMA
//     at l2_bytes_per_cycle from l2_latency cycles after it is issued (outstanding bursts overlap
//     the latency);
//   - the L1 side moves 32-bit words ("beats") through tcdm_ports requesters of the cluster's TCDM
//     interconnect (ids after the cores): a beat is posted in phase 1 of the cluster cycle once its
//     bytes are there (EXT2LOC) or at once (LOC2EXT), and a beat that loses its bank's arbitration
//     retries the next cycle, exactly as a core does;
//   - EXT2LOC ends the cycle after its last beat is written; LOC2EXT ends l2_latency cycles after the
//     later of its last beat read and its last L2 burst (the write response).
//   Data moves when a beat is granted (EXT2LOC reads L2 then; LOC2EXT writes L2 then: the write
//   response latency delays the end, not the data).
//
// Speed: the engine does nothing while its queue is empty. When no core is ready in a cycle range
// the cluster calls run_alone(), which advances the current transfer beat by beat without
// arbitration (nothing else can request a bank), so an uncontended transfer costs one short loop
// iteration per word and no per-cycle work. Per beat the engine does no search: each transfer keeps
// its next beat's ready cycle and how far its beats are ready (BeatClock), the queue its earliest
// wake, and the transfer the RAM that holds its external range; a whole word moves as one 4-byte
// copy.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "memory/address_space.hpp"
#include "memory/device.hpp"

namespace gap8::cluster {
class TcdmInterconnect;
}

namespace gap8::dma {

struct MchanConfig {
  /// L2-side bandwidth in bytes per cluster cycle. 8 = a 64-bit AXI beat per cycle (PULP-Dronet V2
  /// paper); no other public source confirms it (gvsoc's routers cap at 4 B/cycle per hop) [U].
  uint32_t l2_bytes_per_cycle = 8;
  /// Cycles from a burst's issue to its first data (cluster -> SoC AXI -> L2 and back). gvsoc's
  /// cluster-to-L2 path is about 2 + 9 + 8 = 19 cycles (GVSoC gap8_revc.json) [M, U].
  uint32_t l2_latency = 19;
  uint32_t burst_bytes = 256;  ///< GVSoC mchan burst size [M]
  unsigned tcdm_ports = 4;     ///< GVSoC mchan: 4 TCDM ports [M]
  /// Queue depths. GVSoC mchan: 2 per core, 8 in all [M]; the SDK doc's "16" is the number
  /// of counters, which we keep at 16. A command beyond either depth is a queue overflow: the real
  /// hardware back-pressures the core's store, which cannot happen in a correct program that waits
  /// for its transfers, so gap8sim reports it as a guest fault (see push()).
  unsigned queue_per_core = 2;
  unsigned queue_global = 8;
  unsigned counters = 16;
};

/// A transfer's parameters, as the command sequence gave them.
struct MchanCommand {
  uint32_t size = 0;
  bool ext2loc = false;
  bool two_d = false;
  bool event = false;
  bool irq = false;
  bool broadcast = false;
  uint32_t loc = 0;
  uint32_t ext = 0;
  uint32_t stride = 0;
  uint32_t len = 0;
};

class Mchan {
 public:
  static constexpr unsigned kChannels = 9;  ///< 8 cluster cores + the FC (channel 8)
  static constexpr unsigned kFcChannel = 8;

  /// ext_view: the DMA's own view of L2 (and whatever else it may reach outside the cluster);
  /// tcdm: the cluster's L1 storage, based at tcdm_base.
  Mchan(const MchanConfig& config, memory::AddressSpace& ext_view, memory::Ram& tcdm, uint32_t tcdm_base);

  /// The register windows as devices: the per-core demux window (the Initiator picks the channel)
  /// and the FC-side window.
  memory::Device& core_window() { return core_window_; }
  memory::Device& fc_window() { return fc_window_; }

  /// Time of the requesting masters in cluster cycles (core c's clock; the FC's clock converted).
  void set_clock(std::function<uint64_t(unsigned channel)> now) { now_of_ = std::move(now); }
  /// A transfer ended: raise `event` on the cores of core_mask (channel < 8) or tell the FC.
  /// event: 8 for a command with ELE, 9 (the DMA IRQ line, GAP SDK properties.h) for one with ILE.
  void set_notify(std::function<void(unsigned channel, uint32_t core_mask, uint64_t cycle, unsigned event)> f) {
    notify_ = std::move(f);
  }
  /// Back-pressure: block(channel) puts the requesting core to sleep during its store (it replays
  /// the store when woken); wake(channel, cycle) wakes it when a transfer ends.
  void set_backpressure(std::function<void(unsigned)> block, std::function<void(unsigned, uint64_t)> wake) {
    block_ = std::move(block);
    wake_ = std::move(wake);
  }
  /// Called when work is queued, so that the run loop stops sleeping.
  void set_on_activity(std::function<void()> f) { on_activity_ = std::move(f); }
  /// Observer of every transfer's end (the profiler's timeline): channel, start and end cycles,
  /// bytes, direction.
  using TransferObserver = std::function<void(unsigned channel, uint64_t start, uint64_t end, uint32_t bytes, bool to_l1)>;
  void set_transfer_observer(TransferObserver f) { on_transfer_ = std::move(f); }

  /// The functional mode (cluster/functional.cpp): a transfer's data moves when its command is
  /// complete, and it ends (its event, its counter) at that cycle; nothing is ever busy.
  void set_functional(bool on) { functional_ = on; }

  bool busy() const { return !queue_.empty(); }
  /// The first cycle >= now at which the engine must be visited (a beat can be posted or the head
  /// transfer ends); UINT64_MAX when idle.
  uint64_t next_cycle(uint64_t now) const;

  /// Phase 1 of cluster cycle `now`: posts this cycle's beats as requesters first_id... Returns the
  /// mask (relative to first_id) of the ports that posted.
  uint32_t post(uint64_t now, cluster::TcdmInterconnect& xbar, unsigned first_id);
  /// Phase 4: the posted beats not in `lost` (same relative mask) are done.
  void commit(uint64_t now, uint32_t posted, uint32_t lost);

  /// Advances through cycles [now, until) with no other TCDM requester; stops early at the end of
  /// a transfer (its event may wake a core). Returns the cycle reached.
  uint64_t run_alone(uint64_t now, uint64_t until);

  struct Stats {
    uint64_t transfers = 0, bytes = 0, beats = 0, beat_conflicts = 0;
    uint64_t bytes_moved = 0;  ///< bytes whose beat has reached the TCDM side (bytes: when queued)
    uint64_t bytes_to_l1 = 0, bytes_to_l2 = 0;  ///< queued, by direction
  };
  const Stats& stats() const { return stats_; }
  uint32_t status() const { return busy_counters_; }

  /// Checks the command and queues it for channel ch at cycle `now`. Throws GuestFault (transfer
  /// parameters, channel, cycle) for a size of 0, L1 or external ranges outside memory, a bad 2D
  /// shape, or a queue overflow.
  void push(unsigned ch, unsigned counter, const MchanCommand& cmd, uint64_t now);

 private:
  struct Burst {
    uint32_t loc_begin;  ///< local offset (from the transfer's first byte) of this burst's first byte
    uint32_t loc_end;    ///< ... just past this burst
    uint64_t data_at;    ///< cycle its first bytes arrive (EXT2LOC) / it leaves (LOC2EXT)
  };
  /// One beat of a transfer and the cycle its bytes are there (seek()), with the burst that
  /// holds its last byte: a cursor that moves forward beat by beat, so that a beat's readiness is
  /// found without searching the bursts.
  struct BeatClock {
    uint32_t beat = 0;
    unsigned burst = 0;
    uint64_t ready = 0;
  };
  struct Transfer {
    MchanCommand cmd;
    unsigned channel = 0;
    unsigned counter = 0;
    uint64_t queued_at = 0;
    uint64_t start = 0;
    uint64_t l2_done = 0;  ///< cycle after the last L2 burst
    std::vector<Burst> bursts;
    /// The RAM of the external range (push() checks that the whole range, gaps of a 2D pattern
    /// included, lies in one RAM window): host storage at cmd.ext, and cmd.ext's offset in ram.
    uint8_t* ext_host = nullptr;
    memory::Ram* ext_ram = nullptr;
    uint32_t ext_ram_offset = 0;
    uint32_t line = 0, stride = 0;  ///< the external pattern (1-D: one line of cmd.size)
    uint32_t first_word = 0;  ///< L1 word index of the first beat
    uint32_t head = 0;        ///< bytes of the first beat's word before the transfer's first byte
    uint32_t beats = 0;
    /// next.beat: beats before it are done; next.ready: when it can go (next_cycle()).
    BeatClock next;
    uint32_t ahead_done = 0;  ///< beats next.beat + k done (bit k), granted out of order
    /// The first beat not ready at the last select_beats() (every beat from next.beat to it was),
    /// and the ready cycle of the beat before it: a select_beats() at an earlier cycle starts again
    /// from next.
    BeatClock front;
    uint64_t before_front_ready = 0;
    uint64_t last_beat_cycle = 0;
    /// The earliest next.ready of the transfers from this one to the end of the queue that have
    /// beats left (UINT64_MAX if none): select_beats() stops at the first one after `now`.
    uint64_t rest_ready = UINT64_MAX;
  };
  class Window final : public memory::Device {
   public:
    Window(Mchan& m, bool fc) : m_(m), fc_(fc) {}
    const char* name() const override { return fc_ ? "mchan (FC window)" : "mchan (demux)"; }
    uint32_t read(uint32_t offset, unsigned size, const memory::Initiator& who) override;
    void write(uint32_t offset, uint32_t value, unsigned size, const memory::Initiator& who) override;

   private:
    Mchan& m_;
    bool fc_;
  };
  struct Channel {
    unsigned words = 0;  ///< command words received since the counter was allocated
    MchanCommand cmd;
    int counter = -1;
    unsigned queued = 0;
  };

  unsigned channel_of(const memory::Initiator& who, bool fc) const;
  uint32_t reg_read(unsigned ch, uint32_t offset, unsigned size);
  void reg_write(unsigned ch, uint32_t offset, uint32_t value, unsigned size);
  /// Moves c to `beat` (>= c.beat, < t.beats) and sets c.ready: the cycle the beat's bytes are
  /// there, the EXT2LOC side of the timing rules above (LOC2EXT: the transfer's start).
  void seek(const Transfer& t, BeatClock& c, uint32_t beat) const;
  /// After beats of t were granted: moves next past the done beats (and end_at_ if none is left).
  void settle(Transfer& t);
  /// Recomputes rest_ready and next_at_ from the queue (and end_at_ with `ends`).
  void refresh(bool ends = false);
  uint64_t end_cycle(const Transfer& t) const;
  void copy(const Transfer& t, uint32_t l1, uint32_t ext, uint32_t n);
  void move_beat(Transfer& t, uint32_t beat);
  /// move_beat() of a beat that is not one whole word of the transfer and of one external line.
  void move_piecewise(Transfer& t, uint32_t word);
  /// Ends the transfers done by `cycle`; true if one ended.
  bool finish(uint64_t cycle);
  /// Ends queue_[i] at cycle `end`: the observer, the counter, the events, the back-pressured cores.
  void end_transfer(size_t i, uint64_t end);
  /// The functional mode's transfer: all its data at once, line by line.
  void move_all(const Transfer& t);
  [[noreturn]] void fault(unsigned ch, const MchanCommand& cmd, uint64_t now, const std::string& why) const;
  std::string describe(const MchanCommand& cmd) const;

  MchanConfig config_;
  memory::AddressSpace& ext_;
  memory::Ram& tcdm_;
  uint32_t tcdm_base_;
  std::vector<Transfer> queue_;  ///< oldest first; a handful at most (a vector: cheap to index and size)
  std::vector<Channel> channels_;
  uint32_t busy_counters_ = 0;  ///< STATUS: allocated and not yet ended
  uint32_t allocated_ = 0;      ///< counters allocated and not yet freed
  /// Transfers queued and not yet ended, per counter: a core may queue several transfers on the
  /// counter it allocated (DORY's mchan_alloc once, then many mchan_transfer); STATUS stays busy
  /// until the last one ends.
  std::array<uint32_t, 32> outstanding_{};
  uint32_t waiting_ = 0;        ///< channels whose command store is back-pressured
  unsigned select_beats(uint64_t now);
  struct PortBeat {
    unsigned transfer;
    uint32_t beat;
  };
  PortBeat ports_[8]{};
  uint64_t l2_free_ = 0;  ///< first cycle the L2 side is free
  uint64_t next_at_ = UINT64_MAX;  ///< next_cycle() before `now`: the earliest rest_ready or end_at_
  uint64_t end_at_ = UINT64_MAX;   ///< the earliest end of a transfer whose beats are all done
  bool functional_ = false;
  Stats stats_;
  std::function<uint64_t(unsigned)> now_of_;
  std::function<void(unsigned, uint32_t, uint64_t, unsigned)> notify_;
  TransferObserver on_transfer_;
  std::function<void()> on_activity_;
  std::function<void(unsigned)> block_;
  std::function<void(unsigned, uint64_t)> wake_;
  Window core_window_{*this, false};
  Window fc_window_{*this, true};
};

}  // namespace gap8::dma
