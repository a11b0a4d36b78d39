#pragma once
// Validation of one IMU kick against the two-view video (Yu et al. 2022, sec. 3):
//
//   video_kinematics   low-pass + differentiate the merged video positions   (two_views.hpp)
//   align_time         video clock offset from the IMU clock                 (time_align.hpp)
//   resample           video interpolated at the IMU sample times
//   align_space        heading (one rotation about z) and origin             (spatial_align.hpp)
//   compare            path length, RMSE, peak speed, backswing, Bland-Altman (agreement.hpp)
//
// Fit window: the clock offset (speed correlation) and the heading are fitted
// on the kick from its start to fit_after_peak_s after the IMU's peak speed
// (FitWindow::start_to_peak, default), not on the whole kick: the swing to
// the peak is the most distinctive part of the speed profile, and the IMU's
// drift grows with the time since the start, so a method whose kick ends late
// (the paper's, whose speed does not come back to zero) would otherwise pull
// the offset and the heading towards its drift. FitWindow::whole_kick uses
// [start_s, end_s].
//
// Common instants: the IMU sample times from `rest_window_s` before the kick's
// start_s to its end_s (kicks.json, IMU clock); the filtered video position and
// velocity are linearly interpolated at t_imu + time_offset_s. Metrics use the
// samples in [start_s, end_s] that the video covers; a video ending before
// end_s (but after the fit window) is a warning, one missing the kick's start
// or the fit window an error. Everything is expressed in the video frame
// (x forward, y the kicker's left, z up) with the origin at the foot's rest
// position before the kick as seen by the video.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/validate/agreement.hpp"
#include "kicktrack/validate/spatial_align.hpp"
#include "kicktrack/validate/two_views.hpp"

namespace kt::validate {

enum class TimeAlignment {
  speed_correlation,  ///< maximise the correlation of the speed profiles (default)
  motion_start,       ///< the paper's: first time each speed reaches motion_threshold_mps
  fixed,              ///< fixed_offset_s as given
};

enum class FitWindow {
  start_to_peak,  ///< [start_s, t_peak + fit_after_peak_s] (default)
  whole_kick,     ///< [start_s, end_s]
};

struct ValidationSettings {
  double video_cutoff_hz = 12.0;  ///< low-pass of the video positions before differentiating
  TimeAlignment time_alignment = TimeAlignment::speed_correlation;
  double fixed_offset_s = 0.0;        ///< video time minus IMU time, for TimeAlignment::fixed
  double motion_threshold_mps = 0.5;  ///< start of motion, for TimeAlignment::motion_start
  double correlation_pad_s = 0.3;     ///< IMU samples this long before (and after) the fit window join the correlation
  FitWindow fit_window = FitWindow::start_to_peak;
  double fit_after_peak_s = 0.3;  ///< end of the fit window after the IMU's peak speed (start_to_peak)
  /// A weaker speed correlation is an error (wrong kick or files, or a video too
  /// short). True matches give r > 0.99 on simulated kicks (both methods); a
  /// video ending before the peak speed matched a wrong offset with r = 0.84.
  double min_correlation = 0.9;
  OriginAlignment origin = OriginAlignment::rest_before_kick;
  double rest_window_s = 0.1;  ///< the rest before the kick (origin alignment)
  /// Which kick of kicks.json (0-based); unset: the one whose speed profile
  /// matches the video best.
  std::optional<std::size_t> kick_index;
  /// Pairing checks (is the video of this kick?): IMU and video peak speeds
  /// differing by more than warn_peak_speed_pct (%) give a "pairing_peak_speed"
  /// warning, by more than max_peak_speed_pct an error; a clock offset beyond
  /// max_clock_offset_s (s) is an error (two recordings of one session).
  double warn_peak_speed_pct = 20.0;
  double max_peak_speed_pct = 50.0;
  /// The kick's fast part (the time its speed stays above half the peak,
  /// pairing.hpp) in the IMU and in the video differing by more than
  /// warn_fast_part_pct (%) gives a "pairing_fast_part" warning, by more than
  /// max_fast_part_pct an error; not checked where the video cuts it.
  double warn_fast_part_pct = 25.0;
  double max_fast_part_pct = 50.0;
  double max_clock_offset_s = 3600.0;
  /// The video's kick direction (horizontal, forward swing) more than this
  /// (degrees) off the side view's forward axis, either way: an error (the side
  /// and front views swapped, or their axis mappings wrong).
  double max_kick_axis_angle_deg = 60.0;

