// Kick detection and metrics on constructed trajectories with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "kicktrack/kick/metrics.hpp"
#include "support/raised_cosine.hpp"

namespace kt {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A reconstruction sampled at `rate_hz` from a position function, with the
/// still mask set where the speed is zero.
Reconstruction from_path(double rate_hz, double duration_s, const std::function<Vec3(double)>& p) {
  Reconstruction r;
  const auto n = static_cast<std::size_t>(duration_s * rate_hz) + 1;
  const double h = 1e-5;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = k / rate_hz;
    r.trajectory.t_s.push_back(t);
    r.trajectory.p_world_m.push_back(p(t));
    const Vec3 v = (p(t + h) - p(t - h)) / (2 * h);
    r.trajectory.v_world_mps.push_back(v);
    r.stationary.push_back(v.norm() < 1e-6 ? 1 : 0);
  }
  return r;
}

using test::bump;
using test::ramp;

// A kick in the +y direction: backswing 0.4 m back and 0.5 m up (1.0-1.5 s),
// forward swing 1.2 m ahead (1.5-1.8 s), foot down at 2.0 s.
Vec3 kick_path(double t) {
  const double y = -0.4 * ramp(t, 1.0, 1.5) + 1.6 * ramp(t, 1.5, 1.8);
  const double z = 0.5 * bump(t, 1.0, 2.0);
  return {0.0, y, z};
}

TEST(KickDetection, FindsOneKickWithItsBackswingAndPeak) {
  const Reconstruction r = from_path(1000.0, 3.0, kick_path);
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 1u);
  const KickMetrics& k = d.kicks[0];
  EXPECT_NEAR(k.start_s, 1.0, 2e-3);
  EXPECT_NEAR(k.end_s, 2.0, 2e-3);
  // Backswing top: the highest point before the peak speed. z peaks at 1.5 s (0.5 m).
  EXPECT_NEAR(k.backswing_height_m, 0.5, 1e-3);
  EXPECT_NEAR(k.backswing_top_time_s, 1.5, 2e-3);
  // Peak speed: the forward ramp 1.6 m over 0.3 s peaks at pi/2 * 1.6/0.3 = 8.38 m/s at 1.65 s.
  const double vy_max = kPi / 2 * 1.6 / 0.3;
  EXPECT_NEAR(k.peak_speed_mps, std::hypot(vy_max, 0.5 * kPi / 1.0 * std::sin(2 * kPi * 0.65)), 0.02);
  EXPECT_NEAR(k.peak_speed_time_s, 1.65, 0.01);
  EXPECT_NEAR(k.kick_direction_world.y(), 1.0, 1e-6);
  EXPECT_GT(k.path_length_m, 0.4 + 1.6);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(KickDetection, AStepForwardIsNotAKick) {
  // The foot rises and moves forward only (a walking stride), fast enough.
  const Reconstruction r =
      from_path(200.0, 3.0, [](double t) { return Vec3(1.4 * ramp(t, 1.0, 1.4), 0.0, 0.15 * bump(t, 1.0, 1.4)); });
  const KickDetection d = detect_kicks(r, KickSettings{});
  EXPECT_TRUE(d.kicks.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, "no_kick");
}

// Fault found by bench_accuracy (session seed 5003): a walking step whose
// fastest moment is the foot sweeping back as it lands. The foot goes 0.68 m
// forward while rising 0.06 m, then 0.17 m back and down at a peak of 2.8 m/s. The
// forward swing (top -> peak) points backwards, so against it the whole step
// reads as a 0.68 m "retreat"; only the missing lift shows it is not a kick.
Vec3 step_with_landing_sweep(double t) {
  const double x = 0.68 * ramp(t, 1.0, 1.45) - 0.17 * ramp(t, 1.45, 1.55);
  return {x, 0.0, 0.06 * ramp(t, 1.0, 1.45) - 0.06 * ramp(t, 1.45, 1.55)};
}

