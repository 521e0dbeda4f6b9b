// The profiler's reports: the terminal table, the JSON report (schema "gap8sim-profile", version
// kReportVersion, documented in README.md "Profiling"), CSV, and the Chrome/Perfetto timeline.
#pragma once

#include <string>

#include "sim/profile/json.hpp"
#include "sim/profile/profiler.hpp"
#include "sim/soc/gap8_soc.hpp"

namespace gap8::profile {

inline constexpr int kReportVersion = 3;  // 2: stalls gained dma_wait; 3: timeline, power.waveform

/// The first members of every JSON report: schema, version, gap8sim_version, mode ("timed",
/// "functional"), program.
Json report_head(const soc::Gap8Soc& soc, const char* mode);
/// The JSON report: program, gap8sim version, configuration, total, regions[], cores[],
/// functions[] (when function attribution was on), warnings[], timeline (the top-level regions'
/// executions and the DMA engines' bytes over time).
Json report_json(const Profiler& p, const soc::Gap8Soc& soc, const soc::RunResult& run);
/// One row per region and core (core "all": the sum over the region's cores), then the total.
std::string report_csv(const Profiler& p, const soc::RunResult& run);
/// The terminal table: regions with cycles, MAC/cycle, IPC, imbalance and the stall split.
std::string report_table(const Profiler& p, const soc::RunResult& run, unsigned top_functions);
/// Trace-event JSON text ({"traceEvents": [...]}) on one line: one track per core (regions, sleep),
/// one per DMA engine.
std::string timeline_text(const Profiler& p);

/// A region's identity in the JSON reports: name, parent, owner, calls (the timed and the
/// functional report add their figures after it).
Json region_head_json(const Profiler& p, const RegionStats& r);
/// A region's cluster-DMA bytes: {l2_to_l1_bytes, l1_to_l2_bytes}.
Json region_dma_json(const RegionStats& r);
/// The cores that took part in a region: those that retired an instruction in it, and its owner.
std::vector<unsigned> region_cores(const RegionStats& r);
/// 1 - mean/max of the active cycles (not asleep, not in p.elw) of a region's cluster cores: 0 when
/// they are equally busy, near 1 when one core does all the work. 0 with fewer than two cores.
double imbalance(const Profiler& p, const RegionStats& r);

}  // namespace gap8::profile
