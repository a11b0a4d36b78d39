#pragma once
// The error model of the strapdown INS and its block transition.
//
// Nominal state: p, v (world), q_world_sensor, and the sensor parameters:
// accelerometer bias b_a and (optionally) error matrix M_a, gyro bias b_g and
// (optionally) error matrix M_g. The measurements are corrected as
//   f = (I - M_a)(a_meas - b_a),   w = (I - M_g)(g_meas - b_g)
// (M = scale-factor errors on the diagonal, cross-axis sensitivity off it; the
// sensor model T = I + E of sim/sensor_model.hpp has (I - M) = T^-1 to first
// order). Error state dx = [dp, dv, dtheta, d alpha, d gamma] with the accel
// parameters alpha = [b_a, vec(M_a)] (NA = 3 or 12) and the gyro parameters
// gamma = [b_g, vec(M_g)] (NG = 3 or 12), vec() row-major (M(i,j) at 3 i + j):
//   p = p_nom + dp, v = v_nom + dv, q = Exp(dtheta) (x) q_nom (dtheta in the
//   world frame), b = b_nom + db, M = M_nom + dM.
// To first order df = -db_a - dM_a f = -[I, F(f)] d alpha with F(f) the 3 x 9
// matrix whose row i holds f^T in columns 3i..3i+2 (dM f = F(f) vec(dM)), and
// likewise dw = -[I, F(w)] d gamma. With R = R(q_nom):
//   dp' = dv
//   dv' = -[R f]x dtheta - A d alpha + R n_a
//   dtheta' = -G d gamma - R n_g,          G = R [I, F(w)]
//   db_a' = n_ba,  db_g' = n_bg,  dM' = 0
// (Sola, "Quaternion kinematics for the error-state Kalman filter", 2017,
// sec. 7.2 with the global-angular-error variant of sec. 7.3; the error-matrix
// states as in the in-run calibration of Nilsson et al., "Foot-mounted INS for
// everybody", 2012, and Groves, "Principles of GNSS, inertial and multisensor
// integrated navigation", 2nd ed., sec. 14.2.7.)
// Gravity is not a constant but what the first rest measured, consistent with
// the parameters: with a = the mean raw accel of the first rest, g_m = |a| and
// u = a / g_m (the up direction in the sensor frame there),
//   g = g_m - u . b_a - g_m u^T M_a u,
// so a bias or scale component along u is absorbed by g during that rest and
// shows only once the sensor turns (eskf_smoother.cpp). Hence
//   A = [R - e_z u^T,  R F(f) - g_m e_z vec(u u^T)^T]
// (the first block alone when NA = 3; with u = 0 the model is the plain one).
//
// Over a block of samples the transition Phi is unit upper block-triangular in
// the order (p, v, theta, alpha, gamma); it is accumulated sample by sample as
// the product of per-sample first-order steps, keeping only its blocks:
//   Phi = [I  T I  pth  pa  pg ]
//         [0   I   vth  va  vg ]
//         [0   0    I   0   thg]
//         [0   0    0   I   0  ]
//         [0   0    0   0   I  ]
// (pa, va: 3 x NA; pg, vg, thg: 3 x NG).
#include <Eigen/Core>

#include "kicktrack/core/rotation.hpp"

namespace kt::eskf {

constexpr int kP = 0, kV = 3, kTh = 6, kBa = 9;
/// Index of the gyro parameters (its first 3 entries are the gyro bias).
constexpr int gyro_index(int NA) { return 9 + NA; }
constexpr int state_size(int NA, int NG) { return 9 + NA + NG; }
/// Bias only (the 15-state filter) and bias plus error matrix.
constexpr int kBiasOnly = 3, kBiasAndMatrix = 12;

using Vec15 = Eigen::Matrix<double, 15, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;
constexpr int kBg = gyro_index(kBiasOnly);

/// Noise of one sample interval, as variances added over that interval.
struct SampleNoise {
  Mat3 accel_vel_var_m2ps2 = Mat3::Zero();  ///< velocity increment variance (white accel, saturation)
  Mat3 gyro_att_var_rad2 = Mat3::Zero();    ///< attitude increment variance (white gyro, saturation)
  double accel_bias_var = 0.0;              ///< per axis, (m/s^2)^2
  double gyro_bias_var = 0.0;               ///< per axis, (rad/s)^2
};

/// F(x): the 3 x 9 matrix with dM x = F(x) vec(dM), vec() row-major.
inline Eigen::Matrix<double, 3, 9> matrix_sensitivity(const Vec3& x) {
  Eigen::Matrix<double, 3, 9> F = Eigen::Matrix<double, 3, 9>::Zero();
  for (int i = 0; i < 3; ++i) F.block<1, 3>(i, 3 * i) = x.transpose();
  return F;
}

template <int NA, int NG>
class BlockTransitionT {
 public:
  static constexpr int N = state_size(NA, NG);
  static constexpr int kG = gyro_index(NA);
  using MatN = Eigen::Matrix<double, N, N>;
  using MatA = Eigen::Matrix<double, 3, NA>;
  using MatG = Eigen::Matrix<double, 3, NG>;

  /// Appends one (sub-)interval of length dt: A = d(world acceleration)/d(-alpha)
  /// and G = d(world rate)/d(-gamma) as above (R = R_world_sensor at its
  /// middle is in both), f_world = R f.
  void add_sample(const MatA& A, const MatG& G, const Vec3& f_world_mps2, double dt_s, const SampleNoise& noise);
  /// The plain 15-state model: A = G = R.
  void add_sample(const Mat3& R, const Vec3& f_world_mps2, double dt_s,
                  const SampleNoise& noise) requires(NA == kBiasOnly && NG == kBiasOnly) {
    add_sample(R, R, f_world_mps2, dt_s, noise);
  }
  /// Phi of the whole block (N x N).
  MatN phi() const;
  /// Accumulated process noise of the block.
  MatN q() const;
  /// P- = Phi P Phi^T + Q for a symmetric P, using the block structure of Phi
  /// (identity plus the blocks above); also returns Phi P in `phi_P`
  /// (the smoother's gain needs it). Same result as phi() * P * phi()^T + q()
  /// up to rounding, at a fraction of the arithmetic.
  MatN propagate(const MatN& P, MatN& phi_P) const;
  double duration_s() const { return T_; }

 private:
  double T_ = 0.0;
  Mat3 vth_ = Mat3::Zero(), pth_ = Mat3::Zero();
  MatA va_ = MatA::Zero(), pa_ = MatA::Zero();
  MatG vg_ = MatG::Zero(), pg_ = MatG::Zero(), thg_ = MatG::Zero();
  Mat3 qpp_ = Mat3::Zero(), qpv_ = Mat3::Zero(), qvv_ = Mat3::Zero(), qthth_ = Mat3::Zero();
  double qba_ = 0.0, qbg_ = 0.0;
};

using BlockTransition = BlockTransitionT<kBiasOnly, kBiasOnly>;

extern template class BlockTransitionT<kBiasOnly, kBiasOnly>;
extern template class BlockTransitionT<kBiasAndMatrix, kBiasOnly>;
extern template class BlockTransitionT<kBiasOnly, kBiasAndMatrix>;
extern template class BlockTransitionT<kBiasAndMatrix, kBiasAndMatrix>;

}  // namespace kt::eskf
