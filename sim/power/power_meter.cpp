#include "sim/power/power_meter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <tuple>

#include "sim/power/operating_point.hpp"
#include "sim/profile/frames.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::power {

PowerMeter::PowerMeter(soc::Gap8Soc& soc, PowerModel model, uint64_t bin_ps)
    : soc_(soc),
      model_(std::move(model)),
      bin_ps_(bin_ps) {}

void PowerMeter::attach() {
  start_ = last_ = end_ = Activity::read(soc_, 0);
  if (bin_ps_ != 0)
    soc_.set_sampler(bin_ps_, [this](uint64_t t, soc::Gap8Soc::SamplePart part) { sample(t, part); });
  next_ = soc_.region_device().listener();
  soc_.region_device().set_listener(this);
}

void PowerMeter::sample(uint64_t t_ps, soc::Gap8Soc::SamplePart part) {
  using Part = soc::Gap8Soc::SamplePart;
  if (part == Part::kAll) {
    close_bin(t_ps);
    return;
  }
  // Each domain gives its parts in time order: a time not pending yet comes after all that are.
  // (At most the bins of the FC's lead over the cluster, one sync quantum, are pending.)
  auto it = std::find_if(pending_.begin(), pending_.end(), [&](const Pending& q) { return q.t_ps == t_ps; });
  Pending* p = it != pending_.end() ? &*it : &pending_.emplace_back(Pending{t_ps, false, false, Activity{}});
  bool& done = part == Part::kFc ? p->fc : p->cluster;
  if (done) return;  // (each part is read once: the reads add up counters)
  done = true;
  if (part == Part::kFc)
    p->a.read_fc_part(soc_);
  else
    p->a.read_cluster_part(soc_);
}

void PowerMeter::close_bin(uint64_t t_ps) {
  Pending p{t_ps, false, false, Activity{}};
  while (!pending_.empty() && pending_.front().t_ps <= t_ps) {  // (earlier ones: never, bins close in order)
    if (pending_.front().t_ps == t_ps) p = pending_.front();
    pending_.pop_front();
  }
  if (!p.fc) p.a.read_fc_part(soc_);
  if (!p.cluster) p.a.read_cluster_part(soc_);
  p.a.read_time_part(soc_, t_ps);
  Energy e = model_.energy(p.a - last_);
  bins_.push_back({last_.t_ps, t_ps, e.domain});
  last_ = p.a;
}

uint64_t PowerMeter::end_time_ps() {
  return std::max(soc_.fc_clock().ps(soc_.fc().cycle()), soc_.cl_clock().ps(soc_.cluster().now()));
}

void PowerMeter::finish() {
  uint64_t t = end_time_ps();
  if (bin_ps_ != 0 && t > last_.t_ps) close_bin(t);
  end_ = Activity::read(soc_, std::max(t, last_.t_ps));
  for (auto& [core, stack] : stacks_)
    for (const Open& o : stack)
      warnings_.push_back(fmt::format("power: region '{}' was never ended; its energy is not counted", o.name));
  soc_.set_sampler(0, {});
  if (!clock_changes().empty()) {
    const PowerParams& p = model_.params();
    double vdd = model_.op().vdd;
    warnings_.push_back(fmt::format("power: the program changed the clocks ({}); the clocked energy follows each "
                                    "frequency over its time, at the operating point's VDD {:.2f} V (the FLL "
                                    "does not change the voltage)",
                                    clock_changes(), vdd));
    for (auto [what, clk, fmax] : {std::tuple{"FC", &soc_.fc_clock(), fmax_fc_mhz(p, vdd)},
                                   std::tuple{"cluster", &soc_.cl_clock(), fmax_cl_mhz(p, vdd)}})
      for (size_t i = 1; i < clk->segments().size(); ++i)  // the reset clocks are the operating point's
        if (const soc::DomainClock::Segment& s = clk->segments()[i]; s.mhz > fmax + 1e-9)
          warnings_.push_back(fmt::format("power: the program set the {} clock to {} MHz, above the published "
                                          "maximum {:.1f} MHz at {} V (GAP SDK DVFS law)",
                                          what, s.mhz, fmax, vdd));
  }
}

