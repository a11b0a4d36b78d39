#include "kicktrack/calib/still_poses.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"

namespace kt::calib {
namespace {

/// Windowed RMS-over-axes standard deviation around each sample, with prefix
/// sums (O(n)). Values are centred on the first sample to avoid cancellation.
std::vector<double> windowed_std(const std::vector<Vec3>& x, std::size_t half) {
  const std::size_t n = x.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const Vec3 ref = x.front();
  std::vector<Vec3> s1(n + 1, Vec3::Zero()), s2(n + 1, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = x[i] - ref;
    s1[i + 1] = s1[i] + d;
    s2[i + 1] = s2[i] + d.cwiseProduct(d);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k >= half ? k - half : 0;
    const std::size_t hi = std::min(n, k + half + 1);
    const double m = static_cast<double>(hi - lo);
    const Vec3 mean = (s1[hi] - s1[lo]) / m;
    const Vec3 var = ((s2[hi] - s2[lo]) / m - mean.cwiseProduct(mean)).cwiseMax(0.0);
    out[k] = std::sqrt(var.sum() / 3.0);
  }
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

void StillPoseSettings::validate() const {
  constexpr std::string_view what = "still-pose settings";
  require(window_s > 0.0, what, "window_s must be > 0, got " + std::to_string(window_s));
  require(min_duration_s > 0.0, what, "min_duration_s must be > 0");
  require(trim_s >= 0.0, what, "trim_s must be >= 0");
  require(noise_floor_quantile > 0.0 && noise_floor_quantile < 1.0, what, "noise_floor_quantile must be in (0, 1)");
  require(noise_floor_factor >= 1.0, what, "noise_floor_factor must be >= 1");
  require(min_accel_std_mps2 > 0.0 && max_accel_std_mps2 >= min_accel_std_mps2, what,
          "need 0 < min_accel_std_mps2 <= max_accel_std_mps2");
  require(min_gyro_std_radps > 0.0 && max_gyro_std_radps >= min_gyro_std_radps, what,
          "need 0 < min_gyro_std_radps <= max_gyro_std_radps");
}

StillPose summarise_pose(const ImuRecording& rec, std::size_t first, std::size_t end) {
  StillPose p;
  p.first_sample = first;
  p.end_sample = end;
  p.start_s = rec.t_s[first];
  p.end_s = rec.t_s[end - 1];
  const double n = static_cast<double>(end - first);
  for (std::size_t i = first; i < end; ++i) {
    p.accel_mean_mps2 += rec.accel_mps2[i];
    p.gyro_mean_radps += rec.gyro_radps[i];
  }
  p.accel_mean_mps2 /= n;
  p.gyro_mean_radps /= n;
  Vec3 va = Vec3::Zero(), vg = Vec3::Zero();
  double peak_a = 0.0, peak_g = 0.0;
  for (std::size_t i = first; i < end; ++i) {
    const Vec3 da = rec.accel_mps2[i] - p.accel_mean_mps2;
    const Vec3 dg = rec.gyro_radps[i] - p.gyro_mean_radps;
    va += da.cwiseProduct(da);
    vg += dg.cwiseProduct(dg);
    peak_a = std::max(peak_a, rec.accel_mps2[i].cwiseAbs().maxCoeff());
    peak_g = std::max(peak_g, rec.gyro_radps[i].cwiseAbs().maxCoeff());
  }
  const double dof = std::max(1.0, n - 1.0);
  p.accel_std_mps2 = (va / dof).cwiseSqrt();
  p.gyro_std_radps = (vg / dof).cwiseSqrt();
  if (rec.accel_full_scale_mps2 && *rec.accel_full_scale_mps2 > 0.0)
    p.accel_peak_fraction_of_full_scale = peak_a / *rec.accel_full_scale_mps2;
  if (rec.gyro_full_scale_radps && *rec.gyro_full_scale_radps > 0.0)
    p.gyro_peak_fraction_of_full_scale = peak_g / *rec.gyro_full_scale_radps;
  return p;
}

StillPoseDetection detect_still_poses(const ImuRecording& rec, const StillPoseSettings& settings) {
  settings.validate();
  const double rate = nominal_rate_hz(rec);  // the reader's (core/require.hpp)
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * settings.window_s * rate)));
  if (rec.size() < 2 * half + 1)
    throw InputError({rec.source, {}, {}}, "recording has " + std::to_string(rec.size()) +
                                               " samples, a calibration needs several still poses of at least " +
                                               std::to_string(settings.min_duration_s) + " s");

  const std::vector<double> sa = windowed_std(rec.accel_mps2, half);
  const std::vector<double> sg = windowed_std(rec.gyro_radps, half);
  StillPoseDetection out;
  out.accel_noise_floor_mps2 = quantile(sa, settings.noise_floor_quantile);
  out.gyro_noise_floor_radps = quantile(sg, settings.noise_floor_quantile);
  out.accel_threshold_mps2 = std::clamp(settings.noise_floor_factor * out.accel_noise_floor_mps2,
                                        settings.min_accel_std_mps2, settings.max_accel_std_mps2);
  out.gyro_threshold_radps = std::clamp(settings.noise_floor_factor * out.gyro_noise_floor_radps,
                                        settings.min_gyro_std_radps, settings.max_gyro_std_radps);

  const auto trim = static_cast<std::size_t>(std::round(settings.trim_s * rate));
  const auto min_count = static_cast<std::size_t>(std::ceil(settings.min_duration_s * rate));
  const std::size_t n = rec.size();
  std::size_t k = 0;
  while (k < n) {
    if (!(sa[k] <= out.accel_threshold_mps2 && sg[k] <= out.gyro_threshold_radps)) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < n && sa[e] <= out.accel_threshold_mps2 && sg[e] <= out.gyro_threshold_radps) ++e;
    if (e - k > 2 * trim && e - k - 2 * trim >= min_count) out.poses.push_back(summarise_pose(rec, k + trim, e - trim));
    k = e;
  }
  return out;
}

}  // namespace kt::calib
