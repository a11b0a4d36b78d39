#pragma once
// The Rauch-Tung-Striebel smoother over one window of nodes of the filter of
// eskf_smoother.hpp (the equations are there), and the fixed-size kernels it
// runs on.
#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/filter_state.hpp"

namespace kt::eskf {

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
void multiply_add(const Eigen::Matrix<double, R, C>& C0, const Eigen::Matrix<double, R, K>& A,
                  const Eigen::Matrix<double, K, C>& B, Out&& out) {
  for (int j = 0; j < C; ++j) {
    Eigen::Matrix<double, R, 1> c = C0.col(j);
    for (int k = 0; k < K; ++k) c += A.col(k) * B(k, j);
    out.col(j) = c;
  }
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
      if (llt_.info() == Eigen::Success) cholesky_solve_in_place<N, ND>(llt_.matrixLLT(), Ctd_);
      else Ctd_ = Eigen::LDLT<MatN<N>>(nj.p_prior).solve(nj.phi_p_post_prev.template leftCols<ND>());
      Cd_ = Ctd_.transpose();
      e_[j - 1].template head<ND>().noalias() = Cd_ * e_prior;
      e_[j - 1].template tail<NC>() = e_prior.template tail<NC>();
      D_ = ps_[j] - nj.p_prior;
      multiply_add(Eigen::Matrix<double, ND, N>::Zero().eval(), Cd_, D_, CD_.template topRows<ND>());
      CD_.template bottomRows<NC>() = D_.template bottomRows<NC>();
      const MatN<N>& P_post = nodes[j - 1].p_post;
      multiply_add(Eigen::Matrix<double, N, ND>(P_post.template leftCols<ND>()), CD_, Ctd_,
                   ps_[j - 1].template leftCols<ND>());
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
                   : Eigen::Matrix<double, 9, 1>((1.0 - alpha) * e_[j - 1].template head<9>() +
                                                 alpha * e_prior.template head<9>());
        tr.p_world_m[i] += e.segment<3>(kP);
        tr.v_world_mps[i] += e.segment<3>(kV);
        if (i < tr.q_world_sensor.size())  // the attitude may be kept for the first samples only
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
    const Vec3 ppd =
        (1.0 - alpha) * Pa.template block<3, 3>(kP, kP).diagonal() + alpha * Pb.template block<3, 3>(kP, kP).diagonal();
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

}  // namespace kt::eskf
