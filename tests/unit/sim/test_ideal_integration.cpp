// Self-consistency of the simulator: the ideal IMU output at a high rate,
// integrated by a 4th-order Runge-Kutta strapdown, returns the true
// trajectory within millimetres over the whole recording.
//
// Strapdown equations (world frame z up, g = (0, 0, -9.80665) m/s²):
//     dq/dt = 1/2 q ⊗ [0, ω],   dv/dt = R(q) f + g,   dp/dt = v
// RK4 over two sample intervals uses the samples at t, t+h, t+2h as the
// values at the step's start, middle and end.
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {
namespace {

struct State {
  Quat q;
  Vec3 v, p;
};
struct Deriv {
  Eigen::Vector4d dq;
  Vec3 dv, dp;
};

Deriv deriv(const State& s, const Vec3& f, const Vec3& w) {
  const Quat omega(0.0, w.x(), w.y(), w.z());
  const Quat qd = s.q * omega;
  Deriv d;
  d.dq = 0.5 * qd.coeffs();
  d.dv = s.q.toRotationMatrix() * f + Vec3(0.0, 0.0, -kStandardGravity_mps2);
  d.dp = s.v;
  return d;
}

State add(const State& s, const Deriv& d, double h) {
  State o;
  o.q.coeffs() = s.q.coeffs() + h * d.dq;
  o.v = s.v + h * d.dv;
  o.p = s.p + h * d.dp;
  return o;
}

struct Errors {
  double max_p_m = 0.0, max_v_mps = 0.0, max_angle_rad = 0.0;
};

Errors integrate_and_compare(const Simulation& sim) {
  const ImuRecording& r = sim.recording;
  const Trajectory& tr = sim.truth.trajectory;
  State s{tr.q_world_sensor[0], tr.v_world_mps[0], tr.p_world_m[0]};
  Errors e;
  for (std::size_t k = 0; k + 2 < r.size(); k += 2) {
    const double H = r.t_s[k + 2] - r.t_s[k];
    const Deriv k1 = deriv(s, r.accel_mps2[k], r.gyro_radps[k]);
    const Deriv k2 = deriv(add(s, k1, H / 2), r.accel_mps2[k + 1], r.gyro_radps[k + 1]);
    const Deriv k3 = deriv(add(s, k2, H / 2), r.accel_mps2[k + 1], r.gyro_radps[k + 1]);
    const Deriv k4 = deriv(add(s, k3, H), r.accel_mps2[k + 2], r.gyro_radps[k + 2]);
    Deriv sum;
    sum.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6;
    sum.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6;
    sum.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6;
    s = add(s, sum, H);
    s.q.normalize();
    e.max_p_m = std::max(e.max_p_m, (s.p - tr.p_world_m[k + 2]).norm());
    e.max_v_mps = std::max(e.max_v_mps, (s.v - tr.v_world_mps[k + 2]).norm());
    e.max_angle_rad = std::max(e.max_angle_rad, s.q.angularDistance(tr.q_world_sensor[k + 2]));
  }
  return e;
}

SimulationSettings ideal(const std::string& scenario, double rate_hz) {
  SimulationSettings s = scenario_settings(scenario);
  s.sensor.ideal = true;
  s.sensor.rate_hz = rate_hz;
  return s;
}

TEST(IdealImu, IntegratesBackToTheTruthForGentleKicks) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Simulation sim = simulate(seed, ideal("paper", 2000.0));
    const Errors e = integrate_and_compare(sim);
    EXPECT_LT(e.max_p_m, 0.002) << "seed " << seed;
    EXPECT_LT(e.max_v_mps, 0.002) << "seed " << seed;
    EXPECT_LT(e.max_angle_rad, 1e-4) << "seed " << seed;
  }
}

TEST(IdealImu, IntegratesBackToTheTruthForMaximalKicksWithImpactAndAnyMount) {
  SimulationSettings s = ideal("hard", 2000.0);
  s.motion.kick.impact_probability = 1.0;
  s.motion.mount = Mount::Any;
  const Simulation sim = simulate(5, s);
  const Errors e = integrate_and_compare(sim);
  EXPECT_LT(e.max_p_m, 0.005);
  EXPECT_LT(e.max_angle_rad, 1e-3);
}

// The joint profiles are C² (jerk jumps at the spline knots), so this RK4
// converges only at second order in the step across the knots. Over a 20 s
// session the residual velocity error of the integrator (about 1 mm/s at
// 2 kHz) keeps integrating during the still phases: 8 mm at 2 kHz, 1 mm at
// 4 kHz, 0.27 mm at 8 kHz. Hence 4 kHz here, and a convergence check: an
// inconsistency in the simulated signals (a missing term of the specific force
// or body rate) would leave an error that does not shrink with the step.
TEST(IdealImu, IntegratesBackToTheTruthOverASession) {
  const Simulation sim = simulate(9, ideal("session", 4000.0));
  ASSERT_GE(sim.kicks.size(), 3u);
  const Errors e = integrate_and_compare(sim);
  EXPECT_LT(e.max_p_m, 0.002);
  EXPECT_LT(e.max_v_mps, 0.001);
  const Errors fine = integrate_and_compare(simulate(9, ideal("session", 8000.0)));
  EXPECT_LT(fine.max_p_m, 0.4 * e.max_p_m) << "the integration error must shrink with the step";
  EXPECT_LT(fine.max_v_mps, 0.4 * e.max_v_mps) << "the integration error must shrink with the step";
}

TEST(IdealImu, RestIsExactlyStill) {
  const Simulation sim = simulate(4, ideal("paper", 100.0));
  const double first_motion = sim.plan.segments.front().t0_s;
  EXPECT_GE(first_motion, 5.5);
  for (std::size_t k = 0; k < sim.recording.size() && sim.recording.t_s[k] < first_motion; ++k) {
    EXPECT_EQ(sim.recording.gyro_radps[k].norm(), 0.0);
    EXPECT_NEAR(sim.recording.accel_mps2[k].norm(), kStandardGravity_mps2, 1e-12);
  }
  EXPECT_GE(sim.plan.duration_s - sim.plan.segments.back().end_s(), 1.5);
}

}  // namespace
}  // namespace kt::sim
