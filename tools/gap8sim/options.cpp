#include "tools/gap8sim/options.hpp"

#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/error.hpp"

namespace po = boost::program_options;

namespace gap8::cli {

namespace {

/// A whole decimal number in [lo, hi]: no sign, no fraction, no exponent.
template <typename T>
T parse_whole(const std::string& option, const std::string& text, T lo, T hi) {
  T v{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || text[0] == '-' || text[0] == '+' || ec != std::errc() || end != text.data() + text.size() ||
      v < lo || v > hi)
    throw UsageError(fmt::format("--{} '{}': expected a whole number from {} to {}", option, text, lo, hi));
  return v;
}

/// A finite decimal number (the range is validate()'s: its message names the unit).
double parse_finite(const std::string& option, const std::string& text) {
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw UsageError(fmt::format("--{} '{}': expected a finite number", option, text));
  return v;
}

/// The option table: each row binds one option to a RunSpec field through a parser that runs while
/// the command line is read (boost's notifier), so a bad value is reported with its option.
class Table {
 public:
  explicit Table(po::options_description& d) : d_(d) {}
  void flag(const char* name, bool* field, const char* help) { d_.add_options()(name, po::bool_switch(field), help); }
  void flag(const char* name, const char* help) { d_.add_options()(name, help); }
  void text(const char* name, std::string* field, const char* help) {
    d_.add_options()(name, po::value<std::string>(field), help);
  }
  void text(const char* name, std::string* field, const char* dflt, const char* help) {
    d_.add_options()(name, po::value<std::string>(field)->default_value(dflt), help);
  }
  void texts(const char* name, std::vector<std::string>* field, const char* help) {
    d_.add_options()(name, po::value<std::vector<std::string>>(field)->composing(), help);
  }
  /// A value parsed by f(text); dflt is shown in --help ("" none).
  void value(const char* name, const char* dflt, const char* help, std::function<void(const std::string&)> f) {
    auto* v = po::value<std::string>()->notifier(std::move(f));
    if (*dflt != 0) v->default_value(dflt);
    d_.add_options()(name, v, help);
  }
  /// A repeatable value, each occurrence parsed by f.
  void values(const char* name, const char* help, std::function<void(const std::string&)> f) {
    d_.add_options()(name, po::value<std::vector<std::string>>()->composing()->notifier([f](const auto& all) {
      for (const std::string& t : all) f(t);
    }),
                     help);
  }
  /// An option whose value may be left out (--profile-functions [N]).
  void optional_value(const char* name, const char* implicit, const char* help, std::function<void(const std::string&)> f) {
    d_.add_options()(name, po::value<std::string>()->implicit_value(implicit)->notifier(std::move(f)), help);
    optional_.emplace_back(std::string("--") + name, implicit);
  }

  /// The command line as Boost reads it: an optional-value option written alone, followed by a
  /// word that is not a number (`--profile-functions prog.elf`), takes its implicit value, so the
  /// word stays the program (Boost would take it as the option's value).
  std::vector<std::string> arguments(int argc, char** argv) const {
    std::vector<std::string> a(argv, argv + argc);
    for (size_t i = 1; i < a.size(); ++i) {
      for (const auto& [opt, implicit] : optional_) {
        if (a[i] != opt) continue;
        const bool number = i + 1 < a.size() && !a[i + 1].empty() &&
                            a[i + 1].find_first_not_of("0123456789") == std::string::npos;
        if (!number) a[i] += "=" + implicit;
      }
    }
    return a;
  }

