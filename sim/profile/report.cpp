#include "sim/profile/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "sim/version.hpp"

namespace gap8::profile {

namespace {

double ratio(uint64_t a, uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }

Json stalls_json(const Breakdown& b) {
  Json s = Json::object();
  for (const BucketField& f : kBuckets) s[f.name] = b.*f.field;
  return s;
}

/// One core's cycles, instructions, IPC over its awake cycles, and stall split.
Json core_json(const std::string& name, const Breakdown& b) {
  Json o = Json::object();
  o["core"] = name;
  o["cycles"] = b.cycles();
  o["instructions"] = b.exec;
  o["ipc"] = ratio(b.exec, b.cycles() - b.sleep - b.dma_wait);
  o["stalls"] = stalls_json(b);
  return o;
}

Json icache_json(const memory::ICacheConfig& c) {
  Json j = Json::object();
  j["size_bytes"] = c.size_bytes;
  j["line_bytes"] = c.line_bytes;
  j["ways"] = c.ways;
  j["miss_penalty"] = c.miss_penalty;
  return j;
}

double us(uint64_t ps) { return static_cast<double>(ps) * 1e-6; }

/// The run over time: when each top-level region ran, and the DMA engines' bytes per bin.
Json over_time_json(const Profiler& p) {
  Json t = Json::object();
  t["end_us"] = us(p.end_ps());
  Json spans = Json::array();
  for (const RegionSpan& s : p.spans()) {
    Json o = Json::object();
    o["name"] = s.name;
    o["core"] = p.cores()[s.core].name;
    o["start_us"] = us(s.start_ps);
    o["end_us"] = us(s.end_ps);
    spans.push_back(std::move(o));
  }
  t["regions"] = std::move(spans);
  t["regions_dropped"] = p.spans_dropped();
  const ByteBins& b = p.dma_bins();
  Json dma = Json::object();
  dma["bin_us"] = us(b.bin_ps());
  Json series = Json::array();
  for (size_t s = 0; s < b.series_count(); ++s) {
    Json o = Json::object();
    o["key"] = kDmaSeriesNames[s].key;
    o["label"] = kDmaSeriesNames[s].label;
    o["transfers"] = b.transfers(s);
    o["bytes"] = b.bytes(s);
    Json bins = Json::array();
    for (uint64_t v : b.bins(s)) bins.push_back(v);
    o["bytes_per_bin"] = std::move(bins);
    series.push_back(std::move(o));
  }
  dma["series"] = std::move(series);
  t["dma"] = std::move(dma);
  return t;
}

Breakdown region_sum(const RegionStats& r) {
  Breakdown b;
  for (unsigned c : region_cores(r)) b += r.cores[c];
  return b;
}

}  // namespace

Json region_head_json(const Profiler& p, const RegionStats& r) {
  Json o = Json::object();
  o["name"] = r.name;
  o["parent"] = r.parent;
  o["owner"] = p.cores()[r.owner].name;
  o["calls"] = r.calls;
  return o;
}

Json region_dma_json(const RegionStats& r) {
  Json dma = Json::object();
  dma["l2_to_l1_bytes"] = r.dma.l2_to_l1;
  dma["l1_to_l2_bytes"] = r.dma.l1_to_l2;
  return dma;
}

std::vector<unsigned> region_cores(const RegionStats& r) {
  std::vector<unsigned> out;
  for (unsigned c = 0; c < r.cores.size(); ++c)
    if (r.cores[c].exec != 0 || static_cast<int>(c) == r.owner) out.push_back(c);
  return out;
}

double imbalance(const Profiler& p, const RegionStats& r) {
  uint64_t mx = 0, sum = 0, n = 0;
  for (unsigned c : region_cores(r)) {
    if (!p.cores()[c].cluster) continue;
    uint64_t a = r.cores[c].active();
    mx = std::max(mx, a);
    sum += a;
    ++n;
  }
  if (n < 2 || mx == 0) return 0.0;
  return 1.0 - static_cast<double>(sum) / static_cast<double>(n) / static_cast<double>(mx);
}

Json report_head(const soc::Gap8Soc& soc, const char* mode) {
  Json j = Json::object();
  j["schema"] = "gap8sim-profile";
  j["version"] = kReportVersion;
  j["gap8sim_version"] = kVersion;
  j["mode"] = mode;
  j["program"] = soc.program().path;
  return j;
}

Json report_json(const Profiler& p, const soc::Gap8Soc& soc, const soc::RunResult& run) {
  const soc::SocConfig& cfg = soc.config();
  Json j = report_head(soc, "timed");  // (the functional mode's report: sim/profile/functional_report.hpp)

  Json conf = Json::object();
  conf["fc_mhz"] = cfg.fc_mhz;
  conf["cl_mhz"] = cfg.cl_mhz;
  if (soc.fc_clock().changed() || soc.cl_clock().changed()) {
    // The program programmed an FLL (sim/soc/fll.hpp): every frequency with its start time.
    Json clocks = Json::object();
    for (auto [name, clk] : {std::pair{"fc", &soc.fc_clock()}, std::pair{"cluster", &soc.cl_clock()}}) {
      Json segs = Json::array();
      for (const soc::DomainClock::Segment& sg : clk->segments()) {
        Json o = Json::object();
        o["from_ps"] = sg.ps;
        o["mhz"] = sg.mhz;
        segs.push_back(std::move(o));
      }
      clocks[name] = std::move(segs);
    }
    conf["clock_changes"] = std::move(clocks);
  }
  conf["cluster_cores"] = cfg.cluster.cores;
  conf["fc_icache"] = icache_json(cfg.fc_icache);
  conf["cluster_icache"] = icache_json(cfg.cluster.icache);
  conf["sync_quantum_ps"] = cfg.sync_quantum_ps;
  Json timing = Json::object();
  for (const auto& e : cfg.timing_rows()) timing[e.name] = e.value;
  conf["timing"] = std::move(timing);
  Json lat = Json::object();
  lat["fc_tcdm"] = cfg.latency.fc_tcdm;
  lat["fc_l2"] = cfg.latency.fc_l2;
  lat["fc_rom"] = cfg.latency.fc_rom;
  lat["fc_l1"] = cfg.latency.fc_l1;
  lat["fc_periph"] = cfg.latency.fc_periph;
  lat["fc_eu"] = cfg.latency.fc_eu;
  lat["cl_l2"] = cfg.latency.cl_l2;
  lat["cl_soc"] = cfg.latency.cl_soc;
  lat["cl_tcdm"] = cfg.cluster.tcdm_latency;
  lat["cl_periph"] = cfg.cluster.periph_latency;
  lat["cl_wakeup"] = cfg.cluster.wakeup_latency;
  conf["latency"] = std::move(lat);
  j["configuration"] = std::move(conf);

  Json total = Json::object();
  uint64_t macs = p.total_macs();
  uint64_t base = run.cluster_cycles != 0 ? run.cluster_cycles : run.fc_cycles;
  total["exit_status"] = run.exit_status;
  total["cluster_cycles"] = run.cluster_cycles;
  total["fc_cycles"] = run.fc_cycles;
  total["instructions"] = run.instructions;
  total["macs"] = macs;
  total["mac_per_cycle"] = ratio(macs, base);
  total["time_us"] = run.simulated_us;
  Breakdown all;
  for (const Breakdown& b : p.total()) all += b;
  total["stalls"] = stalls_json(all);
  j["total"] = std::move(total);

  Json cores = Json::array();
  for (unsigned c = 0; c < p.cores().size(); ++c) {
    const Breakdown& b = p.total()[c];
    if (b.cycles() == 0 && b.exec == 0) continue;
    cores.push_back(core_json(p.cores()[c].name, b));
  }
  j["cores"] = std::move(cores);

  Json regions = Json::array();
  for (const RegionStats& r : p.regions()) {
    Breakdown sum = region_sum(r);
    Json o = region_head_json(p, r);
    o["cycles"] = r.cycles;
    o["macs"] = r.macs;
    o["mac_per_cycle"] = ratio(r.macs, r.cycles);
    o["instructions"] = sum.exec;
    o["ipc"] = ratio(sum.exec, r.cycles);
    o["imbalance"] = imbalance(p, r);
    o["stalls"] = stalls_json(sum);
    o["dma"] = region_dma_json(r);
    Json rc = Json::array();
    for (unsigned c : region_cores(r)) rc.push_back(core_json(p.cores()[c].name, r.cores[c]));
    o["cores"] = std::move(rc);
    regions.push_back(std::move(o));
  }
  j["regions"] = std::move(regions);

  Json fns = Json::array();
  for (unsigned c = 0; c < p.cores().size(); ++c) {
    for (const FunctionStats& f : p.functions(c)) {
      Json o = Json::object();
      o["core"] = p.cores()[c].name;
      o["name"] = f.name;
      o["calls"] = f.calls;
      o["instructions"] = f.instructions;
      o["exclusive_cycles"] = f.exclusive;
      o["inclusive_cycles"] = f.inclusive;
      fns.push_back(std::move(o));
    }
  }
  j["functions"] = std::move(fns);
  std::vector<std::string> w = p.warnings();
  Json warnings = Json::array();
  for (const std::string& s : w) warnings.push_back(s);
  j["warnings"] = std::move(warnings);
  j["timeline"] = over_time_json(p);
  return j;
}

namespace {
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + '"';
}
void csv_row(std::string& out, const std::string& region, const std::string& core, uint64_t calls,
             uint64_t cycles, uint64_t macs, const Breakdown& b) {
  out += fmt::format("{},{},{},{},{},{:.4f},{},{:.4f}", csv_field(region), core, calls, cycles, b.exec,
                     ratio(b.exec, cycles), macs, ratio(macs, cycles));
  for (const BucketField& f : kBuckets) out += fmt::format(",{}", b.*f.field);
  out += '\n';
}
}  // namespace

