#include "sim/power/power_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <map>
#include <set>

#include "sim/power/decimal.hpp"
#include "sim/power/operating_point.hpp"
#include "sim/profile/html_report.hpp"
#include "sim/version.hpp"

namespace gap8::power {

using profile::Json;
using profile::xml_escape;

namespace {

double mw(double joules, double seconds) { return seconds > 0 ? joules / seconds * 1e3 : 0.0; }

std::vector<Domain> shown_domains(const PowerMeter& m) {
  std::vector<Domain> d = {kSoc, kCluster, kDram};
  if (m.model().params().camera_enabled) d.push_back(kCamera);
  return d;
}

const char* domain_label(Domain d) {
  switch (d) {
    case kSoc: return "SoC (FC, L2, uDMA)";
    case kCluster: return "cluster";
    case kDram: return "HyperRAM";
    default: return "camera";
  }
}

/// The silicon figure for this operating point, if the model has one (0: none).
/// A window's per-frame and nano-drone figures, for the table and the JSON alike.
struct FrameFigures {
  double energy_per_frame_mj, frames_per_s, frames_per_j, drone_mw, share_percent;
};
FrameFigures frame_figures(const Energy& e, double t, unsigned frames, const PowerParams& p) {
  FrameFigures f{};
  f.energy_per_frame_mj = e.total() * 1e3 / frames;
  f.frames_per_s = t > 0 ? frames / t : 0.0;
  f.frames_per_j = e.total() > 0 ? frames / e.total() : 0.0;
  f.drone_mw = p.drone_motors_mw + p.drone_electronics_mw + mw(e.total(), t);
  f.share_percent = f.drone_mw > 0 ? mw(e.total(), t) / f.drone_mw * 100 : 0.0;
  return f;
}

double silicon_chip_mw(const PowerMeter& m, bool& fitted) {
  const OperatingPoint& op = m.model().op();
  const PowerParams& p = m.model().params();
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-6; };
  fitted = false;
  if (near(op.fc_mhz, 50) && near(op.cl_mhz, 100) && near(op.vdd, 1.0)) {
    fitted = true;
    return p.target_soc_mw;
  }
  if (near(op.fc_mhz, 250) && near(op.cl_mhz, 175) && near(op.vdd, 1.2)) return p.check_soc_mw;
  return 0;
}

/// The top-level region active at each time of an increasing sequence (the lowest core index wins),
/// or "": per core its top-level executions in time order (a core's top-level regions follow each
/// other), each with a cursor that only moves forward.
class RegionAt {
 public:
  explicit RegionAt(const PowerMeter& m) {
    for (const auto& iv : m.intervals()) {
      if (iv.depth != 0) continue;
      if (static_cast<size_t>(iv.core) >= cores_.size()) cores_.resize(static_cast<size_t>(iv.core) + 1);
      cores_[static_cast<size_t>(iv.core)].list.push_back(&iv);
    }
    for (Track& c : cores_)
      std::stable_sort(c.list.begin(), c.list.end(), [](auto* a, auto* b) { return a->t0_ps < b->t0_ps; });
  }
  /// t no earlier than at the call before.
  const std::string& operator()(uint64_t t) {
    for (Track& c : cores_) {
      while (c.next < c.list.size() && c.list[c.next]->t1_ps <= t) ++c.next;
      if (c.next < c.list.size() && c.list[c.next]->t0_ps <= t) return c.list[c.next]->name;
    }
    return none_;
  }

