// `kicktrack report --in ANALYZE_DIR [--validation VALIDATE_DIR] --out DIR`:
// figures (SVG) and a self-contained report.html (docs/report.md).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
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

void run_report(const ReportOptions& o) {
  check_options([&] { o.settings.validate(); });
  std::error_code ec;
  if (std::filesystem::weakly_canonical(o.out, ec) == std::filesystem::weakly_canonical(o.in, ec))
    throw UsageError("--out must be another folder than --in (the report replaces its --out folder whole)");
  const kt::io::AnalysisDir analysis = kt::io::read_analysis_dir(o.in);
  std::unique_ptr<kt::report::ValidationData> validation;
  if (!o.validation.empty())
    validation = std::make_unique<kt::report::ValidationData>(kt::report::read_validation_dir(o.validation));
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
