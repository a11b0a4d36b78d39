// Recordings whose gyro bias changes part-way (sensors restarted, recordings of
// different sensors joined end to end): the still-phase check must not lose the
// attitude for good (stationary/gravity_check.hpp, re-acquisition), or the filter
// runs without a zero-velocity update for the rest of the recording.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/motion/stationary/gravity_check.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "support/temp_dir.hpp"

namespace kt {
namespace {

constexpr double kG = 9.80665;

/// Truly still throughout (f = g e_z), with motion marked over [3, 4) s and [8, 9) s,
/// and a gyro bias of `step_radps` about x from t = 3 s on (a restarted sensor).
struct BiasStep {
  ImuRecording rec;
  std::vector<std::uint8_t> candidates;
};
BiasStep bias_step(double step_radps) {
  BiasStep c;
  const double rate_hz = 100.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k / rate_hz;
    c.rec.t_s.push_back(t);
    c.rec.gyro_radps.push_back(t >= 3.0 ? Vec3(step_radps, 0.0, 0.0) : Vec3::Zero());
    c.rec.accel_mps2.push_back(Vec3(0.0, 0.0, kG));
    const bool moving = (t >= 3.0 && t < 4.0) || (t >= 8.0 && t < 9.0);
    c.candidates.push_back(moving ? std::uint8_t{0} : std::uint8_t{kStill});
  }
  return c;
}

TEST(GravityCheckReacquire, ALongRestAfterAGyroBiasStepTakesTheAttitudeAgain) {
  const BiasStep c = bias_step(0.1);  // 5.7 deg/s: two ICM-20649s within their +-5 deg/s turn-on tolerance
  const GravityCheckResult r =
      gravity_check(c.rec, c.candidates, Quat::Identity(), Vec3::Zero(), kG, 0.6, 0.6, 2.33, GravityCheckSettings{});
  // The rest [4, 8) s fails against the drifted attitude but is long enough to re-acquire it
  // (bias = its rate); the rest after the next motion then passes the ordinary test.
  EXPECT_EQ(r.reacquired_runs, 1u);
  EXPECT_NEAR(r.first_reacquired_t_s, 4.0, 1e-9);
  EXPECT_EQ(r.rejected_runs, 0u);
  EXPECT_EQ(r.stationary, c.candidates);

  // Without re-acquisition every rest after the step fails, for good.
  GravityCheckSettings never;
  never.reacquire_min_still_s = 0.0;
  const GravityCheckResult old =
      gravity_check(c.rec, c.candidates, Quat::Identity(), Vec3::Zero(), kG, 0.6, 0.6, 2.33, never);
  EXPECT_EQ(old.rejected_runs, 2u);
  EXPECT_EQ(old.stationary[600], 0);
  EXPECT_EQ(old.stationary[950], 0);
}

TEST(GravityCheckReacquire, AShortRestIsNotEnoughToReacquire) {
  // A world-frame acceleration that SHOE cannot see stays rejected when the run is short
  // (the backswing-top case of the check): here 1 s, under reacquire_min_still_s.
  BiasStep c = bias_step(0.0);
  for (std::size_t k = 400; k < 500; ++k) c.rec.accel_mps2[k] = Vec3(0.0, kG * std::sin(0.5), kG * std::cos(0.5));
  for (std::size_t k = 400; k < 800; ++k) c.candidates[k] = k < 500 ? kStill : 0;
  const GravityCheckResult r =
      gravity_check(c.rec, c.candidates, Quat::Identity(), Vec3::Zero(), kG, 0.6, 0.6, 2.33, GravityCheckSettings{});
  EXPECT_EQ(r.reacquired_runs, 0u);
  EXPECT_EQ(r.rejected_runs, 1u);
  EXPECT_EQ(r.stationary[450], 0);
}

/// Simulated sessions (`simulate --scenario session`) of the sensors of `seeds`,
/// joined end to end in time, each turned so that its first rest has the first
/// one's tilt (so the joins are not a sensor that moved on the foot). Each has its
/// own turn-on biases: at every join the gyro bias jumps by up to ~10 deg/s.
struct Joined {
  ImuRecording rec;
  std::vector<sim::TrueKick> kicks;  ///< true kicks, times on the joined time line
};
Joined join_sessions(const std::vector<std::uint64_t>& seeds) {
  sim::SimulationSettings s = sim::scenario_settings("session");
  Joined out;
  Vec3 g_first = Vec3::Zero();
  double offset_s = 0.0;
  for (std::uint64_t seed : seeds) {
    const sim::Simulation simulation = sim::simulate(seed, s);
    const ImuRecording& part = simulation.recording;
    Vec3 g = Vec3::Zero();  // the first rest's specific force (the first 0.3 s are still)
    for (std::size_t i = 0; i < part.size() && part.t_s[i] - part.t_s.front() < 0.3; ++i) g += part.accel_mps2[i];
    if (out.rec.size() == 0) {
      g_first = g;
      out.rec.format = part.format;
      out.rec.nominal_rate_hz = part.nominal_rate_hz;
    }
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(g, g_first);
    const double shift_s = offset_s - part.t_s.front();
    for (std::size_t i = 0; i < part.size(); ++i) {
      out.rec.t_s.push_back(part.t_s[i] + shift_s);
      out.rec.accel_mps2.push_back(turn * part.accel_mps2[i]);
      out.rec.gyro_radps.push_back(turn * part.gyro_radps[i]);
    }
    for (sim::TrueKick k : simulation.kicks) {
      k.start_s += shift_s;
      k.end_s += shift_s;
      k.metrics.peak_speed_time_s += shift_s;
      out.kicks.push_back(k);
    }
    offset_s = out.rec.t_s.back() + 1.0 / part.nominal_rate_hz;
  }
  return out;
}

/// The joined recording through the x-io CSV reader, as a user would give it.
Analysis analyze_through_file(const ImuRecording& rec, const AnalyzeSettings& settings) {
  const auto dir = test::fresh_temp_dir("kt-joined-", "sessions", true);
  const std::string path = (dir / "joined.xio.csv").string();
  io::write_xio_csv(rec, path);
  return analyze(io::read_recording(path, io::ReadSettings{}), settings);
}

struct Score {
  int found = 0, missed = 0, beyond_limit = 0;
  double worst_peak_error = 0.0;  ///< relative, over the kicks found
};
Score score(const Analysis& a, const std::vector<sim::TrueKick>& truth) {
  Score s;
  for (const KickMetrics& k : a.kicks) s.beyond_limit += k.peak_speed_mps > 40.0;
  for (const sim::TrueKick& t : truth) {
    const KickMetrics* match = nullptr;
    for (const KickMetrics& k : a.kicks)
      if (std::abs(k.peak_speed_time_s - t.metrics.peak_speed_time_s) < 0.1) match = &k;
    if (!match) {
      ++s.missed;
      continue;
    }
    ++s.found;
    s.worst_peak_error = std::max(s.worst_peak_error, std::abs(match->peak_speed_mps / t.metrics.peak_speed_mps - 1.0));
  }
  return s;
}

TEST(JoinedSessions, EveryKickOfEverySensorIsMeasured) {
  const Joined joined = join_sessions({1, 2, 3, 4, 5, 6});
  AnalyzeSettings settings;
  const Analysis a = analyze_through_file(joined.rec, settings);
  const Score s = score(a, joined.kicks);
  EXPECT_EQ(s.beyond_limit, 0);
  EXPECT_EQ(s.missed, 0);
  EXPECT_EQ(a.kicks.size(), joined.kicks.size());
  // Each session alone: worst 1.2 %. Joined, the filter's slowly walking bias states lag each
  // sensor change (docs/method-smoothed.md section 2): worst 5.4 %.
  EXPECT_LT(s.worst_peak_error, 0.08);
  EXPECT_TRUE(std::any_of(a.warnings.begin(), a.warnings.end(),
                          [](const Warning& w) { return w.code == "attitude_reacquired"; }));

  // The failure this guards against: never re-acquired, the check loses the attitude at a join
  // and the filter runs on without zero-velocity updates (kicks lost, or read at 1,000 m/s).
  settings.method.smoothed.gravity_check.reacquire_min_still_s = 0.0;
  const Score old = score(analyze_through_file(joined.rec, settings), joined.kicks);
  EXPECT_GT(old.missed, 5);
}

}  // namespace
}  // namespace kt
