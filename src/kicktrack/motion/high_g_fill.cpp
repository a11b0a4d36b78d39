#include "kicktrack/motion/high_g_fill.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"

namespace kt {

void HighGSettings::validate() const {
  auto fail = [](const std::string& what) { throw InputError({}, "high-g accelerometer: " + what); };
  if (!(noise_density_mps2_per_sqrthz >= 0.0) || !std::isfinite(noise_density_mps2_per_sqrthz))
    fail("noise_density_mps2_per_sqrthz must be >= 0");
  if (!(lsb_mps2 >= 0.0) || !std::isfinite(lsb_mps2)) fail("lsb_mps2 must be >= 0");
  if (!(full_scale_fraction > 0.0 && full_scale_fraction <= 1.0)) fail("full_scale_fraction must be in (0, 1]");
  if (!(min_fit_accel_mps2 >= 0.0) || !std::isfinite(min_fit_accel_mps2)) fail("min_fit_accel_mps2 must be >= 0");
  if (min_fit_samples < 3) fail("min_fit_samples must be >= 3");
}

HighGFill fill_from_high_g(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                           const HighGSettings& s) {
  s.validate();
  HighGFill out;
  const std::size_t n = rec.size();
  if (rec.high_g_accel_mps2.size() != n || saturated.size() != n || n == 0) return out;
  const double limit = rec.high_g_full_scale_mps2 ? s.full_scale_fraction * *rec.high_g_full_scale_mps2 : HUGE_VAL;
  const double rate_hz = rec.nominal_rate_hz > 0.0 ? rec.nominal_rate_hz : 100.0;
  const double noise_var = s.noise_density_mps2_per_sqrthz * s.noise_density_mps2_per_sqrthz * 0.5 * rate_hz +
                           s.lsb_mps2 * s.lsb_mps2 / 12.0;
  for (int axis = 0; axis < 3; ++axis) {
    // h = (1 + s) x + o over the samples where both are valid.
    Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    std::size_t count = 0, positive = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = rec.accel_mps2[k][axis], h = rec.high_g_accel_mps2[k][axis];
      if ((saturated[k] & saturation_bit(axis)) || std::abs(h) >= limit || std::abs(x) < s.min_fit_accel_mps2) continue;
      const Eigen::Vector2d row(x, 1.0);
      N += row * row.transpose();
      r += row * (h - x);
      ++count;
      positive += x > 0.0;
    }
    double scale = 0.0, offset = 0.0, fit_var = 0.0, scale_var = 0.0;
    if (count >= static_cast<std::size_t>(s.min_fit_samples) && positive > 0 && positive < count &&
        std::abs(N.determinant()) > 0.0) {
      const Eigen::Vector2d beta = N.ldlt().solve(r);
      scale = beta(0);
      offset = beta(1);
      double sse = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double x = rec.accel_mps2[k][axis], h = rec.high_g_accel_mps2[k][axis];
        if ((saturated[k] & saturation_bit(axis)) || std::abs(h) >= limit || std::abs(x) < s.min_fit_accel_mps2)
          continue;
        const double e = h - (1.0 + scale) * x - offset;
        sse += e * e;
      }
      fit_var = sse / static_cast<double>(count - 2);
      scale_var = fit_var * N.inverse()(0, 0);
    }
    out.offset_mps2[axis] = offset;
    out.scale_error[axis] = scale;
    for (std::size_t k = 0; k < n; ++k) {
      const double h = rec.high_g_accel_mps2[k][axis];
      if (!(saturated[k] & saturation_bit(axis)) || std::abs(h) >= limit) continue;
      const double value = (h - offset) / (1.0 + scale);
      const double sigma = std::sqrt(noise_var + fit_var + scale_var * value * value);
      out.values.push_back({k, axis, value, sigma});
      if (out.filled.empty()) out.filled.assign(n, 0);
      out.filled[k] |= saturation_bit(axis);
    }
  }
  std::stable_sort(out.values.begin(), out.values.end(),
                   [](const BridgedValue& a, const BridgedValue& b) { return a.sample < b.sample; });
  return out;
}

}  // namespace kt
