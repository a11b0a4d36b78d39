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

/// The foot pitched by 0.5 rad/s x (t - t_flat) from the end of the first rest on (flat while standing).
void pitch_through_foot_flat(Reconstruction& r, double t_flat_s) {
  for (const double t : r.trajectory.t_s) {
    const double pitch = t < 1.0 ? 0.0 : 0.5 * (t - t_flat_s);
    r.trajectory.q_world_sensor.emplace_back(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
  }
}

// Out of a running stance the kick starts at the stance's foot flat: the sample whose
// tilt is closest to the standing foot's, here 5 samples before the detected stance
// (1.60-1.75 s), where the foot slap of a heel strike ends.
TEST(KickOutOfARunningStance, StartsAtTheStancesFootFlat) {
  Reconstruction r = two_motions(0.6, 1.2);
  pitch_through_foot_flat(r, 1.59);
  const KickDetection d = detect_kicks(r, KickSettings{});
  ASSERT_EQ(d.kicks.size(), 1u);
  EXPECT_NEAR(d.kicks[0].start_s, 1.59, 1e-9);
  const std::size_t i0 = d.kicks[0].start_index;
  EXPECT_NEAR(r.trajectory.t_s[i0], 1.59, 1e-9);
  EXPECT_GT(r.trajectory.p_world_m[i0].z(), 0.0);  // the first stride's last millimetre
  EXPECT_NEAR(d.kicks[0].backswing_height_m, d.kicks[0].backswing_top_position_m.z() - r.trajectory.p_world_m[i0].z(),
              1e-12);
  // Foot flat in the middle of the stance.
  Reconstruction mid = two_motions(0.6, 1.2);
  pitch_through_foot_flat(mid, 1.67);
  EXPECT_NEAR(detect_kicks(mid, KickSettings{}).kicks.at(0).start_s, 1.67, 1e-9);
  // Without an attitude, at the stance's last sample; never more than 0.05 s before its first.
  std::size_t first = 0, last = 0;
  for (std::size_t k = 0; k < r.stationary.size(); ++k)
    if (r.stationary[k] == 2) {
      if (first == 0) first = k;
      last = k;
    }
  EXPECT_NEAR(detect_kicks(two_motions(0.6, 1.2), KickSettings{}).kicks.at(0).start_s, r.trajectory.t_s[last], 1e-9);
  Reconstruction early = two_motions(0.6, 1.2);
  pitch_through_foot_flat(early, 1.45);
  EXPECT_NEAR(detect_kicks(early, KickSettings{}).kicks.at(0).start_s, r.trajectory.t_s[first] - 0.05, 1e-9);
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