  void validate() const;  ///< throws kt::InputError
};

/// The kick metrics both systems give, same definitions as kick/metrics.hpp
/// (computed by kt::kick_metrics on the common samples of [start_s, end_s]).
struct SystemMetrics {
  double peak_speed_mps = 0.0;
  double peak_speed_time_s = 0.0;  ///< IMU clock
  double backswing_height_m = 0.0;
  double backswing_top_time_s = 0.0;
  double path_length_m = 0.0;
};

struct KickValidation {
  std::size_t kick_index = 0;
  double kick_start_s = 0.0, kick_end_s = 0.0;  ///< IMU clock
  double fit_end_s = 0.0;                       ///< end of the offset and heading fit window (IMU clock)
  double compared_until_s = 0.0;                ///< last common instant (kick_end_s unless the video ends earlier)
  TimeAlignment time_alignment = TimeAlignment::speed_correlation;
  double time_offset_s = 0.0;      ///< video time (side view clock) minus IMU time
  double speed_correlation = 0.0;  ///< r of the speed profiles at that offset
  SpatialAlignment space;          ///< heading and origin
  Vec3 kick_direction_video = Vec3::UnitX();
  // The video as merged (summary of two_views).
  double video_rate_hz = 0.0;
  double front_minus_side_s = 0.0, front_minus_side_common_m = 0.0, common_axis_rms_difference_m = 0.0;
  double video_cutoff_hz = 0.0;
  // Common instants (IMU clock), video frame.
  std::vector<double> t_s;
  std::vector<Vec3> p_imu_m, p_video_m, v_imu_mps, v_video_mps;
  std::vector<std::uint8_t> in_kick;  ///< 1 for samples in [start_s, end_s]
  // Comparison over the kick.
  SystemMetrics imu, video;
  double peak_speed_error_pct = 0.0;  ///< 100 (imu - video) / video
  double backswing_height_error_pct = 0.0;
  double path_length_error_pct = 0.0;
  double position_rmse_m = 0.0;  ///< sqrt(mean |p_imu - p_video|^2)
  Vec3 position_rmse_axis_m = Vec3::Zero();
  double velocity_rmse_mps = 0.0;                 ///< sqrt(mean |v_imu - v_video|^2)
  double velocity_rmse_kick_direction_mps = 0.0;  ///< of the velocity component along the kick direction
  double speed_rmse_mps = 0.0;                    ///< of |v|
  std::array<BlandAltman, 3> bland_altman;        ///< position per axis, IMU minus video
  std::size_t samples_in_kick = 0;
  /// The fast part's duration (s) in each system (pairing.hpp); unset where the video cuts it.
  std::optional<double> fast_part_imu_s, fast_part_video_s;
  std::vector<Warning> warnings;
};

/// Validates one kick of the analysis against the merged video.
KickValidation validate_kick(const io::AnalysisDir& imu, const VideoTrajectory& video,
                             const ValidationSettings& settings);

/// Table 1 of the paper over a set of kicks, plus repeated-measures limits of
/// agreement per axis (kicks as subjects) and Bland-Altman of the per-kick
/// peak speed and backswing height.
struct SetSummary {
  std::size_t kicks = 0;
  double path_length_imu_m = 0.0, path_length_video_m = 0.0;  ///< means
  double position_rmse_m = 0.0, velocity_rmse_mps = 0.0, velocity_rmse_kick_direction_mps = 0.0;
  double peak_speed_imu_mps = 0.0, peak_speed_video_mps = 0.0;
  double peak_speed_abs_error_pct = 0.0;  ///< mean of |error|
  double backswing_height_imu_m = 0.0, backswing_height_video_m = 0.0;
  double backswing_height_abs_error_pct = 0.0;                     ///< mean of |error|
  std::optional<std::array<RepeatedMeasuresLoa, 3>> position_loa;  ///< >= 2 kicks
  std::optional<BlandAltman> peak_speed_ba, backswing_height_ba;   ///< >= 3 kicks
};

SetSummary summarize(const std::vector<KickValidation>& kicks);

}  // namespace kt::validate
