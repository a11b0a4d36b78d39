#pragma once
// Figures of a session of many kicks (docs/report.md "Session"):
//   kicks_peak_speed_time   each kick's peak speed against its time in the session
//   kicks_backswing_time    each kick's backswing height against its time
//   kicks_peak_speed_hist   distribution of the peak speeds
//   kicks_backswing_hist    distribution of the backswing heights
//   kicks_speed             speed against time from each kick's own peak: median and
//                           10-90 % band over the kicks (two or more)
//   kicks_height            height above the rest against time from the peak, likewise
// No legend of every kick: the page's script draws the kick selected in the table
// into each figure's highlight layer (plot2d.hpp highlight_layer) from the curves of
// session_curves_json().
#include <string>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/figure.hpp"
#include "kicktrack/report/plot2d.hpp"
#include "kicktrack/report/report.hpp"

namespace kt::report {

/// The time grid of the comparison curves: -0.5 s to +0.3 s around each kick's peak, 10 ms.
std::vector<double> comparison_grid_s();

/// Speed |v| (m/s) and height above the rest before the kick (m) of kick k on
/// comparison_grid_s() (linear interpolation; NaN outside the recording).
struct KickCurves {
  std::vector<double> speed_mps, height_m;
};
KickCurves kick_curves(const io::AnalysisDir& a, std::size_t k);

/// The labellings of a speed axis: km/h (shown first) and m/s.
std::vector<AxisUnits> speed_units(const std::string& what);
/// The labellings of a session time axis in s from the first sample: m:ss and,
/// when the session's start time of day is known, clock time.
std::vector<AxisUnits> session_time_units(const io::AnalysisDir& a);

/// The session figures above (none for fewer than two kicks);
/// `curves` holds kick_curves() of every kick.
std::vector<Figure> comparison_figures(const io::AnalysisDir& a, const ReportSettings& s,
                                       const std::vector<KickCurves>& curves);

/// {"grid": [s], "kicks": [{"n", "t" (s from the first sample), "v" (peak m/s),
///  "h" (backswing m), "speed": [m/s on the grid], "height": [m]}]} for the page's script.
std::string session_curves_json(const io::AnalysisDir& a, const std::vector<KickCurves>& curves);

}  // namespace kt::report
