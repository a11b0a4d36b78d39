#pragma once
// Propagation of the filter of eskf_smoother.hpp between two nodes: the
// nominal state is integrated at every sample with the corrected measurements
//   f = (I - M_a)(a - b_a),  w = (I - M_g)(g - b_g),
//   v_k = v_{k-1} + (R_mid f'_k - g e_z) dt,  p_k = p_{k-1} + v_{k-1} dt + 1/2 (R_mid f'_k - g e_z) dt^2,
//   f'_k = f_k + α_k × (f_{k+1} - f_{k-1}) / 24 + α_k × (α_k × f_k) / 24   (α_k = w_k dt: rotation and sculling),
// the attitude of a block in one batch by the coning-corrected rotation vector
// (attitude/rotation_vector.hpp), and the block's transition Phi and process
// noise Q are accumulated over sub-steps of ~transition_substep_s with the
// sub-step's mean R, f and w (error_state.hpp).
#include <cmath>
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/attitude/rotation_vector.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/filter_state.hpp"

namespace kt::eskf {

/// Gravity as the first rest measured it, consistent with the accelerometer
/// parameters: g = g_m - u . b_a - g_m u^T M_a u (error_state.hpp), with
/// u = world up in the sensor frame there and g_m = |mean accel| there.
struct RestGravity {
  Vec3 u_up_sensor = Vec3::UnitZ();
  double g_m = 0.0;
  Eigen::Matrix<double, 1, 9> vec_uuT = Eigen::Matrix<double, 1, 9>::Zero();  ///< vec(u u^T)^T, row-major

  explicit RestGravity(const InitialAlignment& alignment)
      : u_up_sensor(alignment.q_world_sensor.toRotationMatrix().row(2).transpose()), g_m(alignment.gravity_mps2) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) vec_uuT(3 * i + j) = u_up_sensor(i) * u_up_sensor(j);
  }

  template <bool accel_matrix>
  double of(const Nominal& x) const {
    double g = g_m - u_up_sensor.dot(x.ba);
    if constexpr (accel_matrix) g -= g_m * u_up_sensor.dot(x.Ma * u_up_sensor);
    return g;
  }
};

/// The noise of the samples: white noise with a part relative to the
/// measurement, bias random walks, and the clipped axes of saturated samples
/// (the bridged sigma where the saturation bridge reconstructed the sample,
/// else saturation_excess_fraction x full scale).
class SampleNoiseModel {
 public:
  SampleNoiseModel(const SmoothedNoise& nz, const FullScale& full_scale, const std::vector<std::uint8_t>& saturated,
                   const std::vector<BridgedNoise>& bridged)
      : nz_(nz), full_scale_(full_scale), saturated_(saturated), bridged_(bridged) {}

