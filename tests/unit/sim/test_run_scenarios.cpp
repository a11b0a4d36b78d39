// The running foot of the `runup` and `training` scenarios against the
// ranges of docs/simulator.md: declared strides, a near-still but rolling
// stance, heel-strike impacts, no rest before a run-up kick, a sole that stays
// on or above the ground, and every motion type in a training recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {
namespace {

/// Runs of a plan with their start on the recording's time line.
std::vector<const Segment*> runs(const MotionPlan& plan) {
  std::vector<const Segment*> out;
  for (const Segment& s : plan.segments)
    if (s.kind == SegmentKind::Run) out.push_back(&s);
  return out;
}

double horizontal_speed(const MotionPlan& plan, double t) {
  const Vec3 v = plan.at(t).p_world_m.d;
  return std::hypot(v.x(), v.y());
}

Vec3 gyro(const MotionPlan& plan, double t) {
  Vec3 f, w;
  ideal_signals(plan, t, f, w);
  return w;
}

double specific_force_g(const MotionPlan& plan, double t) {
  Vec3 f, w;
  ideal_signals(plan, t, f, w);
  return f.norm() / kStandardGravity_mps2;
}

/// Smallest mean |ω| over a 30 ms window sliding through [a, b] (1 ms steps).
double stillest_30ms_radps(const MotionPlan& plan, double a, double b) {
  double best = 1e9;
  for (double t0 = a; t0 + 0.03 <= b; t0 += 0.001) {
    double sum = 0.0;
    for (int k = 0; k < 30; ++k) sum += gyro(plan, t0 + 0.001 * (k + 0.5)).norm();
    best = std::min(best, sum / 30.0);
  }
  return best;
}

TEST(RunupScenario, TruthHasTheDeclaredStrides) {
  const SimulationSettings s = scenario_settings("runup");
  std::set<std::size_t> counts;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Simulation sim = simulate(seed, s);
    const auto r = runs(sim.plan);
    ASSERT_EQ(r.size(), 1u) << seed;
    const RunMotion& run = *r[0]->run;
    EXPECT_GE(run.strides.size(), 2u) << seed;
    EXPECT_LE(run.strides.size(), 8u) << seed;
    counts.insert(run.strides.size());
    for (const Stride& st : run.strides) {
      EXPECT_GE(st.speed_mps, 3.0) << seed;
      EXPECT_LE(st.speed_mps, 7.0 + 1e-9) << seed;
      EXPECT_GE(st.stance_s, 0.1 - 1e-9) << seed;
      EXPECT_LE(st.stance_s, 0.2 + 1e-9) << seed;
      EXPECT_GE(st.swing_s, 0.3 - 1e-9) << seed;
      EXPECT_LE(st.swing_s, 0.5 + 1e-9) << seed;
      EXPECT_GE(st.length_m, 1.5 - 1e-9) << seed;
      EXPECT_LE(st.length_m, 3.5 + 1e-9) << seed;
    }
    // The strides' lengths are the distances the foot travels between its flat-foot instants.
    for (std::size_t i = 0; i < run.strides.size(); ++i) {
      const double a = r[0]->t0_s + run.stances[i + 1].flat_s, b = r[0]->t0_s + run.stances[i + 2].flat_s;
      const Vec3 d = sim.plan.at(b).p_world_m.v - sim.plan.at(a).p_world_m.v;
      EXPECT_NEAR(std::hypot(d.x(), d.y()), run.strides[i].length_m, 0.02) << seed << " stride " << i;
      EXPECT_NEAR(run.strides[i].speed_mps, run.strides[i].length_m / (b - a), 1e-9);
    }
    // One kick, out of the run, starting at the last stance's foot flat.
    ASSERT_EQ(sim.kicks.size(), 1u) << seed;
    EXPECT_EQ(sim.kicks[0].approach, Approach::Run);
    EXPECT_NEAR(sim.kicks[0].start_s, r[0]->t0_s + run.stances.back().flat_s, 1e-12);
    EXPECT_GE(sim.kicks[0].metrics.peak_speed_mps, 0.95 * 10.0) << seed;
    EXPECT_LE(sim.kicks[0].metrics.peak_speed_mps, 22.0 * 1.005) << seed;
  }
  EXPECT_GE(counts.size(), 4u);  // the stride count is drawn, not fixed
}