 private:
  po::options_description& d_;
  std::vector<std::pair<std::string, std::string>> optional_;
};

template <typename T>
std::function<void(const std::string&)> whole(const char* option, T* field, T lo, T hi) {
  return [=](const std::string& t) { *field = parse_whole<T>(option, t, lo, hi); };
}
std::function<void(const std::string&)> finite(const char* option, std::optional<double>* field) {
  return [=](const std::string& t) { *field = parse_finite(option, t); };
}

// clang-format off
void add_options(Table& t, Command& cmd) {
  run::RunSpec& s = cmd.spec;
  t.flag("help,h", "print this help and exit");
  t.flag("version", "print the version and exit");
  t.value("max-cycles", "10000000000", "stop after this many FC cycles (exit code 124)",
          whole<uint64_t>("max-cycles", &s.max_cycles, 1, std::numeric_limits<uint64_t>::max()));
  // Debugging (sim/debug, sim/trace): the GDB server, the trace and its filters.
  t.text("trace", &s.trace.path, "write an instruction trace to FILE ('-' for stdout)");
  t.text("trace-core", &s.trace.cores, "trace only these cores (FC, CL0..CL7; comma-separated)");
  t.text("trace-pc", &s.trace.pc_range, "trace only PCs in START:END (half-open; 0x for hex)");
  t.texts("trace-symbol", &s.trace.symbols, "trace only inside this ELF symbol (repeatable)");
  t.text("trace-cycles", &s.trace.cycles, "trace only instructions issued in cycles START:END");
  t.value("gdb", "", "serve the GDB remote protocol on 127.0.0.1:PORT (0: any free port, printed) and wait for GDB",
          [&s](const std::string& v) {
            try {
              s.gdb_port = static_cast<int>(parse_whole<unsigned>("gdb", v, 0, 65535));
            } catch (const UsageError&) {
              throw UsageError(fmt::format("--gdb expects a port number 0..65535 (0: any free port), not '{}'", v));
            }
          });
  // Reports (sim/profile).
  t.flag("summary", &s.summary, "print instructions, cycles, stalls and simulated time at the end (and the profile)");
  t.flag("profile", &s.profile, "print the profile: regions marked by the program with their stall split");
  t.optional_value("profile-functions", "20",
                   "attribute cycles to ELF functions (inclusive, exclusive, per core); print the top N (20)",
                   [&s](const std::string& v) { s.profile_functions = parse_whole<unsigned>("profile-functions", v, 0, 1'000'000); });
  t.text("report-json", &s.report_json, "write the profile as JSON (docs: profiling)");
  t.text("report-html", &s.report_html,
         "write the report as one self-contained HTML page of plots (docs: report-html)");
  t.text("report-csv", &s.report_csv, "write the profile as CSV");
  t.text("timeline", &s.timeline, "write a Chrome/Perfetto trace-event JSON timeline (regions, sleep)");
  t.text("budget", &s.budget, "check the cycle budgets of a JSON budget file (exit code 75 when one is exceeded)");
  t.text("junit", &s.junit, "write the budget results as JUnit XML");
  // The SoC (sim/soc).
  t.value("fc-mhz", "50", "FC clock at reset in MHz (1-350)", finite("fc-mhz", &s.fc_mhz));
  t.value("cl-mhz", "100", "cluster clock at reset in MHz (1-350)", finite("cl-mhz", &s.cl_mhz));
  t.value("fll", "follow",
          "follow: a program that programs an FLL changes the FC or cluster clock from then on (--fc-mhz/--cl-mhz "
          "are the clocks at reset); fixed: the clocks stay at --fc-mhz/--cl-mhz",
          [&s](const std::string& v) {
            if (v != "follow" && v != "fixed") throw UsageError(fmt::format("--fll expects follow or fixed, not '{}'", v));
            s.fll = v == "follow" ? soc::FllMode::kFollow : soc::FllMode::kFixed;
          });
  t.flag("functional", &s.functional,
         "functional mode: the program's outputs without the cycle model (several times faster; reports hold "
         "instructions, no cycles and no power)");
  t.flag("trap-illegal", &s.trap_illegal, "illegal instructions trap to mtvec+0x84 instead of stopping the run");
  t.flag("clip-lower-first", &s.clip_lower_first,
         "p.clipr/p.clipur with crossing bounds (rs2 < 0) test the lower bound first, as the RI5CY manual and "
         "CV32E40P do (default: the upper bound first, as GAP8's RI5CY RTL)");
  t.text("flash", &s.flash, "load FILE at the start of the 64 MB HyperFlash (uDMA HyperBus)");
  t.text("uart", &s.uart, "write the UART's TX bytes to FILE (default: stdout)");
  t.text("uart-in", &s.uart_in, "the bytes the UART receives (RX transfers, at the SETUP baud rate)");
  t.texts("camera", &s.camera,
          "a camera frame for the CPI interface: a 324x244 8-bit PGM file; repeat the option for more frames, "
          "delivered in order at the HM01B0's frame rate (after the last one no frame comes)");
  t.text("spim", &s.spim, "write the SPIM masters' TX payload bytes to FILE ('-': stdout)");
  t.flag("strict-periph", &s.strict_periph,
         "stop the run (exit 70) at an access to a peripheral register gap8sim does not model (default: report each once)");
  t.value("poll-limit-ms", "100",
          "a core polling one register unchanged this long (simulated) with nothing pending is stuck (exit 71)",
          [&s](const std::string& v) { s.poll_limit_ms = parse_finite("poll-limit-ms", v); });
  t.values("timing", "override a timing parameter: NAME=VALUE (see --list-timing)", [&s](const std::string& o) {
    auto eq = o.find('=');
    if (eq == std::string::npos) throw UsageError(fmt::format("--timing expects NAME=VALUE, got '{}'", o));
    s.timing.emplace_back(o.substr(0, eq),
                          parse_whole<uint32_t>("timing", o.substr(eq + 1), 0, std::numeric_limits<uint32_t>::max()));
  });
  t.flag("list-timing", "print the timing parameters with their values and sources, then exit");
  // The power model (sim/power).
  t.text("op", &s.power.op, "operating point: 50/100 (FC 50, cluster 100 MHz, 1.0 V) or 250/175 (250/175 MHz, 1.2 V)");
  t.value("vdd", "", "core supply in V (0.8-1.2; default: the preset's, else the lowest 50 mV step within fmax)",
          finite("vdd", &s.power.vdd));
  t.flag("power", &s.power.table, "print the power report: average power per domain, energy per region and per frame");
  t.text("power-params", &s.power.params_path,
         "power model parameters (JSON; default: gap8_power.json beside gap8sim or in share/gap8sim)");
  t.value("power-bin", "1us", "waveform bin width (ps, ns, us, ms; 10 ns to 1 s)", [&s](const std::string& v) {
    std::optional<uint64_t> ps = run::parse_duration_ps(v);
    if (!ps || *ps < run::kMinBinPs || *ps > run::kMaxBinPs)
      throw UsageError(fmt::format("--power-bin '{}': expected a duration from 10ns to 1s, such as 1us, 250ns or 0.5ms", v));
    s.power.bin_ps = *ps;
  });
  t.value("frames", "1", "frames the window holds (energy per frame)",
          whole<unsigned>("frames", &s.power.frames, 1, 1'000'000'000));
  t.text("power-window", &s.power.window, "run",
         "what the power figures cover: run, regions (the top-level regions of the first marking core), frames (the "
         "frame loop; the default for a program that marks 'frame' regions) or a region's name");
  t.text("power-csv", &s.power.csv, "write the power waveform as CSV");
  t.text("power-vcd", &s.power.vcd, "write the power waveform as VCD (real signals, region wires)");
  t.text("power-html", &s.power.html, "write the power waveform as a self-contained HTML/SVG page");
  t.value("log-level", "warn", "diagnostics: trace, debug, info, warn, error, off", [&cmd](const std::string& v) {
    if (v != "trace" && v != "debug" && v != "info" && v != "warn" && v != "error" && v != "off")
      throw UsageError(fmt::format("--log-level '{}': expected one of trace, debug, info, warn, error, off", v));
    cmd.log_level = v;
  });
  t.text("program", &s.program, "the GAP8 ELF program to run");
}
// clang-format on

constexpr const char* kUsageHead =
    "Usage: gap8sim [options] program.elf\n\n"
    "Simulates a GAP8 program on the fabric controller; the program's stdout appears\n"
    "on gap8sim's stdout and gap8sim exits with the program's exit status.\n\n";
constexpr const char* kExitCodes =
    "\nExit codes: the program's status, or 64 usage, 65 bad ELF or input file, 66 cannot\n"
    "read a file, 70 guest fault (illegal instruction, unmapped access, ebreak),\n"
    "69 --gdb port unavailable, 71 deadlock, 74 an output cannot be written, 75 cycle\n"
    "budget exceeded, 76 killed by the debugger, 124 cycle limit.\n";

}  // namespace

Command parse_command_line(int argc, char** argv) {
  Command cmd;
  po::options_description opts("Options");
  Table table(opts);
  add_options(table, cmd);
  po::positional_options_description pos;
  pos.add("program", 1);
  po::variables_map vm;
  try {
    const std::vector<std::string> args = table.arguments(argc, argv);
    po::store(po::command_line_parser(std::vector<std::string>(args.begin() + 1, args.end()))
                  .options(opts)
                  .positional(pos)
                  .run(),
              vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(fmt::format("{} (try --help)", e.what()));
  }
  // The defaults shown in --help are not requests: a clock given explicitly is one (it must not be
  // combined with --op).
  if (vm["fc-mhz"].defaulted()) cmd.spec.fc_mhz.reset();
  if (vm["cl-mhz"].defaulted()) cmd.spec.cl_mhz.reset();
  cmd.spec.power.window_chosen = !vm["power-window"].defaulted();
  cmd.spec.power.frames_given = !vm["frames"].defaulted();
  if (vm.count("help")) {
    std::ostringstream s;
    s << kUsageHead << opts << kExitCodes;
    cmd.kind = Command::kHelp;
    cmd.help = s.str();
    return cmd;
  }
  if (vm.count("version")) {
    cmd.kind = Command::kVersion;
    return cmd;
  }
  if (vm.count("list-timing")) {
    cmd.kind = Command::kListTiming;
    run::soc_config(cmd.spec);  // the overrides, checked
    return cmd;
  }
  run::validate(cmd.spec);
  return cmd;
}

}  // namespace gap8::cli
