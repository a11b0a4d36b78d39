#include "kicktrack/calib/gyro_fit.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/rotation.hpp"

namespace kt::calib {
namespace {

using Params = Eigen::Matrix<double, 9, 1>;

Mat3 to_matrix(const Params& p) {
  Mat3 M;
  M << p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7), p(8);
  return M;
}

struct Turn {
  std::vector<Vec3> rate_radps;  ///< w - b_g
  std::vector<double> dt_s;
  Vec3 u_from, u_to;
};

Mat3 integrate(const Turn& t, const Mat3& M) {
  Quat q = Quat::Identity();
  for (std::size_t k = 0; k < t.rate_radps.size(); ++k)
    q = (q * quat_exp(M * t.rate_radps[k] * t.dt_s[k])).normalized();
  return q.toRotationMatrix();
}

Eigen::VectorXd residuals(const std::vector<Turn>& turns, const Params& p) {
  const Mat3 M = to_matrix(p);
  Eigen::VectorXd r(3 * static_cast<Eigen::Index>(turns.size()));
  for (std::size_t i = 0; i < turns.size(); ++i)
    r.segment<3>(3 * static_cast<Eigen::Index>(i)) =
        turns[i].u_to - integrate(turns[i], M).transpose() * turns[i].u_from;
  return r;
}

Eigen::MatrixXd jacobian(const std::vector<Turn>& turns, const Params& p) {
  const double h = 1e-6;
  Eigen::MatrixXd J(3 * static_cast<Eigen::Index>(turns.size()), 9);
  for (int k = 0; k < 9; ++k) {
    Params d = Params::Zero();
    d(k) = h;
    J.col(k) = (residuals(turns, p + d) - residuals(turns, p - d)) / (2.0 * h);
  }
  return J;
}

double rms_angle(const Eigen::VectorXd& r, std::size_t n) {
  return n ? std::sqrt(r.squaredNorm() / static_cast<double>(n)) : 0.0;
}

}  // namespace

void GyroFitSettings::validate() const {
  if (min_turns < 5) throw InputError({}, "gyro fit settings: min_turns must be >= 5 (9 parameters, 2 per turn)");
  if (!(min_turn_rad >= 0.0)) throw InputError({}, "gyro fit settings: min_turn_rad must be >= 0");
  if (!(saturation_fraction > 0.0 && saturation_fraction <= 1.0))
    throw InputError({}, "gyro fit settings: saturation_fraction must be in (0, 1]");
  if (max_iterations < 1) throw InputError({}, "gyro fit settings: max_iterations must be >= 1");
}

GyroFit fit_gyro(const ImuRecording& rec, const std::vector<StillPose>& poses, const std::vector<Vec3>& up_sensor,
                 const Vec3& gyro_bias_radps, const GyroFitSettings& s) {
  s.validate();
  GyroFit fit;
  std::vector<Turn> turns;
  const double fs = rec.gyro_full_scale_radps.value_or(0.0);
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    Turn t;
    t.u_from = up_sensor[i].normalized();
    t.u_to = up_sensor[i + 1].normalized();
    bool saturated = false;
    for (std::size_t k = poses[i].end_sample; k < poses[i + 1].first_sample && k + 1 < rec.size(); ++k) {
      if (fs > 0.0 && rec.gyro_radps[k].cwiseAbs().maxCoeff() >= s.saturation_fraction * fs) saturated = true;
      t.rate_radps.push_back(rec.gyro_radps[k] - gyro_bias_radps);
      t.dt_s.push_back(rec.t_s[k + 1] - rec.t_s[k]);
    }
    const double angle = std::acos(std::clamp(t.u_from.dot(t.u_to), -1.0, 1.0));
    if (saturated || angle < s.min_turn_rad || t.rate_radps.empty()) {
      ++fit.turns_skipped;
      continue;
    }
    turns.push_back(std::move(t));
  }
  fit.turns_used = turns.size();
  Params p;
  p << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::VectorXd r = residuals(turns, p);
  fit.residual_rms_before_rad = rms_angle(r, turns.size());
  if (turns.size() < s.min_turns) {
    fit.residual_rms_after_rad = fit.residual_rms_before_rad;
    return fit;
  }
  double cost = r.squaredNorm();
  Eigen::MatrixXd J = jacobian(turns, p);
  double lambda = 1e-3;
  for (int it = 0; it < s.max_iterations; ++it) {
    fit.iterations = it + 1;
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    Eigen::MatrixXd A = JtJ;
    A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
    const Params step = -A.ldlt().solve(J.transpose() * r);
    const Eigen::VectorXd r_new = residuals(turns, p + step);
    const double cost_new = r_new.squaredNorm();
    if (cost_new <= cost) {
      p += step;
      r = r_new;
      const bool small = step.norm() < 1e-10 || cost - cost_new <= 1e-14 * cost;
      cost = cost_new;
      J = jacobian(turns, p);
      lambda = std::max(lambda / 3.0, 1e-12);
      if (small) {
        fit.converged = true;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e10) {
        fit.converged = true;
        break;
      }
    }
  }
  fit.estimated = true;
  fit.matrix = to_matrix(p);
  fit.residual_rms_after_rad = rms_angle(r, turns.size());
  const double dof = 2.0 * static_cast<double>(turns.size()) - 9.0;
  const double s2 = cost / std::max(dof, 1.0);
  const Eigen::MatrixXd cov = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse() * s2;
  for (int k = 0; k < 9; ++k) fit.matrix_sigma(k / 3, k % 3) = std::sqrt(std::max(cov(k, k), 0.0));
  return fit;
}

}  // namespace kt::calib
