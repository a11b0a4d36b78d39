// Splines, the impact time warp and the jets against analytic values.
#include <gtest/gtest.h>

#include "kicktrack/sim/jet.hpp"
#include "kicktrack/sim/spline.hpp"
#include "kicktrack/sim/time_warp.hpp"

namespace kt::sim {
namespace {

TEST(Spline, MatchesKnotsAndIsC2) {
  const QuinticSpline s(knots_with_central_accel(
      {{0.0, 0.0, 0.0, 0.0}, {0.3, 1.0, 2.0, 0.0}, {0.5, -0.5, -4.0, 0.0}, {1.0, 0.2, 0.0, 0.0}}));
  for (const Knot& k : s.knots()) {
    const ScalarJet j = s.eval(k.t_s);
    EXPECT_NEAR(j.v, k.value, 1e-12);
    EXPECT_NEAR(j.d, k.rate, 1e-9);
    EXPECT_NEAR(j.dd, k.accel, 1e-6);
    // continuity of value, rate and acceleration across the knot
    const ScalarJet a = s.eval(k.t_s - 1e-7), b = s.eval(k.t_s + 1e-7);
    EXPECT_NEAR(a.v, b.v, 1e-5);
    EXPECT_NEAR(a.d, b.d, 1e-4);
    EXPECT_NEAR(a.dd, b.dd, 1e-2);
  }
  // the rate is the derivative of the value (central difference)
  for (double t = 0.01; t < 1.0; t += 0.037) {
    const double h = 1e-6;
    EXPECT_NEAR((s.eval(t + h).v - s.eval(t - h).v) / (2 * h), s.eval(t).d, 1e-5);
    EXPECT_NEAR((s.eval(t + h).d - s.eval(t - h).d) / (2 * h), s.eval(t).dd, 1e-3);
  }
  EXPECT_EQ(s.eval(-1.0).d, 0.0);
  EXPECT_EQ(s.eval(2.0).v, 0.2);
}

TEST(ImpactWarp, DropsSpeedAndRecovers) {
  ImpactWarp w;
  w.enabled = true;
  w.start_s = 1.0;
  w.speed_loss = 0.25;
  w.contact_s = 0.01;
  w.recovery_s = 0.15;
  EXPECT_NEAR(w.eval(1.01).d, 0.75, 1e-12);  // after contact
  EXPECT_NEAR(w.eval(2.0).d, 1.0, 1e-12);    // recovered
  EXPECT_NEAR(2.0 - w.eval(2.0).v, w.total_lag_s(), 1e-12);
  for (double t = 0.995; t < 1.2; t += 0.0013) {  // s' and s'' are the derivatives of s
    const double h = 1e-6;
    EXPECT_NEAR((w.eval(t + h).v - w.eval(t - h).v) / (2 * h), w.eval(t).d, 1e-6);
    EXPECT_NEAR((w.eval(t + h).d - w.eval(t - h).d) / (2 * h), w.eval(t).dd, 1e-2);
  }
  // peak deceleration of the rate ~ 1.875 Δ / τc (max of the smoothstep's slope)
  EXPECT_NEAR(w.eval(1.005).dd, -1.875 * 0.25 / 0.01, 1e-9);
}

TEST(Jet, RotationRateIsBodyRate) {
  const ScalarJet theta{0.7, 3.0, -2.0};
  const MatJet r = rotation_jet(Vec3::UnitY(), theta);
  EXPECT_TRUE(body_rate(r).isApprox(Vec3(0.0, 3.0, 0.0), 1e-12));
  // product of two rotations: body rate = R2ᵀ ω1 + ω2
  const ScalarJet phi{-0.3, 1.5, 0.0};
  const MatJet r2 = rotation_jet(Vec3::UnitX(), phi);
  const Vec3 expected = r2.v.transpose() * Vec3(0.0, 3.0, 0.0) + Vec3(1.5, 0.0, 0.0);
  EXPECT_TRUE(body_rate(r * r2).isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace kt::sim