 private:
  struct Track {
    std::vector<const PowerMeter::Interval*> list;
    size_t next = 0;
  };
  std::vector<Track> cores_;
  const std::string none_;
};

std::string vcd_id(size_t i) {
  std::string s;
  do {
    s += static_cast<char>('!' + i % 94);
    i /= 94;
  } while (i != 0);
  return s;
}

/// The waveform as plotted (the HTML page, the JSON report's power.waveform): at most kMaxPoints
/// bins, adjacent bins merged by energy (each merged bin's average is exact); group: bins per point.
std::vector<PowerMeter::Bin> plotted_bins(const PowerMeter& m, size_t& group) {
  constexpr size_t kMaxPoints = 2000;
  const auto& bins = m.bins();
  group = std::max<size_t>(1, (bins.size() + kMaxPoints - 1) / kMaxPoints);
  std::vector<PowerMeter::Bin> plot;
  for (size_t i = 0; i < bins.size(); i += group) {
    PowerMeter::Bin b = bins[i];
    for (size_t k = i + 1; k < std::min(bins.size(), i + group); ++k) {
      b.t1_ps = bins[k].t1_ps;
      for (unsigned d = 0; d < kDomains; ++d) b.joules[d] += bins[k].joules[d];
    }
    plot.push_back(b);
  }
  return plot;
}

/// power.waveform: the plotted bins, average mW per domain (bins of bin_us, the last one up to end_us).
Json waveform_json(const PowerMeter& m) {
  size_t group = 1;
  const std::vector<PowerMeter::Bin> plot = plotted_bins(m, group);
  Json w = Json::object();
  w["start_us"] = static_cast<double>(plot.front().t0_ps) * 1e-6;
  w["end_us"] = static_cast<double>(plot.back().t1_ps) * 1e-6;
  w["bin_us"] = static_cast<double>(m.bin_ps() * group) * 1e-6;
  w["points"] = plot.size();
  Json doms = Json::object();
  for (Domain d : shown_domains(m)) {
    Json v = Json::array();
    for (const auto& b : plot) v.push_back(mw(b.joules[d], static_cast<double>(b.t1_ps - b.t0_ps) * 1e-12));
    doms[kDomainNames[d]] = std::move(v);
  }
  w["mw"] = std::move(doms);
  return w;
}

std::string sanitize(const std::string& n) {
  std::string s;
  for (char c : n) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  return s.empty() ? "region" : s;
}


}  // namespace

