#include "sim/run/runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "sim/debug/gdb_server.hpp"
#include "sim/error.hpp"
#include "sim/file_io.hpp"
#include "sim/observer.hpp"
#include "sim/profile/html_report.hpp"
#include "sim/profile/functional_report.hpp"
#include "sim/profile/profiler.hpp"
#include "sim/profile/report.hpp"
#include "sim/run/power_setup.hpp"
#include "sim/trace.hpp"

namespace gap8::run {

namespace {

/// Both the instruction tracer and the profiler watch retired instructions.
class TeeObserver final : public sim::RetireObserver {
 public:
  TeeObserver(sim::RetireObserver* a, sim::RetireObserver* b) : a_(a), b_(b) {}
  void retire(const sim::Core& c, const isa::DecodedInsn& d, uint32_t pc, uint32_t cycles) override {
    a_->retire(c, d, pc, cycles);
    b_->retire(c, d, pc, cycles);
  }

 private:
  sim::RetireObserver* a_;
  sim::RetireObserver* b_;
};

void log_to_stderr(Severity s, const std::string& m) {
  if (s == Severity::kInfo) return;
  std::fprintf(stderr, "gap8sim: %s: %s\n", s == Severity::kError ? "error" : "warning", m.c_str());
}

/// The files a run writes at its end, created before it starts (an unwritable one stops the run
/// before it costs anything).
struct ReportFiles {
  sim::OutputFile json, html, csv, timeline, junit;
  ReportFiles(const RunSpec& s) {
    auto open = [](const std::string& path, const char* what) {
      return path.empty() ? sim::OutputFile() : sim::OutputFile(path, what);
    };
    json = open(s.report_json, "JSON report");
    html = open(s.report_html, "HTML report");
    csv = open(s.report_csv, "CSV report");
    timeline = open(s.timeline, "timeline");
    junit = open(s.junit, "JUnit file");
  }
};

/// The instruction tracer, writing to the trace file, with spec's filters (symbols from the program).
std::unique_ptr<sim::Tracer> make_tracer(const TraceSpec& t, sim::OutputFile& file, const sim::LoadedProgram& prog) {
  if (t.path.empty()) return nullptr;
  sim::TraceFilter filter;
  std::vector<std::string> errors;
  if (!t.cores.empty()) errors.push_back(filter.add_cores(t.cores));
  if (!t.pc_range.empty()) errors.push_back(filter.add_pc_range(t.pc_range));
  for (const std::string& sym : t.symbols) errors.push_back(filter.add_symbol(sym, prog.symbols));
  if (!t.cycles.empty()) errors.push_back(filter.set_cycles(t.cycles));
  for (const std::string& e : errors)
    if (!e.empty()) throw UsageError(e);
  return std::make_unique<sim::Tracer>(file.get(), &prog.symbols, filter);
}

End end_of(ExitCode code) {
  switch (code) {
    case ExitCode::kGuestFault: return End::kGuestFault;
    case ExitCode::kDeadlock: return End::kDeadlock;
    default: return End::kError;
  }
}

/// The report's `stop` object: how the run ended and where each core stood.
profile::Json stop_json(const RunOutcome& o, bool functional) {
  profile::Json stop = profile::Json::object();
  stop["reason"] = end_name(o.end);
  stop["exit_code"] = o.exit_code;
  stop["message"] = o.message;
  profile::Json cores = profile::Json::array();
  for (const soc::CoreStatus& c : o.cores) {
    profile::Json j = profile::Json::object();
    j["core"] = c.core;
    j["state"] = c.state_name();
    j["pc"] = fmt::format("0x{:08x}", c.pc);
    if (!functional) j["cycle"] = c.cycle;  // (a nominal clock in the functional mode)
    j["waiting"] = c.waiting;
    cores.push_back(std::move(j));
  }
  stop["cores"] = std::move(cores);
  return stop;
}

/// Checks the budgets of an exited run: logs each result, sets the exit code (a program's own
/// failure first, then a region never entered (65), then a budget exceeded (75)).
void check_budgets(const std::vector<profile::Budget>& budgets, const profile::Profiler& profiler, const RunSpec& spec,
                   const Log& log, RunOutcome& out, sim::OutputFile& junit) {
  out.budgets = profile::check_budgets(budgets, profiler, out.result);
  bool missing = false, over = false;
  for (const profile::BudgetResult& b : out.budgets) {
    if (b.missing) {
      missing = true;
      log(Severity::kError, "budget: " + profile::describe(b));
    } else if (!b.ok()) {
      over = true;
      log(Severity::kError, "budget exceeded: " + profile::describe(b));
    } else {
      log(Severity::kInfo, "budget: " + profile::describe(b));
    }
  }
  junit.write(profile::junit_xml(out.budgets, spec.program));
  if (out.exit_code != 0) return;
  if (missing) out.exit_code = static_cast<int>(ExitCode::kBadInput);
  else if (over) out.exit_code = static_cast<int>(ExitCode::kOverBudget);
  else if (spec.summary || spec.profile)
    out.text += fmt::format("budgets          {} held ({})\n", out.budgets.size(), spec.budget);
}

}  // namespace

const char* end_name(End e) {
  switch (e) {
    case End::kExit: return "exit";
    case End::kCycleLimit: return "cycle_limit";
    case End::kGuestFault: return "guest_fault";
    case End::kDeadlock: return "deadlock";
    case End::kKilled: return "killed";
    case End::kError: return "error";
  }
  return "error";
}

RunOutcome run(const RunSpec& spec, const Log& log_in) {
  const Log log = log_in ? log_in : Log(log_to_stderr);
  validate(spec);

  // Options -> SoC configuration, the operating point resolved into its clocks.
  soc::SocConfig cfg = soc_config(spec);
  PowerSetup power(spec, cfg);
  if (power.explicit_power())
    for (const std::string& w : power.warnings()) log(Severity::kWarning, w);
  if (!power.note().empty()) log(power.note_is_warning() ? Severity::kWarning : Severity::kInfo, power.note());
  RunOutcome out;
  if (spec.capture_stdout) cfg.stdout_sink = [&out](std::string_view s) { out.program_stdout.append(s); };
  cfg.diagnostic_sink = [&log](const std::string& m) { log(Severity::kWarning, m); };
  std::vector<profile::Budget> budgets;
  if (!spec.budget.empty()) {
    try {
      budgets = profile::load_budgets(spec.budget);
    } catch (const profile::BudgetError& e) {
      throw BadInputError(std::string("bad budget file: ") + e.what());
    }
  }

  // Load.
  soc::Gap8Soc soc(cfg);
  const sim::LoadedProgram& prog = soc.load(spec.program);
  log(Severity::kInfo, fmt::format("loaded {}: {} segments, {} bytes, entry 0x{:08x}, {} symbols", prog.path,
                                   prog.segments, prog.bytes, prog.entry, prog.symbols.symbols().size()));

  // The observers: tracer, profiler (on when any of its outputs is asked for; regions cost nothing
  // per instruction, functions and the timeline's sleep periods watch every one), power meter, GDB.
  sim::OutputFile trace_file = spec.trace.path.empty() ? sim::OutputFile() : sim::OutputFile(spec.trace.path, "trace file");
  ReportFiles files(spec);
  std::unique_ptr<sim::Tracer> tracer = make_tracer(spec.trace, trace_file, prog);
  std::unique_ptr<profile::Profiler> profiler;
  if (spec.wants_profiler()) {
    profile::ProfilerOptions po;
    po.functions = spec.profile_functions.has_value();
    po.timeline = !spec.timeline.empty();
    profiler = std::make_unique<profile::Profiler>(soc, po);
  }
  std::unique_ptr<TeeObserver> tee;
  sim::RetireObserver* observer = tracer.get();
  if (profiler && profiler->wants_retire()) {
    if (observer != nullptr) {
      tee = std::make_unique<TeeObserver>(observer, profiler.get());
      observer = tee.get();
    } else if (!spec.gdb_port && !spec.functional) {
      profiler->attach_blocks();  // the fast loop, reporting its superblocks
    } else {
      observer = profiler.get();
    }
  }
  if (observer != nullptr) {
    soc.set_observer(observer);
    // A trace of some cores alone: the others keep the fast loop (the tracer would skip them all);
    // of some functions or addresses: the traced cores run as superblocks outside them.
    if (observer == tracer.get()) {
      std::vector<sim::Core*> traced;
      for (sim::Core* c : soc.cores()) {
        if (tracer->may_trace(*c))
          traced.push_back(c);
        else
          c->set_observer(nullptr);
      }
      tracer->gate(traced);
    }
  }
  power.attach(soc);
  std::unique_ptr<debug::GdbServer> gdb;
  if (spec.gdb_port) {
    gdb = std::make_unique<debug::GdbServer>(soc, static_cast<uint16_t>(*spec.gdb_port));
    gdb->set_next(observer);
  }

  // Run: from here on, every end of the run gets its reports.
  auto t0 = std::chrono::steady_clock::now();
  try {
    out.result = gdb ? gdb->serve(spec.max_cycles) : soc.run(spec.max_cycles);
    out.end = out.result.reason == soc::StopReason::kCycleLimit ? End::kCycleLimit : End::kExit;
  } catch (const SimError& e) {
    out.end = end_of(e.code());
    out.exit_code = static_cast<int>(e.code());
    out.message = e.what();
    out.result = soc.result(soc::StopReason::kExit);
  }
  out.host_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cores = soc.core_states();
  if (gdb && gdb->killed()) {
    out.end = End::kKilled;
    out.exit_code = static_cast<int>(ExitCode::kKilled);
    out.message = fmt::format("the debugger killed the program (FC cycle {}, PC 0x{:08x})", soc.fc().cycle(),
                              soc.fc().hart().pc);
    return out;
  }
  if (out.end == End::kExit) {
    out.exit_code = static_cast<int>(out.result.exit_status & 0xFF);
  } else if (out.end == End::kCycleLimit) {
    out.exit_code = static_cast<int>(ExitCode::kCycleLimit);
    out.message = fmt::format("cycle limit of {} FC cycles reached (stopped at FC cycle {}, PC 0x{:08x}); raise it "
                              "with --max-cycles",
                              spec.max_cycles, out.result.fc_cycles, soc.fc().hart().pc);
  }

  // Reports.
  if (spec.summary) out.text += summary_text(soc, out);
  std::vector<std::string> warnings;
  power.finish(prog.path, warnings, out.text, out.output_errors);
  for (const std::string& w : warnings) log(Severity::kWarning, w);
  if (profiler) {
    profiler->finish();
    for (const std::string& w : profiler->warnings()) log(Severity::kWarning, w);
    // Per-frame figures of a program that marks "frame" regions (sim/profile/frames.hpp).
    const profile::FrameLoop& frames = profiler->frame_loop();
    const std::string frame_core = frames.count() ? profiler->cores()[frames.core()].name : "";
    if (!spec.functional && (spec.summary || spec.profile || spec.profile_functions)) {  // (cycles)
      out.text += profile::report_table(*profiler, out.result, spec.profile_functions.value_or(0));
      if (frames.count()) out.text += profile::frames_table(frames, frame_core, power.frame_power());
    }
    if (spec.wants_report()) {
      const bool functional = spec.functional;
      profile::Json report = functional ? profile::functional_report_json(*profiler, soc, out.result)
                                        : profile::report_json(*profiler, soc, out.result);
      power.add_to_report(report);
      if (frames.count()) report["frames"] = profile::frames_json(frames, frame_core, power.frame_power());
      report["stop"] = stop_json(out, functional);
      out.report_json = profile::json_text(report) + "\n";
      files.json.write(out.report_json);
      files.html.write(profile::report_html(out.report_json));
      if (!spec.want_report) out.report_json.clear();
    }
    if (!spec.report_csv.empty()) files.csv.write(profile::report_csv(*profiler, out.result));
    if (!spec.timeline.empty()) files.timeline.write(profile::timeline_text(*profiler) + "\n");
    if (!budgets.empty() && out.end == End::kExit) check_budgets(budgets, *profiler, spec, log, out, files.junit);
  }

  // Every output closed and checked: one not written completely makes the exit code 74.
  for (sim::OutputFile* f : {&trace_file, &files.json, &files.html, &files.csv, &files.timeline, &files.junit})
    if (std::string e = f->close(); !e.empty()) out.output_errors.push_back(std::move(e));
  for (std::string& e : soc.close_outputs()) out.output_errors.push_back(std::move(e));
  if (!out.output_errors.empty()) out.exit_code = static_cast<int>(ExitCode::kIoError);
  return out;
}

}  // namespace gap8::run
