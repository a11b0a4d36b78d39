#include "kicktrack/calib/accel_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"

namespace kt::calib {
namespace {

using MatX9 = Eigen::Matrix<double, Eigen::Dynamic, 9>;

AccelModel from_params(const Params9& th) {
  AccelModel m;
  m.bias_mps2 = th.segment<3>(0);
  m.scale = th.segment<3>(3);
  m.misalignment = th.segment<3>(6);
  return m;
}

Params9 to_params(const AccelModel& m) {
  Params9 th;
  th << m.bias_mps2, m.scale, m.misalignment;
  return th;
}

/// Residuals (2) and their Jacobian (header comment) at θ.
void residuals(const std::vector<Vec3>& a, const Params9& th, double g, Eigen::VectorXd& r, MatX9& J) {
  const AccelModel m = from_params(th);
  const Mat3 T = m.misalignment_matrix();
  const Mat3 TK = m.matrix();
  const auto n = static_cast<Eigen::Index>(a.size());
  r.resize(n);
  J.resize(n, 9);
  for (Eigen::Index p = 0; p < n; ++p) {
    const Vec3 d = a[static_cast<std::size_t>(p)] - m.bias_mps2;
    const Vec3 kd = m.scale.cwiseProduct(d);
    const Vec3 v = TK * d;
    const double norm = v.norm();
    r(p) = norm - g;
    const Vec3 u = v / norm;
    J.block<1, 3>(p, 0) = -(u.transpose() * TK);
    for (int i = 0; i < 3; ++i) J(p, 3 + i) = u.dot(T.col(i)) * d(i);
    J(p, 6) = u.y() * kd.x();
    J(p, 7) = u.z() * kd.x();
    J(p, 8) = u.z() * kd.y();
  }
}

double mean_noise(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// Covariance (J^T J)^-1 s^2 over the first `p` parameters, and the fit's
/// residual summaries; shared by both models.
void finish(const std::vector<Vec3>& a, const std::vector<double>& noise_var, const AccelFitSettings& s, int p,
            AccelFit& fit) {
  Eigen::VectorXd r;
  MatX9 J;
  const Params9 th = to_params(fit.model);
  residuals(a, th, s.gravity_mps2, r, J);
  const auto n = static_cast<double>(a.size());
  fit.residual_before_mps2.clear();
  fit.residual_after_mps2.clear();
  for (std::size_t i = 0; i < a.size(); ++i) {
    fit.residual_before_mps2.push_back(a[i].norm() - s.gravity_mps2);
    fit.residual_after_mps2.push_back(r(static_cast<Eigen::Index>(i)));
  }
  const double noise = mean_noise(noise_var);
  fit.variance_from_noise_only = !(n > p);
  const double s2_res = n > p ? r.squaredNorm() / (n - p) : 0.0;
  fit.residual_variance_mps2sq = std::max(s2_res, noise);

  const Eigen::MatrixXd Jp = J.leftCols(p);
  // Column-scaled normal matrix for the condition number (units differ).
  const Eigen::VectorXd col = Jp.colwise().norm().transpose().cwiseMax(1e-300);
  const Eigen::MatrixXd Js = Jp * col.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Js.transpose() * Js);
  const double lo = std::max(es.eigenvalues().minCoeff(), 1e-300);
  fit.condition_number = es.eigenvalues().maxCoeff() / lo;
  const Eigen::MatrixXd JtJ = Jp.transpose() * Jp;
  const Eigen::MatrixXd cov = JtJ.completeOrthogonalDecomposition().pseudoInverse() * fit.residual_variance_mps2sq;
  fit.covariance.setZero();
  fit.covariance.topLeftCorner(p, p) = cov;
  const Params9 sd = fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  fit.bias_sigma_mps2 = sd.segment<3>(0);
  fit.scale_sigma = sd.segment<3>(3);
  fit.misalignment_sigma = sd.segment<3>(6);
}

void require_poses(const std::vector<Vec3>& a, std::size_t p, const char* model) {
  if (a.size() < p)
    throw InputError({}, std::string("the ") + model + " accelerometer model has " + std::to_string(p) +
                             " parameters and needs at least that many still poses, got " + std::to_string(a.size()));
}

}  // namespace

Mat3 AccelModel::misalignment_matrix() const {
  Mat3 T = Mat3::Identity();
  T(1, 0) = misalignment.x();
  T(2, 0) = misalignment.y();
  T(2, 1) = misalignment.z();
  return T;
}

Mat3 AccelModel::matrix() const { return misalignment_matrix() * scale.asDiagonal(); }

void AccelFitSettings::validate() const {
  if (!(gravity_mps2 > 0.0)) throw InputError({}, "accelerometer fit: gravity_mps2 must be > 0");
  if (max_iterations < 1) throw InputError({}, "accelerometer fit: max_iterations must be >= 1");
  if (!(step_tolerance > 0.0)) throw InputError({}, "accelerometer fit: step_tolerance must be > 0");
}

Vec3 fit_sphere_centre(const std::vector<Vec3>& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3& a = points[static_cast<std::size_t>(i)];
    A.block<1, 3>(i, 0) = 2.0 * a.transpose();
    A(i, 3) = 1.0;
    y(i) = a.squaredNorm();
  }
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(y);
  return x.head<3>();
}