std::string power_table(const PowerMeter& m, const PowerSummaryOptions& o) {
  const PowerModel& model = m.model();
  const OperatingPoint& op = model.op();
  const PowerParams& p = model.params();
  const PowerMeter::Window win = m.window();
  Energy e = win.energy;
  double t = win.seconds;
  unsigned frames = o.frames != 0 ? o.frames : std::max(1u, win.frames);
  std::string s = "--- power (activity model, parameters " + p.path + ") ---\n";
  s += fmt::format("operating point  {}FC {} MHz, cluster {} MHz, VDD {:.2f} V (fmax at this VDD: FC {:.0f}, cluster {:.0f} MHz)\n",
                   op.name.empty() ? "" : op.name + ": ", op.fc_mhz, op.cl_mhz, op.vdd, fmax_fc_mhz(p, op.vdd),
                   fmax_cl_mhz(p, op.vdd));
  if (std::string c = m.clock_changes(); !c.empty())
    s += fmt::format("clocks           changed by the program: {} (clocked energy integrated over them)\n", c);
  if (win.name == "run") {
    s += fmt::format("window           the whole run: {:.3f} ms, {} frame{}\n", t * 1e3, frames, frames == 1 ? "" : "s");
  } else {
    Energy all = m.total();
    s += fmt::format("window           {}: {:.3f} ms, {} frame{} (whole run: {:.3f} ms, GAP8 chip {:.3f} mW, total {:.3f} mW, {:.5f} mJ)\n",
                     !win.found           ? "'" + win.name + "' never marked: the whole run"
                     : win.name == "regions" ? std::string("the top-level regions")
                     : win.name == "frames"  ? std::string("the frame loop (first 'frame' begin to last end)")
                                             : "region " + win.name,
                     t * 1e3, frames, frames == 1 ? "" : "s", m.seconds() * 1e3, mw(all.chip(), m.seconds()),
                     mw(all.total(), m.seconds()), all.total() * 1e3);
  }
  s += fmt::format("{:<22} {:>10} {:>12}\n", "domain", "avg mW", "energy mJ");
  for (Domain d : shown_domains(m))
    s += fmt::format("{:<22} {:>10.3f} {:>12.5f}\n", domain_label(d), mw(e.domain[d], t), e.domain[d] * 1e3);
  s += fmt::format("{:<22} {:>10.3f} {:>12.5f}   (SoC + cluster: what the paper's 'SoC power' measures)\n", "GAP8 chip",
                   mw(e.chip(), t), e.chip() * 1e3);
  s += fmt::format("{:<22} {:>10.3f} {:>12.5f}\n", "total (AI-deck)", mw(e.total(), t), e.total() * 1e3);
  s += fmt::format("components mW      SoC: leakage {:.3f}, background {:.3f}, FC core {:.3f}, L2 {:.3f}, uDMA {:.3f}\n",
                   mw(e.soc_leakage, t), mw(e.soc_background, t), mw(e.fc_core, t), mw(e.l2, t), mw(e.udma, t));
  s += fmt::format("                   cluster: leakage {:.3f}, background {:.3f}, cores {:.3f}, TCDM {:.3f}, icache {:.3f}, DMA {:.3f}\n",
                   mw(e.cl_leakage, t), mw(e.cl_background, t), mw(e.cl_cores, t), mw(e.tcdm, t), mw(e.cl_icache, t),
                   mw(e.dma, t));
  s += fmt::format("                   HyperRAM: standby {:.3f}, active {:.3f}\n", mw(e.dram_standby, t), mw(e.dram_active, t));
  const FrameFigures f = frame_figures(e, t, frames, p);
  s += fmt::format("per frame        {:.4f} mJ, {:.2f} frames/s, {:.1f} frames/J\n", f.energy_per_frame_mj,
                   f.frames_per_s, f.frames_per_j);
  s += fmt::format("nano-drone       AI-deck {:.2f}% of {:.0f} mW (motors {:.0f} mW, rest of the electronics {:.0f} mW)\n",
                   f.share_percent, f.drone_mw, p.drone_motors_mw, p.drone_electronics_mw);
  bool fitted = false;
  double si = silicon_chip_mw(m, fitted);
  if (si > 0 && win.found && win.name != "run" && win.name != "frames")  // the silicon figure is one inference
    s += fmt::format("silicon          GAP8 chip {:.1f} mW measured (PULP-Dronet V2, NEMO/DORY); model {:.1f} mW, {:+.1f}% ({})\n", si,
                     mw(e.chip(), t), (mw(e.chip(), t) / si - 1) * 100,
                     fitted ? "the calibration point: fitted on PULP-Dronet's activity" : "predicted, never fitted");
  if (!m.regions().empty()) {
    s += fmt::format("{:<24} {:>6} {:>12} {:>12} {:>10} {:>10}\n", "region", "calls", "time us", "energy uJ", "chip mW",
                     "total mW");
    for (const auto& r : m.regions()) {
      double rt = static_cast<double>(r.ps) * 1e-12;
      s += fmt::format("{:<24} {:>6} {:>12.2f} {:>12.3f} {:>10.3f} {:>10.3f}\n", std::string(2 * r.depth, ' ') + r.name,
                       r.calls, rt * 1e6, r.energy.total() * 1e6, mw(r.energy.chip(), rt), mw(r.energy.total(), rt));
    }
  }
  return s;
}

std::optional<profile::FramePower> frame_power(const PowerMeter& m) {
  const PowerMeter::Window w = m.frame_window();
  if (!w.found) return std::nullopt;
  profile::FramePower f;
  f.seconds = w.seconds;
  f.chip_mw = mw(w.energy.chip(), w.seconds);
  f.total_mw = mw(w.energy.total(), w.seconds);
  f.dram_mw = mw(w.energy.domain[kDram], w.seconds);
  f.chip_mj_per_frame = w.energy.chip() * 1e3 / w.frames;
  f.total_mj_per_frame = w.energy.total() * 1e3 / w.frames;
  return f;
}

