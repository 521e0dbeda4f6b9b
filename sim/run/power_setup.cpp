#include "sim/run/power_setup.hpp"

#include <cstdlib>

#include "sim/error.hpp"
#include "sim/file_io.hpp"
#include "sim/power/power_report.hpp"

namespace gap8::run {

PowerSetup::PowerSetup(const RunSpec& spec, soc::SocConfig& cfg)
    : spec_(spec.power), explicit_(spec.power.wanted()), report_(spec.want_report || !spec.report_json.empty()),
      page_(!spec.report_html.empty()) {
  // --summary too: a program that marks frames gets its power per frame there (nothing else is
  // printed for the others).
  // The HTML page alone does not start the model: it shows power when a power option or the JSON
  // report asked for it.
  if (!explicit_ && !report_ && !spec.summary) return;
  std::string path = spec_.params_path;
  if (path.empty() && !spec_.default_params_path.empty() && std::getenv("GAP8SIM_POWER_PARAMS") == nullptr)
    path = spec_.default_params_path;
  if (path.empty()) path = power::default_power_params_path();
  if (path.empty()) {
    if (!explicit_) return;  // only the report: it goes without its power object
    throw NoInputError("cannot find the power parameters gap8_power.json (beside gap8sim, in share/gap8sim or "
                       "$GAP8SIM_POWER_PARAMS); give --power-params FILE");
  }
  try {
    params_ = std::make_unique<power::PowerParams>(power::load_power_params(path));
  } catch (const power::PowerError& e) {
    if (explicit_) throw BadInputError(std::string("bad power parameter file: ") + e.what());
    note_ = std::string("power object left out of the JSON report: bad power parameter file: ") + e.what();
    note_is_warning_ = true;
    return;
  }
  power::OperatingPointRequest req;
  req.preset = spec_.op;
  req.fc_mhz = spec.fc_mhz;
  req.cl_mhz = spec.cl_mhz;
  req.vdd = spec_.vdd;
  try {
    op_point_ = power::resolve_operating_point(*params_, req, warnings_);
  } catch (const power::PowerError& e) {
    params_.reset();
    if (explicit_) throw UsageError(e.what());
    note_ = std::string("power object left out of the JSON report: ") + e.what();
    return;
  }
  cfg.fc_mhz = op_point_.fc_mhz;
  cfg.cl_mhz = op_point_.cl_mhz;
}

void PowerSetup::attach(soc::Gap8Soc& soc) {
  if (!params_ || soc.config().functional) return;  // (the operating point set the clocks; no figures)
  // The report page draws the waveform (the report's power.waveform).
  bool waveform = !spec_.csv.empty() || !spec_.vcd.empty() || !spec_.html.empty() || page_;
  meter_ = std::make_unique<power::PowerMeter>(soc, power::PowerModel(*params_, op_point_), waveform ? spec_.bin_ps : 0);
  meter_->set_window(spec_.window, spec_.window_given());
  meter_->attach();
}

void PowerSetup::finish(const std::string& program, std::vector<std::string>& warnings, std::string& text,
                        std::vector<std::string>& output_errors) {
  if (!meter_) return;
  meter_->finish();
  if (explicit_ || report_ || meter_->frame_window().found)  // where power figures are shown
    for (const std::string& w : meter_->warnings()) warnings.push_back(w);
  if (explicit_ && !meter_->window().found && spec_.window != "run")
    warnings.push_back("power: the program never marked '" + spec_.window + "': the figures cover the whole run");
  power::PowerSummaryOptions o{spec_.frames_chosen() ? spec_.frames : 0, warnings_};
  if (spec_.table) text += power::power_table(*meter_, o);
  // Each file's text is made only where it is written.
  auto write = [&](const std::string& path, const auto& content, const char* what) {
    if (path.empty()) return;
    if (std::string e = sim::write_file(path, content(), what); !e.empty()) output_errors.push_back(e);
  };
  write(spec_.csv, [&] { return power::waveform_csv(*meter_); }, "power CSV");
  write(spec_.vcd, [&] { return power::waveform_vcd(*meter_, program); }, "power VCD");
  write(spec_.html, [&] { return power::waveform_html(*meter_, program); }, "power HTML");
}

void PowerSetup::add_to_report(profile::Json& report) const {
  if (meter_)
    report["power"] = power::power_json(*meter_, power::PowerSummaryOptions{spec_.frames_chosen() ? spec_.frames : 0, warnings_});
}

std::optional<profile::FramePower> PowerSetup::frame_power() const {
  return meter_ ? power::frame_power(*meter_) : std::nullopt;
}

}  // namespace gap8::run
