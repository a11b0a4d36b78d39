#include "kicktrack/motion/stationary/shoe_detector.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/core/runs.hpp"

namespace kt {

void ShoeSettings::validate() const {
  constexpr std::string_view what = "stationary detector";
  require_positive(window_s, what, "window_s");
  require_positive(accel_noise_density_mps2_per_sqrthz, what, "accel_noise_density_mps2_per_sqrthz");
  require_positive(gyro_noise_density_radps_per_sqrthz, what, "gyro_noise_density_radps_per_sqrthz");
  require_positive(plant_accel_tolerance_mps2, what, "plant_accel_tolerance_mps2");
  require_positive(plant_gyro_tolerance_radps, what, "plant_gyro_tolerance_radps");
  require_positive(noise_estimate_s, what, "noise_estimate_s");
  require(min_window_samples >= 1, what, "min_window_samples must be >= 1");
  require(std::isfinite(false_alarm_z), what, "false_alarm_z must be finite");
  require_non_negative(stance_accel_tolerance_mps2, what, "stance_accel_tolerance_mps2");
  require_non_negative(stance_gyro_tolerance_radps, what, "stance_gyro_tolerance_radps");
  require_positive(stance_half_stride_s, what, "stance_half_stride_s");
  require_non_negative(stance_exclusion_s, what, "stance_exclusion_s");
  require_non_negative(stance_min_still_run_s, what, "stance_min_still_run_s");
  require(stance_relative_threshold >= 1.0 && std::isfinite(stance_relative_threshold), what,
          "stance_relative_threshold must be >= 1");
  require(stance_max_threshold >= 1.0 && std::isfinite(stance_max_threshold), what,
          "stance_max_threshold must be >= 1");
}

double chi_square_quantile(double dof, double z) {
  const double c = 2.0 / (9.0 * dof);
  const double r = 1.0 - c + z * std::sqrt(c);
  return dof * r * r * r;
}

namespace {

struct InitialStats {
  double accel_noise = 0.0, gyro_noise = 0.0, gravity = 0.0;
  Vec3 gyro_mean = Vec3::Zero();
};

/// Mean and per-sample standard deviation (rms over the axes) of the first n samples.
InitialStats initial_stats(const ImuRecording& rec, std::size_t n) {
  Vec3 sa = Vec3::Zero(), sg = Vec3::Zero(), qa = Vec3::Zero(), qg = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    sa += rec.accel_mps2[i];
    sg += rec.gyro_radps[i];
    qa += rec.accel_mps2[i].cwiseAbs2();
    qg += rec.gyro_radps[i].cwiseAbs2();
  }
  const double nn = static_cast<double>(n);
  const Vec3 ma = sa / nn, mg = sg / nn;
  const Vec3 va = (qa / nn - ma.cwiseAbs2()).cwiseMax(0.0), vg = (qg / nn - mg.cwiseAbs2()).cwiseMax(0.0);
  InitialStats s;
  s.accel_noise = std::sqrt(va.sum() / 3.0);
  s.gyro_noise = std::sqrt(vg.sum() / 3.0);
  s.gravity = ma.norm();
  s.gyro_mean = mg;
  return s;
}

/// Marks the candidate stances: maximal runs of T'_k below the stride's own
/// threshold (not saturated) that come no closer than `exclusion` to a still
/// run of at least min_still_run samples (their still samples stay still). The threshold of
/// sample k is c m_k within [gamma, gamma_max], m_k the smallest T' within
/// +-half_stride samples: each stride's stillest window and what is nearly as
/// still around it.
void mark_candidate_stances(ShoeResult& out, const std::vector<std::uint8_t>& saturated, std::size_t half_stride,
                            double c, double gamma_max, std::size_t exclusion, std::size_t min_still_run) {
  const std::size_t n = out.stationary.size();
  // The still samples of runs of at least min_still_run samples.
  std::vector<std::uint8_t> long_still(n, 0);
  for_each_run(
      0, n, [&](std::size_t k) { return out.stationary[k] == kStill; },
      [&](std::size_t begin, std::size_t end) {
        if (end - begin >= std::max<std::size_t>(min_still_run, 1))
          std::fill(long_still.begin() + begin, long_still.begin() + end, 1);
      });
  // Distance (samples) to the nearest of them, capped at exclusion + 1.
  std::vector<std::size_t> to_still(n, exclusion + 1);
  for (std::size_t k = 0, d = exclusion + 1; k < n; ++k) {
    d = long_still[k] ? 0 : std::min(d + 1, exclusion + 1);
    to_still[k] = d;
  }
  for (std::size_t k = n, d = exclusion + 1; k-- > 0;) {
    d = long_still[k] ? 0 : std::min(d + 1, exclusion + 1);
    to_still[k] = std::min(to_still[k], d);
  }
  std::vector<float> local_min(n);
  std::deque<std::size_t> q;  // indices of increasing T' over the sliding window (monotone queue)
  std::size_t next = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t hi = std::min(n - 1, k + half_stride);
    for (; next <= hi; ++next) {
      while (!q.empty() && out.stance_statistic[q.back()] >= out.stance_statistic[next]) q.pop_back();
      q.push_back(next);
    }
    while (q.front() + half_stride < k) q.pop_front();
    local_min[k] = out.stance_statistic[q.front()];
  }
  auto loose = [&](std::size_t i) {
    const double thr = std::clamp(c * local_min[i], out.threshold, gamma_max);
    return out.stance_statistic[i] < thr && (saturated.empty() || saturated[i] == 0);
  };
  for_each_run(0, n, loose, [&](std::size_t begin, std::size_t end) {
    if (std::any_of(to_still.begin() + begin, to_still.begin() + end, [&](std::size_t d) { return d <= exclusion; }))
      return;
    for (std::size_t i = begin; i < end; ++i)
      if (out.stationary[i] != kStill) out.stationary[i] = kCandidateStance;
  });
}

}  // namespace