AccelFit fit_accel_paper(const std::vector<Vec3>& a, const std::vector<double>& noise_var, const AccelFitSettings& s) {
  s.validate();
  require_poses(a, 6, "paper");
  const double g = s.gravity_mps2;
  // Step 1: centre with L = 1.
  const Vec3 c = fit_sphere_centre(a);
  // Step 2: per-axis scale with the centre fixed, linear in u_i = 1 / L_i^2.
  const auto n = static_cast<Eigen::Index>(a.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(n, g * g);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 d = a[static_cast<std::size_t>(i)] - c;
    A.row(i) = d.cwiseProduct(d).transpose();
  }
  const Vec3 u = A.colPivHouseholderQr().solve(y);
  if ((u.array() <= 0.0).any())
    throw InputError({},
                     "paper accelerometer model: the still poses do not determine a per-axis scale "
                     "(they do not span the three axes)");
  Vec3 L = u.cwiseSqrt().cwiseInverse();
  // Step 3: normalisation, mean calibrated magnitude = g.
  double mean_mag = 0.0;
  for (const Vec3& ai : a) mean_mag += (ai - c).cwiseQuotient(L).norm();
  mean_mag /= static_cast<double>(a.size());
  L *= mean_mag / g;

  AccelFit fit;
  fit.model.bias_mps2 = c;
  fit.model.scale = L.cwiseInverse();
  fit.iterations = 1;
  fit.converged = true;
  finish(a, noise_var, s, 6, fit);
  return fit;
}

AccelFit fit_accel_full(const std::vector<Vec3>& a, const std::vector<double>& noise_var, const AccelFitSettings& s) {
  s.validate();
  require_poses(a, 9, "full");
  const double g = s.gravity_mps2;
  // Start: sphere centre and mean radius (close to the answer for small errors).
  AccelModel m0;
  m0.bias_mps2 = fit_sphere_centre(a);
  double mean_r = 0.0;
  for (const Vec3& ai : a) mean_r += (ai - m0.bias_mps2).norm();
  mean_r /= static_cast<double>(a.size());
  m0.scale = Vec3::Constant(g / mean_r);
  Params9 th = to_params(m0);

  Eigen::VectorXd r, r_new;
  MatX9 J, J_new;
  residuals(a, th, g, r, J);
  double cost = r.squaredNorm();
  Eigen::Matrix<double, 9, 9> JtJ = J.transpose() * J;
  double lambda = 1e-3 * JtJ.diagonal().maxCoeff();
  AccelFit fit;
  for (int it = 0; it < s.max_iterations; ++it) {
    fit.iterations = it + 1;
    JtJ = J.transpose() * J;
    const Params9 grad = J.transpose() * r;
    Eigen::Matrix<double, 9, 9> A = JtJ;
    A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
    const Params9 step = -A.ldlt().solve(grad);
    const Params9 th_new = th + step;
    residuals(a, th_new, g, r_new, J_new);
    const double cost_new = r_new.squaredNorm();
    if (cost_new <= cost) {
      th = th_new;
      r = r_new;
      J = J_new;
      const bool small = step.norm() < s.step_tolerance * (1.0 + th.norm()) || cost - cost_new <= 1e-30;
      cost = cost_new;
      lambda = std::max(lambda / 3.0, 1e-15);
      if (small) {
        fit.converged = true;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e12) {
        fit.converged = true;  // no downhill step left: at a minimum to machine precision
        break;
      }
    }
  }
  fit.model = from_params(th);
  finish(a, noise_var, s, 9, fit);
  return fit;
}

}  // namespace kt::calib
