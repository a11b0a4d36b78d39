#include "kicktrack/calib/calibration.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::calib {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double hi = v[k];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k)));
}

double rms(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

double rms_std(const StillPose& p) { return std::sqrt(p.accel_std_mps2.squaredNorm() / 3.0); }

/// Variance of one sample's noise along the pose's gravity direction.
double along_gravity_var(const StillPose& p) {
  const Vec3 u = p.accel_mean_mps2.normalized();
  return u.dot(p.accel_std_mps2.cwiseProduct(p.accel_std_mps2).cwiseProduct(u));
}

void warn(Calibration& c, const std::string& code, const std::string& msg, std::optional<double> t = {}) {
  c.warnings.push_back(Warning{code, msg, t});
}

/// Marks poses that cannot be used, before any fit.
void screen_poses(const ImuRecording& rec, const CalibrationSettings& s, Calibration& c) {
  std::vector<double> stds, gx, gy, gz;
  for (const PoseReport& r : c.poses) {
    stds.push_back(rms_std(r.pose));
    gx.push_back(r.pose.gyro_mean_radps.x());
    gy.push_back(r.pose.gyro_mean_radps.y());
    gz.push_back(r.pose.gyro_mean_radps.z());
  }
  const double motion_thr = s.pose_motion_factor * std::max(median(stds), 0.5 * s.still.min_accel_std_mps2);
  const Vec3 gyro_median(median(gx), median(gy), median(gz));
  const double g = s.fit.gravity_mps2;
  for (PoseReport& r : c.poses) {
    const StillPose& p = r.pose;
    const double mag = p.accel_mean_mps2.norm();
    const double t = p.start_s;
    if (p.accel_peak_fraction_of_full_scale >= s.saturation_fraction ||
        p.gyro_peak_fraction_of_full_scale >= s.saturation_fraction) {
      r.rejected = "saturated";
      warn(c, "pose_saturated", fmt::format("still pose at {:.2f}-{:.2f} s reaches full scale; not used", t, p.end_s),
           t);
    } else if (std::abs(mag - g) > s.gravity_tolerance * g) {
      r.rejected = "not_gravity";
      warn(c, "pose_not_gravity",
           fmt::format("still pose at {:.2f}-{:.2f} s reads |a| = {:.3f} g, expected about 1 g; not used", t, p.end_s,
                       mag / g),
           t);
    } else if (rms_std(p) > motion_thr) {
      r.rejected = "moving";
      warn(c, "pose_moving",
           fmt::format("still pose at {:.2f}-{:.2f} s varies by {:.1f} mg RMS (limit {:.1f} mg): motion; not used", t,
                       p.end_s, rms_std(p) / g * 1e3, motion_thr / g * 1e3),
           t);
    } else if ((p.gyro_mean_radps - gyro_median).norm() > s.pose_rotation_radps) {
      r.rejected = "rotating";
      warn(c, "pose_rotating",
           fmt::format("still pose at {:.2f}-{:.2f} s turns at {:.2f} deg/s relative to the others: motion; not used",
                       t, p.end_s, (p.gyro_mean_radps - gyro_median).norm() * kRadToDeg),
           t);
    } else {
      r.used = true;
    }
  }
  (void)rec;
}

std::vector<std::size_t> used_indices(const Calibration& c) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < c.poses.size(); ++i)
    if (c.poses[i].used) idx.push_back(i);
  return idx;
}

/// Fit to the used poses, leaving out pose `skip` (an index into c.poses) if given.
AccelFit fit_used(const Calibration& c, const CalibrationSettings& s, std::optional<std::size_t> skip = {}) {
  std::vector<Vec3> a;
  std::vector<double> nv;
  for (std::size_t i = 0; i < c.poses.size(); ++i) {
    const PoseReport& r = c.poses[i];
    if (!r.used || (skip && *skip == i)) continue;
    a.push_back(r.pose.accel_mean_mps2);
    nv.push_back(along_gravity_var(r.pose) / static_cast<double>(r.pose.count()));
  }
  return s.model == AccelModelKind::Paper ? fit_accel_paper(a, nv, s.fit) : fit_accel_full(a, nv, s.fit);
}