ShoeResult detect_stationary(const ImuRecording& rec, double rate_hz, const std::vector<std::uint8_t>& saturated,
                             const ShoeSettings& settings) {
  settings.validate();
  if (!(rate_hz > 0.0)) throw InputError({rec.source, {}, {}}, "stationary detector: sample rate must be > 0");
  const std::size_t n = rec.size();
  ShoeResult out;
  out.window_samples =
      std::max(settings.min_window_samples, static_cast<int>(std::lround(settings.window_s * rate_hz)));
  const std::size_t w = static_cast<std::size_t>(out.window_samples);
  if (n < w)
    throw InputError({rec.source, {}, {}}, "recording has " + std::to_string(n) +
                                               " samples; the stationary window needs at least " + std::to_string(w));

  // Noise, gravity and gyro bias: from the start of the recording when it looks still.
  const double tol_a = settings.plant_accel_tolerance_mps2, tol_w = settings.plant_gyro_tolerance_radps;
  double s_a = settings.accel_noise_density_mps2_per_sqrthz * std::sqrt(0.5 * rate_hz);
  double s_w = settings.gyro_noise_density_radps_per_sqrthz * std::sqrt(0.5 * rate_hz);
  double g = 9.80665;
  Vec3 b_g = Vec3::Zero();
  const std::size_t n0 =
      std::min(n, std::max(w, static_cast<std::size_t>(std::lround(settings.noise_estimate_s * rate_hz))));
  const InitialStats st = initial_stats(rec, n0);
  if (st.accel_noise < tol_a && st.gyro_noise < tol_w && st.gyro_mean.norm() < 5.0 * tol_w &&
      std::abs(st.gravity - 9.80665) < 0.15 * 9.80665) {
    s_a = st.accel_noise;
    s_w = st.gyro_noise;
    g = st.gravity;
    b_g = st.gyro_mean;
    out.noise_from_recording = true;
  }
  const double var_a = s_a * s_a + tol_a * tol_a, var_w = s_w * s_w + tol_w * tol_w;
  out.accel_sigma_mps2 = std::sqrt(var_a);
  out.gyro_sigma_radps = std::sqrt(var_w);
  out.gravity_mps2 = g;
  const double wd = static_cast<double>(w);
  out.threshold = chi_square_quantile(6.0 * wd - 2.0, settings.false_alarm_z) / wd;
  const bool stances = settings.stance_accel_tolerance_mps2 > 0.0 && settings.stance_gyro_tolerance_radps > 0.0;
  const double var_a_stance = s_a * s_a + settings.stance_accel_tolerance_mps2 * settings.stance_accel_tolerance_mps2;
  const double var_w_stance = s_w * s_w + settings.stance_gyro_tolerance_radps * settings.stance_gyro_tolerance_radps;
  out.stance_accel_sigma_mps2 = std::sqrt(var_a_stance);
  if (stances) out.stance_statistic.assign(n, 0.0f);

  out.stationary.assign(n, 0);
  out.test_statistic.assign(n, 0.0f);
  // Sliding sums over the window [lo, lo + w): sum a, sum |a|^2, sum |w - b_g|^2.
  Vec3 sum_a = Vec3::Zero();
  double sum_a2 = 0.0, sum_w2 = 0.0;
  auto add = [&](std::size_t i, double sign) {
    const Vec3& a = rec.accel_mps2[i];
    sum_a += sign * a;
    sum_a2 += sign * a.squaredNorm();
    sum_w2 += sign * (rec.gyro_radps[i] - b_g).squaredNorm();
  };
  for (std::size_t i = 0; i < w; ++i) add(i, 1.0);
  std::size_t lo = 0;  // current window start
  const std::size_t half = w / 2;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t want = std::min(k >= half ? k - half : 0, n - w);
    while (lo < want) {  // slide by one
      add(lo, -1.0);
      add(lo + w, 1.0);
      ++lo;
    }
    if ((k & 4095u) == 4095u) {  // refresh the sums now and then against round-off
      sum_a.setZero();
      sum_a2 = sum_w2 = 0.0;
      for (std::size_t i = lo; i < lo + w; ++i) add(i, 1.0);
    }
    // sum |a_i - g u|^2 = sum|a|^2 - 2 g |sum a| + W g^2
    const double acc_term = std::max(0.0, sum_a2 - 2.0 * g * sum_a.norm() + wd * g * g);
    const double t = (acc_term / var_a + sum_w2 / var_w) / wd;
    out.test_statistic[k] = static_cast<float>(t);
    const bool sat = !saturated.empty() && saturated[k] != 0;
    out.stationary[k] = (t < out.threshold && !sat) ? kStill : kMoving;
    if (stances) out.stance_statistic[k] = static_cast<float>((acc_term / var_a_stance + sum_w2 / var_w_stance) / wd);
  }
  if (stances) {
    const auto half_stride = static_cast<std::size_t>(std::lround(settings.stance_half_stride_s * rate_hz));
    const auto exclusion = static_cast<std::size_t>(std::lround(settings.stance_exclusion_s * rate_hz));
    const auto min_still_run = static_cast<std::size_t>(std::lround(settings.stance_min_still_run_s * rate_hz));
    mark_candidate_stances(out, saturated, half_stride, settings.stance_relative_threshold,
                           settings.stance_max_threshold * out.threshold, exclusion, min_still_run);
  }
  return out;
}

}  // namespace kt
