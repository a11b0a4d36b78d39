#pragma once
// Still-pose detection for calibration recordings.
//
// A calibration recording holds the sensor still in many orientations with
// motion between. A sample is "still" when, over a centred sliding window of
// `window_s`, both the accelerometer and the gyroscope fluctuate no more than
// their noise floor:
//
//     s_a(k) = sqrt( (var a_x + var a_y + var a_z) / 3 )   over the window around k
//     s_w(k) = sqrt( (var w_x + var w_y + var w_z) / 3 )
//     still(k)  <=>  s_a(k) <= thr_a  and  s_w(k) <= thr_w
//     thr = clamp(noise_floor_factor * quantile_q(s), min_std, max_std)
//
// The noise floor is the low quantile of the windowed deviation over the whole
// recording (a calibration recording is mostly still, so its low quantile is
// pure sensor noise); the clamp keeps noise-free input usable and makes a
// recording that never stops yield no poses. Runs of still samples are trimmed
// by `trim_s` at both ends and kept when they last at least `min_duration_s`.
// The same windowed-variance idea is Tedaldi et al. (ICRA 2014), sec. IV-A.
#include <cstddef>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt::calib {

struct StillPoseSettings {
  double window_s = 0.25;              ///< sliding window of the motion statistic
  double min_duration_s = 1.0;         ///< a still pose lasts at least this long (after trimming)
  double trim_s = 0.1;                 ///< dropped at both ends of a still run
  double noise_floor_quantile = 0.05;  ///< which quantile of the windowed deviation is the noise floor
  double noise_floor_factor = 4.0;     ///< still when the windowed deviation <= factor * noise floor
  double min_accel_std_mps2 = 0.01;    ///< thresholds never below these (noise-free input)
  double min_gyro_std_radps = 0.002;
  double max_accel_std_mps2 = 0.1;  ///< and never above these (a recording that never stops)
  double max_gyro_std_radps = 0.03;

  void validate() const;  ///< throws kt::InputError naming the bad field
};

/// One still interval [first_sample, end_sample).
struct StillPose {
  std::size_t first_sample = 0;
  std::size_t end_sample = 0;  ///< one past the last sample
  double start_s = 0.0;
  double end_s = 0.0;  ///< time of the last sample
  Vec3 accel_mean_mps2 = Vec3::Zero();
  Vec3 gyro_mean_radps = Vec3::Zero();
  Vec3 accel_std_mps2 = Vec3::Zero();  ///< per-axis standard deviation over the whole pose
  Vec3 gyro_std_radps = Vec3::Zero();
  /// Largest |value| / full scale on any axis inside the pose (0 when the full scale is unknown).
  double accel_peak_fraction_of_full_scale = 0.0;
  double gyro_peak_fraction_of_full_scale = 0.0;

  std::size_t count() const { return end_sample - first_sample; }
};

struct StillPoseDetection {
  std::vector<StillPose> poses;
  double accel_noise_floor_mps2 = 0.0;  ///< quantile of the windowed deviation
  double gyro_noise_floor_radps = 0.0;
  double accel_threshold_mps2 = 0.0;  ///< thresholds used
  double gyro_threshold_radps = 0.0;
};

/// Finds the still poses. Throws kt::InputError when the recording is shorter
/// than one window or has no usable sample rate.
StillPoseDetection detect_still_poses(const ImuRecording& rec, const StillPoseSettings& settings = {});

/// Mean and per-axis deviation of samples [first, end) (helper, also used by tests).
StillPose summarise_pose(const ImuRecording& rec, std::size_t first, std::size_t end);

}  // namespace kt::calib