TEST(RunupScenario, StanceFootRollsButHardlyMoves) {
  const SimulationSettings s = scenario_settings("runup");
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Simulation sim = simulate(seed, s);
    const Segment& seg = *runs(sim.plan)[0];
    const RunMotion& run = *seg.run;
    for (std::size_t i = 1; i < run.stances.size(); ++i) {
      const Stance& st = run.stances[i];
      const double td = seg.t0_s + st.touchdown_s, flat = seg.t0_s + st.flat_s, ho = seg.t0_s + st.heel_off_s;
      const double to = seg.t0_s + st.toe_off_s;
      double vmax = 0.0;
      for (double t = flat; t <= ho; t += 0.001) vmax = std::max(vmax, horizontal_speed(sim.plan, t));
      EXPECT_LT(vmax, 0.25) << "seed " << seed << " stance " << i;
      // Still enough for ~70 ms, but never at rest: the stillest 30 ms turns at 0.2-1.0 rad/s
      // (0.4-0.9 rad/s on the pyshoe-vicon runs).
      int slow = 0;
      for (double t = td - 0.03; t <= to + 0.03; t += 0.001) slow += horizontal_speed(sim.plan, t) < 0.25 ? 1 : 0;
      EXPECT_GE(slow, 500.0 * (to - td)) << "seed " << seed << " stance " << i;
      const double still = stillest_30ms_radps(sim.plan, td, to);
      EXPECT_GT(still, 0.2) << "seed " << seed << " stance " << i;
      EXPECT_LT(still, 1.0) << "seed " << seed << " stance " << i;
      // A sharp heel strike: several g within 25 ms of touchdown, and the pitch rate of the push off.
      double f_peak = 0.0, w_peak = 0.0;
      for (double t = td - 0.025; t <= td + 0.025; t += 0.0005)
        f_peak = std::max(f_peak, specific_force_g(sim.plan, t));
      for (double t = ho; t <= to; t += 0.001) w_peak = std::max(w_peak, gyro(sim.plan, t).norm());
      EXPECT_GT(f_peak, 4.0) << "seed " << seed << " stance " << i;
      EXPECT_LT(f_peak, 30.0) << "seed " << seed << " stance " << i;
      EXPECT_GT(w_peak, 5.0) << "seed " << seed << " stance " << i;
    }
  }
}

TEST(RunupScenario, SwingFootSpeedAndClearance) {
  const SimulationSettings s = scenario_settings("runup");
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Simulation sim = simulate(seed, s);
    const Segment& seg = *runs(sim.plan)[0];
    const RunMotion& run = *seg.run;
    const double z_stand = sim.plan.at(0.0).p_world_m.v.z();
    for (std::size_t i = 0; i < run.strides.size(); ++i) {
      const double a = seg.t0_s + run.stances[i + 1].toe_off_s, b = seg.t0_s + run.stances[i + 2].touchdown_s;
      double v_peak = 0.0, rise = -1.0;
      for (double t = a; t <= b; t += 0.001) {
        v_peak = std::max(v_peak, horizontal_speed(sim.plan, t));
        rise = std::max(rise, sim.plan.at(t).p_world_m.v.z() - z_stand);
      }
      const double ratio = v_peak / run.strides[i].speed_mps;
      EXPECT_GT(ratio, 1.8) << "seed " << seed << " stride " << i;
      EXPECT_LT(ratio, 3.2) << "seed " << seed << " stride " << i;
      EXPECT_GT(rise, 0.18) << "seed " << seed << " stride " << i;
      EXPECT_LT(rise, 0.60) << "seed " << seed << " stride " << i;
    }
  }
}

TEST(RunupScenario, SoleStaysOnOrAboveTheGround) {
  // The sole is the rocker's arc from the heel to the toe joint (the toes bend at toe off): in a stance
  // its contact point is on the ground; in the swings no point of it may go below.
  const SimulationSettings s = scenario_settings("runup");
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Simulation sim = simulate(seed, s);
    const LegGeometry& leg = sim.plan.leg;
    const Segment& run = *runs(sim.plan)[0];
    const Rocker& rk = run.run->rocker;
    const Vec3 C(rk.contact_m, 0.0, rk.radius_m - leg.ankle_height_m);
    std::vector<Vec3> sole_F;
    for (double phi = -0.35; phi <= 0.75; phi += 0.05)
      sole_F.push_back(C + rk.radius_m * Vec3(std::sin(phi), 0.0, -std::cos(phi)));
    const double kick_leg_start = run.t0_s + run.run->stances.back().heel_off_s;
    double lowest = 1e9, highest_contact = -1e9;
    for (double t = 0.0; t < kick_leg_start; t += 0.001) {
      const SensorJet j = sim.plan.at(t);
      const Mat3 R_W_F = j.R_world_sensor.v * leg.R_foot_sensor.transpose();
      const Vec3 ankle = j.p_world_m.v - R_W_F * leg.sensor_in_foot_m;
      double low = 1e9;
      for (const Vec3& p : sole_F) low = std::min(low, (ankle + R_W_F * p).z());
      lowest = std::min(lowest, low);
      if (!sim.plan.moving(t)) highest_contact = std::max(highest_contact, low);
    }
    EXPECT_GT(lowest, -0.005) << "seed " << seed;
    EXPECT_NEAR(highest_contact, 0.0, 0.005) << "seed " << seed;  // standing: on the ground
  }
}

