#pragma once
// Accelerometer calibration models fitted to the mean specific force of still
// poses (whose true magnitude is g, whatever the orientation).
//
// Correction form shared by both models (raw reading a, corrected a_c):
//
//     a_c = T K (a - b)                                              (1)
//
//   b  bias (offset) in the raw reading, m/s^2
//   K  = diag(k_x, k_y, k_z) per-axis scale correction (1 = ideal)
//   T  = [[1, 0, 0], [t_yx, 1, 0], [t_zx, t_zy, 1]] axis non-orthogonality
//
// This is Tedaldi, Pretto & Menegatti, "A robust and easy to implement method
// for IMU calibration without external equipments", ICRA 2014, eqs. (1)-(5)
// and (9), with their upper-triangular T^a transposed to lower-triangular:
// we fix the corrected frame by x = sensor x axis and y in the plane of the
// sensor's x and y axes, so the sensitive axes written in that frame form a
// lower-triangular matrix and so does its inverse T K. A rotation of the
// whole triad is unobservable from gravity magnitudes, so 3 misalignment
// parameters are all that a still-pose fit can determine. For small angles
// t_yx is the angle (rad) by which the y axis leans towards x, t_zx and t_zy
// those of the z axis towards x and y (sign: see docs/calibration.md).
//
// Full model: b, k, t (9 parameters) by Levenberg-Marquardt on
//
//     r_p(θ) = |T K (a_p - b)| - g,     cost = Σ_p r_p^2                 (2)
//
// with the analytic Jacobian (u = v/|v|, v = T K d, d = a_p - b):
//     ∂r/∂b     = -u^T T K
//     ∂r/∂k_i   = u^T T e_i d_i
//     ∂r/∂t_yx  = u_y (K d)_x,  ∂r/∂t_zx = u_z (K d)_x,  ∂r/∂t_zy = u_z (K d)_y
//
// Paper model (Yu et al. 2022, sec. 2.1, "G = L(g + b)"): T = I and
//   step 1  L = 1: least-squares sphere centre c of the raw pose means,
//           |a|^2 = 2 a·c + (r^2 - |c|^2), linear in (c, r^2 - |c|^2);
//   step 2  the same least squares for the per-axis scale with the centre
//           fixed: Σ_i u_i (a_i - c_i)^2 = g^2, u_i = 1 / L_i^2, linear in u;
//   step 3  normalisation: L <- L * mean_p(|(a_p - c) / L|) / g, so that the
//           calibrated still readings have mean magnitude exactly g.
//   In form (1): b = c (raw-space centre), k = 1 / L; the paper's own b
//   (in true units) is c / L.
//
// Standard uncertainties of both: Cov θ = (J^T J)^-1 s^2 with J the Jacobian
// of (2) at the solution (paper model: its 6 columns b, k) and
// s^2 = max(Σ r^2 / (n - p), mean noise variance of a pose-mean magnitude);
// with n = p only the noise term is available (flagged).
#include <Eigen/Core>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::calib {

struct AccelModel {
  Vec3 bias_mps2 = Vec3::Zero();
  Vec3 scale = Vec3::Ones();         ///< k_x, k_y, k_z of K
  Vec3 misalignment = Vec3::Zero();  ///< t_yx, t_zx, t_zy of T (dimensionless, ~rad)

  Mat3 misalignment_matrix() const;  ///< T
  Mat3 matrix() const;               ///< T K
  Vec3 apply(const Vec3& raw_mps2) const { return matrix() * (raw_mps2 - bias_mps2); }
};

using Params9 = Eigen::Matrix<double, 9, 1>;  ///< [b (3), k (3), t (3)]
using Cov9 = Eigen::Matrix<double, 9, 9>;

struct AccelFitSettings {
  double gravity_mps2 = kStandardGravity_mps2;  ///< |true specific force| in a still pose
  int max_iterations = 100;
  double step_tolerance = 1e-12;  ///< stop when |Δθ| below this

  void validate() const;
};

struct AccelFit {
  AccelModel model;
  Cov9 covariance = Cov9::Zero();  ///< of [b, k, t]; rows of unfitted parameters are 0
  Vec3 bias_sigma_mps2 = Vec3::Zero();
  Vec3 scale_sigma = Vec3::Zero();
  Vec3 misalignment_sigma = Vec3::Zero();
  std::vector<double> residual_before_mps2;  ///< per pose: |a_p| - g
  std::vector<double> residual_after_mps2;   ///< per pose: |a_c,p| - g
  double residual_variance_mps2sq = 0.0;     ///< s^2 used for the covariance
  bool variance_from_noise_only = false;     ///< n == p: no residual degrees of freedom
  int iterations = 0;
  bool converged = false;
  double condition_number = 0.0;  ///< of J^T J (scaled), large = poorly determined
};

/// `pose_noise_var_mps2sq`: per pose, the variance of the noise of its mean
/// magnitude (σ^2 / N); may be empty (then treated as 0).
AccelFit fit_accel_full(const std::vector<Vec3>& pose_mean_mps2, const std::vector<double>& pose_noise_var_mps2sq,
                        const AccelFitSettings& settings = {});
AccelFit fit_accel_paper(const std::vector<Vec3>& pose_mean_mps2, const std::vector<double>& pose_noise_var_mps2sq,
                         const AccelFitSettings& settings = {});

/// Step 1 of the paper model: algebraic least-squares sphere centre.
Vec3 fit_sphere_centre(const std::vector<Vec3>& points);

}  // namespace kt::calib
