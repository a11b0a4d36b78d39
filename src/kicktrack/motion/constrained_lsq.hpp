#pragma once
// Least squares with linear inequality constraints, for small dense problems
// (the saturation bridge: tens of unknowns, a few dozen constraints):
//
//   x = argmin || A x - b ||^2   subject to   C x >= d   (row by row).
//
// Active-set method (Lawson & Hanson, "Solving Least Squares Problems", 1974,
// ch. 23; Nocedal & Wright, "Numerical Optimization", 2006, §16.5): the
// constraints in the working set W are held as equalities, C_W x = d_W, and the
// least squares solved under them (null-space method, on A itself); with the
// multipliers l of A^T (A x - b) = C_W^T l, a constraint whose multiplier is
// negative leaves W (the most negative first), otherwise the most violated
// constraint outside W enters it, until no constraint is violated and every
// multiplier is >= 0 (the KKT conditions of this convex problem: the solution).
// A rank-deficient A (a direction the data do not determine) gets the
// minimum-norm solution in that direction.
#include <vector>

#include <Eigen/Dense>

namespace kt {

struct ConstrainedLsq {
  Eigen::VectorXd x;
  std::vector<bool> active;  ///< per constraint row: held at equality at the solution
  bool converged = false;    ///< KKT conditions met within the iteration limit
  int iterations = 0;
};

/// Solves the problem above. A: m x n, b: m, C: p x n (p may be 0), d: p.
ConstrainedLsq solve_constrained_lsq(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                                     const Eigen::VectorXd& d, int max_iterations = 100);

}  // namespace kt
