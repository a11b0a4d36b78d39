#pragma once
// Scoring one method's analysis of one simulated recording against the
// simulator's truth, kick by kick. Every metric is defined in
// docs/accuracy-metrics.md; the numbers in brackets below refer to its sections.
//
//  matching [2]: a detected kick belongs to the true kick whose motion interval
//    [start_s, end_s] (true kick metrics) holds the detected peak-speed time;
//    a detection in no true interval is a false detection.
//  trajectory [3]: over the true kick's samples i = s..e, both trajectories
//    relative to their position at s; the IMU trajectory turned about the
//    vertical by the one heading angle ψ that minimises the horizontal squared
//    error (2-D Procrustes, closed form):
//        ψ = atan2( Σ (x_i y'_i - y_i x'_i), Σ (x_i x'_i + y_i y'_i) )
//    (x, y) IMU, (x', y') truth; then
//        position RMSE = sqrt( mean_i |Rz(ψ) p_i - p'_i|² )   (3-D)
//        velocity RMSE = sqrt( mean_i |Rz(ψ) v_i - v'_i|² )   (3-D)
//  kick metrics [4]: peak speed, backswing height, path length of the matched
//    detection (the one with the highest peak speed if several) against the
//    true kick's metrics.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::bench {

/// One true kick as one method saw it.
struct KickScore {
  std::uint64_t seed = 0;
  std::size_t kick_number = 1;  ///< within the recording, from 1 (as in kicks.json and every other output)
  int detections = 0;           ///< matched detections (1 = detected exactly once)
  bool method_failed = false;   ///< the method threw on this recording: no trajectory, no detection
  // truth (true kick metrics)
  double true_peak_speed_mps = 0.0;
  double true_backswing_height_m = 0.0;
  double true_path_length_m = 0.0;
  std::size_t saturated_samples = 0;  ///< recorded samples of the kick with a saturated axis
  // the method's kick metrics (when detected)
  std::optional<double> peak_speed_mps, backswing_height_m, path_length_m;
  std::optional<double> peak_speed_sigma_mps, backswing_height_sigma_m;  ///< the method's 1-sigma, when it gives one
  // trajectory over the true kick window (when the method ran)
  std::optional<double> position_rmse_m, velocity_rmse_mps, velocity_rmse_along_kick_mps, heading_deg;
};

struct RecordingScore {
  std::vector<KickScore> kicks;
  int false_detections = 0;
};

/// Heading ψ (rad) that turns `imu` onto `truth` about z (both relative to their first point).
double align_heading_rad(const std::vector<Vec3>& imu_rel, const std::vector<Vec3>& truth_rel);

/// Scores `analysis` (one method's result on sim.recording).
RecordingScore score_recording(const sim::Simulation& sim, const Analysis& analysis);

/// Every true kick of `sim` scored as missed by a method that failed on it.
RecordingScore score_failure(const sim::Simulation& sim);

}  // namespace kt::bench
