// `kicktrack report --in ANALYZE_DIR [--validation VALIDATE_DIR] --out DIR`:
// figures (SVG) and report.html (docs/report.md); `--in DIR1 DIR2 ...` compares sessions.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/sessions_page.hpp"
#include "kicktrack/report/validation_data.hpp"
#include "terminal.hpp"

namespace kt::app {
namespace {

struct ReportOptions {
  std::vector<std::string> in;
  std::string validation, out;
  bool quiet = false;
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
      found =
          found || (std::abs(m.start_s - *start) <= tolerance_s && (!end || std::abs(m.end_s - *end) <= tolerance_s) &&
                    (!peak || std::abs(m.peak_speed_mps - *peak) <= 0.05 * m.peak_speed_mps));
    if (!found)
      throw InputError({validation_dir, {}, {}},
                       fmt::format("validates a kick at {:.3f} s (IMU peak speed {:.2f} m/s) that the analysis in "
                                   "--in does not have: a validation of another analysis",
                                   *start, peak.value_or(0.0)));
  }
}

/// Several analysis folders: each one's report in OUT/<name>/ and a page comparing them in OUT/report.html.
void run_sessions(const ReportOptions& o) {
  if (!o.validation.empty())
    throw kt::InputError({o.validation, {}, {}}, "--validation goes with a single --in folder");
  std::vector<kt::io::AnalysisDir> sessions;
  for (const std::string& d : o.in) sessions.push_back(kt::io::read_analysis_dir(d));
  kt::app::Progress progress(!o.quiet, static_cast<double>(sessions.size()));
  const auto files =
      kt::report::write_sessions_report(sessions, o.out, o.settings, [&](std::size_t done, std::size_t n) {
        progress.update(static_cast<double>(done), fmt::format("session {} of {}", done, n));
      });
  progress.clear();
  fmt::print("report: {} ({:.0f} kB) comparing {} sessions; each session's report in {}/<name>/report.html\n",
             files.html.string(), static_cast<double>(files.html_bytes) / 1024.0, sessions.size(), o.out);
  for (const auto& s : sessions)
    kt::app::print_warnings(s.warnings, s.kicks, s.trajectory.size() ? s.trajectory.t_s.front() : 0.0,
                            s.dir.filename().string() + ": ");
}

void run_report(const ReportOptions& o) {
  check_options([&] { o.settings.validate(); });
  for (const std::string& d : o.in) check_not_inside(d, o.out, "--in");
  check_not_inside(o.validation, o.out, "--validation");
  if (o.in.size() > 1) return run_sessions(o);
  const kt::io::AnalysisDir analysis = kt::io::read_analysis_dir(o.in.front());
  std::unique_ptr<kt::report::ValidationData> validation;
  if (!o.validation.empty())
    validation = std::make_unique<kt::report::ValidationData>(kt::report::read_validation_dir(o.validation));
  if (validation) check_same_analysis(analysis, *validation, o.validation);
  kt::report::ReportFiles files;
  {
    kt::app::Progress progress(!o.quiet, static_cast<double>(std::max<std::size_t>(analysis.kicks.size(), 1)));
    files =
        kt::report::write_report(analysis, validation.get(), o.out, o.settings, [&](std::size_t done, std::size_t n) {
          progress.update(static_cast<double>(done), fmt::format("report: kick {} of {}", done, n));
        });
  }
  fmt::print("report: {} ({:.0f} kB), {} SVG figures{}, {} kick{}{}\n", files.html.string(),
             static_cast<double>(files.html_bytes) / 1024.0, files.svgs.size(),
             files.kick_scripts ? fmt::format(", {} kick details in {}/kicks/", files.kick_scripts, o.out) : "",
             analysis.kicks.size(), analysis.kicks.size() == 1 ? "" : "s", validation ? ", with validation" : "");
  for (const auto& note : files.notes) fmt::print(stderr, "report: note: {}\n", note);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto opts = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Figures (SVG) and a self-contained HTML report of an analysis");
  cmd->add_option("--in", opts->in,
                  "Analysis folder written by `kicktrack analyze`; several folders: a page comparing the sessions "
                  "(players, feet) side by side, with each one's report in OUT/<name>/")
      ->required()
      ->expected(1, -1);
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
  cmd->add_option("--inline-kicks-max", opts->settings.inline_kicks_max,
                  "Up to this many kicks each kick's detail is in the page; beyond, in OUT/kicks/kick<N>.js, loaded "
                  "on demand")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opts->quiet, "No progress bar");
  cmd->callback([opts] { run_report(*opts); });
}

}  // namespace kt::app