std::string report_csv(const Profiler& p, const soc::RunResult& run) {
  std::string out = "region,core,calls,cycles,instructions,ipc,macs,mac_per_cycle";
  for (const BucketField& f : kBuckets) out += fmt::format(",{}", f.name);
  out += '\n';
  for (const RegionStats& r : p.regions()) {
    csv_row(out, r.name, "all", r.calls, r.cycles, r.macs, region_sum(r));
    for (unsigned c : region_cores(r)) {
      const Breakdown& b = r.cores[c];
      csv_row(out, r.name, p.cores()[c].name, r.calls, b.cycles(), 0, b);
    }
  }
  for (unsigned c = 0; c < p.cores().size(); ++c) {
    const Breakdown& b = p.total()[c];
    if (b.cycles() == 0) continue;
    csv_row(out, "(total)", p.cores()[c].name, 1, b.cycles(), c == 0 ? p.total_macs() : 0, b);
  }
  (void)run;
  return out;
}

std::string report_table(const Profiler& p, const soc::RunResult& run, unsigned top_functions) {
  std::string out;
  auto pct = [](uint64_t a, uint64_t b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  if (!p.regions().empty()) {
    out += "--- gap8sim profile: regions (cycles on the marking core's clock; stalls in % of the region's core-cycles) ---\n";
    out += fmt::format("{:<24} {:>5} {:>12} {:>10} {:>7} {:>6} {:>5}", "region", "calls", "cycles", "MACs",
                       "MAC/cyc", "IPC", "imbal");
    const char* heads[] = {"exec", "ld-use", "branch", "jump", "multi", "misal", "tcdm", "icache", "memory", "elw", "dma", "sleep"};
    for (const char* h : heads) out += fmt::format(" {:>6}", h);
    out += '\n';
    for (const RegionStats& r : p.regions()) {
      Breakdown s = region_sum(r);
      uint64_t cc = s.cycles();
      std::string name = std::string(r.depth * 2, ' ') + r.name;
      out += fmt::format("{:<24} {:>5} {:>12} {:>10} {:>7.3f} {:>6.3f} {:>5.2f}", name, r.calls, r.cycles, r.macs,
                         ratio(r.macs, r.cycles), ratio(s.exec, r.cycles), imbalance(p, r));
      for (const BucketField& f : kBuckets) out += fmt::format(" {:>5.1f}%", pct(s.*f.field, cc));
      out += '\n';
    }
    uint64_t macs = p.total_macs();
    uint64_t base = run.cluster_cycles ? run.cluster_cycles : run.fc_cycles;
    out += fmt::format("{:<24} {:>5} {:>12} {:>10} {:>7.3f}   ({} cycles: {})\n", "(total)", "", base, macs,
                       ratio(macs, base), run.cluster_cycles ? "cluster" : "FC",
                       fmt::format("{:.3f} us", run.simulated_us));
  }
  for (unsigned c = 0; c < p.cores().size() && top_functions != 0; ++c) {
    std::vector<FunctionStats> fns = p.functions(c);
    if (fns.empty()) continue;
    uint64_t total = p.total()[c].cycles();
    out += fmt::format("--- functions on {} (top {} by exclusive cycles of {}) ---\n", p.cores()[c].name,
                       top_functions, total);
    out += fmt::format("{:<32} {:>8} {:>12} {:>12} {:>7} {:>12}\n", "function", "calls", "instr", "exclusive", "%",
                       "inclusive");
    for (size_t i = 0; i < fns.size() && i < top_functions; ++i)
      out += fmt::format("{:<32} {:>8} {:>12} {:>12} {:>6.1f}% {:>12}\n", fns[i].name, fns[i].calls,
                         fns[i].instructions, fns[i].exclusive, pct(fns[i].exclusive, total), fns[i].inclusive);
  }
  for (const std::string& w : p.warnings()) out += "warning: " + w + "\n";
  return out;
}

// Written event by event into one string: a frame's timeline holds tens of thousands of events,
// which as a Json tree would take several times the memory and time of the text itself.
std::string timeline_text(const Profiler& p) {
  std::string out = R"({"traceEvents":[)";
  auto meta = [&](const char* kind, int tid, const std::string& name) {
    fmt::format_to(std::back_inserter(out), R"({{"name":"{}","ph":"M","pid":0,"tid":{},"args":{{"name":)", kind, tid);
    append_json(out, name);
    out += "}}";
  };
  meta("process_name", 0, "GAP8");
  for (unsigned c = 0; c < p.cores().size(); ++c) {
    out += ',';
    meta("thread_name", static_cast<int>(c), p.cores()[c].name);
  }
  int max_engine = -1;
  for (const TimelineEvent& e : p.timeline())
    if (e.core < 0) max_engine = std::max(max_engine, -1 - e.core);
  for (int e = 0; e <= max_engine; ++e) {
    out += ',';
    meta("thread_name", 100 + e, e == 0 ? "cluster DMA" : e == 1 ? "micro-DMA" : fmt::format("DMA {}", e));
  }
  for (const TimelineEvent& e : p.timeline()) {
    out += R"(,{"name":)";
    append_json(out, e.name);
    out += R"(,"cat":)";
    append_json(out, e.category);
    fmt::format_to(std::back_inserter(out), R"(,"ph":"X","pid":0,"tid":{},"ts":)", e.core >= 0 ? e.core : 100 + (-1 - e.core));
    append_json(out, static_cast<double>(e.start_ps) / 1e6);
    out += R"(,"dur":)";
    append_json(out, static_cast<double>(e.end_ps - e.start_ps) / 1e6);
    out += '}';
  }
  out += R"(],"displayTimeUnit":"ns"})";
  return out;
}

}  // namespace gap8::profile