Json power_json(const PowerMeter& m, const PowerSummaryOptions& o) {
  const PowerModel& model = m.model();
  const OperatingPoint& op = model.op();
  const PowerParams& p = model.params();
  const PowerMeter::Window win = m.window();
  Energy e = win.energy;
  double t = win.seconds;
  unsigned frames = o.frames != 0 ? o.frames : std::max(1u, win.frames);
  Json j = Json::object();
  j["params"] = p.path;
  Json jw = Json::object();
  jw["name"] = win.name;
  jw["found"] = win.found || win.name == "run";
  jw["time_s"] = t;
  j["window"] = jw;
  Json run = Json::object();
  Energy all = m.total();
  run["time_s"] = m.seconds();
  run["soc_mw"] = mw(all.chip(), m.seconds());
  run["dram_mw"] = mw(all.domain[kDram], m.seconds());
  run["total_mw"] = mw(all.total(), m.seconds());
  run["energy_mj"] = all.total() * 1e3;
  j["run"] = run;
  Json jop = Json::object();
  jop["name"] = op.name;
  jop["fc_mhz"] = op.fc_mhz;
  jop["cl_mhz"] = op.cl_mhz;
  jop["vdd"] = op.vdd;
  jop["fmax_fc_mhz"] = fmax_fc_mhz(p, op.vdd);
  jop["fmax_cl_mhz"] = fmax_cl_mhz(p, op.vdd);
  Json w = Json::array();
  for (const std::string& s : o.warnings) w.push_back(s);
  jop["warnings"] = w;
  if (std::string c = m.clock_changes(); !c.empty()) jop["clock_changes"] = c;
  j["operating_point"] = jop;
  j["dynamic_scale"] = p.dynamic_scale;
  j["time_s"] = t;
  j["frames"] = frames;
  j["soc_mw"] = mw(e.chip(), t);
  j["fabric_mw"] = mw(e.domain[kSoc], t);
  j["cluster_mw"] = mw(e.domain[kCluster], t);
  j["dram_mw"] = mw(e.domain[kDram], t);
  j["camera_mw"] = mw(e.domain[kCamera], t);
  j["total_mw"] = mw(e.total(), t);
  j["leakage_mw"] = mw(e.soc_leakage + e.cl_leakage, t);
  Json en = Json::object();
  en["fabric"] = e.domain[kSoc] * 1e3;
  en["cluster"] = e.domain[kCluster] * 1e3;
  en["soc"] = e.chip() * 1e3;
  en["dram"] = e.domain[kDram] * 1e3;
  en["camera"] = e.domain[kCamera] * 1e3;
  en["total"] = e.total() * 1e3;
  j["energy_mj"] = en;
  const FrameFigures f = frame_figures(e, t, frames, p);
  j["energy_per_frame_mj"] = f.energy_per_frame_mj;
  j["frames_per_s"] = f.frames_per_s;
  j["frames_per_j"] = f.frames_per_j;
  Json c = Json::object();
  for (auto [k, v] : std::initializer_list<std::pair<const char*, double>>{
           {"soc_leakage", e.soc_leakage}, {"soc_background", e.soc_background}, {"fc_core", e.fc_core},
           {"l2", e.l2}, {"udma", e.udma}, {"cluster_leakage", e.cl_leakage},
           {"cluster_background", e.cl_background}, {"cluster_cores", e.cl_cores}, {"tcdm", e.tcdm},
           {"cluster_icache", e.cl_icache}, {"cluster_dma", e.dma}, {"dram_standby", e.dram_standby},
           {"dram_active", e.dram_active}})
    c[k] = mw(v, t);
  j["components_mw"] = c;
  Json d = Json::object();
  d["motors_mw"] = p.drone_motors_mw;
  d["electronics_mw"] = p.drone_electronics_mw;
  d["ai_deck_share_percent"] = f.share_percent;
  j["drone"] = d;
  const Activity a = m.activity_end() - m.activity_start();
  Json act = Json::object();
  act["fc_instructions"] = a.fc_insns;
  act["fc_mac_instructions"] = a.fc_macs;
  act["fc_stall_cycles"] = a.fc_stalls;
  act["fc_tcdm_accesses"] = a.fc_tcdm;
  act["fc_icache_refills"] = a.fc_refills;
  act["l2_accesses"] = a.l2_accesses;
  act["udma_bytes"] = a.udma_bytes;
  act["cluster_powered_ps"] = a.cl_on_ps;
  act["cluster_instructions"] = a.cl_insns;
  act["cluster_mac_instructions"] = a.cl_macs;
  act["cluster_stall_cycles"] = a.cl_stalls;
  act["tcdm_accesses"] = a.tcdm_accesses;
  act["cluster_icache_refills"] = a.cl_refills;
  act["cluster_dma_bytes"] = a.dma_bytes;
  act["hyperram_bytes"] = a.hyperram_bytes;
  act["hyperram_busy_ps"] = a.hyperram_busy_ps;
  act["hyperflash_bytes"] = a.hyperflash_bytes;
  j["activity"] = act;
  Json regs = Json::array();
  for (const auto& r : m.regions()) {
    double rt = static_cast<double>(r.ps) * 1e-12;
    Json jr = Json::object();
    jr["name"] = r.name;
    jr["core"] = r.core;
    jr["depth"] = r.depth;
    jr["calls"] = r.calls;
    jr["time_us"] = rt * 1e6;
    jr["energy_uj"] = r.energy.total() * 1e6;
    jr["soc_mw"] = mw(r.energy.chip(), rt);
    jr["cluster_mw"] = mw(r.energy.domain[kCluster], rt);
    jr["dram_mw"] = mw(r.energy.domain[kDram], rt);
    jr["total_mw"] = mw(r.energy.total(), rt);
    regs.push_back(jr);
  }
  j["regions"] = regs;
  j["bin_us"] = static_cast<double>(m.bin_ps()) * 1e-6;
  if (!m.bins().empty()) j["waveform"] = waveform_json(m);
  return j;
}

