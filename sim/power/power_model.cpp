#include "sim/power/power_model.hpp"

#include <algorithm>
#include <cmath>

#include "sim/soc/gap8_soc.hpp"

namespace gap8::power {

namespace {
void add_core(const sim::CoreStats& s, uint64_t& insns, uint64_t& macs, uint64_t& stalls) {
  insns += s.instructions;
  macs += s.mac_insns;
  stalls += s.cycles() - s.instructions - s.sleep;  // every awake cycle without an issue
}
}  // namespace

void Activity::read_fc_part(soc::Gap8Soc& soc) {
  const sim::CoreStats& fs = soc.fc().stats();
  add_core(fs, fc_insns, fc_macs, fc_stalls);
  const uint64_t fc_l2 = soc.l2_accesses_fc(), fc_ldst = fs.loads + fs.stores;
  l2_accesses += fc_l2;
  fc_tcdm = fc_ldst > fc_l2 ? fc_ldst - fc_l2 : 0;  // FC TCDM (and peripheral) accesses
  fc_refills = soc.fc_icache_stats().misses;
}

void Activity::read_cluster_part(soc::Gap8Soc& soc) {
  cluster::Cluster& cl = soc.cluster();
  l2_accesses += soc.l2_accesses_cluster();
  for (unsigned c = 0; c < cl.cores(); ++c) {
    add_core(cl.core(c).stats(), cl_insns, cl_macs, cl_stalls);
    for (unsigned b = 0; b < cluster::TcdmInterconnect::kBanks; ++b) tcdm_accesses += cl.bank_accesses(c, b);
  }
  cl_refills = cl.icache().stats().misses;
  dma_bytes = cl.dma().stats().bytes_moved;
}

void Activity::read_time_part(soc::Gap8Soc& soc, uint64_t t) {
  t_ps = t;
  dma::Udma::Stats u = soc.udma().activity(t);
  udma_bytes = u.hyperram_bytes + u.hyperflash_bytes + u.other_bytes;
  hyperram_bytes = u.hyperram_bytes;
  hyperram_busy_ps = u.hyperram_busy_ps;
  hyperflash_bytes = u.hyperflash_bytes;
  soc_clocks = soc.fc_clock().energy_cycles(t);
  const uint64_t since = soc.cluster().powered_since();
  if (since != UINT64_MAX) {
    const uint64_t on_ps = soc.cl_clock().ps(since);
    cl_on_ps = t > on_ps ? t - on_ps : 0;
    if (t > on_ps) cl_clocks = soc.cl_clock().energy_cycles(t) - soc.cl_clock().energy_cycles(on_ps);
  }
}

Activity Activity::read(soc::Gap8Soc& soc, uint64_t t_ps) {
  Activity a;
  a.read_fc_part(soc);
  a.read_cluster_part(soc);
  a.read_time_part(soc, t_ps);
  return a;
}

// Saturating: a region's end sample can see another domain's counter a quantum earlier than its
// begin did (never for bins, whose samples are in time order); a negative count is never energy.
Activity Activity::operator-(const Activity& o) const {
  auto sub = [](uint64_t a, uint64_t b) { return a > b ? a - b : 0; };
  Activity d;
  d.t_ps = sub(t_ps, o.t_ps);
  d.fc_insns = sub(fc_insns, o.fc_insns);
  d.fc_macs = sub(fc_macs, o.fc_macs);
  d.fc_stalls = sub(fc_stalls, o.fc_stalls);
  d.fc_tcdm = sub(fc_tcdm, o.fc_tcdm);
  d.fc_refills = sub(fc_refills, o.fc_refills);
  d.l2_accesses = sub(l2_accesses, o.l2_accesses);
  d.udma_bytes = sub(udma_bytes, o.udma_bytes);
  d.soc_clocks = std::max(0.0, soc_clocks - o.soc_clocks);
  d.cl_clocks = std::max(0.0, cl_clocks - o.cl_clocks);
  d.cl_on_ps = sub(cl_on_ps, o.cl_on_ps);
  d.cl_insns = sub(cl_insns, o.cl_insns);
  d.cl_macs = sub(cl_macs, o.cl_macs);
  d.cl_stalls = sub(cl_stalls, o.cl_stalls);
  d.tcdm_accesses = sub(tcdm_accesses, o.tcdm_accesses);
  d.cl_refills = sub(cl_refills, o.cl_refills);
  d.dma_bytes = sub(dma_bytes, o.dma_bytes);
  d.hyperram_bytes = sub(hyperram_bytes, o.hyperram_bytes);
  d.hyperram_busy_ps = sub(hyperram_busy_ps, o.hyperram_busy_ps);
  d.hyperflash_bytes = sub(hyperflash_bytes, o.hyperflash_bytes);
  return d;
}

Energy& Energy::operator+=(const Energy& o) {
  for (unsigned d = 0; d < kDomains; ++d) domain[d] += o.domain[d];
  soc_leakage += o.soc_leakage;
  soc_background += o.soc_background;
  fc_core += o.fc_core;
  l2 += o.l2;
  udma += o.udma;
  cl_leakage += o.cl_leakage;
  cl_background += o.cl_background;
  cl_cores += o.cl_cores;
  tcdm += o.tcdm;
  cl_icache += o.cl_icache;
  dma += o.dma;
  dram_standby += o.dram_standby;
  dram_active += o.dram_active;
  return *this;
}

Energy PowerModel::energy(const Activity& a) const {
  const PowerParams& p = p_;
  constexpr double kPj = 1e-12, kMw = 1e-3;
  const double t_s = static_cast<double>(a.t_ps) * 1e-12, on_s = static_cast<double>(a.cl_on_ps) * 1e-12;
  // op_.fc_mhz / cl_mhz are the clocks at reset; the clocked energy counts the cycles the domains
  // actually ran (a.soc_clocks, a.cl_clocks), at whatever frequency the program set.
  const double vr = op_.vdd / p.vref;
  const double dyn = p.dynamic_scale * vr * vr * kPj;  // J per reference pJ
  const double leak = std::pow(vr, p.leakage_alpha) * kMw;
  auto n = [](uint64_t v) { return static_cast<double>(v); };
  Energy e;
  e.soc_leakage = p.soc_leakage_mw * leak * t_s;
  e.soc_background = p.soc_background_pj * dyn * a.soc_clocks;
  e.fc_core = dyn * (n(a.fc_insns) * p.fc.instruction + n(a.fc_macs) * p.fc.mac + n(a.fc_stalls) * p.fc.stall +
                     n(a.fc_tcdm) * p.fc_tcdm_access_pj + n(a.fc_refills) * p.fc_icache_refill_pj);
  e.l2 = dyn * n(a.l2_accesses) * p.l2_access_pj;
  e.udma = dyn * n(a.udma_bytes) * p.udma_byte_pj;
  e.cl_leakage = p.cl_leakage_mw * leak * on_s;
  e.cl_background = p.cl_background_pj * dyn * a.cl_clocks;
  e.cl_cores = dyn * (n(a.cl_insns) * p.cl.instruction + n(a.cl_macs) * p.cl.mac + n(a.cl_stalls) * p.cl.stall);
  e.tcdm = dyn * n(a.tcdm_accesses) * p.tcdm_access_pj;
  e.cl_icache = dyn * n(a.cl_refills) * p.cl_icache_refill_pj;
  e.dma = dyn * n(a.dma_bytes) * p.dma_byte_pj;
  e.dram_standby = p.dram_standby_mw * kMw * t_s;
  e.dram_active = p.dram_busy_mw * kMw * n(a.hyperram_busy_ps) * 1e-12 + p.dram_byte_pj * kPj * n(a.hyperram_bytes);
  e.domain[kSoc] = e.soc_leakage + e.soc_background + e.fc_core + e.l2 + e.udma;
  e.domain[kCluster] = e.cl_leakage + e.cl_background + e.cl_cores + e.tcdm + e.cl_icache + e.dma;
  e.domain[kDram] = e.dram_standby + e.dram_active;
  e.domain[kCamera] = p.camera_enabled ? p.camera_mw * kMw * t_s : 0.0;
  return e;
}

}  // namespace gap8::power
