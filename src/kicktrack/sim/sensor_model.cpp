#include "kicktrack/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::sim {

Vec3 apply_accel_errors(const SensorErrors& e, const Vec3& f) { return e.accel_matrix * f + e.accel_bias_mps2; }
Vec3 apply_gyro_errors(const SensorErrors& e, const Vec3& w) { return e.gyro_matrix * w + e.gyro_bias_radps; }

ImuRecording apply_sensor_errors(const ImuRecording& rec, const SensorErrors& e) {
  ImuRecording out = rec;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.accel_mps2[i] = apply_accel_errors(e, rec.accel_mps2[i]);
    out.gyro_radps[i] = apply_gyro_errors(e, rec.gyro_radps[i]);
  }
  return out;
}

ImuRecording remove_sensor_errors(const ImuRecording& rec, const SensorErrors& e) {
  ImuRecording out = rec;
  const Mat3 Ta_inv = e.accel_matrix.inverse(), Tg_inv = e.gyro_matrix.inverse();
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.accel_mps2[i] = Ta_inv * (rec.accel_mps2[i] - e.accel_bias_mps2);
    out.gyro_radps[i] = Tg_inv * (rec.gyro_radps[i] - e.gyro_bias_radps);
  }
  return out;
}

void SensorErrorRanges::validate() const {
  if (!(accel_bias_mps2 >= 0.0 && gyro_bias_radps >= 0.0 && accel_scale >= 0.0 && accel_scale < 0.5 &&
        gyro_scale >= 0.0 && gyro_scale < 0.5 && cross_axis >= 0.0 && cross_axis < 0.2))
    throw InputError({}, "sensor error bounds must be >= 0 (scale < 0.5, cross-axis < 0.2)");
}

namespace {
double truncated_normal(Rng& rng, double bound) {
  if (bound <= 0.0) return 0.0;
  for (;;) {
    const double x = rng.normal() * bound / 3.0;
    if (std::abs(x) <= bound) return x;
  }
}
Mat3 draw_matrix(Rng& rng, double scale, double cross) {
  Mat3 N = Mat3::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c) N(r, c) = truncated_normal(rng, cross);
  Vec3 s;
  for (int i = 0; i < 3; ++i) s[i] = 1.0 + truncated_normal(rng, scale);
  return s.asDiagonal() * N;
}
/// Declares the samples interval means (stage 2) with the low-pass's delay,
/// where ImuRecording carries the sample timing (the readers' --sample-timing
/// and --sensor-delay-s); without those fields there is nothing to declare.
template <class Recording>
void declare_interval_end_timing(Recording& rec, double delay_s) {
  if constexpr (requires {
                  rec.sample_timing = decltype(rec.sample_timing)::IntervalEnd;
                  rec.sensor_delay_s = delay_s;
                }) {
    rec.sample_timing = decltype(rec.sample_timing)::IntervalEnd;
    rec.sensor_delay_s = delay_s;
  }
}

}  // namespace

SensorErrors draw_sensor_errors(const SensorErrorRanges& r, Rng& rng) {
  r.validate();
  SensorErrors e;
  for (int i = 0; i < 3; ++i) e.accel_bias_mps2[i] = truncated_normal(rng, r.accel_bias_mps2);
  for (int i = 0; i < 3; ++i) e.gyro_bias_radps[i] = truncated_normal(rng, r.gyro_bias_radps);
  e.accel_matrix = draw_matrix(rng, r.accel_scale, r.cross_axis);
  e.gyro_matrix = draw_matrix(rng, r.gyro_scale, r.cross_axis);
  return e;
}

double SensorSettings::accel_lsb_mps2() const {
  // ICM-20649: 32768 LSB span over the full-scale range; ±30 g is the exception with 1024 LSB/g.
  const double lsb_per_g = accel_range_g == 30 ? 1024.0 : 32768.0 / accel_range_g;
  return kStandardGravity_mps2 / lsb_per_g;
}

double SensorSettings::gyro_lsb_radps() const {
  double lsb_per_dps = 8.2;
  switch (gyro_range_dps) {
    case 500:
      lsb_per_dps = 65.5;
      break;
    case 1000:
      lsb_per_dps = 32.8;
      break;
    case 2000:
      lsb_per_dps = 16.4;
      break;
    default:
      lsb_per_dps = 8.2;
      break;
  }
  return kDegToRad / lsb_per_dps;
}