std::string waveform_csv(const PowerMeter& m) {
  std::vector<Domain> ds = shown_domains(m);
  std::string s = "time_us,bin_us";
  for (Domain d : ds) s += fmt::format(",{}_mw", kDomainNames[d]);
  s += ",chip_mw,total_mw,region\n";
  RegionAt region_at(m);
  for (const auto& b : m.bins()) {
    double dt = static_cast<double>(b.t1_ps - b.t0_ps) * 1e-12;
    append_fixed6(s, static_cast<double>(b.t0_ps) * 1e-6);
    s += ',';
    append_fixed6(s, dt * 1e6);
    double total = 0;
    for (double j : b.joules) total += j;
    for (Domain d : ds) {
      s += ',';
      append_general9(s, mw(b.joules[d], dt));
    }
    s += ',';
    append_general9(s, mw(b.joules[kSoc] + b.joules[kCluster], dt));
    s += ',';
    append_general9(s, mw(total, dt));
    s += ',';
    s += region_at(b.t0_ps);
    s += '\n';
  }
  return s;
}

std::string waveform_vcd(const PowerMeter& m, const std::string& program) {
  std::vector<Domain> ds = shown_domains(m);
  std::string s = fmt::format("$version gap8sim {} power waveform $end\n$comment {} at {} MHz / {} MHz, {} V; bins of {} ps $end\n",
                              kVersion, program, m.model().op().fc_mhz, m.model().op().cl_mhz, m.model().op().vdd, m.bin_ps());
  s += "$timescale 1 ps $end\n$scope module power $end\n";
  size_t id = 0;
  for (Domain d : ds) s += fmt::format("$var real 64 {} {}_mw $end\n", vcd_id(id++), kDomainNames[d]);
  s += fmt::format("$var real 64 {} total_mw $end\n", vcd_id(id++));
  s += "$upscope $end\n$scope module regions $end\n";
  // One wire per (region, core); the value is 1 while it runs.
  std::map<std::pair<std::string, int>, std::string> wires;
  for (const auto& iv : m.intervals()) {
    auto key = std::make_pair(iv.name, iv.core);
    if (wires.count(key)) continue;
    std::string w = vcd_id(id++);
    wires[key] = w;
    std::string core = iv.core == 0 ? "FC" : fmt::format("CL{}", iv.core - 1);
    s += fmt::format("$var wire 1 {} {}_{} $end\n", w, sanitize(iv.name), core);
  }
  s += "$upscope $end\n$enddefinitions $end\n";
  // Changes by time: region edges (ends before begins at the same time), then the bin that starts
  // there. The edges are few and sorted once; the bins, in time order, are merged with them.
  std::vector<std::pair<uint64_t, std::string>> edges;
  for (const auto& iv : m.intervals()) {
    const std::string& w = wires[{iv.name, iv.core}];
    edges.emplace_back(iv.t0_ps, "1" + w);
    edges.emplace_back(iv.t1_ps, "0" + w);
  }
  std::stable_sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return a.second[0] == '0' && b.second[0] != '0';
  });
  s += "#0\n$dumpvars\n";
  for (size_t i = 0; i <= ds.size(); ++i) s += fmt::format("r0 {}\n", vcd_id(i));
  for (const auto& [k, w] : wires) s += "0" + w + "\n";
  s += "$end\n";
  uint64_t now = 0;
  auto at = [&](uint64_t t) {
    if (t != now) {
      s += '#';
      s += std::to_string(t);
      s += '\n';
      now = t;
    }
  };
  std::vector<std::string> ids;
  for (size_t i = 0; i <= ds.size(); ++i) ids.push_back(vcd_id(i));
  size_t e = 0;
  for (const auto& b : m.bins()) {
    for (; e < edges.size() && edges[e].first <= b.t0_ps; ++e) {
      at(edges[e].first);
      s += edges[e].second;
      s += '\n';
    }
    at(b.t0_ps);
    double dt = static_cast<double>(b.t1_ps - b.t0_ps) * 1e-12, total = 0;
    size_t i = 0;
    for (Domain d : ds) {
      s += 'r';
      append_general9(s, mw(b.joules[d], dt));
      s += ' ';
      s += ids[i++];
      s += '\n';
    }
    for (double j : b.joules) total += j;
    s += 'r';
    append_general9(s, mw(total, dt));
    s += ' ';
    s += ids[i];
    s += '\n';
  }
  for (; e < edges.size(); ++e) {
    at(edges[e].first);
    s += edges[e].second;
    s += '\n';
  }
  if (!m.bins().empty()) s += fmt::format("#{}\n", std::max(now + 1, m.bins().back().t1_ps));
  return s;
}

