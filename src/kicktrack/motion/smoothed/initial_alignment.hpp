#pragma once
// Initial alignment from the still period at the start of a recording:
// gyro bias = mean gyro, roll and pitch from the mean specific force, yaw such
// that the sensor x axis points along world x horizontally (core/rotation.hpp).
//
// With f = mean specific force (sensor frame) and u = f/|f| (world up in the
// sensor frame), the rows of R_world_sensor are
//   x_w = normalize(e_x - (e_x . u) u),  y_w = u x x_w,  z_w = u
// (e_y - (e_y . u) u takes the place of e_x when the sensor x axis is within
// 1 degree of vertical; then world y is the horizontal sensor y). g = |f|.
//
// Robust to a still period whose ends are not still (StillConsistency): the
// detector's "still" means zero velocity to within a planted foot's roll
// (shoe_detector.hpp, 0.1 rad/s per sample), not zero rate, and its window
// smears the onset of the first motion into the rest. The period is cut into
// blocks of L samples with mean rates m_j; with m~ the per-axis median of the
// m_j, only blocks with |m_j - m~|^2 / sigma_b^2 <= gate (chi-square, 3 dof;
// sigma_b = the zero-rate update's sigma for a block of that length) enter the
// means: a turn at the end of the rest would otherwise become a gyro bias and,
// over the whole recording, heading drift (docs/method-smoothed.md section 3).
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct InitialAlignment {
  Quat q_world_sensor = Quat::Identity();
  Vec3 gyro_bias_radps = Vec3::Zero();
  double gyro_bias_sigma_radps = 0.0;  ///< standard error of the mean gyro
  double gravity_mps2 = 9.80665;
  std::size_t still_samples = 0;     ///< samples of the still period that entered the means
  std::size_t rejected_samples = 0;  ///< samples of the still period left out as not consistent with zero rate
  bool from_still_period = false;    ///< false: fallback to the first samples
};

/// Which samples of the still period may enter the means (see above).
/// block_samples = 0: all of them.
struct StillConsistency {
  std::size_t block_samples = 0;
  double block_rate_sigma_radps = 0.0;
  double gate_chi2 = 16.27;  ///< 3 dof, 0.1 % false rejection
};

/// Aligns on the first run of stationary samples when it starts within the
/// first `fallback_samples` and lasts at least `min_still_samples`; otherwise
/// on the first `fallback_samples` samples.
InitialAlignment initial_alignment(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary,
                                   std::size_t min_still_samples, std::size_t fallback_samples,
                                   const StillConsistency& consistency = {});

/// R_world_sensor from the mean specific force by the construction above.
Mat3 level_from_specific_force(const Vec3& f_sensor_mps2);

}  // namespace kt
