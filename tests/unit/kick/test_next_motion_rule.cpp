// The first stride of a run from rest against a kick that runs on: the rule on the
// motion after a running stance (KickSettings::min_peak_over_next_motion).
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "support/raised_cosine.hpp"

namespace kt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRateHz = 500.0;

using test::bump;
using test::ramp;

/// Two motions joined by a running stance (1.6-1.75 s, stationary = 2), at rest before
/// and after. Each lifts the foot 0.3 m and moves it forward by reach_m within 0.18 s of
/// its 0.6 s, so each passes the speed, lift and peak-to-mean rules on its own
/// (peak pi/2 reach / 0.18 s, mean reach / 0.6 s).
Reconstruction two_motions(double first_reach_m, double second_reach_m, double first_lift_m = 0.3) {
  auto p = [&](double t) {
    const double x = first_reach_m * ramp(t, 1.2, 1.38) + second_reach_m * ramp(t, 1.95, 2.13);
    return Vec3(x, 0.0, first_lift_m * bump(t, 1.0, 1.6) + 0.3 * bump(t, 1.75, 2.35));
  };
  Reconstruction r;
  const double h = 1e-5;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(3.0 * kRateHz); ++k) {
    const double t = static_cast<double>(k) / kRateHz;
    r.trajectory.t_s.push_back(t);
    r.trajectory.p_world_m.push_back(p(t));
    const Vec3 v = (p(t + h) - p(t - h)) / (2 * h);
    r.trajectory.v_world_mps.push_back(v);
    const bool still = v.norm() < 1e-6;
    r.stationary.push_back(!still ? 0 : (t > 1.55 && t < 1.8) ? 2 : 1);
  }
  return r;
}

TEST(NextMotionRule, AFirstStrideFromRestSlowerThanTheNextIsNotAKick) {
  const Reconstruction r = two_motions(0.6, 1.2);  // peaks 5.2 and 10.5 m/s
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 1u);
  EXPECT_GT(d.kicks[0].start_s, 1.7);  // the second motion
  EXPECT_NEAR(d.kicks[0].peak_speed_mps, kPi / 2 * 1.2 / 0.18, 0.05);
  // Without the rule the first stride passes every other rule.
  KickSettings off;
  off.min_peak_over_next_motion = 0.0;
  EXPECT_EQ(detect_kicks(r, off).kicks.size(), 2u);
}

TEST(NextMotionRule, AKickThatRunsOnIntoASlowerStrideIsKept) {
  const Reconstruction r = two_motions(1.2, 0.6);
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 2u);  // the second ends at rest: no motion after it to compare with
  EXPECT_LT(d.kicks[0].start_s, 1.1);
  EXPECT_NEAR(d.kicks[0].peak_speed_mps, kPi / 2 * 1.2 / 0.18, 0.05);
}

// A shot, then straight off on a run: the first stride after it is faster than a
// gentle shot, but the shot lifted the foot twice as high as that stride.
TEST(NextMotionRule, AShotFollowedStraightByRunningIsKept) {
  const Reconstruction r = two_motions(0.6, 1.2, 0.6);  // peaks 5.2 and 10.5 m/s, lifts 0.6 and 0.3 m
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 2u);
  EXPECT_LT(d.kicks[0].start_s, 1.1);
  EXPECT_NEAR(d.kicks[0].backswing_height_m, 0.6, 0.01);
  KickSettings no_lift;
  no_lift.kick_lift_over_next_motion = 0.0;
  EXPECT_EQ(detect_kicks(r, no_lift).kicks.size(), 1u);
}

TEST(NextMotionRule, AStillPhaseBetweenTheMotionsIsNotARunningStance) {
  Reconstruction r = two_motions(0.6, 1.2);
  for (std::uint8_t& s : r.stationary) s = s == 2 ? 1 : s;  // a rest, not a stance
  EXPECT_EQ(detect_kicks(r, KickSettings{}).kicks.size(), 2u);
}

TEST(NextMotionRule, ANegativeFactorIsRefused) {
  KickSettings s;
  s.min_peak_over_next_motion = -1.0;
  EXPECT_THROW(s.validate(), InputError);
  s.min_peak_over_next_motion = std::nan("");
  EXPECT_THROW(s.validate(), InputError);
  KickSettings l;
  l.kick_lift_over_next_motion = -1.0;
  EXPECT_THROW(l.validate(), InputError);
}

}  // namespace
}  // namespace kt
