// The smoothed method on the shared real recordings, default settings, no
// per-file tuning: closed-loop end errors and gaitmap stride lengths against
// motion capture (bench/real/real_data.hpp), with asserted bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "kicktrack/motion/method.hpp"
#include "support/pyshoe_vicon.hpp"
#include "support/real_data.hpp"

namespace kt {
namespace {

const std::string kRoot = KICKTRACK_SHARED_DATA;

double closure(const ImuRecording& rec) {
  return real::closure_error_m(reconstruct_smoothed(rec, SmoothedSettings{}).trajectory);
}

// Regression bounds at the measured closure plus ~20-40 % (docs/method-smoothed.md
// section 8: short_walk 0.082 m, long_walk 0.237 m, openshoe 0.419 m; x-io's own
// method: 0.082 / 0.421 m, OpenShoe's: 0.64 m).
// The closures of these loops are dominated by heading error, which no
// zero-velocity update observes; they move by +-0.1-0.3 m with any change that
// touches the heading (docs/method-smoothed.md, "Known limits"), so gaitmap's
// motion capture, not the closures, judges the heading.
TEST(SmoothedReal, XioShortWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "short_walk")), 0.11); }
TEST(SmoothedReal, XioLongWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "long_walk")), 0.3); }
TEST(SmoothedReal, OpenShoeFigureEightCloses) { EXPECT_LT(closure(real::read_openshoe(kRoot)), 0.5); }

// gaitmap's whole walk against motion capture (real::compare_track): the
// heading of the sensor against the foot's heel -> toe, and the track after
// the best horizontal rigid fit. Measured 4.4 / 4.0 deg rms and 0.18 / 0.22 m
// (left / right); --method paper's plain gyro integration 3.6 / 5.0 deg; the
// method before the ZARU gate 24 / 31 deg and 2.3 / 2.2 m.
TEST(SmoothedReal, GaitmapHeadingFollowsMocap) {
  const auto mocap = real::read_gaitmap_mocap(kRoot);
  for (bool left : {true, false}) {
    const Reconstruction r = reconstruct_smoothed(real::read_gaitmap(kRoot, left), SmoothedSettings{});
    const real::TrackErrors e = real::compare_track(r.trajectory, mocap, left);
    ASSERT_GT(e.rows, 3000u);
    EXPECT_LT(e.heading_rms_rad, 7.0 * M_PI / 180.0) << (left ? "left" : "right");
    EXPECT_LT(e.horizontal_rmse_m, 0.4) << (left ? "left" : "right");
  }
}

// The adaptive velocity noise warns when it had to raise the noise by more
// than 2x in sigma: gaitmap's left NilsPod (3.5x), not the x-io walk (1x).
TEST(SmoothedReal, NoiseModelWarningOnlyWhereTheModelIsWrong) {
  auto warned = [](const ImuRecording& rec) {
    const Reconstruction r = reconstruct_smoothed(rec, SmoothedSettings{});
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [](const Warning& w) { return w.code == "noise_model_inflated"; });
  };
  EXPECT_TRUE(warned(real::read_gaitmap(kRoot, true)));
  EXPECT_FALSE(warned(real::read_xio(kRoot, "short_walk")));
}

TEST(SmoothedReal, GaitmapStrideLengthMatchesMocap) {
  const auto mocap = real::read_gaitmap_mocap(kRoot);
  const auto strides = real::read_gaitmap_strides(kRoot);
  real::StrideErrors e;
  for (bool left : {true, false}) {
    const Reconstruction r = reconstruct_smoothed(real::read_gaitmap(kRoot, left), SmoothedSettings{});
    real::compare_strides(r.trajectory, mocap, strides, left, e);
  }
  ASSERT_GE(e.length_error_m.size(), 50u);
  // -0.006 m measured; zero-velocity updates that ignore the foot's roll about its
  // contact shorten every stride (-0.016 m).
  EXPECT_LT(std::abs(real::mean(e.length_error_m)), 0.012);
  EXPECT_LT(real::stddev(e.length_error_m), 0.05);
  EXPECT_LT(std::abs(real::mean(e.clearance_error_m)), 0.05);
}

}  // namespace
}  // namespace kt

namespace kt {
namespace {

// pyshoe-vicon (data/real/pyshoe-vicon): walking, a fast walk and runs at
// 200 Hz against Vicon, default settings, scored as PyShoe scores it (mean
// horizontal error after the best 2D rigid fit, bench/real/pyshoe_vicon.hpp).
// Bounds at the measured error plus ~40 % (bench_real prints the table); the
// runs need the running-stance detection (without it 2.0-9.1 m).
TEST(SmoothedReal, PyshoeViconWalksAndRunsFollowVicon) {
  const std::map<std::string, double> bound_m = {{"2017-12-15-17-59-19", 0.08}, {"2017-12-15-17-59-50", 0.17},
                                                 {"2017-12-15-18-00-13", 0.05}, {"2017-12-15-18-00-40", 0.17},
                                                 {"2017-12-15-18-01-18", 0.10}, {"2017-12-15-18-01-51", 0.16},
                                                 {"2017-12-15-18-02-28", 0.17}, {"2017-12-15-18-03-05", 0.14},
                                                 {"2018-02-09-11-29-43", 0.11}, {"2018-02-09-11-32-01", 0.045}};
  double sum = 0.0;
  for (const real::PyshoeTrial& t : real::pyshoe_trials()) {
    const Reconstruction r = reconstruct_smoothed(real::read_pyshoe(kRoot, t.name), SmoothedSettings{});
    const double err =
        real::aligned_mean_horizontal_error_m(r.trajectory.p_world_m, real::read_pyshoe_truth(kRoot, t.name).vicon_m);
    EXPECT_LT(err, bound_m.at(t.name)) << t.name << " (" << t.motion << ")";
    sum += err;
  }
  // The target: at most 0.09 m over the trials (0.083 m measured; zero-velocity
  // updates that ignore the rolling of the foot about its contact: 0.099 m).
  EXPECT_LT(sum / static_cast<double>(real::pyshoe_trials().size()), 0.09);
}

}  // namespace
}  // namespace kt
