#include "kicktrack/pipeline/segments.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"

namespace kt {

std::vector<Segment> split_at_gaps(const ImuRecording& rec, double max_gap_s) {
  const std::size_t n = rec.size();
  const double period_s = rec.nominal_rate_hz > 0.0 ? 1.0 / rec.nominal_rate_hz : 0.0;
  const double gap_s = std::max(max_gap_s, kMinGapPeriods * period_s);
  std::vector<Segment> out;
  std::size_t begin = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (!(rec.t_s[i] - rec.t_s[i - 1] <= gap_s)) {
      out.push_back({begin, i});
      begin = i;
    }
  if (n > 0) out.push_back({begin, n});
  return out;
}

namespace {

template <typename T>
void copy_range(const std::vector<T>& from, std::vector<T>& to, const Segment& s) {
  if (from.size() >= s.end)
    to.assign(from.begin() + static_cast<std::ptrdiff_t>(s.begin), from.begin() + static_cast<std::ptrdiff_t>(s.end));
}

template <typename T>
void append_vec(std::vector<T>& whole, const std::vector<T>& part) {
  whole.insert(whole.end(), part.begin(), part.end());
}

}  // namespace

ImuRecording slice(const ImuRecording& rec, const Segment& s) {
  ImuRecording out;
  out.source = rec.source;
  out.format = rec.format;
  out.nominal_rate_hz = rec.nominal_rate_hz;
  out.accel_full_scale_mps2 = rec.accel_full_scale_mps2;
  out.gyro_full_scale_radps = rec.gyro_full_scale_radps;
  out.sample_timing = rec.sample_timing;
  out.sensor_delay_s = rec.sensor_delay_s;
  out.high_g_full_scale_mps2 = rec.high_g_full_scale_mps2;
  copy_range(rec.t_s, out.t_s, s);
  copy_range(rec.accel_mps2, out.accel_mps2, s);
  copy_range(rec.gyro_radps, out.gyro_radps, s);
  copy_range(rec.high_g_accel_mps2, out.high_g_accel_mps2, s);
  copy_range(rec.saturated_mask, out.saturated_mask, s);
  return out;
}

void append(ImuRecording& whole, const ImuRecording& part) {
  append_vec(whole.t_s, part.t_s);
  append_vec(whole.accel_mps2, part.accel_mps2);
  append_vec(whole.gyro_radps, part.gyro_radps);
  append_vec(whole.high_g_accel_mps2, part.high_g_accel_mps2);
  append_vec(whole.saturated_mask, part.saturated_mask);
}

void append(Reconstruction& whole, const Reconstruction& part) {
  if (!whole.method) whole.method = part.method;
  append_vec(whole.trajectory.t_s, part.trajectory.t_s);
  append_vec(whole.trajectory.p_world_m, part.trajectory.p_world_m);
  append_vec(whole.trajectory.v_world_mps, part.trajectory.v_world_mps);
  append_vec(whole.trajectory.q_world_sensor, part.trajectory.q_world_sensor);
  append_vec(whole.stationary, part.stationary);
  append_vec(whole.saturated, part.saturated);
  append_vec(whole.speed_sigma_mps, part.speed_sigma_mps);
  append_vec(whole.p_sigma_m, part.p_sigma_m);
  append_vec(whole.still_test, part.still_test);
  append_vec(whole.stance_test, part.stance_test);
  append_vec(whole.warnings, part.warnings);
}

void require_finite(const Reconstruction& r, const ImuRecording& rec) {
  const Trajectory& tr = r.trajectory;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const bool q_ok = k >= tr.q_world_sensor.size() || tr.q_world_sensor[k].coeffs().allFinite();
    if (std::isfinite(tr.t_s[k]) && tr.p_world_m[k].allFinite() && tr.v_world_mps[k].allFinite() && q_ok) continue;
    throw InputError({rec.source, {}, k},
                     fmt::format("the reconstruction is not finite from t = {:.6g} s on (the input's values or time "
                                 "stamps are beyond what a foot IMU records); nothing written",
                                 tr.t_s[k]));
  }
}

}  // namespace kt
