// The world-frame check of candidate still phases (stationary/gravity_check.hpp).
#include <gtest/gtest.h>

#include "kicktrack/motion/stationary/gravity_check.hpp"

namespace kt {
namespace {

constexpr double kG = 9.80665;

/// Still [0, 1) s, a 0.5 rad turn about sensor x over [1, 2) s (marked as
/// motion), then candidates [2, 3) s whose specific force is either the
/// gravity of the turned sensor (truly still) or the untouched (0, 0, g) --
/// which SHOE alone cannot tell from still, but which means 4.7 m/s^2 of real
/// horizontal acceleration in the world frame.
struct Case {
  ImuRecording rec;
  std::vector<std::uint8_t> candidates;
};
Case make(bool consistent) {
  Case c;
  const double rate = 100.0, turn = 0.5;
  for (int k = 0; k < 300; ++k) {
    c.rec.t_s.push_back(k / rate);
    const bool turning = k >= 100 && k < 200;
    c.rec.gyro_radps.push_back(turning ? Vec3(turn, 0.0, 0.0) : Vec3::Zero());
    const double angle = k < 100 ? 0.0 : turn;
    Vec3 f = Vec3(0.0, 0.0, kG);
    if (k >= 200 && consistent) f = quat_exp(Vec3(angle, 0.0, 0.0)).inverse() * f;
    if (turning) f = Vec3(0.0, 0.0, kG);  // motion samples are not tested
    c.rec.accel_mps2.push_back(f);
    c.candidates.push_back(turning ? 0 : 1);
  }
  return c;
}

TEST(GravityCheck, KeepsStillPhasesAfterATurn) {
  const Case c = make(true);
  const GravityCheckResult r =
      gravity_check(c.rec, c.candidates, Quat::Identity(), Vec3::Zero(), kG, 0.6, 0.6, 2.33, GravityCheckSettings{});
  EXPECT_EQ(r.rejected_runs, 0u);
  EXPECT_EQ(r.stationary, c.candidates);
}

TEST(GravityCheck, RejectsARunThatAcceleratesInTheWorldFrame) {
  const Case c = make(false);
  const GravityCheckResult r =
      gravity_check(c.rec, c.candidates, Quat::Identity(), Vec3::Zero(), kG, 0.6, 0.6, 2.33, GravityCheckSettings{});
  EXPECT_EQ(r.rejected_runs, 1u);
  EXPECT_EQ(r.stationary[50], 1);
  EXPECT_EQ(r.stationary[250], 0);
}

TEST(GravityCheck, ValidateRejectsNegativeSigmas) {
  GravityCheckSettings s;
  s.gyro_relative_sigma = -1.0;
  EXPECT_THROW(s.validate(), std::exception);
}

}  // namespace
}  // namespace kt
