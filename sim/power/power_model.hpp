// The activity-based power model of GAP8 (gap8sim's own, in the form of GVSoC's power engine).
//
// Per domain: P = on * Pleak,ref * (V/Vref)^alpha + clocked * Ebg,ref * (V/Vref)^2 * f
//                 + sum over events of n_e * E_e,ref * (V/Vref)^2 / dt,
// so a domain's background energy is Ebg,ref * (V/Vref)^2 per clock cycle: the model counts the
// domain's clock cycles (the integral of f over the interval, Activity::soc_clocks / cl_clocks),
// which stays right when the program changes a clock mid-run (an FLL, sim/soc/fll.hpp); the
// voltage stays the operating point's.
// with the chip's dynamic energies multiplied by one calibration factor (PowerParams::dynamic_scale,
// fitted by tools/power/fit.py). Domains: the SoC (FC, L2, micro-DMA), the cluster (cores by activity
// class, TCDM, icache refills, DMA; powered and clocked from its first core start), the HyperRAM
// (standby plus power while the HyperBus moves RAM data, at its own 1.8 V) and an optional camera.
//
// Activity comes only from counters the simulator keeps (Activity::read): core statistics, TCDM
// bank counts, L2 window counts, icache and DMA statistics. The model is linear in the counters and
// in time, so the energy of a run equals the sum of the energies of any split of it into bins: the
// waveform integrates to the reported energy by construction (and the tests check it).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sim/power/power_params.hpp"

namespace gap8::soc {
class Gap8Soc;
}

namespace gap8::power {

/// Counter totals since reset as of a time. Differences of two samples are a bin's activity.
struct Activity {
  uint64_t t_ps = 0;
  // SoC domain
  uint64_t fc_insns = 0, fc_macs = 0, fc_stalls = 0, fc_tcdm = 0, fc_refills = 0;
  uint64_t l2_accesses = 0;   ///< data accesses of the FC and the cluster cores to L2
  uint64_t udma_bytes = 0;    ///< all micro-DMA bytes (L2 side)
  double soc_clocks = 0;      ///< SoC clock cycles since reset (integral of the SoC frequency)
  // Cluster domain
  uint64_t cl_on_ps = 0;      ///< time the cluster has been powered
  double cl_clocks = 0;       ///< cluster clock cycles while powered (integral of its frequency)
  uint64_t cl_insns = 0, cl_macs = 0, cl_stalls = 0;
  uint64_t tcdm_accesses = 0; ///< core accesses to the 16 banks
  uint64_t cl_refills = 0;    ///< cluster icache misses (line refills from L2)
  uint64_t dma_bytes = 0;     ///< cluster DMA bytes moved
  // HyperRAM / HyperFlash
  uint64_t hyperram_bytes = 0, hyperram_busy_ps = 0, hyperflash_bytes = 0;

  /// Reads the counters of soc at time t_ps (the run loop's sample time or the end of the run).
  static Activity read(soc::Gap8Soc& soc, uint64_t t_ps);
  /// read() in three parts, each read once into an Activity that starts empty: the counters the
  /// FC's runs move, those the cluster's runs move (each read when its domain passes a sample time,
  /// Gap8Soc::set_sampler), and those that follow from the time itself (the clocks, the micro-DMA).
  void read_fc_part(soc::Gap8Soc& soc);
  void read_cluster_part(soc::Gap8Soc& soc);
  void read_time_part(soc::Gap8Soc& soc, uint64_t t_ps);
  Activity operator-(const Activity& o) const;
};

enum Domain : unsigned { kSoc, kCluster, kDram, kCamera, kDomains };
inline constexpr std::array<const char*, kDomains> kDomainNames = {"soc", "cluster", "dram", "camera"};

/// Energy of an interval, in joules, per domain and by component.
struct Energy {
  std::array<double, kDomains> domain{};
  // components (J)
  double soc_leakage = 0, soc_background = 0, fc_core = 0, l2 = 0, udma = 0;
  double cl_leakage = 0, cl_background = 0, cl_cores = 0, tcdm = 0, cl_icache = 0, dma = 0;
  double dram_standby = 0, dram_active = 0;
  double chip() const { return domain[kSoc] + domain[kCluster]; }  ///< the GAP8 chip
  double total() const { return chip() + domain[kDram] + domain[kCamera]; }
  Energy& operator+=(const Energy& o);
};

/// The clocks at reset and the voltage (a program may change the clocks: Activity counts cycles).
struct OperatingPoint {
  double fc_mhz = 50, cl_mhz = 100, vdd = 1.0;
  std::string name;  ///< the preset's name, "" for free values
};

class PowerModel {
 public:
  PowerModel(PowerParams params, OperatingPoint op) : p_(std::move(params)), op_(std::move(op)) {}
  /// The energy of the activity a (a difference of two samples, or a run's totals).
  Energy energy(const Activity& a) const;
  const PowerParams& params() const { return p_; }
  const OperatingPoint& op() const { return op_; }

 private:
  PowerParams p_;
  OperatingPoint op_;
};

}  // namespace gap8::power
