#pragma once
// Ideal IMU data from an analytic trajectory, for the smoothed-method tests.
// still -> motion -> still; during the motion (tau = (t - t0)/T in [0, 1])
//   p(t) = D * s(tau) + e_z * H * 64 tau^3 (1 - tau)^3,   s = 10 tau^3 - 15 tau^4 + 6 tau^5
//   R_world_sensor(t) = R0 * Exp(axis * Theta * s(tau))   (axis fixed in the sensor frame)
// Samples are interval means over [t_k - dt/2, t_k + dt/2] (or (t_{k-1}, t_k]),
// as a sensor with an averaging anti-alias stage gives: gyro_k = axis * Theta
// (s(end) - s(start)) / dt exactly, specific force by 5-point Gauss-Legendre on R^T (a + g e_z).
#include <cmath>
#include <vector>

#include "kicktrack/core/rotation.hpp"
#include "kicktrack/core/types.hpp"

namespace kt::test {

struct AnalyticMotion {
  double rate_hz = 100.0;
  double still_before_s = 1.0, motion_s = 0.6, still_after_s = 1.0;
  Vec3 displacement_m{1.5, 0.4, 0.0};
  double height_m = 0.5;
  Vec3 axis_sensor = Vec3(0.3, 1.0, 0.2).normalized();
  double rotation_rad = M_PI;
  Quat q0 = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()));
  double g_mps2 = 9.80665;
  /// Constant accelerometer bias (sensor frame) on every sample, rests included.
  Vec3 accel_bias_mps2 = Vec3::Zero();
  /// Constant gyro bias (sensor frame) on every sample.
  Vec3 gyro_bias_radps = Vec3::Zero();
  /// Gyro scale-factor / cross-axis error E: gyro = (I + E) w + b.
  Mat3 gyro_error_matrix = Mat3::Zero();
  /// Accelerometer scale-factor / cross-axis error E: accel = (I + E) f + b.
  Mat3 accel_error_matrix = Mat3::Zero();
  /// Extra accelerometer bias (sensor frame) present only during the motion.
  Vec3 motion_accel_bias_mps2 = Vec3::Zero();
  /// Extra acceleration error in the WORLD frame, +this in the first half of the
  /// motion and -this in the second: the velocity error it causes is back to
  /// zero at the end (a zero-velocity update cannot see it), the position error
  /// is |e| T^2 / 4 (a shape error inside the motion).
  Vec3 motion_accel_doublet_world_mps2 = Vec3::Zero();
  /// true: a sample averages [t_k - dt/2, t_k + dt/2] (as the simulator);
  /// false: (t_{k-1}, t_k].
  bool centred = true;
  /// The sensor's output delay: sample k describes the interval above moved
  /// this much earlier (a filter's group delay); record() states it, and the timing.
  double delay_s = 0.0;

  double t0() const { return still_before_s; }
  double duration() const { return still_before_s + motion_s + still_after_s; }
  static double s(double u) { return u <= 0 ? 0 : u >= 1 ? 1 : u * u * u * (10 - 15 * u + 6 * u * u); }
  static double ds(double u) { return (u <= 0 || u >= 1) ? 0 : 30 * u * u * (1 - u) * (1 - u); }
  static double dds(double u) { return (u <= 0 || u >= 1) ? 0 : 60 * u * (1 - u) * (1 - 2 * u); }
  double tau(double t) const { return (t - t0()) / motion_s; }
  Vec3 p(double t) const {
    const double u = std::clamp(tau(t), 0.0, 1.0);
    return displacement_m * s(u) + Vec3::UnitZ() * height_m * 64 * std::pow(u * (1 - u), 3);
  }
  Vec3 v(double t) const {
    const double u = tau(t);
    if (u <= 0 || u >= 1) return Vec3::Zero();
    const double dz = 64 * 3 * std::pow(u * (1 - u), 2) * (1 - 2 * u);
    return (displacement_m * ds(u) + Vec3::UnitZ() * height_m * dz) / motion_s;
  }
  Vec3 a(double t) const {
    const double u = tau(t);
    if (u <= 0 || u >= 1) return Vec3::Zero();
    const double w = u * (1 - u), dw = 1 - 2 * u;
    const double ddz = 64 * (6 * w * dw * dw - 6 * w * w);  // d2/du2 of w^3
    return (displacement_m * dds(u) + Vec3::UnitZ() * height_m * ddz) / (motion_s * motion_s);
  }
  Quat q(double t) const { return q0 * quat_exp(axis_sensor * rotation_rad * s(tau(t))); }

  ImuRecording record() const {
    ImuRecording rec;
    rec.source = "analytic";
    rec.format = "simulated";
    rec.nominal_rate_hz = rate_hz;
    // Known (large) full scales: noise-free still data would otherwise look
    // like saturation plateaus to kt::detect_saturation.
    rec.accel_full_scale_mps2 = 1000.0;
    rec.gyro_full_scale_radps = 100.0;
    rec.sample_timing = centred ? SampleTiming::Instant : SampleTiming::IntervalEnd;
    rec.sensor_delay_s = delay_s;
    const auto n = static_cast<std::size_t>(std::lround(duration() * rate_hz)) + 1;
    const double dt = 1.0 / rate_hz;
    static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                 0.2369268850561891};
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      rec.t_s.push_back(t);
      const double ta = (centred ? t - 0.5 * dt : t - dt) - delay_s;
      Vec3 f = Vec3::Zero();
      for (int i = 0; i < 5; ++i) {
        const double tt = ta + 0.5 * dt * (1 + gx[i]);
        f += 0.5 * gw[i] * (q(tt).inverse() * (a(tt) + g_mps2 * Vec3::UnitZ()));
      }
      const double u = tau(ta + dt);
      if (u > 0 && u < 1 + dt / motion_s) f += motion_accel_bias_mps2;
      // Doublet: exact interval means of the +e / -e step function.
      const double ua = tau(ta), ub = tau(ta + dt);
      const double plus = std::max(0.0, std::min(ub, 0.5) - std::max(ua, 0.0));
      const double minus = std::max(0.0, std::min(ub, 1.0) - std::max(ua, 0.5));
      if (plus > 0.0 || minus > 0.0)
        f += q(t).inverse() * (motion_accel_doublet_world_mps2 * ((plus - minus) * motion_s / dt));
      rec.accel_mps2.push_back(f + accel_error_matrix * f + accel_bias_mps2);
      const Vec3 w = axis_sensor * rotation_rad * (s(tau(ta + dt)) - s(tau(ta))) / dt;
      rec.gyro_radps.push_back(w + gyro_error_matrix * w + gyro_bias_radps);
    }
    return rec;
  }

  /// The truth in the output frame of core/rotation.hpp (origin at sample 0,
  /// x = horizontal sensor x at sample 0): R_out_world * p.
  Mat3 output_rotation() const {
    const Vec3 x = q0 * Vec3::UnitX();
    return rot_z(-std::atan2(x.y(), x.x()));
  }
};

}  // namespace kt::test
