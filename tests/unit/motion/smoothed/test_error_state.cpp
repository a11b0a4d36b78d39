// The ESKF block transition: the structured covariance propagation against the
// dense product Phi P Phi^T + Q it replaces.
#include <gtest/gtest.h>

#include <random>

#include "kicktrack/motion/smoothed/error_state.hpp"

namespace kt {
namespace {

using eskf::Mat15;

TEST(ErrorState, StructuredPropagationEqualsDenseProduct) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd(0.0, 1.0);
  auto rnd3 = [&] { return Vec3(nd(rng), nd(rng), nd(rng)); };
  eskf::BlockTransition block;
  for (int i = 0; i < 10; ++i) {  // ten 1 ms samples of a fast rotation under 30 m/s^2
    const Mat3 R = quat_exp(rnd3()).toRotationMatrix();
    eskf::SampleNoise sn;
    sn.accel_vel_var_m2ps2 = 1e-5 * Mat3::Identity() + 1e-6 * rnd3() * rnd3().transpose();
    sn.accel_vel_var_m2ps2 = 0.5 * (sn.accel_vel_var_m2ps2 + sn.accel_vel_var_m2ps2.transpose()).eval();
    sn.gyro_att_var_rad2 = 1e-7 * Mat3::Identity();
    sn.accel_bias_var = 1e-9;
    sn.gyro_bias_var = 1e-11;
    block.add_sample(R, 30.0 * rnd3(), 1e-3, sn);
  }
  Eigen::Matrix<double, 15, 15> L = Eigen::Matrix<double, 15, 15>::Zero();
  for (int r = 0; r < 15; ++r)
    for (int c = 0; c <= r; ++c) L(r, c) = nd(rng) * (r == c ? 1.0 : 0.3);
  const Mat15 P = L * L.transpose() + 0.1 * Mat15::Identity();
  const Mat15 phi = block.phi();
  const Mat15 dense = phi * P * phi.transpose() + block.q();
  Mat15 phi_P;
  const Mat15 structured = block.propagate(P, phi_P);
  EXPECT_LT((structured - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
  EXPECT_LT((phi_P - phi * P).cwiseAbs().maxCoeff(), 1e-12 * (phi * P).cwiseAbs().maxCoeff());
  // The transition is not the identity (the test would pass trivially otherwise).
  EXPECT_GT((phi - Mat15::Identity()).cwiseAbs().maxCoeff(), 1e-3);
}

// The same with the error-matrix states (24 and 33 states): the wider
// parameter blocks must go through the structured product like the biases.
template <int NA, int NG>
void check_structured_propagation(unsigned seed) {
  using T = eskf::BlockTransitionT<NA, NG>;
  constexpr int N = T::N;
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  auto rnd3 = [&] { return Vec3(nd(rng), nd(rng), nd(rng)); };
  T block;
  for (int i = 0; i < 10; ++i) {
    const Mat3 R = quat_exp(rnd3()).toRotationMatrix();
    const Vec3 f = 30.0 * rnd3(), w = 10.0 * rnd3();
    typename T::MatA A;
    typename T::MatG G;
    A.template leftCols<3>() = R;
    G.template leftCols<3>() = R;
    if constexpr (NA == eskf::kBiasAndMatrix) A.template rightCols<9>() = R * eskf::matrix_sensitivity(f);
    if constexpr (NG == eskf::kBiasAndMatrix) G.template rightCols<9>() = R * eskf::matrix_sensitivity(w);
    eskf::SampleNoise sn;
    sn.accel_vel_var_m2ps2 = 1e-5 * Mat3::Identity();
    sn.gyro_att_var_rad2 = 1e-7 * Mat3::Identity();
    sn.accel_bias_var = 1e-9;
    sn.gyro_bias_var = 1e-11;
    block.add_sample(A, G, R * f, 1e-3, sn);
  }
  Eigen::Matrix<double, N, N> L = Eigen::Matrix<double, N, N>::Zero();
  for (int r = 0; r < N; ++r)
    for (int c = 0; c <= r; ++c) L(r, c) = nd(rng) * (r == c ? 1.0 : 0.3);
  const Eigen::Matrix<double, N, N> P = L * L.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity();
  const Eigen::Matrix<double, N, N> phi = block.phi();
  const Eigen::Matrix<double, N, N> dense = phi * P * phi.transpose() + block.q();
  Eigen::Matrix<double, N, N> phi_P;
  const Eigen::Matrix<double, N, N> structured = block.propagate(P, phi_P);
  EXPECT_LT((structured - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
  EXPECT_LT((phi_P - phi * P).cwiseAbs().maxCoeff(), 1e-12 * (phi * P).cwiseAbs().maxCoeff());
  // The matrix states reach v and theta: those blocks of Phi are not zero.
  EXPECT_GT((phi.template block<3, NG>(eskf::kTh, eskf::gyro_index(NA)).cwiseAbs().maxCoeff()), 1e-4);
  EXPECT_GT((phi.template block<3, NA>(eskf::kV, eskf::kBa).cwiseAbs().maxCoeff()), 1e-4);
}

TEST(ErrorState, StructuredPropagationWithErrorMatrixStates) {
  check_structured_propagation<eskf::kBiasOnly, eskf::kBiasAndMatrix>(11);
  check_structured_propagation<eskf::kBiasAndMatrix, eskf::kBiasOnly>(12);
  check_structured_propagation<eskf::kBiasAndMatrix, eskf::kBiasAndMatrix>(13);
}

// F(x): dM x = F(x) vec(dM) with vec row-major.
TEST(ErrorState, MatrixSensitivityIsTheLinearMapOfTheMatrix) {
  Mat3 dM;
  dM << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  Eigen::Matrix<double, 9, 1> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v(3 * i + j) = dM(i, j);
  const Vec3 x(0.5, -1.0, 2.0);
  EXPECT_LT((eskf::matrix_sensitivity(x) * v - dM * x).norm(), 1e-15);
}

}  // namespace
}  // namespace kt
