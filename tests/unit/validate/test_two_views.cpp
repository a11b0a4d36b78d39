// Two Tracker views merged into 3D, and clock offsets recovered to sub-frame
// accuracy (two_views.hpp, time_align.hpp, signal.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/signal.hpp"
#include "kicktrack/validate/time_align.hpp"
#include "kicktrack/validate/tracker_export.hpp"
#include "kicktrack/validate/two_views.hpp"
#include "support/kick_fixture.hpp"

namespace kt::validate {
namespace {

TEST(TimeAlign, RecoversAKnownOffsetToSubFrame) {
  // a: a speed-like bump sampled at 1 kHz; b: the same bump on a clock 0.012345 s ahead, at 240 fps.
  const auto bump = [](double t) {
    return std::exp(-std::pow((t - 1.0) / 0.08, 2)) + 0.3 * std::exp(-std::pow((t - 0.7) / 0.1, 2));
  };
  const double tau = 0.012345;
  std::vector<double> ta, a, tb, b;
  for (int i = 0; i <= 2000; ++i) {
    ta.push_back(i / 1000.0);
    a.push_back(bump(ta.back()));
  }
  for (int k = 0; k <= 600; ++k) {
    tb.push_back(k / 240.0);
    b.push_back(bump(tb.back() - tau));
  }
  OffsetSearch s;
  s.tau_min_s = -0.5;
  s.tau_max_s = 0.5;
  s.step_s = 0.5 / 240.0;
  s.min_overlap = 1000;
  const auto e = estimate_offset(ta, a, tb, b, s);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->offset_s, tau, 0.02 / 240.0);  // 1/50 of a frame
  EXPECT_GT(e->correlation, 0.9999);
  // A scale difference does not move the peak (Pearson correlation).
  for (double& v : b) v *= 1.3;
  EXPECT_NEAR(estimate_offset(ta, a, tb, b, s)->offset_s, tau, 0.02 / 240.0);
}

TEST(TimeAlign, FirstCrossingInterpolates) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3}, y{0.0, 0.2, 0.6, 1.0};
  EXPECT_NEAR(*first_crossing(t, y, 0.4, 0.0), 0.15, 1e-12);
  EXPECT_FALSE(first_crossing(t, y, 2.0, 0.0).has_value());
}

TEST(Signal, LowpassKeepsLinesAndRemovesNoise) {
  std::vector<double> line, noisy;
  for (int k = 0; k < 200; ++k) line.push_back(0.3 + 0.01 * k);
  const auto f = lowpass_zero_phase(line, 240.0, 12.0);
  for (std::size_t k = 0; k < line.size(); ++k) EXPECT_NEAR(f[k], line[k], 1e-9) << k;
  // A 12 Hz sine is at -3 dB after the two passes (Winter's correction); 2 Hz passes, 60 Hz is gone.
  const auto gain = [](double f_hz) {
    std::vector<double> y;
    for (int k = 0; k < 2400; ++k) y.push_back(std::sin(2 * std::numbers::pi * f_hz * k / 240.0));
    const auto out = lowpass_zero_phase(y, 240.0, 12.0);
    double s = 0, so = 0;
    for (int k = 600; k < 1800; ++k) {
      s += y[k] * y[k];
      so += out[k] * out[k];
    }
    return std::sqrt(so / s);
  };
  EXPECT_NEAR(gain(12.0), std::sqrt(0.5), 0.02);
  EXPECT_GT(gain(2.0), 0.995);
  EXPECT_LT(gain(60.0), 0.01);
}

TEST(Signal, FrameStepFromSevenDigitTimes) {
  // 240 fps times as Tracker writes them (7 significant digits), frames 50-59 not marked.
  std::vector<double> t;
  for (int k = 0; k < 600; ++k)
    if (k < 50 || k >= 60) t.push_back(std::stod(java_scientific(0.4321 + k / 240.0)));
  EXPECT_NEAR(1.0 / frame_step_s(t), 240.0, 1e-4);
  EXPECT_GT(std::abs(1.0 / median_step_s(t) - 240.0), 1e-3);  // why the median alone is not enough
}

TEST(Signal, CentralDifferencesOfAParabolaAreExact) {
  std::vector<double> t;
  std::vector<Vec3> p;
  for (int k = 0; k < 10; ++k) {
    t.push_back(0.01 * k);
    p.emplace_back(t.back() * t.back(), 2.0 * t.back(), 1.0);
  }
  const auto v = differentiate(t, p);
  for (int k = 1; k < 9; ++k) {
    EXPECT_NEAR(v[k].x(), 2.0 * t[k], 1e-12);
    EXPECT_NEAR(v[k].y(), 2.0, 1e-12);
    EXPECT_NEAR(v[k].z(), 0.0, 1e-12);
  }
}

struct Views {
  VideoExport e;
  TrackerTrack side, front;
};

Views views_of(const VideoExportSettings& vs) {
  Views v;
  v.e = export_views(test::kick_truth({}, 1000.0), vs);
  v.side = parse_tracker_export(v.e.side_text, "side.txt");
  v.front = parse_tracker_export(v.e.front_text, "front.txt");
  return v;
}