TEST(RunupScenario, NoRestBeforeTheKick) {
  const SimulationSettings s = scenario_settings("runup");
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Simulation sim = simulate(seed, s);
    const Segment& seg = *runs(sim.plan)[0];
    const double kick_start = sim.kicks[0].start_s;
    // From the run's first motion to the kick's end, no recorded sample is truly still ...
    for (std::size_t i = 0; i < sim.truth_t_s.size(); ++i) {
      if (sim.truth_t_s[i] > seg.t0_s + 0.01 && sim.truth_t_s[i] < sim.kicks[0].end_s - 0.01) {
        EXPECT_EQ(sim.truth.stationary[i], 0) << "seed " << seed << " t " << sim.truth_t_s[i];
      }
    }
    // ... and the kick's stance turns like any other: the stillest 30 ms of it at >= 0.2 rad/s.
    const Stance& last = seg.run->stances.back();
    EXPECT_GT(stillest_30ms_radps(sim.plan, seg.t0_s + last.touchdown_s, seg.t0_s + last.toe_off_s), 0.2) << seed;
    // The specific force and rate are continuous across the run's end and the kick's start.
    for (const double t : {kick_start, seg.t0_s + last.heel_off_s, seg.t0_s + seg.run->roll_end_s}) {
      Vec3 fa, wa, fb, wb;
      ideal_signals(sim.plan, t - 1e-7, fa, wa);
      ideal_signals(sim.plan, t + 1e-7, fb, wb);
      EXPECT_LT((fa - fb).norm(), 0.05) << "seed " << seed << " t " << t;
      EXPECT_LT((wa - wb).norm(), 0.005) << "seed " << seed << " t " << t;
    }
    // The kick's truth is measured from the stance: the backswing above the ground the player runs on.
    const KickMetrics& m = sim.kicks[0].metrics;
    EXPECT_NEAR(sim.truth.trajectory.p_world_m[m.start_index].z(), sim.truth.trajectory.p_world_m[0].z(), 0.01);
    EXPECT_GT(m.backswing_height_m, 0.25) << seed;
  }
}

TEST(TrainingScenario, ContainsEveryMotionType) {
  const SimulationSettings s = scenario_settings("training");
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Simulation sim = simulate(seed, s);
    EXPECT_GE(sim.plan.duration_s, 120.0);
    int steps = 0, jogs = 0, sprints = 0, kick_segments = 0, run_offs = 0;
    std::set<Approach> approaches;
    double longest_rest = 0.0, prev_end = 0.0;
    const Segment* prev = nullptr;
    for (const Segment& seg : sim.plan.segments) {
      longest_rest = std::max(longest_rest, seg.t0_s - prev_end);
      prev_end = seg.end_s();
      // A kick followed straight by a run, no rest between them.
      if (prev != nullptr && prev->kind == SegmentKind::Kick && seg.kind == SegmentKind::Run &&
          std::abs(seg.t0_s - prev->end_s()) < 1e-9)
        ++run_offs;
      prev = &seg;
      if (seg.kind == SegmentKind::Step) ++steps;
      if (seg.kind == SegmentKind::Kick) ++kick_segments;
      if (seg.kind != SegmentKind::Run) continue;
      double v = 0.0;
      for (const Stride& st : seg.run->strides) v += st.speed_mps / static_cast<double>(seg.run->strides.size());
      if (seg.run->end == RunEnd::Stop && v < 4.5) ++jogs;
      if (seg.run->end == RunEnd::Stop && v > 5.0) ++sprints;
    }
    for (const TrueKick& k : sim.kicks) approaches.insert(k.approach);
    EXPECT_GE(steps, 8) << seed;
    EXPECT_GE(jogs, 1) << seed;
    EXPECT_GE(sprints, 1) << seed;
    EXPECT_GE(longest_rest, 2.0) << seed;
    EXPECT_EQ(approaches.size(), 3u) << seed;
    EXPECT_GE(run_offs, 1) << seed;
    // Every kick segment is a true kick with its metrics; the strides are not.
    EXPECT_EQ(static_cast<int>(sim.kicks.size()), kick_segments);
    for (const TrueKick& k : sim.kicks) {
      EXPECT_GT(k.metrics.peak_speed_mps, 5.5) << seed;
      EXPECT_GT(k.end_index, k.start_index);
    }
  }
}

}  // namespace
}  // namespace kt::sim
