// `kicktrack report --in ANALYZE_DIR [--validation VALIDATE_DIR] --out DIR`:
// figures (SVG) and a self-contained report.html (docs/report.md).
#include <fmt/format.h>

#include <filesystem>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>
#include <string>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::app {
namespace {

struct ReportOptions {
  std::string in, validation, out;
  kt::report::ReportSettings settings;
};

/// The validation must be of this analysis: each validated kick starts and ends where a kick of the analysis
/// does (within 2 samples), with the same IMU peak speed (within 5 %: the validation's is over the common samples).
void check_same_analysis(const kt::io::AnalysisDir& analysis, const kt::report::ValidationData& v,
                         const std::string& validation_dir) {
  std::vector<const kt::report::ValidationMetrics*> kicks;
  for (const auto& k : v.per_kick) kicks.push_back(&k);
  if (kicks.empty()) kicks.push_back(&v.overall);
  const double tolerance_s = analysis.sample_rate_hz > 0.0 ? 2.0 / analysis.sample_rate_hz : 0.05;
  for (const auto* k : kicks) {
    const std::optional<double> start = k->number("kick_start_s"), end = k->number("kick_end_s"),
                                peak = k->number("peak_speed_imu_mps");
    if (!start) continue;
    bool found = false;
    for (const KickMetrics& m : analysis.kicks)
      found = found || (std::abs(m.start_s - *start) <= tolerance_s && (!end || std::abs(m.end_s - *end) <= tolerance_s) &&
                        (!peak || std::abs(m.peak_speed_mps - *peak) <= 0.05 * m.peak_speed_mps));
    if (!found)
      throw InputError({validation_dir, {}, {}},
                       fmt::format("validates a kick at {:.3f} s (IMU peak speed {:.2f} m/s) that the analysis in "
                                   "--in does not have: a validation of another analysis",
                                   *start, peak.value_or(0.0)));
  }
}

void run_report(const ReportOptions& o) {
  check_options([&] { o.settings.validate(); });
  check_not_inside(o.in, o.out, "--in");
  check_not_inside(o.validation, o.out, "--validation");
  const kt::io::AnalysisDir analysis = kt::io::read_analysis_dir(o.in);
  std::unique_ptr<kt::report::ValidationData> validation;
  if (!o.validation.empty())
    validation = std::make_unique<kt::report::ValidationData>(kt::report::read_validation_dir(o.validation));
  if (validation) check_same_analysis(analysis, *validation, o.validation);
  const auto files = kt::report::write_report(analysis, validation.get(), o.out, o.settings);
  fmt::print("report: {} ({:.0f} kB), {} SVG figures, {} kick{}{}\n", files.html.string(),
             static_cast<double>(files.html_bytes) / 1024.0, files.svgs.size(), analysis.kicks.size(),
             analysis.kicks.size() == 1 ? "" : "s", validation ? ", with validation" : "");
  for (const auto& note : files.notes) fmt::print("report: note: {}\n", note);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto opts = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Figures (SVG) and a self-contained HTML report of an analysis");
  cmd->add_option("--in", opts->in, "Analysis folder written by `kicktrack analyze`")->required();
  cmd->add_option("--validation", opts->validation, "Folder written by `kicktrack validate` (optional)");
  cmd->add_option("--out", opts->out, "Report folder (report.html and *.svg)")->required();
  cmd->add_option("--title", opts->settings.title, "Title of the page")->capture_default_str();
  cmd->add_option("--triads", opts->settings.triads_per_kick, "Sensor axes drawn along each kick's 3D path")
      ->capture_default_str();
  cmd->add_option("--margin-s", opts->settings.margin_s, "Time shown before and after each kick (s)")
      ->capture_default_str();
  cmd->add_option("--view-max-points", opts->settings.view_max_points,
                  "Samples per kick in the interactive 3D view (decimated beyond)")
      ->capture_default_str();
  cmd->add_flag("!--no-svg", opts->settings.write_svg_files, "Write report.html only, no separate SVG files");
  cmd->callback([opts] { run_report(*opts); });
}

}  // namespace kt::app