TEST(TwoViews, MergeRecoversThePathInTheVideoFrame) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  vs.front_minus_side_s = -0.0271;
  const Views v = views_of(vs);
  const VideoTrajectory m = merge_views(v.side, v.front, {});
  EXPECT_NEAR(m.front_minus_side_s, vs.front_minus_side_s, 1e-4);
  EXPECT_NEAR(m.rate_hz, 240.0, 1e-3);
  EXPECT_LT(m.common_axis_rms_difference_m, 5e-4);
  // Origins: the side view sees z - side_origin.z, the front z - front_origin.z.
  EXPECT_NEAR(m.front_minus_side_common_m, vs.side_origin_m.z() - vs.front_origin_m.z(), 1e-4);
  const Mat3 R = rot_z(v.e.heading_rad);
  const Vec3 origin(vs.side_origin_m.x(), vs.front_origin_m.y(), vs.side_origin_m.z());
  double worst = 0.0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Vec3 truth = R * test::kick_position({}, m.t_s[k] - vs.clock_offset_s) - origin;
    worst = std::max(worst, (m.p_video_m[k] - truth).norm());
  }
  EXPECT_LT(worst, 2e-3);  // linear interpolation of the front view between frames
}

TEST(TwoViews, AxisMappingOptions) {
  // The front camera behind the kicker (image x -> kicker's right) and the side
  // camera on the other side (image x -> backward): merge with the same mappings.
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  vs.side = parse_view_mapping("-x,+z");
  vs.front = parse_view_mapping("-y,+z");
  const Views v = views_of(vs);
  TwoViewSettings s;
  s.side = vs.side;
  s.front = vs.front;
  const VideoTrajectory m = merge_views(v.side, v.front, s);
  const Mat3 R = rot_z(v.e.heading_rad);
  const Vec3 origin(vs.side_origin_m.x(), vs.front_origin_m.y(), vs.side_origin_m.z());
  for (std::size_t k = 0; k < m.size(); k += 17) {
    const Vec3 truth = R * test::kick_position({}, m.t_s[k] - vs.clock_offset_s) - origin;
    EXPECT_LT((m.p_video_m[k] - truth).norm(), 2e-3) << k;
  }
  EXPECT_EQ(to_string(s.front), "-y,+z");
  EXPECT_THROW(parse_view_mapping("x,z"), InputError);
  EXPECT_THROW(parse_view_mapping("+x"), InputError);
  s.front = parse_view_mapping("+x,+z");  // both views see x and z: y is missing
  EXPECT_THROW(s.validate(), InputError);
}

TEST(TwoViews, FixedSyncUsesTheGivenOffset) {
  VideoExportSettings vs;
  vs.noise_m = 0.0;
  vs.front_minus_side_s = 0.0;
  const Views v = views_of(vs);
  TwoViewSettings s;
  s.sync = ViewSync::fixed;
  const VideoTrajectory m = merge_views(v.side, v.front, s);
  EXPECT_EQ(m.front_minus_side_s, 0.0);
  EXPECT_LT(m.common_axis_rms_difference_m, 1e-5);
}

TEST(TwoViews, InconsistentHeightsTooFewFramesAndGapsAreErrors) {
  VideoExportSettings vs;
  Views v = views_of(vs);
  TrackerTrack bad = v.front;
  for (double& y : bad.y_m) y *= 1.5;  // a wrong calibration of the front view
  try {
    merge_views(v.side, bad, {});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "front.txt");
    EXPECT_NE(std::string(e.what()).find("disagree"), std::string::npos) << e.what();
  }
  TrackerTrack few = v.side;
  few.t_s.resize(10);
  few.x_m.resize(10);
  few.y_m.resize(10);
  few.line.resize(10);
  EXPECT_THROW(merge_views(few, v.front, {}), InputError);
  // 30 unmarked frames (0.125 s) in the side view: an error naming the line after the gap.
  TrackerTrack gap = v.side;
  for (auto* vec : {&gap.t_s, &gap.x_m, &gap.y_m}) vec->erase(vec->begin() + 100, vec->begin() + 130);
  gap.line.erase(gap.line.begin() + 100, gap.line.begin() + 130);
  try {
    merge_views(gap, v.front, {});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line.value_or(0), v.side.line[130]);
  }
  // Views that never overlap in time.
  TrackerTrack late = v.front;
  for (double& t : late.t_s) t += 100.0;
  TwoViewSettings fixed;
  fixed.sync = ViewSync::fixed;
  EXPECT_THROW(merge_views(v.side, late, fixed), InputError);
}

TEST(TrackerExport, JavaScientificFormat) {
  EXPECT_EQ(java_scientific(0.0), "0.000000E0");
  EXPECT_EQ(java_scientific(0.012345678), "1.234568E-2");
  EXPECT_EQ(java_scientific(-5.0), "-5.000000E0");
  EXPECT_EQ(java_scientific(9.9999999), "1.000000E1");
  EXPECT_EQ(java_scientific(123.5, true), "1,235000E2");
}

TEST(TrackerExport, DecimalCommaSemicolonRoundTrip) {
  VideoExportSettings vs;
  vs.delimiter = Delimiter::semicolon;
  vs.decimal_comma = true;
  vs.scale_to_m = 0.01;  // the file in cm
  const VideoExport e = export_views(test::kick_truth({}, 1000.0), vs);
  EXPECT_NE(e.side_text.find(";"), std::string::npos);
  TrackerReadSettings rs;
  rs.scale_to_m = 0.01;
  const TrackerTrack t = parse_tracker_export(e.side_text, "side.txt", rs);
  EXPECT_EQ(t.size(), e.side_frames);
  EXPECT_NEAR(t.t_s[1] - t.t_s[0], 1.0 / 240.0, 1e-6);
  EXPECT_LT(std::abs(t.y_m.front() + vs.side_origin_m.z()), 0.02);  // foot at rest near z = 0
}

}  // namespace
}  // namespace kt::validate
