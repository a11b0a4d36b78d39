#pragma once
// An analytic kick-like foot path for the validation tests: rest, backswing
// (back and up), a fast forward swing near the ground, follow-through (forward
// and up), rest. Built from minimum-jerk steps and sin^2 bumps, so position and
// velocity are smooth and known exactly.
#include <cmath>
#include <numbers>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read_results.hpp"

namespace kt::validate::test {

struct KickShape {
  double rest_s = 0.4;  ///< before and after the motion
  double motion_s = 0.9;
  double reach_m = 1.6;  ///< net forward travel
};

inline Vec3 kick_position(const KickShape& k, double t) {
  const double u = std::clamp((t - k.rest_s) / k.motion_s, 0.0, 1.0);
  const double s5 = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);  // minimum-jerk step 0 -> 1
  const double b = std::pow(std::sin(std::numbers::pi * u), 2);   // bump, flat at both ends
  const double late = std::pow(std::sin(std::numbers::pi * u), 2) * u * u;
  const double x = k.reach_m * s5 - 1.6 * b * (1.0 - u) * (1.0 - u);  // backswing: back first
  const double y = 0.12 * b;
  const double z = 1.4 * b * (1.0 - u) * (1.0 - u) + 0.8 * late;  // up behind, then up in front
  return {x, y, z};
}

inline Vec3 kick_velocity(const KickShape& k, double t) {
  const double h = 1e-6;
  return (kick_position(k, t + h) - kick_position(k, t - h)) / (2.0 * h);
}

/// The truth sampled at rate_hz over rest + motion + rest.
inline Trajectory kick_truth(const KickShape& k, double rate_hz) {
  Trajectory tr;
  const double T = 2.0 * k.rest_s + k.motion_s;
  const auto n = static_cast<std::size_t>(std::floor(T * rate_hz)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    tr.t_s.push_back(t);
    tr.p_world_m.push_back(kick_position(k, t));
    tr.v_world_mps.push_back(kick_velocity(k, t));
  }
  return tr;
}

/// An analysis folder as `kicktrack analyze` would read back: the truth seen
/// in an IMU world frame (rotated by yaw_rad about z, origin at the first
/// sample), one kick from the motion's start to its end.
inline io::AnalysisDir imu_analysis(const Trajectory& truth, const KickShape& k, double yaw_rad,
                                    const Vec3& velocity_bias_mps = Vec3::Zero()) {
  io::AnalysisDir a;
  a.dir = "imu-analysis";
  a.method = "test";
  a.frame = "world";
  const Mat3 R = rot_z(yaw_rad);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double t = truth.t_s[i];
    const double in_motion = (t > k.rest_s && t < k.rest_s + k.motion_s) ? 1.0 : 0.0;
    const Vec3 drift = velocity_bias_mps * std::max(0.0, std::min(t, k.rest_s + k.motion_s) - k.rest_s);
    a.trajectory.t_s.push_back(t);
    a.trajectory.p_world_m.push_back(R * (truth.p_world_m[i] - truth.p_world_m[0] + drift));
    a.trajectory.v_world_mps.push_back(R * (truth.v_world_mps[i] + velocity_bias_mps * in_motion));
  }
  a.sample_rate_hz = 1.0 / (truth.t_s[1] - truth.t_s[0]);
  KickMetrics m;
  m.start_s = k.rest_s;
  m.end_s = k.rest_s + k.motion_s;
  m.kick_direction_world = R * Vec3::UnitX();
  a.kicks.push_back(m);
  return a;
}

}  // namespace kt::validate::test
