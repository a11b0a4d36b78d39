// The default method on noise-free motions with a known answer beyond a kick:
// a foot rolling on the ground (the ZUPT of a rolling foot) and a sensor
// turning fast on a turntable (the velocity increment's rotation terms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {
namespace {

/// A foot on the ground that rolls: the sensor at the hub of a wheel of radius
/// h whose contact point is straight below it, rolling without slipping about
/// the sensor's y axis at w(t) = w_max sin^2(pi u) over `roll_s` between two
/// rests of `rest_s`. The hub moves at w(t) h along x (a = w'(t) h), the
/// attitude turns by the integral of w about y. Instant samples at `rate_hz`.
/// An empty noise-free recording with full scales far above its signals.
ImuRecording noise_free_recording(const char* source, double rate_hz, double accel_full_scale_mps2) {
  ImuRecording rec;
  rec.source = source;
  rec.format = "simulated";
  rec.nominal_rate_hz = rate_hz;
  rec.accel_full_scale_mps2 = accel_full_scale_mps2;
  rec.gyro_full_scale_radps = 100.0;
  return rec;
}

struct RollingFoot {
  double h_m = 0.1, w_max_radps = 0.6, roll_s = 2.0, rest_s = 1.0, rate_hz = 100.0;
  double u(double t) const { return std::clamp((t - rest_s) / roll_s, 0.0, 1.0); }
  double w(double t) const { return w_max_radps * std::pow(std::sin(M_PI * u(t)), 2); }
  double dw(double t) const {
    const double x = u(t);
    return x <= 0.0 || x >= 1.0 ? 0.0 : w_max_radps * M_PI / roll_s * std::sin(2.0 * M_PI * x);
  }
  double theta(double t) const {
    const double x = u(t);
    return w_max_radps * roll_s * (0.5 * x - std::sin(2.0 * M_PI * x) / (4.0 * M_PI));
  }
  double distance_m() const { return h_m * theta(2.0 * rest_s + roll_s); }
  ImuRecording record() const {
    ImuRecording rec = noise_free_recording("rolling foot", rate_hz, 1000.0);
    const auto n = static_cast<std::size_t>(std::lround((2.0 * rest_s + roll_s) * rate_hz)) + 1;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / rate_hz;
      const Mat3 R = Eigen::AngleAxisd(theta(t), Vec3::UnitY()).toRotationMatrix();  // world <- sensor
      rec.t_s.push_back(t);
      rec.accel_mps2.push_back(R.transpose() * Vec3(dw(t) * h_m, 0.0, 9.80665));
      rec.gyro_radps.push_back(Vec3(0.0, w(t), 0.0));
    }
    return rec;
  }
};

// Known answer: a foot that rolls on the ground while the detector calls it
// still (every sample still here) moves the sensor at w x (0, 0, h). With the
// sensor h = zupt_contact_height_m above the contact, the zero-velocity update
// measures that roll and the track follows it (6 cm); measuring zero velocity
// holds the sensor back (the strides of a run come out short).
TEST(SmoothedMethod, ZeroVelocityUpdateFollowsAFootRollingOnTheGround) {
  RollingFoot foot;
  foot.h_m = SmoothedNoise{}.zupt_contact_height_m;
  const ImuRecording rec = foot.record();
  InitialAlignment al;
  al.from_still_period = true;
  al.gyro_bias_sigma_radps = 1e-4;
  const std::vector<std::uint8_t> still(rec.size(), kStill);
  auto distance = [&](double h_m) {
    SmoothedSettings s;
    s.noise.zupt_contact_height_m = h_m;
    const SmoothedTrack t = eskf_smooth(rec, still, {}, FullScale{}, al, foot.rate_hz, s);
    return t.trajectory.p_world_m.back().x();
  };
  ASSERT_GT(foot.distance_m(), 0.05);
  EXPECT_NEAR(distance(foot.h_m), foot.distance_m(), 0.1 * foot.distance_m());
  EXPECT_LT(distance(0.0), 0.5 * foot.distance_m());
}

