// Simulated kicks fall within the physical ranges of docs/simulator.md, and
// the same seed gives the same recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {
namespace {

struct Range2 {
  double lo, hi;
};

void check_kicks(const std::string& scenario, int seeds, Range2 speed, Range2 height, Range2 duration) {
  const SimulationSettings s = scenario_settings(scenario);
  for (int seed = 100; seed < 100 + seeds; ++seed) {
    const Simulation sim = simulate(static_cast<std::uint64_t>(seed), s);
    ASSERT_FALSE(sim.kicks.empty());
    for (const TrueKick& k : sim.kicks) {
      const KickMetrics& m = k.metrics;
      // The sampled peak (every 10 ms) lies a little below the continuous one.
      EXPECT_GE(m.peak_speed_mps, 0.95 * speed.lo) << scenario << " seed " << seed;
      EXPECT_LE(m.peak_speed_mps, speed.hi * 1.005) << scenario << " seed " << seed;
      EXPECT_NEAR(m.peak_speed_mps, k.target_peak_speed_mps, 0.06 * k.target_peak_speed_mps);
      EXPECT_GE(m.backswing_height_m, height.lo) << scenario << " seed " << seed;
      EXPECT_LE(m.backswing_height_m, height.hi) << scenario << " seed " << seed;
      EXPECT_GE(m.end_s - m.start_s, duration.lo) << scenario << " seed " << seed;
      EXPECT_LE(m.end_s - m.start_s, duration.hi) << scenario << " seed " << seed;
      // the peak is in the forward swing, after the backswing top
      EXPECT_GT(m.peak_speed_time_s, m.backswing_top_time_s);
    }
  }
}

TEST(KickRanges, GentleKicks) { check_kicks("paper", 25, {5.0, 9.0}, {0.35, 1.0}, {0.9, 2.6}); }

TEST(KickRanges, MaximalKicksSaturateTheAccelerometer) {
  check_kicks("hard", 10, {18.0, 30.0}, {0.3, 1.05}, {0.8, 2.0});
  const Simulation sim = simulate(7, scenario_settings("hard"));
  std::size_t saturated = 0;
  for (std::uint8_t m : sim.truth.saturated) saturated += m != 0;
  EXPECT_GT(saturated, 0u);
  double peak_g = 0.0, peak_dps = 0.0;
  Vec3 f, w;
  for (double t = sim.kicks[0].start_s; t < sim.kicks[0].end_s; t += 1e-4) {
    ideal_signals(sim.plan, t, f, w);
    peak_g = std::max(peak_g, f.norm() / kStandardGravity_mps2);
    peak_dps = std::max(peak_dps, w.norm() * kRadToDeg);
  }
  EXPECT_GT(peak_g, 32.0);
  // Foot angular rate near contact in maximal kicks: about 1400-3000 deg/s
  // (docs/simulator.md, "Angular rate"): past a ±2000 deg/s gyro for the
  // fastest kicks, within the ICM-20649's ±4000 deg/s.
  EXPECT_GT(peak_dps, 1400.0);
  EXPECT_LT(peak_dps, 3000.0);
}

/// Peak |ω| of the sensor over each kick of a scenario, from the exact signals.
std::vector<double> peak_rates_dps(const std::string& scenario, int seeds) {
  std::vector<double> out;
  const SimulationSettings s = scenario_settings(scenario);
  for (int seed = 100; seed < 100 + seeds; ++seed) {
    const Simulation sim = simulate(static_cast<std::uint64_t>(seed), s);
    for (const TrueKick& k : sim.kicks) {
      double peak = 0.0;
      Vec3 f, w;
      for (double t = k.start_s; t < k.end_s; t += 2e-4) {
        ideal_signals(sim.plan, t, f, w);
        peak = std::max(peak, w.norm() * kRadToDeg);
      }
      out.push_back(peak);
    }
  }
  return out;
}

TEST(KickRanges, AngularRatesWithinTheDocumentedRanges) {
  for (double dps : peak_rates_dps("hard", 8)) {
    EXPECT_GT(dps, 1400.0);
    EXPECT_LT(dps, 3000.0);
  }
  for (double dps : peak_rates_dps("paper", 8)) {
    EXPECT_GT(dps, 300.0);
    EXPECT_LT(dps, 1300.0);
  }
}

// The kick's peak speed is in the forward swing, and the backswing stays
// slower (below 3/4 of the peak), even for the gentlest draws with a quick,
// large knee flexion (which the backswing stretch exists for).
TEST(KickRanges, BackswingIsSlowerThanTheForwardSwing) {
  for (const char* scenario : {"paper", "hard"}) {
    const SimulationSettings s = scenario_settings(scenario);
    Rng rng(2024);
    for (int i = 0; i < 60; ++i) {
      LegGeometry leg;
      leg.thigh_m = s.motion.thigh_m.draw(rng);
      leg.shank_m = s.motion.shank_m.draw(rng);
      const KickDraw kick = draw_kick(s.motion.kick, leg, rng);
      const double t1 = kick.motion.thigh_rad.knots()[1].t_s;  // top of the backswing
      const double v_back = peak_sensor_speed(leg, kick.motion, 5e-4, 0.0, t1);
      EXPECT_LE(v_back, 0.75 * kick.target_peak_speed_mps * 1.01) << scenario << " draw " << i;
      EXPECT_NEAR(kick.achieved_peak_speed_mps, kick.target_peak_speed_mps, 0.005 * kick.target_peak_speed_mps)
          << scenario << " draw " << i;
    }
  }
}

TEST(KickRanges, SessionHasKicksStepsAndStillPlants) {
  const Simulation sim = simulate(21, scenario_settings("session"));
  int kicks = 0, steps = 0;
  for (const Segment& s : sim.plan.segments) (s.kind == SegmentKind::Kick ? kicks : steps)++;
  EXPECT_GE(kicks, 3);
  EXPECT_GE(steps, kicks - 1);
  for (std::size_t i = 1; i < sim.plan.segments.size(); ++i) {
    const double still = sim.plan.segments[i].t0_s - sim.plan.segments[i - 1].end_s();
    EXPECT_GE(still, 0.2 - 1e-9);
    EXPECT_LE(still, 1.2 + 1e-9);
  }
}

// Steps move the foot forward only (so they are not mistaken for a backswing,
// and walking looks like walking): the sensor's position along the heading is
// non-decreasing through every step, to 1 cm (the sensor sits on the instep,
// so the ankle's rotation moves it a little), over many sessions.
TEST(KickRanges, StepsMoveTheFootForwardOnly) {
  int steps = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Simulation sim = simulate(seed, scenario_settings("session"));
    const Vec3 dir(std::cos(sim.plan.heading_rad), std::sin(sim.plan.heading_rad), 0.0);
    for (const Segment& s : sim.plan.segments) {
      if (s.kind != SegmentKind::Step) continue;
      ++steps;
      double x_max = sim.plan.at(s.t0_s).p_world_m.v.dot(dir);
      const double x0 = x_max;
      for (double t = s.t0_s; t < s.end_s(); t += 0.005) {
        const double x = sim.plan.at(t).p_world_m.v.dot(dir);
        EXPECT_GT(x - x_max, -0.01) << "seed " << seed << " t " << t;
        x_max = std::max(x_max, x);
      }
      EXPECT_GT(sim.plan.at(s.end_s()).p_world_m.v.dot(dir) - x0, 0.4);  // it advanced
    }
  }
  EXPECT_GT(steps, 20);
}

TEST(Reproducibility, SameSeedSameRecordingOtherSeedOther) {
  const SimulationSettings s = scenario_settings("paper");
  const Simulation a = simulate(42, s), b = simulate(42, s), c = simulate(43, s);
  ASSERT_EQ(a.recording.size(), b.recording.size());
  for (std::size_t i = 0; i < a.recording.size(); ++i) {
    ASSERT_EQ(a.recording.t_s[i], b.recording.t_s[i]);
    ASSERT_EQ(a.recording.accel_mps2[i], b.recording.accel_mps2[i]);
    ASSERT_EQ(a.recording.gyro_radps[i], b.recording.gyro_radps[i]);
  }
  EXPECT_NE(a.kicks[0].metrics.peak_speed_mps, c.kicks[0].metrics.peak_speed_mps);
}

}  // namespace
}  // namespace kt::sim
