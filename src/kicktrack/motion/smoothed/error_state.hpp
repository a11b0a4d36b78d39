#pragma once
// The 15-state error model of the strapdown INS and its block transition.
//
// Nominal state: p, v (world), q_world_sensor, accel bias b_a, gyro bias b_g.
// Error state dx = [dp, dv, dtheta, db_a, db_g] with
//   p = p_nom + dp, v = v_nom + dv, b = b_nom + db, q = Exp(dtheta) (x) q_nom
// (dtheta in the world frame). With f = accel - b_a_nom and R = R(q_nom):
//   dp' = dv
//   dv' = -[R f]x dtheta - A db_a + R n_a,   A = R - e_z u^T
//   dtheta' = -R db_g - R n_g
//   db_a' = n_ba,  db_g' = n_bg
// (Sola, "Quaternion kinematics for the error-state Kalman filter", 2017,
// sec. 7.2 with the global-angular-error variant of sec. 7.3.)
// The e_z u^T term: gravity is not a constant but what the first rest
// measured, g = g_m - u . b_a (u = the up direction in the sensor frame at that
// rest, g_m = |mean accel| there), so a bias component along u is absorbed by
// g during that rest and shows only once the sensor turns (eskf_smoother.cpp).
// With u = 0 the model is the plain one (A = R).
//
// Over a block of samples the transition Phi is unit upper block-triangular in
// the order (p, v, theta, b_a, b_g); it is accumulated sample by sample as the
// product of per-sample first-order steps, keeping only its 3x3 blocks:
//   Phi = [I  T I  pth  pa  pg ]
//         [0   I   vth  va  vg ]
//         [0   0    I   0   thg]
//         [0   0    0   I   0  ]
//         [0   0    0   0   I  ]
#include <Eigen/Core>

#include "kicktrack/core/rotation.hpp"

namespace kt::eskf {

using Vec15 = Eigen::Matrix<double, 15, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;
constexpr int kP = 0, kV = 3, kTh = 6, kBa = 9, kBg = 12;

/// Noise of one sample interval, as variances added over that interval.
struct SampleNoise {
  Mat3 accel_vel_var_m2ps2 = Mat3::Zero();  ///< velocity increment variance (white accel, saturation)
  Mat3 gyro_att_var_rad2 = Mat3::Zero();    ///< attitude increment variance (white gyro, saturation)
  double accel_bias_var = 0.0;              ///< per axis, (m/s^2)^2
  double gyro_bias_var = 0.0;               ///< per axis, (rad/s)^2
};

class BlockTransition {
 public:
  /// Appends one sample interval: R = R_world_sensor at mid-interval,
  /// f_world = R (accel - b_a), dt its length; A = d(world acceleration)/d(-b_a)
  /// (R, or R - e_z u^T with gravity measured by the first rest, see above).
  void add_sample(const Mat3& R, const Mat3& A, const Vec3& f_world_mps2, double dt_s, const SampleNoise& noise);
  void add_sample(const Mat3& R, const Vec3& f_world_mps2, double dt_s, const SampleNoise& noise) { add_sample(R, R, f_world_mps2, dt_s, noise); }
  /// Phi of the whole block (15 x 15).
  Mat15 phi() const;
  /// Accumulated process noise of the block.
  Mat15 q() const;
  /// P- = Phi P Phi^T + Q for a symmetric P, using the block structure of Phi
  /// (identity plus the 3x3 blocks above); also returns Phi P in `phi_P`
  /// (the smoother's gain needs it). Same result as phi() * P * phi()^T + q()
  /// up to rounding, at about a sixth of the arithmetic.
  Mat15 propagate(const Mat15& P, Mat15& phi_P) const;
  double duration_s() const { return T_; }

 private:
  double T_ = 0.0;
  Mat3 vth_ = Mat3::Zero(), va_ = Mat3::Zero(), vg_ = Mat3::Zero();
  Mat3 pth_ = Mat3::Zero(), pa_ = Mat3::Zero(), pg_ = Mat3::Zero(), thg_ = Mat3::Zero();
  Mat3 qpp_ = Mat3::Zero(), qpv_ = Mat3::Zero(), qvv_ = Mat3::Zero(), qthth_ = Mat3::Zero();
  double qba_ = 0.0, qbg_ = 0.0;
};

}  // namespace kt::eskf
