// The inequality-constrained least squares of the saturation bridge (constrained_lsq.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "kicktrack/motion/constrained_lsq.hpp"

namespace kt {
namespace {

// The active-set solver against the analytic solution of min |x - b|^2 s.t. x >= d
// (A = I: x = max(b, d) elementwise), and on a random instance against the KKT conditions.
TEST(ConstrainedLsq, MeetsTheKktConditions) {
  Eigen::VectorXd b(4), d(4);
  b << 1.0, -2.0, 3.0, 0.5;
  d << 0.0, 0.0, 4.0, -1.0;
  const ConstrainedLsq box =
      solve_constrained_lsq(Eigen::MatrixXd::Identity(4, 4), b, Eigen::MatrixXd::Identity(4, 4), d);
  ASSERT_TRUE(box.converged);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(box.x(i), std::max(b(i), d(i)), 1e-12);
  EXPECT_TRUE(box.active[1] && box.active[2] && !box.active[0] && !box.active[3]);
  std::srand(3);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(30, 6), C = Eigen::MatrixXd::Random(8, 6);
  const Eigen::VectorXd y = Eigen::VectorXd::Random(30) * 3.0,
                        lim = Eigen::VectorXd::Random(8) + Eigen::VectorXd::Constant(8, 1.0);
  const ConstrainedLsq r = solve_constrained_lsq(A, y, C, lim);
  ASSERT_TRUE(r.converged);
  const Eigen::VectorXd slack = C * r.x - lim;
  EXPECT_GE(slack.minCoeff(), -1e-9);  // feasible
  // stationarity with non-negative multipliers on the active rows: A^T (A x - y) = C_a^T l, l >= 0
  std::vector<Eigen::Index> act;
  for (Eigen::Index i = 0; i < 8; ++i)
    if (r.active[static_cast<std::size_t>(i)]) act.push_back(i);
  Eigen::MatrixXd Ca(static_cast<Eigen::Index>(act.size()), 6);
  for (std::size_t i = 0; i < act.size(); ++i) Ca.row(static_cast<Eigen::Index>(i)) = C.row(act[i]);
  const Eigen::VectorXd grad = A.transpose() * (A * r.x - y);
  if (!act.empty()) {
    const Eigen::VectorXd l = Ca.transpose().completeOrthogonalDecomposition().solve(grad);
    EXPECT_LT((Ca.transpose() * l - grad).norm(), 1e-8);
    EXPECT_GE(l.minCoeff(), -1e-9);
  } else {
    EXPECT_LT(grad.norm(), 1e-8);
  }
  // and no better feasible point nearby
  const double f0 = (A * r.x - y).squaredNorm();
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd x = r.x + 0.05 * Eigen::VectorXd::Random(6);
    if ((C * x - lim).minCoeff() >= 0.0) {
      EXPECT_GE((A * x - y).squaredNorm(), f0 - 1e-9);
    }
  }
}

}  // namespace
}  // namespace kt