TEST(KickDetection, AStepThatSweepsBackAsItLandsIsNotAKick) {
  const Reconstruction r = from_path(500.0, 3.0, step_with_landing_sweep);
  // Peak of the sweep at 1.5 s: pi/2 / 0.1 s * (0.17 m back, 0.06 m down).
  const KickMetrics m = kick_metrics(r, 500, 775);
  EXPECT_NEAR(m.peak_speed_time_s, 1.5, 2e-3);
  EXPECT_NEAR(m.peak_speed_mps, kPi / 2 / 0.1 * std::hypot(0.17, 0.06), 1e-3);
  EXPECT_NEAR(m.backswing_top_time_s, 1.45, 2e-3);
  EXPECT_NEAR(m.backswing_height_m, 0.06, 1e-6);
  EXPECT_LT(m.kick_direction_world.x(), -0.99);  // the "forward swing" points back
  KickSettings s;
  s.min_peak_speed_mps = 0.8 * m.peak_speed_mps;  // fast enough: only the backswing rules decide
  s.min_peak_to_mean_speed = 0.0;
  const KickDetection d = detect_kicks(r, s);
  EXPECT_TRUE(d.kicks.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, "no_kick");
  EXPECT_NE(d.warnings[0].message.find("1 with a backswing lower than"), std::string::npos) << d.warnings[0].message;
  // A retreat rule alone (retreat against the forward swing, no lift needed) takes it for a kick.
  s.min_backswing_height_m = 0.0;
  s.min_backswing_retreat_m = 0.10;
  EXPECT_EQ(detect_kicks(r, s).kicks.size(), 1u);
}

// A kick stepped into: the hip's advance cancels the foot's retreat behind the
// body, so in the world the foot only rises (0.5 m) before the forward swing
// (1.2 m ahead). It has a backswing (the lift) but no retreat.
Vec3 kick_without_retreat(double t) { return {0.0, 1.2 * ramp(t, 1.5, 1.8), 0.5 * bump(t, 1.0, 2.0)}; }

TEST(KickDetection, AKickWithLiftButNoRetreatIsAKick) {
  const Reconstruction r = from_path(1000.0, 3.0, kick_without_retreat);
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 1u);
  EXPECT_NEAR(d.kicks[0].backswing_height_m, 0.5, 1e-3);
  EXPECT_NEAR(d.kicks[0].peak_speed_mps, std::hypot(kPi / 2 * 1.2 / 0.3, 0.5 * kPi * std::sin(2 * kPi * 0.65)), 0.02);
  // Requiring a retreat (0.10 m) rejects it.
  KickSettings s;
  s.min_backswing_retreat_m = 0.10;
  EXPECT_TRUE(detect_kicks(r, s).kicks.empty());
}

TEST(KickDetection, ALowFastSwingAndASlowHighOneAreNotKicks) {
  // Low: a 0.2 m-high swing at 8 m/s (below min_backswing_height_m = 0.25 m).
  const Reconstruction low = from_path(1000.0, 3.0, [](double t) {
    return Vec3(0.0, -0.4 * ramp(t, 1.0, 1.5) + 1.6 * ramp(t, 1.5, 1.8), 0.2 * bump(t, 1.0, 2.0));
  });
  EXPECT_TRUE(detect_kicks(low, KickSettings{}).kicks.empty());
  // Slow: the kick path taken 3x slower peaks at ~2.9 m/s (< 4 m/s).
  const Reconstruction slow = from_path(200.0, 6.0, [](double t) { return kick_path(1.0 + (t - 1.0) / 3.0); });
  EXPECT_TRUE(detect_kicks(slow, KickSettings{}).kicks.empty());
}

TEST(KickDetection, AMotionFastestAtItsStillEndIsNotAKick) {
  // The kick path, but the still mask claims rest from 1.65 s (the peak) on,
  // as a drifting reconstruction cut off by a velocity reset would: the
  // motion's fastest sample is its last (still) one.
  Reconstruction r = from_path(1000.0, 3.0, kick_path);
  for (std::size_t k = 1650; k < r.stationary.size(); ++k) r.stationary[k] = 1;
  const KickDetection d = detect_kicks(r, KickSettings{});
  EXPECT_TRUE(d.kicks.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].message.find("1 fastest at a still end"), std::string::npos) << d.warnings[0].message;
  // The same motion with the true mask is a kick.
  EXPECT_EQ(detect_kicks(from_path(1000.0, 3.0, kick_path), KickSettings{}).kicks.size(), 1u);
}

TEST(KickDetection, NoMotionGivesZeroKicksAndAWarning) {
  const Reconstruction r = from_path(100.0, 5.0, [](double) { return Vec3(0, 0, 0); });
  const KickDetection d = detect_kicks(r, KickSettings{});
  EXPECT_TRUE(d.kicks.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, "no_kick");
}