double magnitude_residual(const AccelModel& m, const Vec3& a, double g) { return m.apply(a).norm() - g; }

/// The most outlying used pose by leave-one-out: for each used pose i, fit
/// without it; the candidate is the pose whose removal leaves the smallest
/// cost. Its deviation is its residual under the fit without it, from the
/// median residual of the others, and the limit is factor * σ (at least the
/// floor) with σ = max(1.4826 MAD, sqrt(Σ r² / (n - p))) of the others: the
/// second term keeps a model that misfits every pose (the paper model under
/// misalignment, few residual degrees of freedom) from calling its own misfit
/// an outlier; that misfit is the warning residual_above_noise instead.
/// Several disturbed poses can mask each other here, but then the residual
/// stays above the noise floor and is warned. A least-squares fit spreads one
/// disturbed pose over all residuals (with 9 parameters and 18 poses about
/// half of it), which masks it in the residuals of the fit with it; the fit
/// without it does not.
struct OutlierCandidate {
  std::size_t pose = 0;
  double deviation_mps2 = 0.0;
  double limit_mps2 = 0.0;
};
std::optional<OutlierCandidate> worst_pose(const Calibration& c, const CalibrationSettings& s) {
  const std::vector<std::size_t> idx = used_indices(c);
  const std::size_t params = s.model == AccelModelKind::Paper ? 6 : 9;
  if (idx.size() <= params + 1) return std::nullopt;  // no residual left to judge by
  std::optional<OutlierCandidate> best;
  double best_cost = 0.0;
  for (std::size_t i : idx) {
    const AccelFit f = fit_used(c, s, i);
    double cost = 0.0;
    for (double r : f.residual_after_mps2) cost += r * r;
    if (best && cost >= best_cost) continue;
    const double med = median(f.residual_after_mps2);
    std::vector<double> dev;
    for (double r : f.residual_after_mps2) dev.push_back(std::abs(r - med));
    OutlierCandidate cand;
    cand.pose = i;
    cand.deviation_mps2 = magnitude_residual(f.model, c.poses[i].pose.accel_mean_mps2, s.fit.gravity_mps2) - med;
    const double dof = static_cast<double>(f.residual_after_mps2.size()) - static_cast<double>(params);
    const double sigma = std::max(1.4826 * median(dev), std::sqrt(cost / dof));
    cand.limit_mps2 = std::max(s.outlier_factor * sigma, s.outlier_floor_mps2);
    best = cand;
    best_cost = cost;
  }
  return best;
}

std::string rejection_summary(const Calibration& c) {
  std::string out;
  for (const PoseReport& r : c.poses)
    if (!r.used)
      out += fmt::format("{}{:.1f}-{:.1f} s {}", out.empty() ? "" : ", ", r.pose.start_s, r.pose.end_s, r.rejected);
  return out.empty() ? "" : " (rejected: " + out + ")";
}

void require_enough(const Calibration& c, const CalibrationSettings& s, const std::string& source) {
  const std::size_t n = used_indices(c).size();
  if (n < s.min_poses)
    throw InputError({source, {}, {}},
                     fmt::format("found {} usable still poses of at least {:.1f} s out of {} detected; a calibration "
                                 "needs at least {} (ideally 12-24) in well-spread orientations{}",
                                 n, s.still.min_duration_s, c.poses.size(), s.min_poses, rejection_summary(c)));
}

