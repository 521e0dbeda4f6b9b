#include "sim/soc/domain_clock.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gap8::soc {

uint64_t DomainClock::period_of(double mhz) {
  if (!(mhz > 0)) throw std::invalid_argument("clock frequencies must be positive");
  uint64_t p = static_cast<uint64_t>(std::llround(1e6 / mhz));
  if (p == 0) throw std::invalid_argument("clock frequencies must be below 2 THz");
  return p;
}

DomainClock::DomainClock(double mhz) { segs_.push_back({0, 0, period_of(mhz), mhz}); }

// The last segment answers almost every lookup (the run goes forwards); the others are searched
// from the back.
const DomainClock::Segment& DomainClock::segment_of_cycle(uint64_t cycle) const {
  size_t i = segs_.size() - 1;
  while (i > 0 && segs_[i].cycle > cycle) --i;
  return segs_[i];
}

const DomainClock::Segment& DomainClock::segment_of_ps(uint64_t ps) const {
  size_t i = segs_.size() - 1;
  while (i > 0 && segs_[i].ps > ps) --i;
  return segs_[i];
}

uint64_t DomainClock::ps(uint64_t cycle) const {
  const Segment& s = segment_of_cycle(cycle);
  unsigned __int128 t = static_cast<unsigned __int128>(cycle - s.cycle) * s.period_ps + s.ps;
  return t > UINT64_MAX ? UINT64_MAX : static_cast<uint64_t>(t);
}

uint64_t DomainClock::cycles_floor(uint64_t ps) const {
  const Segment& s = segment_of_ps(ps);
  return s.cycle + (ps - s.ps) / s.period_ps;
}

uint64_t DomainClock::cycles_ceil(uint64_t ps) const {
  const Segment& s = segment_of_ps(ps);
  uint64_t d = ps - s.ps;
  return s.cycle + d / s.period_ps + (d % s.period_ps != 0);
}

double DomainClock::energy_cycles(uint64_t ps) const {
  double n = 0;
  for (size_t i = 0; i < segs_.size() && segs_[i].ps < ps; ++i) {
    uint64_t end = i + 1 < segs_.size() ? std::min(ps, segs_[i + 1].ps) : ps;
    n += static_cast<double>(end - segs_[i].ps) * 1e-12 * segs_[i].mhz * 1e6;
  }
  return n;
}

std::string DomainClock::describe() const {
  std::string s = fmt::format("{} MHz at reset", segs_.front().mhz);
  for (size_t i = 1; i < segs_.size(); ++i)
    s += fmt::format(", {} MHz from {:.3f} us", segs_[i].mhz, static_cast<double>(segs_[i].ps) * 1e-6);
  return s;
}

bool DomainClock::change(uint64_t cycle, double mhz) {
  uint64_t period = period_of(mhz);
  Segment& last = segs_.back();
  if (mhz == last.mhz) return false;
  if (cycle < last.cycle) cycle = last.cycle;
  uint64_t at = ps(cycle);
  if (cycle == last.cycle) {
    // No cycle of the last segment has elapsed: it is replaced (or merged with the one before).
    if (segs_.size() > 1 && segs_[segs_.size() - 2].mhz == mhz) {
      segs_.pop_back();
    } else {
      last.period_ps = period;
      last.mhz = mhz;
    }
    return true;
  }
  segs_.push_back({cycle, at, period, mhz});
  return true;
}

}  // namespace gap8::soc