TEST(KickDetection, TwoKicksSeparatedByStillness) {
  const Reconstruction r = from_path(500.0, 5.0, [](double t) -> Vec3 { return kick_path(t) + kick_path(t - 2.5); });
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 2u);
  EXPECT_NEAR(d.kicks[1].start_s, 3.5, 3e-3);
  // Heights are relative to the rest position just before each kick.
  EXPECT_NEAR(d.kicks[1].backswing_height_m, 0.5, 1e-3);
}

TEST(KickDetection, SaturationAndSigmaAreCarried) {
  Reconstruction r = from_path(1000.0, 3.0, kick_path);
  r.saturated.assign(r.trajectory.size(), 0);
  for (std::size_t k = 1640; k < 1660; ++k) r.saturated[k] = 0b000001;
  r.speed_sigma_mps.assign(r.trajectory.size(), 0.05);
  r.p_sigma_m.assign(r.trajectory.size(), Vec3(0.01, 0.01, 0.02));
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 1u);
  EXPECT_EQ(d.kicks[0].saturated_samples, 20u);
  EXPECT_DOUBLE_EQ(*d.kicks[0].peak_speed_sigma_mps, 0.05);
  EXPECT_DOUBLE_EQ(*d.kicks[0].backswing_height_sigma_m, 0.02);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].code, "saturation");
}

}  // namespace
}  // namespace kt

namespace kt {
namespace {

// A run-up: four running strides (2.5 m in 0.5 s, the foot rising 0.35 m,
// peaking at pi/2 x its mean speed) between 40 ms running stances
// (Reconstruction::stationary = 2), then a kick straight out of the last
// stance. Every stride is fast and lifts the foot: only the peak-to-mean
// rule tells it from the kick, which is found once, from its own stance.
constexpr double kStrideS = 0.5, kStanceS = 0.04, kStrideM = 2.5;
Vec3 runup_path(double t) {
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    const double a = 0.5 + i * kStrideS + kStanceS, b = 0.5 + (i + 1) * kStrideS;
    p.x() += kStrideM * ramp(t, a, b);
    p.z() += 0.35 * bump(t, a, b);
  }
  const double k0 = 0.5 + 4 * kStrideS + kStanceS;  // the kick: as kick_path, along +x
  p.x() += -0.4 * ramp(t, k0, k0 + 0.5) + 1.6 * ramp(t, k0 + 0.5, k0 + 0.8);
  p.z() += 0.5 * bump(t, k0, k0 + 1.0);
  return p;
}

TEST(KickDetection, ARunUpKickIsFoundOnceFromItsLastStanceAndNoStrideIsAKick) {
  Reconstruction r = from_path(1000.0, 5.0, runup_path);
  // The stances between strides are running stances (2), shorter than min_still_s.
  const auto n = r.stationary.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = r.trajectory.t_s[k];
    if (r.stationary[k] && t > 0.6 && t < 0.5 + 4 * kStrideS + kStanceS + 0.01) r.stationary[k] = 2;
  }
  KickSettings s;
  const KickDetection d = detect_kicks(r, s);
  ASSERT_EQ(d.kicks.size(), 1u);
  const KickMetrics& k = d.kicks[0];
  EXPECT_NEAR(k.start_s, 0.5 + 4 * kStrideS + kStanceS, 2e-3);  // the last stance's end
  EXPECT_NEAR(k.backswing_height_m, 0.5, 1e-3);                 // above that stance
  // Without the stride rules every stride is a "kick" too.
  s.min_peak_to_mean_speed = 0.0;
  s.min_peak_over_next_motion = 0.0;
  EXPECT_EQ(detect_kicks(r, s).kicks.size(), 5u);
  // Marked as plain still (1) and with still phases of at least 50 ms required, the 40 ms stances
  // would not split the motion: one long "kick" from the first rest.
  for (auto& v : r.stationary) v = v ? 1 : 0;
  s.min_still_s = 0.05;
  const KickDetection merged = detect_kicks(r, s);
  ASSERT_EQ(merged.kicks.size(), 1u);
  EXPECT_LT(merged.kicks[0].start_s, 0.6);
}

}  // namespace
}  // namespace kt