// A sensor on a turntable of radius r: rest, spin up to w_max, spin at w_max, spin
// down, rest (sensor x radial, z up). Each sample is the mean of its centred interval
// (midpoint rule on 200 sub-steps); at the plateau the sensor-frame specific force is
// constant, (-r w^2, 0, g), while the world frame turns by w dt per sample.
struct Turntable {
  double r_m = 0.5, w_max_radps = 30.0, rest_s = 1.0, ramp_s = 0.2, spin_s = 0.3, rate_hz = 100.0;
  double end_s() const { return 2.0 * rest_s + 2.0 * ramp_s + spin_s; }
  /// Rate and its derivative at t: raised-cosine ramps.
  double w(double t) const { return w_max_radps * shape(t); }
  double dw(double t) const {
    const double a = t - rest_s, b = end_s() - rest_s - t;
    if (a > 0.0 && a < ramp_s) return w_max_radps * M_PI / (2.0 * ramp_s) * std::sin(M_PI * a / ramp_s);
    if (b > 0.0 && b < ramp_s) return -w_max_radps * M_PI / (2.0 * ramp_s) * std::sin(M_PI * b / ramp_s);
    return 0.0;
  }
  double shape(double t) const {
    const double a = t - rest_s, b = end_s() - rest_s - t;
    if (a <= 0.0 || b <= 0.0) return 0.0;
    if (a < ramp_s) return 0.5 * (1.0 - std::cos(M_PI * a / ramp_s));
    if (b < ramp_s) return 0.5 * (1.0 - std::cos(M_PI * b / ramp_s));
    return 1.0;
  }
  ImuRecording record() const {
    ImuRecording rec = noise_free_recording("turntable", rate_hz, 10000.0);
    const double dt = 1.0 / rate_hz;
    const auto n = static_cast<std::size_t>(std::lround(end_s() * rate_hz)) + 1;
    constexpr int kSub = 200;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      Vec3 f = Vec3::Zero(), g = Vec3::Zero();
      for (int i = 0; i < kSub; ++i) {
        const double u = t + dt * ((i + 0.5) / kSub - 0.5);
        f += Vec3(-r_m * w(u) * w(u), r_m * dw(u), 9.80665) / kSub;
        g += Vec3(0.0, 0.0, w(u)) / kSub;
      }
      rec.t_s.push_back(t);
      rec.accel_mps2.push_back(f);
      rec.gyro_radps.push_back(g);
    }
    return rec;
  }
};

// Known answer: the turntable's sensor moves at r w_max = 15 m/s on the plateau while the
// world frame turns by 0.3 rad per sample at 100 Hz. Integrating R_mid f alone leaves out
// the rotation of f inside each interval and overstates the plateau speed by up to 0.48 %; with
// the rotation and sculling terms of the velocity increment it is within 0.13 %.
TEST(SmoothedMethod, VelocityIncrementKeepsTheSpeedOfAFastTurningSensor) {
  const Turntable table;
  const ImuRecording rec = table.record();
  std::vector<std::uint8_t> still(rec.size(), kMoving);
  for (std::size_t k = 0; k < rec.size(); ++k)
    if (rec.t_s[k] < table.rest_s - 0.05 || rec.t_s[k] > table.end_s() - table.rest_s + 0.05) still[k] = kStill;
  InitialAlignment al;
  al.from_still_period = true;
  al.gyro_bias_sigma_radps = 1e-4;
  const SmoothedTrack t = eskf_smooth(rec, still, {}, FullScale{}, al, table.rate_hz, SmoothedSettings{});
  const double truth = table.r_m * table.w_max_radps;
  double worst = 0.0;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const double a = rec.t_s[k] - table.rest_s - table.ramp_s;
    if (a > 0.02 && a < table.spin_s - 0.02)
      worst = std::max(worst, std::abs(t.trajectory.v_world_mps[k].norm() - truth));
  }
  EXPECT_LT(worst, 2e-3 * truth);
}

}  // namespace
}  // namespace kt
