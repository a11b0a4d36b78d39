#pragma once
// The figures of one kick and of the session, each an SVG text.
// Colours (colours.hpp): IMU red, video blue, sensor axes orange/green/purple.
#include <string>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/figure.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::report {

/// Samples [first, last] shown for kick k: its motion widened by settings.margin_s.
struct KickWindow {
  std::size_t first = 0, last = 0;
};
KickWindow kick_window(const io::AnalysisDir& a, std::size_t k, const ReportSettings& s);

/// Rows of the aligned validation samples that belong to kick k (its "kick"
/// column when present, else the rows inside the kick's time window).
std::vector<std::size_t> validation_rows(const io::AnalysisDir& a, std::size_t k, const AlignedSamples& v,
                                         const ReportSettings& s);

/// The figures of kick k (0-based): trajectory_3d, side_view, top_view, speed,
/// acceleration and angular_rate (those two when signals.csv was present) and,
/// with validation samples, bland_altman.
std::vector<Figure> kick_figures(const io::AnalysisDir& a, std::size_t k, const ValidationData* v,
                                 const ReportSettings& s);

/// Speed over the whole recording with each kick shaded.
Figure session_figure(const io::AnalysisDir& a, const ReportSettings& s);

}  // namespace kt::report