  /// The noise of sample k (interval dt ending there), with the corrected
  /// measurements f, w and the mid-interval attitude R_mid.
  SampleNoise at(std::size_t k, const Vec3& f, const Vec3& w, const Mat3& R_mid, double dt,
                 double velocity_noise_scale) {
    const double ka = nz_.accel_relative_noise_per_sqrthz, kg = nz_.gyro_relative_noise_per_sqrthz;
    const double sa2 = nz_.accel_noise_density_mps2_per_sqrthz * nz_.accel_noise_density_mps2_per_sqrthz;
    const double sg2 = nz_.gyro_noise_density_radps_per_sqrthz * nz_.gyro_noise_density_radps_per_sqrthz;
    SampleNoise sn;
    sn.accel_vel_var_m2ps2 = velocity_noise_scale * (sa2 + ka * ka * f.squaredNorm()) * dt * Mat3::Identity();
    sn.gyro_att_var_rad2 = (sg2 + kg * kg * w.squaredNorm()) * dt * Mat3::Identity();
    const std::uint8_t sat = saturated_.empty() ? 0 : saturated_[k];
    while (next_bridged_ < bridged_.size() && bridged_[next_bridged_].sample < k) ++next_bridged_;
    auto sigma_of = [&](int axis, double full_scale_axis) {  // the bridged sigma, else the plain excess
      for (std::size_t i = next_bridged_; i < bridged_.size() && bridged_[i].sample == k; ++i)
        if (bridged_[i].axis == axis) return bridged_[i].sigma;
      return nz_.saturation_excess_fraction * full_scale_axis;
    };
    for (std::size_t i = next_bridged_; i < bridged_.size() && bridged_[i].sample == k; ++i)
      if (bridged_[i].axis == kImpactAxis) {
        const double s = bridged_[i].sigma * dt;
        sn.accel_vel_var_m2ps2 += s * s * Mat3::Identity();
      }
    for (int axis = 0; axis < 3; ++axis) {
      if (sat & (1u << axis)) {
        const Vec3 u = R_mid.col(axis);
        const double s = sigma_of(axis, full_scale_.accel_mps2[axis]) * dt;
        sn.accel_vel_var_m2ps2 += s * s * u * u.transpose();
      }
      if (sat & (1u << (axis + 3))) {
        const Vec3 u = R_mid.col(axis);
        const double s = sigma_of(axis + 3, full_scale_.gyro_radps[axis]) * dt;
        sn.gyro_att_var_rad2 += s * s * u * u.transpose();
      }
    }
    sn.accel_bias_var = nz_.accel_bias_walk_mps3_per_sqrthz * nz_.accel_bias_walk_mps3_per_sqrthz * dt;
    sn.gyro_bias_var = nz_.gyro_bias_walk_radps2_per_sqrthz * nz_.gyro_bias_walk_radps2_per_sqrthz * dt;
    return sn;
  }

 private:
  const SmoothedNoise& nz_;
  const FullScale& full_scale_;
  const std::vector<std::uint8_t>& saturated_;
  const std::vector<BridgedNoise>& bridged_;
  std::size_t next_bridged_ = 0;  ///< first entry of `bridged` at or after the current sample
};

/// Integrates the nominal state sample by sample and accumulates the
/// transition of the current block.
template <int NA, int NG>
class Propagation {
  static constexpr bool accel_matrix = NA == kBiasAndMatrix, gyro_matrix = NG == kBiasAndMatrix;

 public:
  static constexpr int N = state_size(NA, NG);
  using Transition = BlockTransitionT<NA, NG>;

  Propagation(const ImuRecording& rec, const SmoothedSettings& settings, const RestGravity& gravity,
              SampleNoiseModel noise)
      : rec_(rec), settings_(settings), gravity_(gravity), noise_(noise) {}

