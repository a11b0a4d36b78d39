#include "kicktrack/motion/smoothed/eskf_smoother.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "kicktrack/motion/attitude/rotation_vector.hpp"
#include "kicktrack/motion/smoothed/error_state.hpp"

namespace kt {
namespace {

using eskf::kBa;
using eskf::kBg;
using eskf::kP;
using eskf::kTh;
using eskf::kV;
using eskf::Mat15;
using eskf::Vec15;

struct Nominal {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 ba = Vec3::Zero(), bg = Vec3::Zero();
};

struct Node {
  std::size_t sample = 0;
  Mat15 phi_p_post_prev = Mat15::Zero();  ///< Phi_j P+_{j-1}: transition from the previous node times its posterior
  Mat15 p_prior = Mat15::Zero();
  Mat15 p_post = Mat15::Zero();
  Vec15 dx = Vec15::Zero();  ///< correction injected at this node
};

constexpr double kPositionFloorM = 1e-4;

Mat15 initial_covariance(const InitialAlignment& al, const SmoothedSettings& s) {
  Mat15 P = Mat15::Zero();
  P.block<3, 3>(kP, kP) = kPositionFloorM * kPositionFloorM * Mat3::Identity();
  P.block<3, 3>(kV, kV) = s.noise.zupt_sigma_mps * s.noise.zupt_sigma_mps * Mat3::Identity();
  // Level from the mean specific force absorbs the horizontal accel bias:
  // -[g_up]x dtheta = R db_a  =>  dtheta = M db_a (initial_alignment.hpp).
  const double sa2 = s.noise.accel_bias_sigma_mps2 * s.noise.accel_bias_sigma_mps2;
  Mat3 J = Mat3::Zero();
  J(0, 1) = -1.0;
  J(1, 0) = 1.0;
  const Mat3 M = J * al.q_world_sensor.toRotationMatrix() / al.gravity_mps2;
  P.block<3, 3>(kBa, kBa) = sa2 * Mat3::Identity();
  P.block<3, 3>(kTh, kBa) = sa2 * M;
  P.block<3, 3>(kBa, kTh) = sa2 * M.transpose();
  P.block<3, 3>(kTh, kTh) = sa2 * M * M.transpose() + 1e-8 * Mat3::Identity();
  const double sg = std::hypot(al.gyro_bias_sigma_radps, s.noise.gyro_bias_sigma_floor_radps);
  P.block<3, 3>(kBg, kBg) = sg * sg * Mat3::Identity();
  return P;
}

/// Kalman update with a measurement of the 3 states starting at `idx`.
Vec15 update_block(Mat15& P, int idx, const Vec3& y, double sigma) {
  const Mat3 S = P.block<3, 3>(idx, idx) + sigma * sigma * Mat3::Identity();
  const Eigen::Matrix<double, 15, 3> PHt = P.middleCols<3>(idx);
  const Eigen::Matrix<double, 15, 3> K = PHt * S.inverse();
  const Vec15 dx = K * y;
  P.noalias() -= K.lazyProduct(PHt.transpose());
  P = 0.5 * (P + P.transpose()).eval();
  return dx;
}

/// Kalman update with a scalar measurement y = h^T dx (1-sigma `sigma`).
Vec15 update_linear(Mat15& P, const Vec15& h, double y, double sigma) {
  const Vec15 PHt = P * h;
  const double S = h.dot(PHt) + sigma * sigma;
  const Vec15 K = PHt / S;
  P.noalias() -= K * PHt.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return K * y;
}

/// Kalman update with a scalar measurement of state `idx`.
Vec15 update_scalar(Mat15& P, int idx, double y, double sigma) {
  const double S = P(idx, idx) + sigma * sigma;
  const Vec15 PHt = P.col(idx);
  const Vec15 K = PHt / S;
  P.noalias() -= K * PHt.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return K * y;
}

// Fixed-size 15 x 15 kernels for the smoother. Eigen's default product at
// this size goes through its general GEMM (packing, blocking) and its
// triangular solver likewise; these plain loops, vectorised over contiguous
// columns, take about half the time (and give the same values up to rounding).

/// Solves (L L^T) X = B in place for the 15 columns of X = B, with L the lower
/// Cholesky factor in the lower triangle of `LLt` (Eigen::LLT::matrixLLT()).
/// Works on Y = X^T so that forward and back substitution are operations on
/// whole (contiguous) columns of Y, i.e. on all right-hand sides at once.
void cholesky_solve_in_place(const Mat15& LLt, Mat15& X) {
  Mat15 Y = X.transpose();
  double inv_diag[15];
  for (int k = 0; k < 15; ++k) inv_diag[k] = 1.0 / LLt(k, k);
  for (int k = 0; k < 15; ++k) {  // L Z = B:  z_k = (b_k - sum_{i<k} L_ki z_i) / L_kk
    Y.col(k) *= inv_diag[k];
    for (int i = k + 1; i < 15; ++i) Y.col(i) -= LLt(i, k) * Y.col(k);
  }
  for (int k = 14; k >= 0; --k) {  // L^T X = Z:  x_k = (z_k - sum_{i>k} L_ik x_i) / L_kk
    for (int i = k + 1; i < 15; ++i) Y.col(k) -= LLt(i, k) * Y.col(i);
    Y.col(k) *= inv_diag[k];
  }
  X = Y.transpose();
}

/// out = C0 + A B, column by column as sums of A's columns.
void multiply_add(const Mat15& C0, const Mat15& A, const Mat15& B, Mat15& out) {
  for (int j = 0; j < 15; ++j) {
    Vec15 c = C0.col(j);
    for (int k = 0; k < 15; ++k) c += A.col(k) * B(k, j);
    out.col(j) = c;
  }
}

void inject(Nominal& x, const Vec15& dx) {
  x.p += dx.segment<3>(kP);
  x.v += dx.segment<3>(kV);
  x.q = (quat_exp(dx.segment<3>(kTh)) * x.q).normalized();
  x.ba += dx.segment<3>(kBa);
  x.bg += dx.segment<3>(kBg);
}

class Smoother {
 public:
  Smoother(const ImuRecording& rec, SmoothedTrack& out) : rec_(rec), out_(out) {}

