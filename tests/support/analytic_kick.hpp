#pragma once
// A hand-built analysis folder with known truth, for the report's tests (no
// dependence on a reconstruction method): a session of still phases and kicks
// shaped like the paper's instep kick (Yu et al. 2022, Figs. 3-5): the foot
// swings about a pivot L = 0.9 m above it while the pivot moves forward,
//     p(t) = p0 + R_z(psi) [ d(t) + L sin th(t),  w(t),  L (1 - cos th(t)) ],
// th(t) a minimum-jerk angle 0 -> -th_b (backswing) -> +th_f (forward swing)
// -> 0 (follow-through), d(t) a minimum-jerk forward step, w(t) a small
// sideways bulge. The sensor pitches with the leg: q = R_z(psi) R_y(th).
// Velocity, specific force and angular rate come from finite differences of
// the closed form (h = 1e-5 s), so they are exact to ~1e-6.
#include <filesystem>

#include "kicktrack/io/read_results.hpp"

namespace kt::test {

struct AnalyticKickSettings {
  double rate_hz = 200.0;
  double rest_s = 1.0;  ///< still before, between and after the kicks
  int kicks = 2;
  double accel_full_scale_mps2 = 16.0 * 9.80665;  ///< specific force is clipped here (saturation)
};

/// The default session with a single kick.
inline AnalyticKickSettings one_kick() {
  AnalyticKickSettings s;
  s.kicks = 1;
  return s;
}

/// The analytic session as read_analysis_dir would return it.
io::AnalysisDir analytic_kick_session(const AnalyticKickSettings& s = {});

/// Writes kicks.json, trajectory.csv, attitude.csv and signals.csv (the
/// formats of io/read_results.hpp) into `dir`.
void write_analysis_files(const io::AnalysisDir& a, const std::filesystem::path& dir);

}  // namespace kt::test