/// Coverage of the usable poses: all near one plane is fatal, poor is a warning.
void check_coverage(const CalibrationSettings& s, const std::string& source, Calibration& c) {
  std::vector<Vec3> dirs;
  for (std::size_t i : used_indices(c)) dirs.push_back(c.poses[i].pose.accel_mean_mps2);
  c.coverage = sphere_coverage(dirs);
  if (c.coverage.min_eigenvalue < s.min_coverage_eigenvalue)
    throw InputError({source, {}, {}},
                     fmt::format("the {} still poses lie near one plane (smallest eigenvalue of the direction second "
                                 "moment {:.4f}, need >= {:.3f}; 1/3 is ideal): the scale along its normal cannot be "
                                 "determined; hold the sensor in orientations spread over the whole sphere",
                                 dirs.size(), c.coverage.min_eigenvalue, s.min_coverage_eigenvalue));
  if (c.coverage.min_eigenvalue < s.warn_coverage_eigenvalue)
    warn(c, "poor_coverage",
         fmt::format("still poses cover the sphere poorly (smallest second-moment eigenvalue {:.3f}, 1/3 is ideal): "
                     "the fit is not to be trusted",
                     c.coverage.min_eigenvalue));
  if (c.coverage.largest_empty_cap_deg >= s.warn_empty_cap_deg)
    warn(c, "empty_hemisphere",
         fmt::format("no still pose within {:.0f} deg of some direction (a hemisphere is nearly empty): the fit is not "
                     "to be trusted",
                     c.coverage.largest_empty_cap_deg));
}

/// Residual-outlier rejection, one pose per round, by leave-one-out.
void reject_outliers(const CalibrationSettings& s, const std::string& source, Calibration& c) {
  for (int round = 0; round < s.max_outlier_rounds; ++round) {
    const std::optional<OutlierCandidate> worst = worst_pose(c, s);
    if (!worst || std::abs(worst->deviation_mps2) <= worst->limit_mps2) break;
    PoseReport& bad = c.poses[worst->pose];
    bad.used = false;
    bad.rejected = "outlier";
    warn(c, "pose_outlier",
         fmt::format("still pose at {:.2f}-{:.2f} s misfits the others by {:+.1f} mg (limit {:.1f} mg): motion or a "
                     "disturbance; not used",
                     bad.pose.start_s, bad.pose.end_s, worst->deviation_mps2 / c.gravity_mps2 * 1e3,
                     worst->limit_mps2 / c.gravity_mps2 * 1e3),
         bad.pose.start_s);
    require_enough(c, s, source);
  }
}

/// The accelerometer fit's results into the calibration.
void store_accel_fit(const AccelFit& fit, Calibration& c) {
  c.accel = fit.model;
  c.accel_bias_sigma_mps2 = fit.bias_sigma_mps2;
  c.accel_scale_sigma = fit.scale_sigma;
  c.accel_misalignment_sigma = fit.misalignment_sigma;
  c.condition_number = fit.condition_number;
  c.iterations = fit.iterations;
  c.converged = fit.converged;
  c.uncertainty_from_noise_only = fit.variance_from_noise_only;
  c.residual_rms_before_mps2 = rms(fit.residual_before_mps2);
  c.residual_rms_after_mps2 = rms(fit.residual_after_mps2);
}