std::string waveform_html(const PowerMeter& m, const std::string& program) {
  std::vector<Domain> ds = shown_domains(m);
  // The domains' colours are the pages' palette (sim/profile/html/palette.css): --domain-<name>.
  auto color = [](Domain d) { return fmt::format("var(--domain-{})", kDomainNames[d]); };
  size_t group = 1;
  const std::vector<PowerMeter::Bin> plot = plotted_bins(m, group);
  const double W = 1150, H = 460, L = 70, R = 240, T = 40, B = 60;
  const double pw = W - L - R, ph = H - T - B;
  double t_end = plot.empty() ? 1.0 : static_cast<double>(plot.back().t1_ps);
  double ymax = 0;
  for (const auto& b : plot)
    for (Domain d : ds) ymax = std::max(ymax, mw(b.joules[d], static_cast<double>(b.t1_ps - b.t0_ps) * 1e-12));
  // A round axis maximum.
  double step = std::pow(10.0, std::floor(std::log10(std::max(ymax, 1e-3))));
  double top = std::ceil(std::max(ymax, 1e-3) / step) * step;
  if (top / step < 4) step /= 2;
  auto X = [&](double ps) { return L + pw * ps / t_end; };
  auto Y = [&](double v) { return T + ph * (1 - v / top); };
  bool ms = t_end >= 1e9;  // >= 1 ms: axis in ms
  double unit = ms ? 1e9 : 1e6;
  Energy e = m.total();
  double t = m.seconds();
  const OperatingPoint& op = m.model().op();
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  s += fmt::format("<title>gap8sim power: {}</title>\n", xml_escape(program));
  s += "<style>\n";
  s += profile::html_palette_css();
  s += "body{font-family:sans-serif;margin:16px} .axis{stroke:#000;stroke-width:1} .grid{stroke:var(--grid)} "
       ".region{fill:var(--band);stroke:var(--band-line)} .region.odd{fill:var(--band-alt)} .trace{fill:none;stroke-width:1.3} "
       "text{font-size:12px} table{border-collapse:collapse} td,th{padding:2px 8px;text-align:right}</style>\n</head><body>\n";
  s += fmt::format("<h2>GAP8 power over time: {}</h2>\n", xml_escape(program));
  s += fmt::format("<p>FC {} MHz, cluster {} MHz, VDD {:.2f} V. Bins of {:.3f} us{}. GAP8 chip {:.2f} mW, HyperRAM {:.2f} mW, "
                   "total {:.2f} mW over {:.3f} ms ({:.4f} mJ).</p>\n",
                   op.fc_mhz, op.cl_mhz, op.vdd, static_cast<double>(m.bin_ps()) * 1e-6,
                   group > 1 ? fmt::format(" (plotted merged by {}: {} points per trace)", group, plot.size()) : "",
                   mw(e.chip(), t), mw(e.domain[kDram], t), mw(e.total(), t), t * 1e3, e.total() * 1e3);
  s += fmt::format("<svg id=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n", W, H, W, H);
  // Regions: top-level intervals of the lowest-numbered marking core, as bands with their names.
  int band_core = INT_MAX;
  for (const auto& iv : m.intervals())
    if (iv.depth == 0) band_core = std::min(band_core, iv.core);
  std::vector<const PowerMeter::Interval*> bands;
  for (const auto& iv : m.intervals())
    if (iv.depth == 0 && iv.core == band_core) bands.push_back(&iv);
  std::sort(bands.begin(), bands.end(), [](auto* a, auto* b) { return a->t0_ps < b->t0_ps; });
  s += "<g id=\"regions\">\n";
  std::set<std::string> labelled;
  for (size_t i = 0; i < bands.size(); ++i) {
    const auto& iv = *bands[i];
    double x0 = X(static_cast<double>(iv.t0_ps)), x1 = X(static_cast<double>(iv.t1_ps));
    s += fmt::format("<rect class=\"region{}\" x=\"{:.2f}\" y=\"{}\" width=\"{:.2f}\" height=\"{}\"><title>{}</title></rect>\n",
                     i % 2 ? " odd" : "", x0, T, std::max(0.5, x1 - x0), ph, xml_escape(iv.name));
    // Label a band when it is wide enough or the first of its name (fused tiles repeat names).
    bool first = labelled.insert(iv.name).second;
    if (x1 - x0 >= 12 || first)
      s += fmt::format("<text class=\"region-label\" x=\"{:.2f}\" y=\"{}\" text-anchor=\"end\" transform=\"rotate(-90 {:.2f} {})\" "
                     "font-size=\"10\">{}</text>\n",
                     (x0 + x1) / 2 + 3, T + 6, (x0 + x1) / 2 + 3, T + 6, xml_escape(iv.name));
  }
  s += "</g>\n<g id=\"axes\">\n";
  for (double v = 0; v <= top + 1e-9; v += step) {
    s += fmt::format("<line class=\"grid\" x1=\"{}\" x2=\"{}\" y1=\"{:.2f}\" y2=\"{:.2f}\"/>", L, L + pw, Y(v), Y(v));
    s += fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\">{:g}</text>\n", L - 6, Y(v) + 4, v);
  }
  // Time ticks at a round step (1, 2 or 5 times a power of ten), about ten of them.
  double raw = t_end / unit / 10, tstep = std::pow(10.0, std::floor(std::log10(raw)));
  if (raw / tstep > 5) tstep *= 10;
  else if (raw / tstep > 2) tstep *= 5;
  else if (raw / tstep > 1) tstep *= 2;
  for (int k = 0; k * tstep * unit <= t_end * (1 + 1e-9); ++k) {
    double ps = k * tstep * unit;
    s += fmt::format("<line class=\"axis\" x1=\"{:.2f}\" x2=\"{:.2f}\" y1=\"{}\" y2=\"{}\"/>", X(ps), X(ps), T + ph, T + ph + 5);
    s += fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{:.4g}</text>\n", X(ps), T + ph + 18, ps / unit);
  }
  s += fmt::format("<line class=\"axis\" x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\"/><line class=\"axis\" x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\"/>\n",
                   L, L + pw, T + ph, T + ph, L, L, T, T + ph);
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time ({})</text>\n", L + pw / 2, H - 15, ms ? "ms" : "us");
  s += fmt::format("<text x=\"16\" y=\"{}\" transform=\"rotate(-90 16 {})\" text-anchor=\"middle\">power (mW)</text>\n</g>\n",
                   T + ph / 2, T + ph / 2);
  s += "<g id=\"traces\">\n";
  double ly = T + 10;
  for (Domain d : ds) {
    std::string pts;
    for (const auto& b : plot) {
      double v = mw(b.joules[d], static_cast<double>(b.t1_ps - b.t0_ps) * 1e-12);
      pts += fmt::format("{:.2f},{:.2f} {:.2f},{:.2f} ", X(static_cast<double>(b.t0_ps)), Y(v), X(static_cast<double>(b.t1_ps)), Y(v));
    }
    s += fmt::format("<polyline class=\"trace\" data-domain=\"{}\" style=\"stroke:{}\" points=\"{}\"/>\n", kDomainNames[d],
                     color(d), pts);
    s += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\" style=\"stroke:{}\" stroke-width=\"3\"/><text x=\"{}\" y=\"{}\">{} {:.2f} mW</text>\n",
                     L + pw + 12, L + pw + 32, ly, ly, color(d), L + pw + 38, ly + 4, domain_label(d), mw(e.domain[d], t));
    ly += 20;
  }
  s += "</g>\n</svg>\n";
  if (!m.regions().empty()) {
    s += "<table id=\"region-table\"><tr><th>region</th><th>calls</th><th>time us</th><th>energy uJ</th><th>chip mW</th><th>total mW</th></tr>\n";
    for (const auto& r : m.regions()) {
      double rt = static_cast<double>(r.ps) * 1e-12;
      s += fmt::format("<tr><td style=\"text-align:left\">{}</td><td>{}</td><td>{:.2f}</td><td>{:.3f}</td><td>{:.3f}</td><td>{:.3f}</td></tr>\n",
                       xml_escape(std::string(2 * r.depth, '.') + r.name), r.calls, rt * 1e6, r.energy.total() * 1e6,
                       mw(r.energy.chip(), rt), mw(r.energy.total(), rt));
    }
    s += "</table>\n";
  }
  s += "<p>Generated by gap8sim " + std::string(kVersion) + "; the model and its sources: docs/power.md.</p>\n</body></html>\n";
  return s;
}

}  // namespace gap8::power
