#pragma once
// The state of the error-state filter of eskf_smoother.hpp, shared by its
// parts (propagation.hpp, still_updates.hpp, rts_smoother.hpp): the nominal
// state, the error covariance and a smoother node, and the Kalman updates of
// the error state (error model: error_state.hpp).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cstddef>

#include "kicktrack/core/rotation.hpp"
#include "kicktrack/motion/smoothed/error_state.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/smoothed/smoothed_settings.hpp"

namespace kt::eskf {

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;
template <int N>
using MatN = Eigen::Matrix<double, N, N>;

/// The nominal state: p, v (world), q_world_sensor and the sensor parameters.
struct Nominal {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 ba = Vec3::Zero(), bg = Vec3::Zero();
  Mat3 Ma = Mat3::Zero(), Mg = Mat3::Zero();  ///< error matrices: f = (I - Ma)(a - ba), w = (I - Mg)(g - bg)
};

/// The nominal state and the error covariance of the forward pass.
template <int NA, int NG>
struct FilterState {
  static constexpr int N = state_size(NA, NG);
  Nominal x;
  MatN<N> P;
};

/// A node of the smoother: the end of a covariance block.
template <int N>
struct Node {
  std::size_t sample = 0;
  // The matrices are set by whoever makes the node (no zero fill: a node is
  // made per block, and these are 3 N x N).
  MatN<N> phi_p_post_prev;  ///< Phi_j P+_{j-1}: transition from the previous node times its posterior
  MatN<N> p_prior;
  MatN<N> p_post;
  VecN<N> dx = VecN<N>::Zero();  ///< correction injected at this node
};

/// 1-sigma floor of the position covariance at the start of a window.
constexpr double kPositionFloorM = 1e-4;
/// Variance floor of an error-matrix entry whose prior sigma is 0, keeping
/// P positive definite (the entry then stays at 0 to within 1e-7).
constexpr double kMatrixVarianceFloor = 1e-14;

/// Prior variances of the 9 entries of an error matrix, row-major.
inline Eigen::Matrix<double, 9, 1> matrix_prior_variance(double scale_sigma, double cross_sigma) {
  Eigen::Matrix<double, 9, 1> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      v(3 * i + j) = std::max(kMatrixVarianceFloor, i == j ? scale_sigma * scale_sigma : cross_sigma * cross_sigma);
  return v;
}

/// The covariance after the initial alignment: position at its floor,
/// velocity at the ZUPT sigma, the sensor parameters at their priors, and the
/// level error that the accelerometer parameters leave in the alignment.
template <int NA, int NG>
MatN<state_size(NA, NG)> initial_covariance(const InitialAlignment& al, const SmoothedSettings& s) {
  constexpr int N = state_size(NA, NG), kG = gyro_index(NA);
  MatN<N> P = MatN<N>::Zero();
  P.template block<3, 3>(kP, kP) = kPositionFloorM * kPositionFloorM * Mat3::Identity();
  P.template block<3, 3>(kV, kV) = s.noise.zupt_sigma_mps * s.noise.zupt_sigma_mps * Mat3::Identity();
  // Accel parameters alpha = [b_a, vec(M_a)], independent a priori.
  Eigen::Matrix<double, NA, 1> var_a;
  var_a.template head<3>().setConstant(s.noise.accel_bias_sigma_mps2 * s.noise.accel_bias_sigma_mps2);
  if constexpr (NA == kBiasAndMatrix)
    var_a.template tail<9>() =
        matrix_prior_variance(s.noise.accel_scale_sigma_fraction, s.noise.accel_cross_axis_sigma_fraction);
  const Eigen::Matrix<double, NA, NA> P_aa = var_a.asDiagonal();
  // Level from the mean specific force absorbs its horizontal error: the rest
  // measured a + db_a + dM_a a = a + L d alpha, L = [I, F(a)] (a = the rest's
  // mean accel, sensor frame), and -[g_up]x dtheta = R L d alpha
  // =>  dtheta = M L d alpha (initial_alignment.hpp).
  Mat3 J = Mat3::Zero();
  J(0, 1) = -1.0;
  J(1, 0) = 1.0;
  const Mat3 R0 = al.q_world_sensor.toRotationMatrix();
  const Mat3 M = J * R0 / al.gravity_mps2;
  Eigen::Matrix<double, 3, NA> L;
  L.template leftCols<3>().setIdentity();
  if constexpr (NA == kBiasAndMatrix)
    L.template rightCols<9>() = matrix_sensitivity(al.gravity_mps2 * R0.row(2).transpose());
  const Eigen::Matrix<double, 3, NA> ML = M * L;
  P.template block<NA, NA>(kBa, kBa) = P_aa;
  P.template block<3, NA>(kTh, kBa) = ML * P_aa;
  P.template block<NA, 3>(kBa, kTh) = (ML * P_aa).transpose();
  P.template block<3, 3>(kTh, kTh) = ML * P_aa * ML.transpose() + 1e-8 * Mat3::Identity();
  const double sg = std::hypot(al.gyro_bias_sigma_radps, s.noise.gyro_bias_sigma_floor_radps);
  P.template block<3, 3>(kG, kG) = sg * sg * Mat3::Identity();
  if constexpr (NG == kBiasAndMatrix)
    P.template block<9, 9>(kG + 3, kG + 3) =
        matrix_prior_variance(s.noise.gyro_scale_sigma_fraction, s.noise.gyro_cross_axis_sigma_fraction).asDiagonal();
  return P;
}

/// Kalman update with a measurement of the 3 states starting at `idx`.
template <int N>
VecN<N> update_block(MatN<N>& P, int idx, const Vec3& y, double sigma) {
  const Mat3 S = P.template block<3, 3>(idx, idx) + sigma * sigma * Mat3::Identity();
  const Eigen::Matrix<double, N, 3> PHt = P.template middleCols<3>(idx);
  const Eigen::Matrix<double, N, 3> K = PHt * S.inverse();
  const VecN<N> dx = K * y;
  P.noalias() -= K.lazyProduct(PHt.transpose());
  P = 0.5 * (P + P.transpose()).eval();
  return dx;
}

/// Kalman update with a 3-vector measurement y = H dx (1-sigma `sigma` on each axis).
template <int N>
VecN<N> update_rows(MatN<N>& P, const Eigen::Matrix<double, 3, N>& H, const Vec3& y, double sigma) {
  const Eigen::Matrix<double, N, 3> PHt = P * H.transpose();
  const Mat3 S = H * PHt + sigma * sigma * Mat3::Identity();
  const Eigen::Matrix<double, N, 3> K = PHt * S.inverse();
  P.noalias() -= K.lazyProduct(PHt.transpose());
  P = 0.5 * (P + P.transpose()).eval();
  return K * y;
}

/// Kalman update with a scalar measurement y = h^T dx (1-sigma `sigma`).
template <int N>
VecN<N> update_linear(MatN<N>& P, const VecN<N>& h, double y, double sigma) {
  const VecN<N> PHt = P * h;
  const double S = h.dot(PHt) + sigma * sigma;
  const VecN<N> K = PHt / S;
  P.noalias() -= K * PHt.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return K * y;
}

/// Kalman update with a scalar measurement of state `idx`.
template <int N>
VecN<N> update_scalar(MatN<N>& P, int idx, double y, double sigma) {
  VecN<N> h = VecN<N>::Zero();
  h(idx) = 1.0;
  return update_linear<N>(P, h, y, sigma);
}

/// A 9-vector (row-major) as a 3 x 3 matrix.
inline Mat3 unvec(const Eigen::Matrix<double, 9, 1>& m) {
  Mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = m(3 * i + j);
  return M;
}

/// Injects the error estimate dx into the nominal state (the reset).
template <int NA, int NG, typename Derived>
void inject(Nominal& x, const Eigen::MatrixBase<Derived>& dx) {
  constexpr int kG = gyro_index(NA);
  x.p += dx.template segment<3>(kP);
  x.v += dx.template segment<3>(kV);
  x.q = (quat_exp(dx.template segment<3>(kTh)) * x.q).normalized();
  x.ba += dx.template segment<3>(kBa);
  x.bg += dx.template segment<3>(kG);
  if constexpr (NA == kBiasAndMatrix) x.Ma += unvec(dx.template segment<9>(kBa + 3));
  if constexpr (NG == kBiasAndMatrix) x.Mg += unvec(dx.template segment<9>(kG + 3));
}

}  // namespace kt::eskf
