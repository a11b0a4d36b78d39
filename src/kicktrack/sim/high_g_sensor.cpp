#include "kicktrack/sim/high_g_sensor.hpp"

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::sim {

void HighGSettings::validate() const {
  if (!(range_g >= 16.0 && range_g <= 2000.0)) throw InputError({}, "high-g range must be within 16..2000 g");
  if (!(lsb_g > 0.0 && lsb_g < 0.05 * range_g))
    throw InputError({}, "high-g LSB must be > 0 and below 5 % of the range");
  if (!(noise_density_g_per_rthz >= 0.0 && bias_bound_g >= 0.0 && scale_bound >= 0.0 && scale_bound < 0.5 &&
        cross_axis_bound >= 0.0 && cross_axis_bound < 0.2))
    throw InputError({}, "high-g noise and error bounds must be >= 0 (scale < 0.5, cross-axis < 0.2)");
  if (!(lowpass_group_delay_s >= 0.0 && lowpass_group_delay_s <= 0.05))
    throw InputError({}, "high-g lowpass_group_delay_s must be in [0, 0.05] s");
}

SensedHighG sense_high_g(const std::vector<Vec3>& averaged_mps2, const std::vector<std::size_t>& kept, double rate_hz,
                         const HighGSettings& s, Rng& rng) {
  s.validate();
  SensorErrorRanges bounds;
  bounds.accel_bias_mps2 = s.bias_bound_g * kStandardGravity_mps2;
  bounds.accel_scale = s.scale_bound;
  bounds.cross_axis = s.cross_axis_bound;
  bounds.gyro_bias_radps = 0.0;
  bounds.gyro_scale = 0.0;
  SensedHighG out;
  out.errors = draw_sensor_errors(bounds, rng);
  out.errors.gyro_matrix = Mat3::Identity();
  const double lsb = s.lsb_g * kStandardGravity_mps2;
  const double max_counts = std::floor(s.range_g / s.lsb_g);
  const double sigma = s.noise_density_g_per_rthz * kStandardGravity_mps2 * std::sqrt(0.5 * rate_hz);
  // Noise for every instant (dropped ones too), as sense() does for the main part.
  std::vector<Vec3> all(averaged_mps2.size());
  for (std::size_t i = 0; i < averaged_mps2.size(); ++i) {
    Vec3 a = apply_accel_errors(out.errors, averaged_mps2[i]);
    for (int k = 0; k < 3; ++k) a[k] = quantise(a[k] + sigma * rng.normal(), lsb, max_counts);
    all[i] = a;
  }
  out.accel_mps2.reserve(kept.size());
  for (std::size_t i : kept) out.accel_mps2.push_back(all.at(i));
  return out;
}

}  // namespace kt::sim