std::string PowerMeter::clock_changes() const { return soc_.clock_changes(); }

PowerMeter::Window PowerMeter::frame_window() const {
  Window w;
  w.name = "frames";
  w.found = frame_count_ != 0;
  w.frames = frame_begins_ > 1 ? frame_begins_ - 1 : frame_count_;
  if (w.found) {
    const Activity& end = frame_begins_ > 1 ? frame_last_begin_ : frame_first_end_;
    w.seconds = static_cast<double>(end.t_ps - frame_first_.t_ps) * 1e-12;
    w.energy = model_.energy(end - frame_first_);
  } else {
    w.energy = total();
    w.seconds = seconds();
  }
  return w;
}

PowerMeter::Window PowerMeter::window() const {
  if (window_name_ == "frames" || (!window_chosen_ && frame_count_ != 0)) return frame_window();
  Window w;
  w.name = window_name_;
  int first_core = INT_MAX;
  for (const Region& r : regions_)
    if (r.depth == 0 && r.calls != 0) first_core = std::min(first_core, r.core);
  if (window_name_ != "run") {
    for (const Region& r : regions_)
      if (window_name_ == "regions" ? (r.depth == 0 && r.core == first_core && r.calls != 0)
                                    : (r.name == window_name_ && r.calls != 0)) {
        w.found = true;
        w.energy += r.energy;
        w.seconds += static_cast<double>(r.ps) * 1e-12;
      }
  }
  if (!w.found) {
    w.energy = total();
    w.seconds = seconds();
  }
  return w;
}

uint64_t PowerMeter::core_time_ps(int core_index) {
  if (core_index <= 0) return soc_.fc_clock().ps(soc_.fc().cycle());
  return soc_.cl_clock().ps(soc_.cluster().core(static_cast<unsigned>(core_index - 1)).cycle());
}

void PowerMeter::region_begin(int core_index, const std::string& name, uint64_t macs) {
  std::vector<Open>& stack = stacks_[core_index];
  auto key = std::make_pair(core_index, name);
  auto it = region_index_.find(key);
  if (it == region_index_.end()) {
    it = region_index_.emplace(key, regions_.size()).first;
    Region r;
    r.name = name;
    r.core = core_index;
    r.depth = static_cast<unsigned>(stack.size());
    regions_.push_back(r);
  }
  uint64_t t = core_time_ps(core_index);
  stack.push_back({name, it->second, t, Activity::read(soc_, t)});
  if (name == profile::FrameLoop::kRegion && stack.size() == 1 && (frame_core_ < 0 || frame_core_ == core_index)) {
    frame_core_ = core_index;
    (frame_begins_++ == 0 ? frame_first_ : frame_last_begin_) = stack.back().at;
  }

  if (next_ != nullptr) next_->region_begin(core_index, name, macs);
}

void PowerMeter::region_end(int core_index, const std::string& name) {
  std::vector<Open>& stack = stacks_[core_index];
  if (!stack.empty() && stack.back().name == name) {
    const Open& o = stack.back();
    uint64_t t = core_time_ps(core_index);
    Region& r = regions_[o.region];
    ++r.calls;
    r.ps += t - o.t0_ps;
    Activity now = Activity::read(soc_, t);
    r.energy += model_.energy(now - o.at);
    if (name == profile::FrameLoop::kRegion && stack.size() == 1 && core_index == frame_core_ && frame_count_++ == 0)
      frame_first_end_ = now;
    intervals_.push_back({name, core_index, static_cast<unsigned>(stack.size() - 1), o.t0_ps, t});
    stack.pop_back();
  }
  if (next_ != nullptr) next_->region_end(core_index, name);
}

}  // namespace gap8::power
