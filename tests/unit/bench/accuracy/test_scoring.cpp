// The accuracy benchmark's scoring (bench/accuracy/scoring.hpp, summary.hpp)
// against known answers: the truth scored as a method is perfect; a trajectory
// turned about the vertical is aligned back; a constant offset after the start
// gives that RMSE; a missed kick counts 100 %; percentiles by type 7.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "scoring.hpp"
#include "summary.hpp"

namespace kt::bench {
namespace {

Analysis truth_as_analysis(const sim::Simulation& sim) {
  Analysis a;
  a.reconstruction = sim.truth;
  for (const sim::TrueKick& k : sim.kicks) a.kicks.push_back(k.metrics);
  return a;
}

TEST(BenchScoring, TheTruthScoresPerfectly) {
  const sim::Simulation sim = sim::simulate(21, sim::scenario_settings("session"));
  const RecordingScore s = score_recording(sim, truth_as_analysis(sim));
  ASSERT_EQ(s.kicks.size(), sim.kicks.size());
  EXPECT_EQ(s.false_detections, 0);
  for (const KickScore& k : s.kicks) {
    EXPECT_EQ(k.detections, 1);
    EXPECT_NEAR(*k.position_rmse_m, 0.0, 1e-12);
    EXPECT_NEAR(*k.velocity_rmse_mps, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(*k.peak_speed_mps, k.true_peak_speed_mps);
  }
  const Row r = summarise("truth", false, {s});
  EXPECT_DOUBLE_EQ(r.detected_once_share, 1.0);
  EXPECT_NEAR(r.peak_rel_error.p95, 0.0, 1e-15);
}

TEST(BenchScoring, HeadingIsAlignedAndAnOffsetIsItsRmse) {
  const sim::Simulation sim = sim::simulate(5, sim::scenario_settings("paper"));
  Analysis a = truth_as_analysis(sim);
  const double psi = 0.7;  // the method's heading differs by 0.7 rad
  const Mat3 R = Eigen::AngleAxisd(-psi, Vec3::UnitZ()).toRotationMatrix();
  const sim::TrueKick& k = sim.kicks[0];
  for (std::size_t i = 0; i < a.reconstruction.trajectory.size(); ++i) {
    Vec3& p = a.reconstruction.trajectory.p_world_m[i];
    p = R * p + Vec3(3.0, -2.0, 1.0);  // any origin: the kick start is the reference
    a.reconstruction.trajectory.v_world_mps[i] = R * a.reconstruction.trajectory.v_world_mps[i];
    if (i > k.start_index) p.z() += 0.05;  // 5 cm too high after the start
  }
  const KickScore s = score_recording(sim, a).kicks[0];
  EXPECT_NEAR(*s.heading_deg, psi * 180.0 / std::numbers::pi, 1e-6);
  const double n = static_cast<double>(k.end_index - k.start_index + 1);
  EXPECT_NEAR(*s.position_rmse_m, 0.05 * std::sqrt((n - 1.0) / n), 1e-9);
  EXPECT_NEAR(*s.velocity_rmse_mps, 0.0, 1e-9);
}

TEST(BenchScoring, MissedKicksCountAsHundredPercentAndSplitsAreCounted) {
  const sim::Simulation sim = sim::simulate(7, sim::scenario_settings("paper"));
  Analysis none = truth_as_analysis(sim);
  none.kicks.clear();
  Analysis twice = truth_as_analysis(sim);
  KickMetrics half = twice.kicks[0];
  half.peak_speed_mps *= 0.5;
  twice.kicks.push_back(half);  // a second, slower detection of the same kick
  KickMetrics stray = twice.kicks[0];
  stray.peak_speed_time_s = 0.5;  // during the lead stillness: belongs to no true kick
  twice.kicks.push_back(stray);
  const RecordingScore missed = score_recording(sim, none), split = score_recording(sim, twice);
  EXPECT_EQ(missed.kicks[0].detections, 0);
  EXPECT_TRUE(missed.kicks[0].position_rmse_m.has_value());  // trajectory errors need no detection
  EXPECT_EQ(split.kicks[0].detections, 2);
  EXPECT_DOUBLE_EQ(*split.kicks[0].peak_speed_mps, sim.kicks[0].metrics.peak_speed_mps);  // the fastest one
  EXPECT_EQ(split.false_detections, 1);
  const Row r = summarise("m", false, {missed, split});
  EXPECT_EQ(r.missed, 1u);
  EXPECT_EQ(r.detected_more, 1u);
  EXPECT_DOUBLE_EQ(r.detected_once_share, 0.0);
  EXPECT_DOUBLE_EQ(r.peak_rel_error.max, 1.0);
  EXPECT_DOUBLE_EQ(r.peak_rel_error.median, 0.5);  // {0, 1}
}

// Known answer for the sigma check: errors of +1 and -3 sigma on peak speed
// (rms z = sqrt(5), one of two within 2 sigma) and of exactly 0.5 sigma on the height.
TEST(BenchScoring, SigmaCheckIsTheRmsOfErrorOverSigma) {
  const sim::Simulation sim = sim::simulate(7, sim::scenario_settings("paper"));
  std::vector<RecordingScore> recs;
  for (const double z : {1.0, -3.0}) {
    Analysis a = truth_as_analysis(sim);
    KickMetrics& k = a.kicks[0];
    k.peak_speed_sigma_mps = 0.1;
    k.peak_speed_mps += z * 0.1;
    k.backswing_height_sigma_m = 0.02;
    k.backswing_height_m += 0.5 * 0.02;
    recs.push_back(score_recording(sim, a));
  }
  const Row r = summarise("m", false, recs);
  EXPECT_EQ(r.sigma_kicks, 2u);
  EXPECT_NEAR(r.peak_z_rms, std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(r.backswing_z_rms, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(r.peak_within_2sigma, 0.5);
  EXPECT_DOUBLE_EQ(r.backswing_within_2sigma, 1.0);
  // a method without sigmas is not in the check
  EXPECT_EQ(summarise("m", false, {score_recording(sim, truth_as_analysis(sim))}).sigma_kicks, 0u);
}

TEST(BenchScoring, PercentilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(percentile({1.0, 2.0, 3.0, 4.0, 5.0}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(percentile({2.0, 4.0}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(stats_of({5.0, 1.0, 3.0}).median, 3.0);
}

}  // namespace
}  // namespace kt::bench
