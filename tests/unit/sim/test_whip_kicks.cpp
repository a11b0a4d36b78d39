// The `hard` scenario's maximal kicks are a whip (docs/simulator.md, "Whip"):
// the knee finishes its extension through contact, so the instep's effective
// radius |v|/|ω| grows from about the shank's to about the whole leg's within a
// few tens of ms after the peak speed; foot speeds 18-30 m/s, peak specific
// force far past ±30 g, angular rate within the ±4000 deg/s gyro. Checked on
// seeds the ranges were not chosen on (the benchmark's are 2000+).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {
namespace {

struct WhipStats {
  double peak_speed_mps = 0.0, peak_time_s = 0.0, peak_g = 0.0, peak_dps = 0.0;
  double radius_at_peak_m = 0.0, radius_max_after_m = 0.0, radius_before_m = 0.0;
  double max_jump_g = 0.0;  ///< largest change of the specific force over 1 µs
  bool impact = false;
};

double radius(const MotionPlan& plan, double t) {
  Vec3 f, w;
  ideal_signals(plan, t, f, w);
  return plan.at(t).p_world_m.d.norm() / w.norm();
}

WhipStats whip_stats(const Simulation& sim, const Segment& kick) {
  WhipStats s;
  s.impact = kick.motion.impact.enabled;
  Vec3 f, w;
  for (double t = kick.t0_s; t < kick.end_s(); t += 1e-4) {
    ideal_signals(sim.plan, t, f, w);
    const double v = sim.plan.at(t).p_world_m.d.norm();
    if (v > s.peak_speed_mps) {
      s.peak_speed_mps = v;
      s.peak_time_s = t;
    }
    s.peak_g = std::max(s.peak_g, f.norm() / kStandardGravity_mps2);
    s.peak_dps = std::max(s.peak_dps, w.norm() * kRadToDeg);
  }
  s.radius_at_peak_m = radius(sim.plan, s.peak_time_s);
  s.radius_before_m = radius(sim.plan, s.peak_time_s - 0.02);
  for (double t = s.peak_time_s; t < s.peak_time_s + 0.05; t += 1e-3)
    s.radius_max_after_m = std::max(s.radius_max_after_m, radius(sim.plan, t));
  Vec3 f0, f1;
  for (double t = s.peak_time_s - 0.1; t < s.peak_time_s + 0.1; t += 1e-6) {
    ideal_signals(sim.plan, t, f0, w);
    ideal_signals(sim.plan, t + 1e-6, f1, w);
    s.max_jump_g = std::max(s.max_jump_g, (f1 - f0).norm() / kStandardGravity_mps2);
    t += 4e-6;  // every 5 µs
  }
  return s;
}

TEST(WhipKicks, RangesOverManySeeds) {
  const SimulationSettings settings = scenario_settings("hard");
  std::vector<double> speeds, dps;
  for (std::uint64_t seed = 100; seed < 140; ++seed) {
    const Simulation sim = simulate(seed, settings);
    for (const Segment& kick : sim.plan.segments) {
      if (kick.kind != SegmentKind::Kick) continue;
      const WhipStats s = whip_stats(sim, kick);
      speeds.push_back(s.peak_speed_mps);
      dps.push_back(s.peak_dps);
      EXPECT_GE(s.peak_speed_mps, 18.0 * 0.995) << "seed " << seed;
      EXPECT_LE(s.peak_speed_mps, 30.0 * 1.005) << "seed " << seed;
      EXPECT_GE(s.peak_g, 35.0) << "seed " << seed;
      EXPECT_LE(s.peak_g, s.impact ? 230.0 : 130.0) << "seed " << seed;
      EXPECT_GE(s.peak_dps, 1300.0) << "seed " << seed;
      EXPECT_LE(s.peak_dps, 2700.0) << "seed " << seed;  // the ICM-20649's ±4000 deg/s never clips
      // the whip: about the shank's radius at the peak, the whole leg's soon after
      EXPECT_GE(s.radius_at_peak_m, 0.55) << "seed " << seed;
      EXPECT_LE(s.radius_at_peak_m, 0.82) << "seed " << seed;
      EXPECT_GE(s.radius_max_after_m, 0.75) << "seed " << seed;
      EXPECT_GE(s.radius_max_after_m - s.radius_at_peak_m, 0.05) << "seed " << seed;
      // smooth: the specific force is continuous (no jump over 1 µs)
      EXPECT_LT(s.max_jump_g, 0.2) << "seed " << seed;
      // the knee extends fully but never past straight
      double knee_min = 1.0;
      for (double t = 0.0; t < kick.motion.duration_s; t += 1e-4)
        knee_min = std::min(knee_min, kick.motion.knee_rad.eval(t).v);
      EXPECT_GT(knee_min * kRadToDeg, -0.5) << "seed " << seed;
      EXPECT_LT(knee_min * kRadToDeg, 4.5) << "seed " << seed;
    }
  }
  std::sort(speeds.begin(), speeds.end());
  std::sort(dps.begin(), dps.end());
  EXPECT_GT(speeds[speeds.size() / 2], 21.0);
  EXPECT_LT(speeds[speeds.size() / 2], 27.0);
  EXPECT_LT(dps[dps.size() / 2], 2150.0);  // the median kick stays near 2000 deg/s
}

}  // namespace
}  // namespace kt::sim