  /// Smooths the window `nodes` (nodes.front() is the previous terminal node).
  void smooth(const std::vector<Node>& nodes) {
    const std::size_t J = nodes.size() - 1;
    if (J == 0) return;
    e_.assign(J + 1, Vec15::Zero());
    ps_.resize(J + 1);
    ps_[J] = nodes[J].p_post;
    for (std::size_t j = J; j >= 1; --j) {
      const Node& nj = nodes[j];
      const Vec15 e_prior = e_[j] + nj.dx;
      // C^T = (P-_j)^-1 Phi_j P+_{j-1}; P-_j is symmetric positive definite
      // (Phi P Phi^T + Q with P > 0), so a Cholesky factor does; LDLT only if
      // rounding ever made it fail.
      Ct_ = nj.phi_p_post_prev;
      llt_.compute(nj.p_prior);
      if (llt_.info() == Eigen::Success)
        cholesky_solve_in_place(llt_.matrixLLT(), Ct_);
      else
        Ct_ = Eigen::LDLT<Mat15>(nj.p_prior).solve(nj.phi_p_post_prev);
      C_ = Ct_.transpose();
      e_[j - 1].noalias() = C_ * e_prior;
      D_ = ps_[j] - nj.p_prior;
      multiply_add(Mat15::Zero(), C_, D_, CD_);
      multiply_add(nodes[j - 1].p_post, CD_, Ct_, ps_[j - 1]);
    }
    auto& tr = out_.trajectory;
    for (std::size_t j = 1; j <= J; ++j) {
      const std::size_t a = nodes[j - 1].sample, b = nodes[j].sample;
      const double ta = rec_.t_s[a], tb = rec_.t_s[b];
      const Vec15 e_prior = e_[j] + nodes[j].dx;
      for (std::size_t i = a + 1; i <= b; ++i) {
        const double alpha = tb > ta ? (rec_.t_s[i] - ta) / (tb - ta) : 1.0;
        const Vec15 e = i == b ? e_[j] : Vec15((1.0 - alpha) * e_[j - 1] + alpha * e_prior);
        tr.p_world_m[i] += e.segment<3>(kP);
        tr.v_world_mps[i] += e.segment<3>(kV);
        tr.q_world_sensor[i] = (quat_exp(e.segment<3>(kTh)) * tr.q_world_sensor[i]).normalized();
        const Mat3 pvv = (1.0 - alpha) * ps_[j - 1].block<3, 3>(kV, kV) + alpha * ps_[j].block<3, 3>(kV, kV);
        const Vec3 ppd = (1.0 - alpha) * ps_[j - 1].block<3, 3>(kP, kP).diagonal() + alpha * ps_[j].block<3, 3>(kP, kP).diagonal();
        const Vec3& v = tr.v_world_mps[i];
        const double speed = v.norm();
        const double var_speed = speed > 1e-6 ? (v.transpose() * pvv * v)(0) / (speed * speed) : pvv.trace() / 3.0;
        out_.speed_sigma_mps[i] = std::sqrt(std::max(0.0, var_speed));
        out_.p_sigma_m[i] = ppd.cwiseMax(0.0).cwiseSqrt();
      }
    }
  }

