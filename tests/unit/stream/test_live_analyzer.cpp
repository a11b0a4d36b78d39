// The live analyzer against the batch analysis on the same samples.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include "kicktrack/pipeline/segments.hpp"
#include "stream_support.hpp"

namespace kt::test {
namespace {

using stream::Interruption;
using stream::LiveAnalyzer;
using stream::LiveSettings;

/// Kicks of `live` matched to `batch` in order; every batch kick found, every metric within 2 % (docs/live.md:
/// peak speed and path length agree within 1 %, the backswing height within 2 %).
void expect_same_kicks(const std::vector<KickMetrics>& live, const std::vector<KickMetrics>& batch,
                       const std::string& what) {
  ASSERT_EQ(live.size(), batch.size()) << what;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_NEAR(live[i].peak_speed_mps, batch[i].peak_speed_mps, 0.01 * batch[i].peak_speed_mps) << what;
    EXPECT_NEAR(live[i].path_length_m, batch[i].path_length_m, 0.01 * batch[i].path_length_m) << what;
    EXPECT_LT(worst_relative_difference(live[i], batch[i]), 0.02)
        << what << " kick " << i + 1 << ": live " << live[i].peak_speed_mps << " m/s, " << live[i].backswing_height_m
        << " m; batch " << batch[i].peak_speed_mps << " m/s, " << batch[i].backswing_height_m << " m";
  }
}

TEST(LiveAnalyzer, GivesTheBatchKicksOfSimulatedSessions) {
  for (const std::uint64_t seed : {11u, 12u, 13u}) {
    const ImuRecording rec = simulated("session", seed);
    const Analysis batch = analyze(rec, AnalyzeSettings{});
    ASSERT_GE(batch.kicks.size(), 3u);
    LiveAnalyzer live(format_of(rec), LiveSettings{}, "sim");
    const auto events = feed(live, rec);
    expect_same_kicks(complete_kicks(events), batch.kicks, "session seed " + std::to_string(seed));
    EXPECT_EQ(live.stats().incomplete, 0u);
    // each kick is confirmed still_confirm_s after its end (not at the end of the stream)
    for (const auto& e : events) {
      if (e.complete) {
        EXPECT_NEAR(e.confirmed_at_s, e.kick.end_s + LiveSettings{}.still_confirm_s, 0.06);
      }
    }
  }
}

TEST(LiveAnalyzer, KicksAreConfirmedWithinAnAnalysisIntervalOfTheStillPhase) {
  const ImuRecording rec = simulated("paper", 21);
  LiveAnalyzer live(format_of(rec), LiveSettings{}, "sim");
  std::vector<stream::LiveEvent> events;
  double t_event = 0.0;
  for (std::size_t i = 0; i < rec.size() && events.empty(); ++i) {
    io::LineSample s;
    s.t_s = rec.t_s[i];
    s.accel_mps2 = rec.accel_mps2[i];
    s.gyro_radps = rec.gyro_radps[i];
    events = live.push(s);
    t_event = s.t_s;
  }
  ASSERT_EQ(events.size(), 1u);
  const double confirm_at = events[0].kick.end_s + LiveSettings{}.still_confirm_s;
  EXPECT_GE(t_event, confirm_at - 1e-9);
  EXPECT_LE(t_event, confirm_at + LiveSettings{}.analysis_interval_s + 0.011);
}

/// The recording with every time stamp from `from_s` on shifted by `shift_s`.
ImuRecording with_gap(ImuRecording rec, double from_s, double shift_s) {
  for (double& t : rec.t_s)
    if (t >= from_s) t += shift_s;
  return rec;
}

TEST(LiveAnalyzer, ATimeGapMidKickReportsItIncompleteAndRestarts) {
  const ImuRecording base = simulated("session", 12);
  const Analysis before = analyze(base, AnalyzeSettings{});
  ASSERT_GE(before.kicks.size(), 3u);
  const KickMetrics& cut = before.kicks[1];
  const ImuRecording rec = with_gap(base, cut.peak_speed_time_s, 2.0);
  LiveAnalyzer live(format_of(rec), LiveSettings{}, "sim");
  const auto events = feed(live, rec);
  std::size_t gaps = 0;
  for (const auto& e : events)
    if (!e.complete) {
      EXPECT_EQ(e.why, Interruption::TimeGap);
      EXPECT_LT(e.start_s, cut.peak_speed_time_s);
      EXPECT_GT(e.last_s, cut.start_s);
      ++gaps;
    }
  EXPECT_EQ(gaps, 1u);
  EXPECT_EQ(live.stats().restarts, 2u);  // the gap and the end of the stream
  // the kicks of the batch analysis without the gap, less the cut one (later ones 2 s later): after the
  // gap the analysis starts again at the next still phase
  std::vector<KickMetrics> expected;
  for (std::size_t i = 0; i < before.kicks.size(); ++i) {
    if (i == 1) continue;
    KickMetrics k = before.kicks[i];
    if (i > 1)
      for (double* t : {&k.start_s, &k.end_s, &k.peak_speed_time_s, &k.backswing_top_time_s}) *t += 2.0;
    expected.push_back(k);
  }
  expect_same_kicks(complete_kicks(events), expected, "gap");
}

TEST(LiveAnalyzer, AStopMidKickReportsItIncomplete) {
  const ImuRecording rec = simulated("paper", 21);
  const Analysis batch = analyze(rec, AnalyzeSettings{});
  ASSERT_EQ(batch.kicks.size(), 1u);
  LiveAnalyzer live(format_of(rec), LiveSettings{}, "sim");
  std::vector<stream::LiveEvent> events;
  for (std::size_t i = 0; i < rec.size() && rec.t_s[i] < batch.kicks[0].peak_speed_time_s; ++i) {
    io::LineSample s{rec.t_s[i], rec.accel_mps2[i], rec.gyro_radps[i]};
    for (const auto& e : live.push(s)) events.push_back(e);
  }
  EXPECT_TRUE(events.empty());
  const auto last = live.restart(Interruption::Stopped);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_FALSE(last[0].complete);
  EXPECT_EQ(last[0].why, Interruption::Stopped);
  EXPECT_NEAR(last[0].start_s, batch.kicks[0].start_s, 0.05);
}

TEST(LiveAnalyzer, MemoryStaysBoundedOnALongStream) {
  // 20 simulated kicks back to back (~4 min at 100 Hz): the window never holds more than one motion and its context
  LiveSettings settings;
  LiveAnalyzer live(format_of(simulated("paper", 30)), settings, "sim");
  double offset_s = 0.0;
  std::size_t kicks = 0;
  for (std::uint64_t seed = 30; seed < 50; ++seed) {
    const ImuRecording rec = simulated("paper", seed);
    for (std::size_t i = 0; i < rec.size(); ++i) {
      io::LineSample s{rec.t_s[i] + offset_s, rec.accel_mps2[i], rec.gyro_radps[i]};
      kicks += complete_kicks(live.push(s)).size();
    }
    offset_s += rec.t_s.back() + 0.01;
  }
  EXPECT_GE(kicks, 18u);
  EXPECT_EQ(live.stats().incomplete, 0u);
  const double longest_kick_s = 4.0;  // the paper scenario's rest-to-rest kicks last 1.2-2.2 s
  EXPECT_LT(static_cast<double>(live.stats().peak_window_samples),
            (settings.context_still_s + longest_kick_s + settings.still_confirm_s + 1.0) * 100.0);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  EXPECT_LT(ru.ru_maxrss, 256 * 1024) << "peak RSS " << ru.ru_maxrss << " kB";
}

}  // namespace
}  // namespace kt::test
