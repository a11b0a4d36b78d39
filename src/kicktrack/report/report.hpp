#pragma once
// `kicktrack report`: figures (SVG) and one self-contained HTML page from an
// analysis folder and, optionally, a validation folder (docs/report.md).
//
//   DIR/report.html                    the session first (kick table, figures over the
//                                      session, comparison), then each kick's detail:
//                                      inline for up to inline_kicks_max kicks, else
//                                      loaded on demand from DIR/kicks/kick<N>.js
//   DIR/session_speed.svg              speed over the recording, kicks shaded
//   DIR/kicks_<figure>.svg             session figures (comparison_figures.hpp)
//   DIR/kick<N>_<figure>.svg           inline kicks: trajectory_3d, side_view, top_view,
//                                      speed, acceleration, angular_rate and, with
//                                      validation, video_overlay, bland_altman
//   DIR/kicks/kick<N>.js               more kicks: kick N's section and 3D view data
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::report {

struct ReportSettings {
  std::string title = "kicktrack report";
  double figure_width_px = 640.0;
  double figure_height_px = 400.0;
  int triads_per_kick = 9;      ///< sensor axes drawn along each kick's path in the 3D figure
  double margin_s = 0.25;       ///< shown before a kick's start and after its end in its figures
  int view_max_points = 600;    ///< per kick in the interactive 3D view (decimated beyond)
  bool write_svg_files = true;  ///< also write each figure as DIR/*.svg
  /// Up to this many kicks, every kick's detail is in the page; beyond, each
  /// is written to DIR/kicks/kick<N>.js and loaded when the kick is chosen.
  int inline_kicks_max = 12;

  void validate() const;  ///< throws kt::InputError naming the setting
};

struct ReportFiles {
  std::filesystem::path html;
  std::vector<std::filesystem::path> svgs;
  std::size_t kick_scripts = 0;  ///< DIR/kicks/kick<N>.js files
  std::size_t html_bytes = 0;
  std::size_t total_bytes = 0;     ///< of every file written
  std::vector<std::string> notes;  ///< what the page says about the validation data (missing parts, frame map)
};

/// The report's files (name in DIR, content), all made in memory.
struct RenderedReport {
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> notes;  ///< as ReportFiles::notes
};

/// Called after each kick's figures are made: (kicks done, kicks in all).
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// Renders every figure and the page. `validation` may be null. Throws
/// kt::InputError when the analysis has no trajectory or a setting is bad.
RenderedReport render_report(const io::AnalysisDir& analysis, const ValidationData* validation,
                             const ReportSettings& settings = {}, const ProgressFn& progress = {});

/// Renders the report, then writes it into `out` atomically (io/atomic_dir.hpp:
/// every file is staged next to `out` and moved in only when all are written,
/// so a failure leaves `out` as it was; files with the same names are
/// replaced). Throws kt::InputError as render_report, or when `out` cannot be
/// written.
ReportFiles write_report(const io::AnalysisDir& analysis, const ValidationData* validation,
                         const std::filesystem::path& out, const ReportSettings& settings = {},
                         const ProgressFn& progress = {});

}  // namespace kt::report
