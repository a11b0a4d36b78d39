#pragma once
// Gyroscope scale and misalignment from the turns between still poses.
//
// Between two consecutive still poses i and j the sensor turns; integrating
// the corrected rate over the samples of the turn must carry the gravity
// direction of pose i onto that of pose j (Tedaldi, Pretto & Menegatti, ICRA
// 2014, sec. IV-C, eq. (13)-(16)):
//
//     w_c(k) = M_g (w(k) - b_g)                     corrected rate, M_g 3x3 (9 parameters)
//     R_ij(M_g) = Π_k Exp(w_c(k) Δt_k)               k over [end_i, first_j), Δt_k = t_{k+1} - t_k
//     u_j(pred) = R_ij^T u_i                          u = a_c / |a_c|, corrected accel of the pose (accel_fit.hpp)
//     cost = Σ_turns |u_j - R_ij^T u_i|^2             minimised by Levenberg-Marquardt from M_g = I,
//                                                     Jacobian by central differences
//
// Because u comes from the corrected accelerometer, M_g maps the raw rate
// into the accelerometer's corrected frame: it holds the gyro scale, its
// non-orthogonality and its rotation relative to the accelerometer triad (all
// nine entries are observable once the turns span the three axes). Each turn
// gives 2 constraints; at least `min_turns` turns are needed. Turns in which
// the gyroscope reaches its full scale are skipped. Uncertainty as in
// accel_fit.hpp: Cov = (J^T J)^-1 s^2, s^2 = Σ r^2 / (2 n - 9).
#include <cstddef>
#include <vector>

#include "kicktrack/calib/still_poses.hpp"
#include "kicktrack/core/types.hpp"

namespace kt::calib {

struct GyroFitSettings {
  std::size_t min_turns = 8;           ///< fewer usable turns: no fit (gyro scale not estimated)
  double min_turn_rad = 0.35;          ///< turns smaller than this (20 deg) carry no scale information
  double saturation_fraction = 0.999;  ///< a turn reaching this fraction of full scale is skipped
  int max_iterations = 50;
  void validate() const;  ///< throws kt::InputError naming the bad field
};

struct GyroFit {
  bool estimated = false;            ///< false: too few turns (matrix = I)
  Mat3 matrix = Mat3::Identity();    ///< M_g
  Mat3 matrix_sigma = Mat3::Zero();  ///< standard uncertainty of each entry
  std::size_t turns_used = 0;
  std::size_t turns_skipped = 0;         ///< saturated or too small
  double residual_rms_before_rad = 0.0;  ///< RMS over turns of the direction misfit |u_j - R^T u_i| with M_g = I
  double residual_rms_after_rad = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// `poses`: the used still poses in time order, `up_sensor`: their corrected
/// accelerometer directions (unit), `gyro_bias_radps`: b_g.
GyroFit fit_gyro(const ImuRecording& rec, const std::vector<StillPose>& poses, const std::vector<Vec3>& up_sensor,
                 const Vec3& gyro_bias_radps, const GyroFitSettings& settings = {});

}  // namespace kt::calib