/// Per-pose residuals (rejected poses too), the noise floors and the gyro bias
/// (mean over the used poses, with its standard error).
void pose_residuals_and_gyro_bias(const ImuRecording& rec, Calibration& c) {
  const Mat3 M = c.accel.matrix();
  double noise_var = 0.0, sample_var = 0.0, sample_sq = 0.0;
  std::size_t n_used = 0, n_samples = 0;
  Vec3 gyro_sum = Vec3::Zero();
  std::vector<Vec3> gyro_means;
  for (PoseReport& r : c.poses) {
    r.residual_before_mps2 = r.pose.accel_mean_mps2.norm() - c.gravity_mps2;
    r.residual_after_mps2 = (M * (r.pose.accel_mean_mps2 - c.accel.bias_mps2)).norm() - c.gravity_mps2;
    if (!r.used) continue;
    ++n_used;
    noise_var += along_gravity_var(r.pose) / static_cast<double>(r.pose.count());
    sample_var += along_gravity_var(r.pose);
    for (std::size_t k = r.pose.first_sample; k < r.pose.end_sample; ++k) {
      const double e = (M * (rec.accel_mps2[k] - c.accel.bias_mps2)).norm() - c.gravity_mps2;
      sample_sq += e * e;
    }
    n_samples += r.pose.count();
    gyro_sum += r.pose.gyro_mean_radps;
    gyro_means.push_back(r.pose.gyro_mean_radps);
  }
  c.poses_used = n_used;
  c.residual_noise_floor_mps2 = std::sqrt(noise_var / static_cast<double>(n_used));
  c.sample_noise_mps2 = std::sqrt(sample_var / static_cast<double>(n_used));
  c.sample_residual_rms_after_mps2 = std::sqrt(sample_sq / static_cast<double>(n_samples));
  c.gyro_bias_radps = gyro_sum / static_cast<double>(n_used);
  Vec3 spread = Vec3::Zero();
  for (const Vec3& m : gyro_means) spread += (m - c.gyro_bias_radps).cwiseProduct(m - c.gyro_bias_radps);
  c.gyro_bias_sigma_radps =
      (spread / static_cast<double>(std::max<std::size_t>(1, n_used - 1)) / static_cast<double>(n_used)).cwiseSqrt();
}

/// Gyroscope matrix from the turns between the used poses (gyro_fit.hpp).
void fit_gyro_matrix(const ImuRecording& rec, const CalibrationSettings& s, Calibration& c) {
  std::vector<StillPose> used;
  std::vector<Vec3> ups;
  for (const PoseReport& r : c.poses)
    if (r.used) {
      used.push_back(r.pose);
      ups.push_back(c.accel.apply(r.pose.accel_mean_mps2).normalized());
    }
  const GyroFit gf = fit_gyro(rec, used, ups, c.gyro_bias_radps, s.gyro_fit);
  c.gyro_turns_used = gf.turns_used;
  c.gyro_residual_rms_before_rad = gf.residual_rms_before_rad;
  c.gyro_residual_rms_after_rad = gf.residual_rms_after_rad;
  if (gf.estimated && gf.converged && gf.matrix.allFinite()) {
    c.gyro_matrix = gf.matrix;
    c.gyro_matrix_sigma = gf.matrix_sigma;
    c.gyro_matrix_estimated = true;
    if (gf.residual_rms_after_rad > s.warn_gyro_residual_rad)
      warn(c, "gyro_fit_residual",
           fmt::format("the turns between poses misfit by {:.2f} deg RMS after the gyroscope fit (limit {:.2f} deg): "
                       "the gyroscope scale is not to be trusted",
                       gf.residual_rms_after_rad * kRadToDeg, s.warn_gyro_residual_rad * kRadToDeg));
  } else {
    warn(c, "gyro_scale_not_estimated",
         fmt::format("only {} usable turns between still poses (need {}): gyroscope scale and misalignment not "
                     "estimated, bias only",
                     gf.turns_used, s.gyro_fit.min_turns));
  }
}

/// Doubts that still allow a result, as warnings.
void warn_doubts(const CalibrationSettings& s, Calibration& c) {
  if (c.poses_used < s.recommended_poses)
    warn(c, "few_poses",
         fmt::format("only {} usable still poses (at least {} recommended, ideally 12-24): the uncertainties are "
                     "large and the fit is not to be trusted",
                     c.poses_used, s.recommended_poses));
  if (c.uncertainty_from_noise_only)
    warn(c, "no_residual_dof",
         "as many poses as parameters: the uncertainties come from the sensor noise only and misfit cannot be seen");
  if (!c.converged) warn(c, "not_converged", fmt::format("the fit did not converge in {} iterations", c.iterations));
  if (c.condition_number > 1e8)
    warn(c, "ill_conditioned",
         fmt::format("the fit is poorly determined (condition number {:.2g}): the poses do not constrain every "
                     "parameter",
                     c.condition_number));
  const double limit = s.warn_residual_factor * c.residual_noise_floor_mps2 + 1e-3 * c.gravity_mps2;
  if (c.residual_rms_after_mps2 > limit)
    warn(c, "residual_above_noise",
         fmt::format("residual RMS after calibration {:.2f} mg is above the noise floor {:.2f} mg: the model does not "
                     "explain the poses (motion, temperature drift, or the paper model lacks misalignment)",
                     c.residual_rms_after_mps2 / c.gravity_mps2 * 1e3,
                     c.residual_noise_floor_mps2 / c.gravity_mps2 * 1e3));
}

}  // namespace

