// The power meter of one run: reads the model's counters at the start, at every waveform bin
// boundary (Gap8Soc::set_sampler) and at every region marker, and turns the differences into
// energy with the PowerModel.
//
// Resolution, honestly: a bin's counters are read on the way, without changing the domains' run
// targets (Gap8Soc::set_sampler), so the simulation is the one without a waveform: the FC's when
// it reaches the bin's end (within one instruction), the cluster's in front of its scheduler's
// first round at or after it (each core then stands at its next data access, a few tens of cycles
// at most past it). A region's counters are read at the marking core's time; the other clock
// domain is then within one sync quantum (1 us) of it, as for the profiler's regions. Energy is
// exact in total: bins and the run's total are differences of the same counters.
#pragma once

#include <array>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "sim/power/power_model.hpp"
#include "sim/profile/region_device.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::power {

class PowerMeter final : public profile::RegionListener {
 public:
  /// bin_ps: waveform bin width, 0 for none.
  PowerMeter(soc::Gap8Soc& soc, PowerModel model, uint64_t bin_ps);
  PowerMeter(const PowerMeter&) = delete;
  PowerMeter& operator=(const PowerMeter&) = delete;

  /// Before the run: takes the start sample, installs the sampler, listens to the region markers
  /// (forwarding them to the listener already there, the profiler).
  void attach();
  /// After the run: the last sample at the end of simulated time.
  void finish();

  const PowerModel& model() const { return model_; }
  double seconds() const { return static_cast<double>(end_.t_ps - start_.t_ps) * 1e-12; }
  Energy total() const { return model_.energy(end_ - start_); }
  const Activity& activity_start() const { return start_; }
  const Activity& activity_end() const { return end_; }
  uint64_t bin_ps() const { return bin_ps_; }

  struct Bin {
    uint64_t t0_ps, t1_ps;
    std::array<double, kDomains> joules;
  };
  const std::vector<Bin>& bins() const { return bins_; }

  /// A region over all its executions (first-entry order).
  struct Region {
    std::string name;
    int core = 0;
    unsigned depth = 0;
    uint64_t calls = 0;
    uint64_t ps = 0;  ///< inclusive time summed over calls
    Energy energy;
  };
  const std::vector<Region>& regions() const { return regions_; }
  /// Every execution of a region, for the waveforms' markers.
  struct Interval {
    std::string name;
    int core = 0;
    unsigned depth = 0;
    uint64_t t0_ps = 0, t1_ps = 0;
  };
  const std::vector<Interval>& intervals() const { return intervals_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// When the program changed a clock (an FLL): the frequencies over time, "" otherwise. The
  /// clocked energy is integrated over them (PowerModel); the voltage stays the operating point's.
  std::string clock_changes() const;

  /// The measurement window the headline figures cover, as a scope's trigger would: "run" (the
  /// whole run), "regions" (the top-level regions of the first core that marks any: for
  /// PULP-Dronet the 15 layers, without the checksums between them), "frames" (the frame loop's
  /// steady state: from the first top-level "frame" region's begin to the last one's begin, its
  /// frames - 1 periods; one frame's region if there is one, sim/profile/frames.hpp)
  /// or a region's name (the sum of its executions). Set before the run; chosen = false (the
  /// default "run" not asked for) lets a program that marks frames have the frame loop instead.
  void set_window(std::string w, bool chosen = true) {
    window_name_ = std::move(w);
    window_chosen_ = chosen;
  }
  struct Window {
    std::string name;
    double seconds = 0;
    Energy energy;
    bool found = false;   ///< false: the program never marked it (the figures are the run's)
    unsigned frames = 0;  ///< the frame loop: the periods it covers (0 for the other windows)
  };
  Window window() const;
  /// The frame loop's window, whatever the headline one (found = false if no frame was marked).
  Window frame_window() const;

  void region_begin(int core_index, const std::string& name, uint64_t macs) override;
  void region_end(int core_index, const std::string& name) override;

 private:
  /// A sample time's part (Gap8Soc::set_sampler): the FC's and the cluster's counters as each
  /// domain passes it; the whole sample, its bin, once both have.
  void sample(uint64_t t_ps, soc::Gap8Soc::SamplePart part);
  /// The bin from the last sample to t_ps, its parts read now where not read before.
  void close_bin(uint64_t t_ps);
  uint64_t core_time_ps(int core_index);
  uint64_t end_time_ps();

  soc::Gap8Soc& soc_;
  PowerModel model_;
  uint64_t bin_ps_;
  Activity start_, end_, last_;
  std::vector<Bin> bins_;
  struct Pending {  ///< a sample time some domain has passed, with the parts read so far
    uint64_t t_ps;
    bool fc = false, cluster = false;
    Activity a;
  };
  std::deque<Pending> pending_;  ///< in time order
  struct Open {
    std::string name;
    size_t region;
    uint64_t t0_ps;
    Activity at;
  };
  std::map<int, std::vector<Open>> stacks_;
  std::vector<Region> regions_;
  std::map<std::pair<int, std::string>, size_t> region_index_;
  std::vector<Interval> intervals_;
  std::vector<std::string> warnings_;
  profile::RegionListener* next_ = nullptr;
  std::string window_name_ = "run";
  bool window_chosen_ = true;
  /// The frame loop: the core that marks it, its frames, the activity at the first begin, at the
  /// last begin and at the first end (the window of a single frame).
  int frame_core_ = -1;
  unsigned frame_count_ = 0, frame_begins_ = 0;
  Activity frame_first_, frame_last_begin_, frame_first_end_;

};

}  // namespace gap8::power
