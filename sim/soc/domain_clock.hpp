// One clock domain's clock (the FC/SoC domain or the cluster): how its cycle numbers map to
// simulated time in picoseconds when the frequency changes during a run (an FLL programmed by the
// program, sim/soc/fll.hpp).
//
// A domain counts whole cycles. The clock is a list of segments, each starting at a cycle edge
// with its own period: the time of cycle edge c is the start time of c's segment plus (c - start
// cycle) x period. A change takes effect at a cycle edge at or after the last segment's start, so
// the times of earlier cycles never move: every cycle count kept by a core, the DMA or a timer
// stays valid, and the time of a run is the sum of its segments. Periods are whole picoseconds
// (rounded from the frequency, as with a fixed clock); frequencies are kept as given for the
// reports and for the power model's clocked energy (energy_cycles).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gap8::soc {

class DomainClock {
 public:
  struct Segment {
    uint64_t cycle = 0;      ///< first cycle edge of the segment
    uint64_t ps = 0;         ///< its time
    uint64_t period_ps = 0;
    double mhz = 0;
  };
  /// A clock at `mhz` from cycle 0 (throws std::invalid_argument unless mhz > 0).
  explicit DomainClock(double mhz);

  /// Time of cycle edge `cycle` (saturates at UINT64_MAX).
  uint64_t ps(uint64_t cycle) const;
  /// Cycle edges at or before `ps` (the number of whole cycles completed by then).
  uint64_t cycles_floor(uint64_t ps) const;
  /// The first cycle edge at or after `ps`.
  uint64_t cycles_ceil(uint64_t ps) const;
  /// Clock cycles between time 0 and ps as the power model counts them: the integral of the
  /// frequency over time, sum of (segment time x MHz x 1e6), not rounded to whole cycles.
  double energy_cycles(uint64_t ps) const;

  uint64_t period_ps() const { return segs_.back().period_ps; }
  double mhz() const { return segs_.back().mhz; }
  double reset_mhz() const { return segs_.front().mhz; }
  bool changed() const { return segs_.size() > 1; }
  const std::vector<Segment>& segments() const { return segs_; }

  /// From cycle edge `cycle` on (at least the last segment's start), the clock runs at `mhz`.
  /// Returns false, changing nothing, when that is already the current frequency.
  bool change(uint64_t cycle, double mhz);

  static uint64_t period_of(double mhz);
  /// The frequencies in order, for reports: "50 MHz at reset, 100 MHz from 1234.567 us".
  std::string describe() const;

 private:
  const Segment& segment_of_cycle(uint64_t cycle) const;
  const Segment& segment_of_ps(uint64_t ps) const;
  std::vector<Segment> segs_;
};

}  // namespace gap8::soc