void SensorSettings::validate() const {
  if (!(rate_hz >= 10.0 && rate_hz <= 10000.0))
    throw InputError({}, "sample rate must be within 10..10000 Hz (got " + std::to_string(rate_hz) + ")");
  if (accel_range_g != 4 && accel_range_g != 8 && accel_range_g != 16 && accel_range_g != 30)
    throw InputError({}, "accelerometer range must be 4, 8, 16 or 30 g (ICM-20649)");
  if (gyro_range_dps != 500 && gyro_range_dps != 1000 && gyro_range_dps != 2000 && gyro_range_dps != 4000)
    throw InputError({}, "gyroscope range must be 500, 1000, 2000 or 4000 deg/s (ICM-20649)");
  if (!(accel_noise_density_mps2_per_rthz >= 0.0 && gyro_noise_density_radps_per_rthz >= 0.0))
    throw InputError({}, "noise densities must be >= 0");
  if (!(antialias_substep_s > 0.0 && antialias_substep_s <= 0.01))
    throw InputError({}, "antialias_substep_s must be in (0, 0.01] s");
  if (!(lowpass_group_delay_s >= 0.0 && lowpass_group_delay_s <= 0.05))
    throw InputError({}, "lowpass_group_delay_s must be in [0, 0.05] s");
  if (!(accel_analog_clip_min_g > 0.0 && accel_analog_clip_min_g <= accel_analog_clip_max_g &&
        accel_analog_clip_max_g <= 1000.0))
    throw InputError({}, "the accelerometer's analogue clip range must satisfy 0 < min <= max <= 1000 g");
  if (!(timestamp_jitter_s >= 0.0 && drop_probability >= 0.0 && drop_probability < 0.5))
    throw InputError({}, "timestamp jitter must be >= 0 and drop probability in [0, 0.5)");
  errors.validate();
}

double quantise(double value, double lsb, double max_counts) {
  const double counts = std::clamp(std::nearbyint(value / lsb), -max_counts, max_counts);
  return counts * lsb;
}

SensedRecording sense(const std::vector<double>& t_true_s, const TrueSignal& truth, const SensorSettings& s, Rng& rng) {
  s.validate();
  SensorErrors errors;
  if (!s.ideal && s.with_errors) errors = draw_sensor_errors(s.errors, rng);
  return sense(t_true_s, truth, s, errors, false, rng);
}

SensedRecording sense(const std::vector<double>& t_true_s, const TrueSignal& truth, const SensorSettings& s,
                      const SensorErrors& errors, bool accel_errors_applied, Rng& rng) {
  s.validate();
  SensedRecording out;
  ImuRecording& rec = out.recording;
  rec.format = "simulated";
  rec.nominal_rate_hz = s.rate_hz;
  const std::size_t n = t_true_s.size();
  rec.t_s.reserve(n);
  rec.accel_mps2.reserve(n);
  rec.gyro_radps.reserve(n);
  if (s.ideal) {
    rec.t_s = t_true_s;
    rec.accel_mps2 = truth.accel_mps2;
    rec.gyro_radps = truth.gyro_radps;
    out.kept.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.kept[i] = i;
    return out;
  }
  out.errors = errors;
  rec.accel_full_scale_mps2 = s.accel_full_scale_mps2();
  rec.gyro_full_scale_radps = s.gyro_full_scale_radps();
  declare_interval_end_timing(rec, s.lowpass_group_delay_s);
  const double sigma_a = s.accel_noise_density_mps2_per_rthz * std::sqrt(0.5 * s.rate_hz);
  const double sigma_g = s.gyro_noise_density_radps_per_rthz * std::sqrt(0.5 * s.rate_hz);
  const double dt = 1.0 / s.rate_hz;
  const double lsb_a = s.accel_lsb_mps2(), lsb_g = s.gyro_lsb_radps();
  for (std::size_t i = 0; i < n; ++i) {
    // Draw every random number of a sample even when it is dropped, so the
    // drop setting does not change the noise of the other samples.
    Vec3 a = accel_errors_applied ? truth.accel_mps2[i] : apply_accel_errors(out.errors, truth.accel_mps2[i]);
    Vec3 g = apply_gyro_errors(out.errors, truth.gyro_radps[i]);
    for (int k = 0; k < 3; ++k) a[k] += sigma_a * rng.normal();
    for (int k = 0; k < 3; ++k) g[k] += sigma_g * rng.normal();
    const double jitter = std::clamp(s.timestamp_jitter_s * rng.normal(), -0.4 * dt, 0.4 * dt);
    const bool dropped = rng.bernoulli(s.drop_probability);
    if (dropped && i > 0 && i + 1 < n) continue;  // never drop the first or last sample
    for (int k = 0; k < 3; ++k) a[k] = quantise(a[k], lsb_a);
    for (int k = 0; k < 3; ++k) g[k] = quantise(g[k], lsb_g);
    rec.t_s.push_back(t_true_s[i] + jitter);
    rec.accel_mps2.push_back(a);
    rec.gyro_radps.push_back(g);
    out.kept.push_back(i);
  }
  return out;
}

}  // namespace kt::sim