std::string to_string(AccelModelKind k) { return k == AccelModelKind::Paper ? "paper" : "full"; }

std::string to_string(GyroModelKind k) { return k == GyroModelKind::Bias ? "bias" : "full"; }

GyroModelKind parse_gyro_model(const std::string& name) {
  if (name == "bias") return GyroModelKind::Bias;
  if (name == "full") return GyroModelKind::Full;
  throw InputError({}, "unknown gyroscope model '" + name + "', expected 'bias' or 'full'");
}

AccelModelKind parse_accel_model(const std::string& name) {
  if (name == "paper") return AccelModelKind::Paper;
  if (name == "full") return AccelModelKind::Full;
  throw InputError({}, "unknown calibration model '" + name + "', expected 'paper' or 'full'");
}

void CalibrationSettings::validate() const {
  still.validate();
  fit.validate();
  gyro_fit.validate();
  constexpr std::string_view what = "calibration settings";
  require(min_poses >= 6, what, "min_poses must be >= 6");
  require(recommended_poses >= min_poses, what, "recommended_poses must be >= min_poses");
  require(pose_motion_factor > 1.0, what, "pose_motion_factor must be > 1");
  require(pose_rotation_radps > 0.0, what, "pose_rotation_radps must be > 0");
  require(gravity_tolerance > 0.0 && gravity_tolerance < 1.0, what, "gravity_tolerance must be in (0, 1)");
  require(saturation_fraction > 0.0 && saturation_fraction <= 1.0, what, "saturation_fraction must be in (0, 1]");
  require(outlier_factor > 1.0 && outlier_floor_mps2 >= 0.0, what,
          "outlier_factor must be > 1, outlier_floor_mps2 >= 0");
  require(max_outlier_rounds >= 0, what, "max_outlier_rounds must be >= 0");
  require(min_coverage_eigenvalue >= 0.0 && warn_coverage_eigenvalue >= min_coverage_eigenvalue, what,
          "need 0 <= min_coverage_eigenvalue <= warn_coverage_eigenvalue");
  require(warn_residual_factor > 1.0, what, "warn_residual_factor must be > 1");
}

Calibration calibrate(const ImuRecording& rec, const CalibrationSettings& s) {
  s.validate();
  Calibration c;
  c.model = to_string(s.model);
  c.source = rec.source;
  c.format = rec.format;
  c.accel_range_g = accel_range_g_of(rec);
  c.gyro_range_dps = gyro_range_dps_of(rec);
  c.gravity_mps2 = s.fit.gravity_mps2;
  c.detection = detect_still_poses(rec, s.still);
  for (const StillPose& p : c.detection.poses) c.poses.push_back(PoseReport{p, false, "", 0.0, 0.0});
  c.detection.poses.clear();
  c.poses_found = c.poses.size();

  screen_poses(rec, s, c);
  require_enough(c, s, rec.source);
  check_coverage(s, rec.source, c);
  reject_outliers(s, rec.source, c);
  store_accel_fit(fit_used(c, s), c);
  pose_residuals_and_gyro_bias(rec, c);
  if (s.gyro_model == GyroModelKind::Full) fit_gyro_matrix(rec, s, c);
  warn_doubts(s, c);
  return c;
}

}  // namespace kt::calib