 private:
  const ImuRecording& rec_;
  SmoothedTrack& out_;
  std::vector<Vec15> e_;
  std::vector<Mat15> ps_;
  Eigen::LLT<Mat15> llt_;
  Mat15 Ct_, C_, D_, CD_;
};

}  // namespace

SmoothedTrack eskf_smooth(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary, const std::vector<std::uint8_t>& saturated,
                          const FullScale& full_scale, const InitialAlignment& alignment, double rate_hz, const SmoothedSettings& settings,
                          const std::vector<BridgedNoise>& bridged) {
  const std::size_t n = rec.size();
  const SmoothedNoise& nz = settings.noise;
  SmoothedTrack out;
  auto& tr = out.trajectory;
  tr.t_s = rec.t_s;
  tr.p_world_m.assign(n, Vec3::Zero());
  tr.v_world_mps.assign(n, Vec3::Zero());
  tr.q_world_sensor.assign(n, alignment.q_world_sensor);
  out.speed_sigma_mps.assign(n, 0.0);
  out.p_sigma_m.assign(n, Vec3::Zero());
  if (n == 0) return out;

  const std::size_t block_samples = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(settings.covariance_step_s * rate_hz)));
  // Gravity as the first rest measured it, consistent with the accelerometer
  // bias: g = g_m - u . b_a (error_state.hpp). u = world up in the sensor frame there.
  const Vec3 u_up_sensor = alignment.q_world_sensor.toRotationMatrix().row(2).transpose();
  const double g_m = alignment.gravity_mps2;
  Nominal x;
  x.q = alignment.q_world_sensor;
  x.bg = alignment.gyro_bias_radps;
  Mat15 P = initial_covariance(alignment, settings);
  if (alignment.from_still_period && nz.gravity_sigma_mps2 > 0.0) {
    // The local gravity g0 is known to gravity_sigma: with g = g_m - u . b_a
    // that measures the bias along u, y = g0 - g_m + u . b_a,nom = -u^T db_a.
    Vec15 h = Vec15::Zero();
    h.segment<3>(kBa) = -u_up_sensor;
    inject(x, update_linear(P, h, nz.gravity_mps2 - g_m, nz.gravity_sigma_mps2));
  }

  std::vector<Node> nodes;
  nodes.reserve(1024);
  Node first;
  first.sample = 0;
  first.p_prior = first.p_post = P;
  nodes.push_back(first);
  Smoother smoother(rec, out);

  eskf::BlockTransition block;
  std::size_t block_start = 0;
  Vec3 block_gyro_sum = Vec3::Zero();
  double window_start_t = rec.t_s[0];
  double still_since_t = stationary[0] ? rec.t_s[0] : -1.0;
  Vec3 alpha_prev = Vec3::Zero();
  std::size_t next_bridged = 0;  ///< first entry of `bridged` at or after the current sample
  bool seen_motion = false;  ///< the level-ground update needs a motion before the still phase
  const double ka = nz.accel_relative_noise_per_sqrthz, kg = nz.gyro_relative_noise_per_sqrthz;
  const double sa2 = nz.accel_noise_density_mps2_per_sqrthz * nz.accel_noise_density_mps2_per_sqrthz;
  const double sg2 = nz.gyro_noise_density_radps_per_sqrthz * nz.gyro_noise_density_radps_per_sqrthz;

  for (std::size_t k = 1; k < n; ++k) {
    const double dt = rec.t_s[k] - rec.t_s[k - 1];
    const Vec3 w = rec.gyro_radps[k] - x.bg;
    const Vec3 f = rec.accel_mps2[k] - x.ba;
    const AttitudeStep st = attitude_step(x.q, w, dt, alpha_prev, AttitudeUpdate::ConingCorrected);
    const Mat3 R_mid = st.q_mid.toRotationMatrix();
    const Vec3 f_world = R_mid * f;
    if (dt > 0.0) {
      const Vec3 a_world = f_world - Vec3(0.0, 0.0, g_m - u_up_sensor.dot(x.ba));
      x.p += x.v * dt + 0.5 * dt * dt * a_world;
      x.v += a_world * dt;
      x.q = st.q_end;
      alpha_prev = st.alpha;
      eskf::SampleNoise sn;
      sn.accel_vel_var_m2ps2 = (sa2 + ka * ka * f.squaredNorm()) * dt * Mat3::Identity();
      sn.gyro_att_var_rad2 = (sg2 + kg * kg * w.squaredNorm()) * dt * Mat3::Identity();
      const std::uint8_t sat = saturated.empty() ? 0 : saturated[k];
      while (next_bridged < bridged.size() && bridged[next_bridged].sample < k) ++next_bridged;
      auto sigma_of = [&](int axis, double full_scale_axis) {  // the bridged sigma, else the plain excess
        for (std::size_t i = next_bridged; i < bridged.size() && bridged[i].sample == k; ++i)
          if (bridged[i].axis == axis) return bridged[i].sigma;
        return nz.saturation_excess_fraction * full_scale_axis;
      };
      for (int axis = 0; axis < 3; ++axis) {
        if (sat & (1u << axis)) {
          const Vec3 u = R_mid.col(axis);
          const double s = sigma_of(axis, full_scale.accel_mps2[axis]) * dt;
          sn.accel_vel_var_m2ps2 += s * s * u * u.transpose();
        }
        if (sat & (1u << (axis + 3))) {
          const Vec3 u = R_mid.col(axis);
          const double s = sigma_of(axis + 3, full_scale.gyro_radps[axis]) * dt;
          sn.gyro_att_var_rad2 += s * s * u * u.transpose();
        }
      }
      sn.accel_bias_var = nz.accel_bias_walk_mps3_per_sqrthz * nz.accel_bias_walk_mps3_per_sqrthz * dt;
      sn.gyro_bias_var = nz.gyro_bias_walk_radps2_per_sqrthz * nz.gyro_bias_walk_radps2_per_sqrthz * dt;
      block.add_sample(R_mid, R_mid - Vec3::UnitZ() * u_up_sensor.transpose(), f_world, dt, sn);
    }
    tr.p_world_m[k] = x.p;
    tr.v_world_mps[k] = x.v;
    tr.q_world_sensor[k] = x.q;
    block_gyro_sum += rec.gyro_radps[k];

    const bool still = stationary[k] != 0;
    if (still && still_since_t < 0.0) still_since_t = rec.t_s[k];
    if (!still) still_since_t = -1.0;
    const bool last = k + 1 == n;
    const bool boundary = !last && stationary[k + 1] != stationary[k];
    if (!(k - block_start >= block_samples || last || boundary)) continue;

    // Node: propagate the covariance over the block, then the still updates.
    Node& node = nodes.emplace_back();
    node.sample = k;
    node.p_prior = block.propagate(P, node.phi_p_post_prev);
    P = node.p_prior;
    if (still) {
      const Vec3 gyro_mean = block_gyro_sum / static_cast<double>(k - block_start);
      const double zupt_sigma = std::hypot(nz.zupt_sigma_mps, nz.zupt_lever_arm_m * (gyro_mean - x.bg).norm());
      node.dx = update_block(P, kV, -x.v, zupt_sigma);
      ++out.zupt_updates;
      inject(x, node.dx);
      if (rec.t_s[k] - still_since_t >= nz.zaru_min_still_s) {
        const Vec3 y = gyro_mean - x.bg;
        const Vec15 dx2 = update_block(P, kBg, y, nz.zaru_sigma_radps);
        inject(x, dx2);
        node.dx += dx2;
        ++out.zaru_updates;
      }
      // Level ground: once per still phase, at its first block, the height
      // is measured to be the first rest's (z = 0 in the nominal frame).
      // (Blocks never cross a still/motion boundary: the block is a still
      // phase's first when the sample before it moved.)
      const bool first_block_of_still = !stationary[block_start];
      if (nz.level_ground_sigma_m > 0.0 && first_block_of_still && seen_motion) {
        const Vec15 dx3 = update_scalar(P, kP + 2, -x.p.z(), nz.level_ground_sigma_m);
        inject(x, dx3);
        node.dx += dx3;
      }
      tr.p_world_m[k] = x.p;
      tr.v_world_mps[k] = x.v;
      tr.q_world_sensor[k] = x.q;
    }
    if (!still) seen_motion = true;
    node.p_post = P;
    block = eskf::BlockTransition();
    block_start = k;
    block_gyro_sum.setZero();

    const bool end_of_still = still && (last || !stationary[k + 1]);
    if (end_of_still || last || rec.t_s[k] - window_start_t >= settings.max_window_s) {
      smoother.smooth(nodes);
      ++out.windows;
      // The next window starts from this (terminal, filtered) node; position
      // is re-anchored: its covariance is reset to the floor.
      P.middleRows<3>(kP).setZero();
      P.middleCols<3>(kP).setZero();
      P.block<3, 3>(kP, kP) = kPositionFloorM * kPositionFloorM * Mat3::Identity();
      Node start;
      start.sample = k;
      start.p_prior = start.p_post = P;
      nodes.clear();
      nodes.push_back(start);
      window_start_t = rec.t_s[k];
    }
  }
  out.final_accel_bias_mps2 = x.ba;
  out.final_gyro_bias_radps = x.bg;
  return out;
}

}  // namespace kt
