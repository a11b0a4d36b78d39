#include "kicktrack/motion/constrained_lsq.hpp"

#include <cassert>

namespace kt {

namespace {

/// The equality-constrained least squares of working set `w` by the null-space method
/// (Lawson & Hanson 1974, ch. 20): C_W^T = Q [R; 0], x = Q1 R^-T d_W + Q2 z, z the
/// minimum-norm least-squares solution of (A Q2) z = b - A Q1 R^-T d_W; the multipliers
/// of A^T (A x - b) = C_W^T l are l = R^-1 Q1^T A^T (A x - b). Works on A itself, not on
/// A^T A, so the conditioning is A's.
void solve_working_set(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                       const Eigen::VectorXd& d, const std::vector<Eigen::Index>& w, Eigen::VectorXd& x,
                       Eigen::VectorXd& lambda) {
  const Eigen::Index n = A.cols(), q = static_cast<Eigen::Index>(w.size());
  if (q == 0) {
    x = A.completeOrthogonalDecomposition().solve(b);
    lambda.resize(0);
    return;
  }
  Eigen::MatrixXd Ct(n, q);
  Eigen::VectorXd dw(q);
  for (Eigen::Index i = 0; i < q; ++i) {
    Ct.col(i) = C.row(w[static_cast<std::size_t>(i)]).transpose();
    dw(i) = d(w[static_cast<std::size_t>(i)]);
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Ct);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd R = qr.matrixQR().topLeftCorner(q, q).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Q1 = Q.leftCols(q), Q2 = Q.rightCols(n - q);
  const Eigen::VectorXd x0 = Q1 * R.transpose().triangularView<Eigen::Lower>().solve(dw);
  x = x0;
  if (n > q) x += Q2 * (A * Q2).completeOrthogonalDecomposition().solve(b - A * x0);
  lambda = R.triangularView<Eigen::Upper>().solve(Q1.transpose() * (A.transpose() * (A * x - b)));
}

}  // namespace

ConstrainedLsq solve_constrained_lsq(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                                     const Eigen::VectorXd& d, int max_iterations) {
  assert(A.rows() == b.size() && C.rows() == d.size() && (C.rows() == 0 || C.cols() == A.cols()));
  const Eigen::Index p = C.rows();
  const double scale = 1.0 + (A.transpose() * b).norm();
  ConstrainedLsq out;
  out.active.assign(static_cast<std::size_t>(p), false);
  std::vector<Eigen::Index> w;
  Eigen::VectorXd lambda;
  for (out.iterations = 1; out.iterations <= max_iterations; ++out.iterations) {
    solve_working_set(A, b, C, d, w, out.x, lambda);
    // A negative multiplier: that constraint pulls the solution the wrong way; drop the worst.
    Eigen::Index worst = -1;
    for (Eigen::Index i = 0; i < lambda.size(); ++i)
      if (lambda(i) < -1e-12 * scale && (worst < 0 || lambda(i) < lambda(worst))) worst = i;
    if (worst >= 0) {
      out.active[static_cast<std::size_t>(w[static_cast<std::size_t>(worst)])] = false;
      w.erase(w.begin() + worst);
      continue;
    }
    // The most violated constraint outside the set enters it.
    Eigen::Index enter = -1;
    double most = 0.0;
    for (Eigen::Index i = 0; i < p; ++i) {
      if (out.active[static_cast<std::size_t>(i)]) continue;
      const double violation = d(i) - C.row(i).dot(out.x);
      const double tol = 1e-9 * (1.0 + std::abs(d(i)));
      if (violation > tol && violation > most) {
        most = violation;
        enter = i;
      }
    }
    if (enter < 0) {
      out.converged = true;
      break;
    }
    out.active[static_cast<std::size_t>(enter)] = true;
    w.push_back(enter);
  }
  return out;
}

}  // namespace kt
