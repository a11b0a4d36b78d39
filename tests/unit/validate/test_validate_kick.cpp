// The whole validation chain on an analytic kick: synthetic Tracker exports
// of a known path, an "IMU" analysis of the same path in another frame and on
// another clock; the chain must recover the offsets, the heading and report
// near-zero errors (validate_kick.hpp).
#include <gtest/gtest.h>

#include <numbers>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/tracker_export.hpp"
#include "kicktrack/validate/validate_kick.hpp"
#include "support/kick_fixture.hpp"

namespace kt::validate {
namespace {

using test::KickShape;

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

struct Chain {
  VideoExport exported;
  VideoTrajectory video;
  io::AnalysisDir imu;
};

Chain make_chain(const VideoExportSettings& vs, double imu_yaw_rad, double imu_rate_hz = 500.0,
                 const TwoViewSettings& views = {}) {
  const KickShape k;
  Chain c;
  c.exported = export_views(test::kick_truth(k, 1000.0), vs);
  c.imu = test::imu_analysis(test::kick_truth(k, imu_rate_hz), k, imu_yaw_rad);
  c.video = merge_views(parse_tracker_export(c.exported.side_text, "side.txt"),
                        parse_tracker_export(c.exported.front_text, "front.txt"), views);
  return c;
}

TEST(ValidateKick, NoiseFreeRecoversOffsetHeadingAndAgrees) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  const double yaw = 1.1;
  const Chain c = make_chain(vs, yaw);
  EXPECT_NEAR(c.video.front_minus_side_s, vs.front_minus_side_s, 1e-4);
  const KickValidation r = validate_kick(c.imu, c.video, {});
  EXPECT_NEAR(r.time_offset_s, vs.clock_offset_s, 2e-4);  // 1/20 of a frame at 240 fps
  EXPECT_GT(r.speed_correlation, 0.999);
  EXPECT_NEAR(wrap(r.space.heading_rad - (c.exported.heading_rad - yaw)), 0.0, 2e-3);
  EXPECT_LT(r.position_rmse_m, 0.003);
  EXPECT_LT(r.velocity_rmse_mps, 0.06);
  EXPECT_LT(std::abs(r.peak_speed_error_pct), 1.0);
  EXPECT_LT(std::abs(r.backswing_height_error_pct), 1.0);
  EXPECT_LT(std::abs(r.path_length_error_pct), 0.5);
  EXPECT_GT(r.imu.peak_speed_mps, 4.0);
  EXPECT_GT(r.imu.backswing_height_m, 0.2);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(std::abs(r.bland_altman[a].bias), 0.003) << a;
    EXPECT_LT(r.bland_altman[a].loa_upper - r.bland_altman[a].loa_lower, 0.01) << a;
  }
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_NEAR(r.kick_direction_video.x(), 1.0, 0.05);
}

TEST(ValidateKick, TrackingNoiseStaysWithinDocumentedBounds) {
  VideoExportSettings vs;  // 3 mm noise, 240 fps
  const Chain c = make_chain(vs, -2.0, 1000.0);
  const KickValidation r = validate_kick(c.imu, c.video, {});
  EXPECT_NEAR(r.time_offset_s, vs.clock_offset_s, 1e-3);
  EXPECT_LT(r.position_rmse_m, 0.006);
  EXPECT_LT(r.velocity_rmse_mps, 0.15);
  EXPECT_LT(std::abs(r.peak_speed_error_pct), 2.0);
  EXPECT_LT(r.common_axis_rms_difference_m, 0.01);
}

TEST(ValidateKick, MotionStartAndFixedAlignment) {
  VideoExportSettings vs;
  vs.noise_m = 0.001;
  const Chain c = make_chain(vs, 0.3);
  ValidationSettings s;
  s.time_alignment = TimeAlignment::motion_start;
  const KickValidation r = validate_kick(c.imu, c.video, s);
  EXPECT_NEAR(r.time_offset_s, vs.clock_offset_s, 3.0 / 240.0);  // the filter shifts the crossing a little
  s.time_alignment = TimeAlignment::fixed;
  s.fixed_offset_s = vs.clock_offset_s;
  const KickValidation f = validate_kick(c.imu, c.video, s);
  EXPECT_DOUBLE_EQ(f.time_offset_s, vs.clock_offset_s);
  EXPECT_LT(f.position_rmse_m, 0.004);
  // A fixed offset under which the video does not cover the kick is an error naming the side file.
  s.fixed_offset_s = 50.0;
  try {
    validate_kick(c.imu, c.video, s);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "side.txt");
  }
}

TEST(ValidateKick, LeastSquaresOriginZeroesTheBias) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  Chain c = make_chain(vs, 0.5);
  // An IMU that drifts: a constant velocity error during the motion.
  const KickShape k;
  c.imu = test::imu_analysis(test::kick_truth(k, 500.0), k, 0.5, Vec3(0.05, 0.0, 0.02));
  ValidationSettings s;
  const KickValidation rest = validate_kick(c.imu, c.video, s);
  EXPECT_GT(std::abs(rest.bland_altman[2].bias), 0.005);
  s.origin = OriginAlignment::least_squares;
  const KickValidation ls = validate_kick(c.imu, c.video, s);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(ls.bland_altman[a].bias, 0.0, 1e-9) << a;
  EXPECT_LT(ls.position_rmse_m, rest.position_rmse_m);
}

TEST(ValidateKick, WrongSignOfAViewIsFlagged) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  TwoViewSettings views;
  views.front = parse_view_mapping("-y,+z");  // the file was made with +y
  const Chain c = make_chain(vs, 0.0, 500.0, views);
  const KickValidation r = validate_kick(c.imu, c.video, {});
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.front().code, "video_axes_mirrored");
}