  /// Starts a block of m samples after `block_start`: their attitude in one
  /// batch (attitude_step's values to rounding, at twice its speed), since
  /// the gyro correction only changes at the nodes.
  void begin_block(std::size_t block_start, std::size_t m, const Nominal& x) {
    block_start_ = block_start;
    w_block_.resize(m);
    q_end_block_.resize(m);
    q_mid_block_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      w_block_[j] = rec_.gyro_radps[block_start + 1 + j] - x.bg;
      if constexpr (gyro_matrix) w_block_[j] -= x.Mg * w_block_[j];
    }
    integrate_attitude_span(&rec_.t_s[block_start], w_block_.data(), m, x.q, alpha_prev_, q_end_block_.data(),
                            q_mid_block_.data());
  }

  /// Integrates sample k of the current block into x.
  void step(std::size_t k, Nominal& x, double velocity_noise_scale) {
    const std::size_t j_block = k - block_start_ - 1;
    const double dt = rec_.t_s[k] - rec_.t_s[k - 1];
    const Vec3& w = w_block_[j_block];
    Vec3 f = rec_.accel_mps2[k] - x.ba;
    if constexpr (accel_matrix) f -= x.Ma * f;
    const Mat3 R_mid = q_mid_block_[j_block].toRotationMatrix();
    // The interval's velocity change R_prev ∫ Exp(ω s) f(s) ds to second order about the middle: the sensor
    // turns by α = ω dt during the interval while f changes by f' dt (central difference of the samples),
    //   R_mid (f + α × f' dt / 12 + α × (α × f) / 24) dt
    // (the rotation and sculling terms; R_mid f alone overstates the speed of a fast-turning foot at 100 Hz).
    const Vec3 alpha = w * dt;
    const std::size_t k_next = std::min(k + 1, rec_.size() - 1);
    const Vec3 df = (rec_.accel_mps2[k_next] - rec_.accel_mps2[k - 1]) / static_cast<double>(k_next - (k - 1));
    const Vec3 f_rot = f + alpha.cross(df) / 12.0 + alpha.cross(alpha.cross(f)) / 24.0;
    const Vec3 f_world = R_mid * f_rot;
    x.q = q_end_block_[j_block];
    if (dt > 0.0) {
      const Vec3 a_world = f_world - Vec3(0.0, 0.0, gravity_.of<accel_matrix>(x));
      x.p += x.v * dt + 0.5 * dt * dt * a_world;
      x.v += a_world * dt;
      sub_.add(R_mid, f, w, f_world, dt, noise_.at(k, f, w, R_mid, dt, velocity_noise_scale));
      if (sub_.dt_s >= settings_.transition_substep_s) flush_substep();
    }
  }

  /// Ends the block: P- = Phi P Phi^T + Q over it (and Phi P in phi_P).
  MatN<N> propagate(const MatN<N>& P, MatN<N>& phi_P) {
    flush_substep();
    MatN<N> p_prior = block_.propagate(P, phi_P);
    block_ = Transition();
    return p_prior;
  }

 private:
  /// One sub-step's sums of R dt, f dt, w dt, R f dt and its noise.
  struct SubStep {
    double dt_s = 0.0;
    Mat3 R_dt = Mat3::Zero();
    Vec3 f_dt = Vec3::Zero(), w_dt = Vec3::Zero(), f_world_dt = Vec3::Zero();
    SampleNoise noise;
    void add(const Mat3& R, const Vec3& f, const Vec3& w, const Vec3& f_world, double dt, const SampleNoise& sn) {
      dt_s += dt;
      R_dt += R * dt;
      f_dt += f * dt;
      w_dt += w * dt;
      f_world_dt += f_world * dt;
      noise.accel_vel_var_m2ps2 += sn.accel_vel_var_m2ps2;
      noise.gyro_att_var_rad2 += sn.gyro_att_var_rad2;
      noise.accel_bias_var += sn.accel_bias_var;
      noise.gyro_bias_var += sn.gyro_bias_var;
    }
  };

  void flush_substep() {
    if (!(sub_.dt_s > 0.0)) return;
    const double inv = 1.0 / sub_.dt_s;
    const Mat3 R = sub_.R_dt * inv;
    const Vec3 f = sub_.f_dt * inv, w = sub_.w_dt * inv;
    // A = [R - e_z u^T, R F(f) - g_m e_z vec(u u^T)^T], G = [R, R F(w)]
    // (error_state.hpp); (R F(x)) column 3i + j = R column i times x_j.
    A_.template leftCols<3>() = R - Vec3::UnitZ() * gravity_.u_up_sensor.transpose();
    G_.template leftCols<3>() = R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if constexpr (accel_matrix)
          A_.col(3 + 3 * i + j) = R.col(i) * f(j) - Vec3::UnitZ() * (gravity_.g_m * gravity_.vec_uuT(3 * i + j));
        if constexpr (gyro_matrix) G_.col(3 + 3 * i + j) = R.col(i) * w(j);
      }
    block_.add_sample(A_, G_, sub_.f_world_dt * inv, sub_.dt_s, sub_.noise);
    sub_ = SubStep();
  }

  const ImuRecording& rec_;
  const SmoothedSettings& settings_;
  const RestGravity& gravity_;
  SampleNoiseModel noise_;
  Transition block_;
  SubStep sub_;
  typename Transition::MatA A_;
  typename Transition::MatG G_;
  std::size_t block_start_ = 0;
  Vec3 alpha_prev_ = Vec3::Zero();
  std::vector<Vec3> w_block_;
  std::vector<Quat> q_end_block_, q_mid_block_;
};

}  // namespace kt::eskf
