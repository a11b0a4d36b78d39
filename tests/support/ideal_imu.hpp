#pragma once
// Ideal IMU samples from an analytic motion, for tests against analytic truth.
#include <functional>

#include "kicktrack/core/types.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::test {

/// A recording of a sensor whose attitude q_world_sensor(t) and world
/// acceleration a_world(t) are given; gyro from the given body rate.
/// World frame z up; gravity (0, 0, -g); specific force f = R^T (a - g).
inline ImuRecording ideal_recording(double rate_hz, double duration_s,
                                    const std::function<Quat(double)>& q_world_sensor,
                                    const std::function<Vec3(double)>& omega_sensor_radps,
                                    const std::function<Vec3(double)>& a_world_mps2) {
  ImuRecording rec;
  rec.source = "ideal";
  rec.format = "simulated";
  rec.nominal_rate_hz = rate_hz;
  const auto n = static_cast<std::size_t>(duration_s * rate_hz) + 1;
  const Vec3 g_world(0.0, 0.0, -kStandardGravity_mps2);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    rec.t_s.push_back(t);
    rec.accel_mps2.push_back(q_world_sensor(t).conjugate() * (a_world_mps2(t) - g_world));
    rec.gyro_radps.push_back(omega_sensor_radps(t));
  }
  return rec;
}

}  // namespace kt::test