TEST(ValidateKick, BadInput) {
  VideoExportSettings vs;
  const Chain c = make_chain(vs, 0.0);
  ValidationSettings s;
  s.kick_index = 3;
  EXPECT_THROW(validate_kick(c.imu, c.video, s), InputError);
  io::AnalysisDir none = c.imu;
  none.kicks.clear();
  EXPECT_THROW(validate_kick(none, c.video, {}), InputError);
  s = {};
  s.video_cutoff_hz = 200.0;  // above the 240 fps Nyquist margin
  EXPECT_THROW(validate_kick(c.imu, c.video, s), InputError);
  // A video of another motion: a kick twice as slow and half as long does not correlate well enough.
  KickShape other;
  other.motion_s = 0.5;
  other.reach_m = -1.0;
  io::AnalysisDir imu2 = test::imu_analysis(test::kick_truth(other, 500.0), other, 0.0);
  s = {};
  s.min_correlation = 0.99;
  EXPECT_THROW(validate_kick(imu2, c.video, s), InputError);
}

double imu_peak_time(const io::AnalysisDir& imu) {
  double t_peak = 0.0, v_peak = 0.0;
  for (std::size_t i = 0; i < imu.trajectory.size(); ++i)
    if (imu.trajectory.v_world_mps[i].norm() > v_peak) {
      v_peak = imu.trajectory.v_world_mps[i].norm();
      t_peak = imu.trajectory.t_s[i];
    }
  return t_peak;
}

void cut_video(VideoTrajectory& v, double after_s) {
  while (v.t_s.back() > after_s) {
    v.t_s.pop_back();
    v.p_video_m.pop_back();
  }
}

TEST(ValidateKick, VideoEndingBeforeTheKickEndIsAWarning) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  Chain c = make_chain(vs, 0.7);
  const double t_peak = imu_peak_time(c.imu);
  ASSERT_LT(t_peak + 0.15, c.imu.kicks[0].end_s - 0.1);
  ValidationSettings s;
  s.fit_after_peak_s = 0.05;
  // The video ends 0.15 s after the peak speed: after the fit window, before the kick's end.
  cut_video(c.video, t_peak + 0.15 + vs.clock_offset_s);
  const KickValidation r = validate_kick(c.imu, c.video, s);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_EQ(r.warnings.front().code, "video_ends_before_kick_end");
  EXPECT_NEAR(r.compared_until_s, t_peak + 0.15, 0.01);
  EXPECT_NEAR(r.time_offset_s, vs.clock_offset_s, 2e-4);
  EXPECT_LT(r.position_rmse_m, 0.003);
  // A video ending inside the fit window is an error, not an offset at the edge of the search.
  cut_video(c.video, t_peak - 0.1 + vs.clock_offset_s);
  // (Here the best match inside the range is a wrong one with r = 0.84: the default min_correlation 0.9 rejects it.)
  EXPECT_THROW(validate_kick(c.imu, c.video, s), InputError);
}

TEST(ValidateKick, FitWindowResistsDriftAfterThePeak) {
  // An IMU whose position drifts sideways only after the peak speed (as a
  // method whose velocity does not return to zero): fitting the heading on the
  // whole kick turns the frame towards the drift, start-to-peak does not.
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  const double yaw = 0.4;
  Chain c = make_chain(vs, yaw);
  const double t_peak = imu_peak_time(c.imu);
  const Vec3 drift_mps = rot_z(yaw) * Vec3(0.0, 1.5, 0.0);
  for (std::size_t i = 0; i < c.imu.trajectory.size(); ++i) {
    const double dt = c.imu.trajectory.t_s[i] - (t_peak + 0.3);
    if (dt > 0) c.imu.trajectory.p_world_m[i] += drift_mps * dt;
  }
  const double truth = c.exported.heading_rad - yaw;
  ValidationSettings s;
  const KickValidation peak = validate_kick(c.imu, c.video, s);
  s.fit_window = FitWindow::whole_kick;
  const KickValidation whole = validate_kick(c.imu, c.video, s);
  EXPECT_NEAR(wrap(peak.space.heading_rad - truth), 0.0, 2e-3);
  EXPECT_GT(std::abs(wrap(whole.space.heading_rad - truth)), 0.02);
  EXPECT_NEAR(peak.fit_end_s, t_peak + 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(whole.fit_end_s, whole.kick_end_s);
}

TEST(ValidateKick, SummaryOfASet) {
  std::vector<KickValidation> kicks;
  for (int i = 0; i < 3; ++i) {
    VideoExportSettings vs;
    vs.seed = 10 + i;
    vs.clock_offset_s = 0.2 + 0.1 * i;
    const Chain c = make_chain(vs, 0.4 * i);
    kicks.push_back(validate_kick(c.imu, c.video, {}));
  }
  const SetSummary s = summarize(kicks);
  EXPECT_EQ(s.kicks, 3u);
  ASSERT_TRUE(s.position_loa.has_value());
  ASSERT_TRUE(s.peak_speed_ba.has_value());
  EXPECT_NEAR(s.path_length_imu_m, kicks[0].imu.path_length_m, 1e-9);  // same path every time
  for (int a = 0; a < 3; ++a) {
    const RepeatedMeasuresLoa& l = (*s.position_loa)[a];
    EXPECT_LT(l.loa_upper - l.loa_lower, 0.03) << a;
    EXPECT_GE(l.sd_total, l.sd_within - 1e-12);
  }
}

}  // namespace
}  // namespace kt::validate
