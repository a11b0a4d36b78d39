#include "kicktrack/motion/smoothed/eskf_smoother.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "kicktrack/motion/attitude/rotation_vector.hpp"
#include "kicktrack/motion/smoothed/error_state.hpp"

namespace kt {
namespace {

using eskf::kBa;
using eskf::kP;
using eskf::kTh;
using eskf::kV;

struct Nominal {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  Quat q = Quat::Identity();
  Vec3 ba = Vec3::Zero(), bg = Vec3::Zero();
  Mat3 Ma = Mat3::Zero(), Mg = Mat3::Zero();  ///< error matrices: f = (I - Ma)(a - ba), w = (I - Mg)(g - bg)
};

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;
template <int N>
using MatN = Eigen::Matrix<double, N, N>;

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

constexpr double kPositionFloorM = 1e-4;
/// Variance floor of an error-matrix entry whose prior sigma is 0, keeping
/// P positive definite (the entry then stays at 0 to within 1e-7).
constexpr double kMatrixVarianceFloor = 1e-14;

/// Prior variances of the 9 entries of an error matrix, row-major.
Eigen::Matrix<double, 9, 1> matrix_prior_variance(double scale_sigma, double cross_sigma) {
  Eigen::Matrix<double, 9, 1> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v(3 * i + j) = std::max(kMatrixVarianceFloor, i == j ? scale_sigma * scale_sigma : cross_sigma * cross_sigma);
  return v;
}

template <int NA, int NG>
MatN<eskf::state_size(NA, NG)> initial_covariance(const InitialAlignment& al, const SmoothedSettings& s) {
  constexpr int N = eskf::state_size(NA, NG), kG = eskf::gyro_index(NA);
  MatN<N> P = MatN<N>::Zero();
  P.template block<3, 3>(kP, kP) = kPositionFloorM * kPositionFloorM * Mat3::Identity();
  P.template block<3, 3>(kV, kV) = s.noise.zupt_sigma_mps * s.noise.zupt_sigma_mps * Mat3::Identity();
  // Accel parameters alpha = [b_a, vec(M_a)], independent a priori.
  Eigen::Matrix<double, NA, 1> var_a;
  var_a.template head<3>().setConstant(s.noise.accel_bias_sigma_mps2 * s.noise.accel_bias_sigma_mps2);
  if constexpr (NA == eskf::kBiasAndMatrix)
    var_a.template tail<9>() = matrix_prior_variance(s.noise.accel_scale_sigma_fraction, s.noise.accel_cross_axis_sigma_fraction);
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
  if constexpr (NA == eskf::kBiasAndMatrix) L.template rightCols<9>() = eskf::matrix_sensitivity(al.gravity_mps2 * R0.row(2).transpose());
  const Eigen::Matrix<double, 3, NA> ML = M * L;
  P.template block<NA, NA>(kBa, kBa) = P_aa;
  P.template block<3, NA>(kTh, kBa) = ML * P_aa;
  P.template block<NA, 3>(kBa, kTh) = (ML * P_aa).transpose();
  P.template block<3, 3>(kTh, kTh) = ML * P_aa * ML.transpose() + 1e-8 * Mat3::Identity();
  const double sg = std::hypot(al.gyro_bias_sigma_radps, s.noise.gyro_bias_sigma_floor_radps);
  P.template block<3, 3>(kG, kG) = sg * sg * Mat3::Identity();
  if constexpr (NG == eskf::kBiasAndMatrix)
    P.template block<9, 9>(kG + 3, kG + 3) = matrix_prior_variance(s.noise.gyro_scale_sigma_fraction, s.noise.gyro_cross_axis_sigma_fraction).asDiagonal();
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

// Fixed-size N x N kernels for the smoother. Eigen's default product at
// this size goes through its general GEMM (packing, blocking) and its
// triangular solver likewise; these plain loops, vectorised over contiguous
// columns, take about half the time (and give the same values up to rounding).

/// Solves (L L^T) X = B in place for the K columns of X = B (N rows), with L
/// the lower Cholesky factor in the lower triangle of `LLt`
/// (Eigen::LLT::matrixLLT()). Works on Y = X^T so that forward and back
/// substitution are operations on whole (contiguous) columns of Y, i.e. on all
/// right-hand sides at once.
template <int N, int K>
void cholesky_solve_in_place(const MatN<N>& LLt, Eigen::Matrix<double, N, K>& X) {
  Eigen::Matrix<double, K, N> Y = X.transpose();
  double inv_diag[N];
  for (int k = 0; k < N; ++k) inv_diag[k] = 1.0 / LLt(k, k);
  for (int k = 0; k < N; ++k) {  // L Z = B:  z_k = (b_k - sum_{i<k} L_ki z_i) / L_kk
    Y.col(k) *= inv_diag[k];
    for (int i = k + 1; i < N; ++i) Y.col(i) -= LLt(i, k) * Y.col(k);
  }
  for (int k = N - 1; k >= 0; --k) {  // L^T X = Z:  x_k = (z_k - sum_{i>k} L_ik x_i) / L_kk
    for (int i = k + 1; i < N; ++i) Y.col(k) -= LLt(i, k) * Y.col(i);
    Y.col(k) *= inv_diag[k];
  }
  X = Y.transpose();
}

/// out = C0 + A B (R x C, with A: R x K), column by column as sums of A's columns.
template <int R, int K, int C, typename Out>
void multiply_add(const Eigen::Matrix<double, R, C>& C0, const Eigen::Matrix<double, R, K>& A, const Eigen::Matrix<double, K, C>& B,
                  Out&& out) {
  for (int j = 0; j < C; ++j) {
    Eigen::Matrix<double, R, 1> c = C0.col(j);
    for (int k = 0; k < K; ++k) c += A.col(k) * B(k, j);
    out.col(j) = c;
  }
}

/// A 9-vector (row-major) as a 3 x 3 matrix.
Mat3 unvec(const Eigen::Matrix<double, 9, 1>& m) {
  Mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M(i, j) = m(3 * i + j);
  return M;
}

template <int NA, int NG, typename Derived>
void inject(Nominal& x, const Eigen::MatrixBase<Derived>& dx) {
  constexpr int kG = eskf::gyro_index(NA);
  x.p += dx.template segment<3>(kP);
  x.v += dx.template segment<3>(kV);
  x.q = (quat_exp(dx.template segment<3>(kTh)) * x.q).normalized();
  x.ba += dx.template segment<3>(kBa);
  x.bg += dx.template segment<3>(kG);
  if constexpr (NA == eskf::kBiasAndMatrix) x.Ma += unvec(dx.template segment<9>(kBa + 3));
  if constexpr (NG == eskf::kBiasAndMatrix) x.Mg += unvec(dx.template segment<9>(kG + 3));
}

/// RTS smoother over a window. The last NC states are constants of the
/// sensor (the error matrices: no process noise, Phi rows [0 I]); for them
/// P-_{c,:} = P+_{c,:} Phi^T, so the gain's rows are C_{c,:} = P+_{c,:} Phi^T
/// (P-)^-1 = [0 I]: their smoothed error is carried back unchanged, and only
/// the first ND = N - NC rows of C are computed,
///   C_d = (P+ Phi^T)_{d,:} (P-)^-1,   e_{j-1} = [C_d e; e_c],
///   CD = C (Ps_j - P-_j) = [C_d D; D_{c,:}],
///   Ps_{j-1} = P+_{j-1} + [CD C_d^T, CD_{:,c}]
/// (the same as the full C up to rounding, at about 60 % of the arithmetic).
template <int N, int NC>
class Smoother {
  static constexpr int ND = N - NC;

 public:
  Smoother(const ImuRecording& rec, SmoothedTrack& out) : rec_(rec), out_(out) {}

  /// Smooths the window `nodes` (nodes.front() is the previous terminal node).
  void smooth(const std::vector<Node<N>>& nodes) {
    const std::size_t J = nodes.size() - 1;
    if (J == 0) return;
    e_.assign(J + 1, VecN<N>::Zero());
    ps_.resize(J + 1);
    ps_[J] = nodes[J].p_post;
    for (std::size_t j = J; j >= 1; --j) {
      const Node<N>& nj = nodes[j];
      const VecN<N> e_prior = e_[j] + nj.dx;
      // C_d^T = (P-_j)^-1 (Phi_j P+_{j-1})_{:,d}; P-_j is symmetric positive
      // definite (Phi P Phi^T + Q with P > 0), so a Cholesky factor does; LDLT
      // only if rounding ever made it fail.
      Ctd_ = nj.phi_p_post_prev.template leftCols<ND>();
      llt_.compute(nj.p_prior);
      if (llt_.info() == Eigen::Success)
        cholesky_solve_in_place<N, ND>(llt_.matrixLLT(), Ctd_);
      else
        Ctd_ = Eigen::LDLT<MatN<N>>(nj.p_prior).solve(nj.phi_p_post_prev.template leftCols<ND>());
      Cd_ = Ctd_.transpose();
      e_[j - 1].template head<ND>().noalias() = Cd_ * e_prior;
      e_[j - 1].template tail<NC>() = e_prior.template tail<NC>();
      D_ = ps_[j] - nj.p_prior;
      multiply_add(Eigen::Matrix<double, ND, N>::Zero().eval(), Cd_, D_, CD_.template topRows<ND>());
      CD_.template bottomRows<NC>() = D_.template bottomRows<NC>();
      const MatN<N>& P_post = nodes[j - 1].p_post;
      multiply_add(Eigen::Matrix<double, N, ND>(P_post.template leftCols<ND>()), CD_, Ctd_, ps_[j - 1].template leftCols<ND>());
      ps_[j - 1].template rightCols<NC>() = P_post.template rightCols<NC>() + CD_.template rightCols<NC>();
    }
    auto& tr = out_.trajectory;
    for (std::size_t j = 1; j <= J; ++j) {
      const std::size_t a = nodes[j - 1].sample, b = nodes[j].sample;
      const double ta = rec_.t_s[a], tb = rec_.t_s[b];
      const VecN<N> e_prior = e_[j] + nodes[j].dx;
      for (std::size_t i = a + 1; i <= b; ++i) {
        const double alpha = tb > ta ? (rec_.t_s[i] - ta) / (tb - ta) : 1.0;
        // Only the navigation part of the error is needed between nodes.
        const Eigen::Matrix<double, 9, 1> e =
            i == b ? Eigen::Matrix<double, 9, 1>(e_[j].template head<9>())
                   : Eigen::Matrix<double, 9, 1>((1.0 - alpha) * e_[j - 1].template head<9>() + alpha * e_prior.template head<9>());
        tr.p_world_m[i] += e.segment<3>(kP);
        tr.v_world_mps[i] += e.segment<3>(kV);
        tr.q_world_sensor[i] = (quat_exp(e.segment<3>(kTh)) * tr.q_world_sensor[i]).normalized();
        write_sigmas(i, alpha, ps_[j - 1], ps_[j]);
      }
    }
  }

  /// A block of a long rest that is not smoothed (smoothing_rest_s): the
  /// filtered state stands; only the sigmas of its samples are written, from
  /// the posteriors at its two ends.
  void filtered_only(const Node<N>& a, const Node<N>& b) {
    const double ta = rec_.t_s[a.sample], tb = rec_.t_s[b.sample];
    for (std::size_t i = a.sample + 1; i <= b.sample; ++i)
      write_sigmas(i, tb > ta ? (rec_.t_s[i] - ta) / (tb - ta) : 1.0, a.p_post, b.p_post);
  }

 private:
  /// Speed and position 1-sigma of sample i from the covariances at the ends
  /// of its block, interpolated linearly (alpha = 0 at the start).
  void write_sigmas(std::size_t i, double alpha, const MatN<N>& Pa, const MatN<N>& Pb) {
    const Mat3 pvv = (1.0 - alpha) * Pa.template block<3, 3>(kV, kV) + alpha * Pb.template block<3, 3>(kV, kV);
    const Vec3 ppd = (1.0 - alpha) * Pa.template block<3, 3>(kP, kP).diagonal() + alpha * Pb.template block<3, 3>(kP, kP).diagonal();
    const Vec3& v = out_.trajectory.v_world_mps[i];
    const double speed = v.norm();
    const double var_speed = speed > 1e-6 ? (v.transpose() * pvv * v)(0) / (speed * speed) : pvv.trace() / 3.0;
    out_.speed_sigma_mps[i] = std::sqrt(std::max(0.0, var_speed));
    out_.p_sigma_m[i] = ppd.cwiseMax(0.0).cwiseSqrt();
  }

  const ImuRecording& rec_;
  SmoothedTrack& out_;
  std::vector<VecN<N>> e_;
  std::vector<MatN<N>> ps_;
  Eigen::LLT<MatN<N>> llt_;
  Eigen::Matrix<double, N, ND> Ctd_;
  Eigen::Matrix<double, ND, N> Cd_;
  MatN<N> D_, CD_;
};

template <int NA, int NG>
SmoothedTrack eskf_smooth_impl(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary, const std::vector<std::uint8_t>& saturated,
                               const FullScale& full_scale, const InitialAlignment& alignment, double rate_hz, const SmoothedSettings& settings,
                               const std::vector<BridgedNoise>& bridged) {
  constexpr int N = eskf::state_size(NA, NG), kG = eskf::gyro_index(NA);
  constexpr bool accel_matrix = NA == eskf::kBiasAndMatrix, gyro_matrix = NG == eskf::kBiasAndMatrix;
  using Transition = eskf::BlockTransitionT<NA, NG>;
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
  const std::size_t still_block_samples =
      std::max<std::size_t>(block_samples, static_cast<std::size_t>(std::lround(settings.still_covariance_step_s * rate_hz)));
  // Blocks in a still phase are longer; block_start + 1 is the block's first sample.
  auto block_len = [&](std::size_t start) { return start + 1 < n && stationary[start + 1] ? still_block_samples : block_samples; };
  // Gravity as the first rest measured it, consistent with the accelerometer
  // parameters: g = g_m - u . b_a - g_m u^T M_a u (error_state.hpp). u = world
  // up in the sensor frame there.
  const Vec3 u_up_sensor = alignment.q_world_sensor.toRotationMatrix().row(2).transpose();
  const double g_m = alignment.gravity_mps2;
  Eigen::Matrix<double, 1, 9> vec_uuT;  // vec(u u^T)^T, row-major
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) vec_uuT(3 * i + j) = u_up_sensor(i) * u_up_sensor(j);
  auto gravity_of = [&](const Nominal& x) {
    double g = g_m - u_up_sensor.dot(x.ba);
    if constexpr (accel_matrix) g -= g_m * u_up_sensor.dot(x.Ma * u_up_sensor);
    return g;
  };
  Nominal x;
  x.q = alignment.q_world_sensor;
  x.bg = alignment.gyro_bias_radps;
  MatN<N> P = initial_covariance<NA, NG>(alignment, settings);
  if (alignment.from_still_period && nz.gravity_sigma_mps2 > 0.0) {
    // The local gravity g0 is known to gravity_sigma: with g as above that
    // measures the accel parameters along u, y = g0 - g_nom = -(u^T db_a + g_m u^T dM_a u).
    VecN<N> h = VecN<N>::Zero();
    h.template segment<3>(kBa) = -u_up_sensor;
    if constexpr (accel_matrix) h.template segment<9>(kBa + 3) = -g_m * vec_uuT.transpose();
    inject<NA, NG>(x, update_linear<N>(P, h, nz.gravity_mps2 - gravity_of(x), nz.gravity_sigma_mps2));
  }

  std::vector<Node<N>> nodes;
  nodes.reserve(64);
  Node<N> first;
  first.sample = 0;
  first.p_prior = first.p_post = P;
  first.phi_p_post_prev.setZero();  // a window's first node has no transition into it
  nodes.push_back(first);
  Smoother<N, gyro_matrix ? 9 : 0> smoother(rec, out);

  Transition block;
  std::size_t block_start = 0;
  Vec3 block_gyro_sum = Vec3::Zero();
  double window_start_t = rec.t_s[0];
  double still_since_t = stationary[0] ? rec.t_s[0] : -1.0;
  Vec3 alpha_prev = Vec3::Zero();
  std::size_t next_bridged = 0;  ///< first entry of `bridged` at or after the current sample
  // Velocity process-noise scale from the zero-velocity innovations at the
  // start of each still phase (SmoothedNoise::velocity_noise_batch): the
  // normalised innovation y^T S^-1 y / 3 should average 1; every
  // `batch` still phases the scale is multiplied by their mean, within
  // [velocity_noise_min_scale, velocity_noise_max_scale].
  double velocity_noise_scale = 1.0, nis_sum = 0.0;
  int nis_count = 0;
  bool seen_motion = false;  ///< the level-ground update needs a motion before the still phase
  const double ka = nz.accel_relative_noise_per_sqrthz, kg = nz.gyro_relative_noise_per_sqrthz;
  const double sa2 = nz.accel_noise_density_mps2_per_sqrthz * nz.accel_noise_density_mps2_per_sqrthz;
  const double sg2 = nz.gyro_noise_density_radps_per_sqrthz * nz.gyro_noise_density_radps_per_sqrthz;
  typename Transition::MatA A;
  typename Transition::MatG G;
  // The transition is accumulated over sub-steps of ~transition_substep_s
  // (one sample at 100 Hz, several at 1 kHz) with the sub-step's mean R, f
  // and w (error_state.hpp); the nominal state is integrated at every sample.
  struct SubStep {
    double dt_s = 0.0;
    Mat3 R_dt = Mat3::Zero();
    Vec3 f_dt = Vec3::Zero(), w_dt = Vec3::Zero(), f_world_dt = Vec3::Zero();
    eskf::SampleNoise noise;
    void add(const Mat3& R, const Vec3& f, const Vec3& w, const Vec3& f_world, double dt, const eskf::SampleNoise& sn) {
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
  } sub;
  auto flush_substep = [&] {
    if (!(sub.dt_s > 0.0)) return;
    const double inv = 1.0 / sub.dt_s;
    const Mat3 R = sub.R_dt * inv;
    const Vec3 f = sub.f_dt * inv, w = sub.w_dt * inv;
    // A = [R - e_z u^T, R F(f) - g_m e_z vec(u u^T)^T], G = [R, R F(w)]
    // (error_state.hpp); (R F(x)) column 3i + j = R column i times x_j.
    A.template leftCols<3>() = R - Vec3::UnitZ() * u_up_sensor.transpose();
    G.template leftCols<3>() = R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if constexpr (accel_matrix) A.col(3 + 3 * i + j) = R.col(i) * f(j) - Vec3::UnitZ() * (g_m * vec_uuT(3 * i + j));
        if constexpr (gyro_matrix) G.col(3 + 3 * i + j) = R.col(i) * w(j);
      }
    block.add_sample(A, G, sub.f_world_dt * inv, sub.dt_s, sub.noise);
    sub = SubStep();
  };

  // The attitude of a block in one batch (attitude_step's values to rounding,
  // at twice its speed): the gyro correction only changes at the nodes.
  std::vector<Vec3> w_block;
  std::vector<Quat> q_end_block, q_mid_block;
  for (std::size_t k = 1; k < n; ++k) {
    if (k == block_start + 1) {
      std::size_t k1 = k;  // this block's node, by the test below
      const std::size_t len = block_len(block_start);
      while (!(k1 - block_start >= len || k1 + 1 == n || stationary[k1 + 1] != stationary[k1])) ++k1;
      const std::size_t m = k1 - block_start;
      w_block.resize(m);
      q_end_block.resize(m);
      q_mid_block.resize(m);
      for (std::size_t j = 0; j < m; ++j) {
        w_block[j] = rec.gyro_radps[block_start + 1 + j] - x.bg;
        if constexpr (gyro_matrix) w_block[j] -= x.Mg * w_block[j];
      }
      integrate_attitude_span(&rec.t_s[block_start], w_block.data(), m, x.q, alpha_prev, q_end_block.data(), q_mid_block.data());
    }
    const std::size_t j_block = k - block_start - 1;
    const double dt = rec.t_s[k] - rec.t_s[k - 1];
    const Vec3& w = w_block[j_block];
    Vec3 f = rec.accel_mps2[k] - x.ba;
    if constexpr (accel_matrix) f -= x.Ma * f;
    const Mat3 R_mid = q_mid_block[j_block].toRotationMatrix();
    const Vec3 f_world = R_mid * f;
    x.q = q_end_block[j_block];
    if (dt > 0.0) {
      const Vec3 a_world = f_world - Vec3(0.0, 0.0, gravity_of(x));
      x.p += x.v * dt + 0.5 * dt * dt * a_world;
      x.v += a_world * dt;
      eskf::SampleNoise sn;
      sn.accel_vel_var_m2ps2 = velocity_noise_scale * (sa2 + ka * ka * f.squaredNorm()) * dt * Mat3::Identity();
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
      sub.add(R_mid, f, w, f_world, dt, sn);
      if (sub.dt_s >= settings.transition_substep_s) flush_substep();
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
    if (!(k - block_start >= block_len(block_start) || last || boundary)) continue;

    // Node: propagate the covariance over the block, then the still updates.
    flush_substep();
    Node<N>& node = nodes.emplace_back();
    node.sample = k;
    node.p_prior = block.propagate(P, node.phi_p_post_prev);
    P = node.p_prior;
    if (still) {
      const Vec3 gyro_mean = block_gyro_sum / static_cast<double>(k - block_start);
      // The pseudo-measurement sigmas are per block of covariance_step_s: a
      // longer still block of L samples stands for L / block_samples
      // independent updates, sigma / sqrt(L / block_samples).
      const double per_step = 1.0 / std::sqrt(std::max(1.0, static_cast<double>(k - block_start) / static_cast<double>(block_samples)));
      const double zupt_sigma = per_step * std::hypot(nz.zupt_sigma_mps, nz.zupt_lever_arm_m * (gyro_mean - x.bg).norm());
      if (nz.velocity_noise_batch > 0 && !stationary[block_start] && seen_motion) {  // the first block of a still phase after a motion
        const Mat3 S = P.template block<3, 3>(kV, kV) + zupt_sigma * zupt_sigma * Mat3::Identity();
        nis_sum += x.v.dot(S.ldlt().solve(x.v)) / 3.0;
        if (++nis_count == nz.velocity_noise_batch) {
          velocity_noise_scale = std::clamp(velocity_noise_scale * nis_sum / nis_count, nz.velocity_noise_min_scale, nz.velocity_noise_max_scale);
          nis_sum = 0.0;
          nis_count = 0;
        }
      }
      node.dx = update_block<N>(P, kV, -x.v, zupt_sigma);
      ++out.zupt_updates;
      inject<NA, NG>(x, node.dx);
      const Vec3 y_zaru = gyro_mean - x.bg;
      const double s_zaru = per_step * nz.zaru_sigma_radps;
      // Gate: a rest whose mean rate is not zero to within the bias and the
      // ZARU noise is a foot that turns while it looks still (a pivot, the
      // roll onto the toes): no zero-rate update there.
      const Mat3 S_zaru = P.template block<3, 3>(kG, kG) + s_zaru * s_zaru * Mat3::Identity();
      const bool zaru_consistent = !(nz.zaru_gate_chi2 > 0.0) || y_zaru.dot(S_zaru.ldlt().solve(y_zaru)) <= nz.zaru_gate_chi2;
      if (rec.t_s[k] - still_since_t >= nz.zaru_min_still_s && zaru_consistent) {
        const Vec3& y = y_zaru;
        const VecN<N> dx2 = update_block<N>(P, kG, y, s_zaru);
        inject<NA, NG>(x, dx2);
        node.dx += dx2;
        ++out.zaru_updates;
      }
      // Level ground: once per still phase, at its first block, the height
      // is measured to be the first rest's (z = 0 in the nominal frame).
      // (Blocks never cross a still/motion boundary: the block is a still
      // phase's first when the sample before it moved.)
      const bool first_block_of_still = !stationary[block_start];
      if (nz.level_ground_sigma_m > 0.0 && first_block_of_still && seen_motion) {
        const VecN<N> dx3 = update_scalar<N>(P, kP + 2, -x.p.z(), nz.level_ground_sigma_m);
        inject<NA, NG>(x, dx3);
        node.dx += dx3;
      }
      tr.p_world_m[k] = x.p;
      tr.v_world_mps[k] = x.v;
      tr.q_world_sensor[k] = x.q;
    }
    if (!still) seen_motion = true;
    node.p_post = P;
    block = Transition();
    block_start = k;
    block_gyro_sum.setZero();

    const bool end_of_still = still && (last || !stationary[k + 1]);
    // Long rest: once a still phase has lasted smoothing_rest_s the window is
    // closed, and every later block of that rest is its own window, filtered
    // only (a two-node window: nothing after it to smooth with).
    const bool long_rest = still && settings.smoothing_rest_s > 0.0 && rec.t_s[k] - still_since_t >= settings.smoothing_rest_s;
    if (end_of_still || last || long_rest || rec.t_s[k] - window_start_t >= settings.max_window_s) {
      if (long_rest && nodes.size() == 2) {
        smoother.filtered_only(nodes[0], nodes[1]);
      } else {
        smoother.smooth(nodes);
        ++out.windows;
      }
      // The next window starts from this (terminal, filtered) node; position
      // is re-anchored: its covariance is reset to the floor.
      P.template middleRows<3>(kP).setZero();
      P.template middleCols<3>(kP).setZero();
      P.template block<3, 3>(kP, kP) = kPositionFloorM * kPositionFloorM * Mat3::Identity();
      Node<N> start;
      start.sample = k;
      start.p_prior = start.p_post = P;
      start.phi_p_post_prev.setZero();
      nodes.clear();
      nodes.push_back(start);
      window_start_t = rec.t_s[k];
    }
  }
  out.final_accel_bias_mps2 = x.ba;
  out.final_gyro_bias_radps = x.bg;
  out.final_accel_matrix = x.Ma;
  out.final_gyro_matrix = x.Mg;
  out.velocity_noise_scale = velocity_noise_scale;
  return out;
}

}  // namespace

SmoothedTrack eskf_smooth(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary, const std::vector<std::uint8_t>& saturated,
                          const FullScale& full_scale, const InitialAlignment& alignment, double rate_hz, const SmoothedSettings& settings,
                          const std::vector<BridgedNoise>& bridged) {
  using eskf::kBiasAndMatrix;
  using eskf::kBiasOnly;
  const SmoothedNoise& nz = settings.noise;
  const bool accel_matrix = nz.accel_scale_sigma_fraction > 0.0 || nz.accel_cross_axis_sigma_fraction > 0.0;
  const bool gyro_matrix = nz.gyro_scale_sigma_fraction > 0.0 || nz.gyro_cross_axis_sigma_fraction > 0.0;
  if (accel_matrix && gyro_matrix)
    return eskf_smooth_impl<kBiasAndMatrix, kBiasAndMatrix>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings, bridged);
  if (accel_matrix)
    return eskf_smooth_impl<kBiasAndMatrix, kBiasOnly>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings, bridged);
  if (gyro_matrix)
    return eskf_smooth_impl<kBiasOnly, kBiasAndMatrix>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings, bridged);
  return eskf_smooth_impl<kBiasOnly, kBiasOnly>(rec, stationary, saturated, full_scale, alignment, rate_hz, settings, bridged);
}

}  // namespace kt
