// The smoothed method on the shared real recordings, default settings, no
// per-file tuning: closed-loop end errors and gaitmap stride lengths against
// motion capture (bench/real/real_data.hpp), with asserted bounds.
#include <gtest/gtest.h>

#include "kicktrack/motion/method.hpp"
#include "real_data.hpp"

namespace kt {
namespace {

const std::string kRoot = KICKTRACK_SHARED_DATA;

double closure(const ImuRecording& rec) { return real::closure_error_m(reconstruct_smoothed(rec, SmoothedSettings{}).trajectory); }

// Regression bounds at the measured closure plus ~20-40 %. The issue-4 targets
// (short_walk <= 0.04 m, long_walk <= 0.2 m) are NOT met yet: measured
// 0.051 m and 0.321 m (openshoe 0.141 m) with a 0.02 s covariance step (0.045 /
// 0.366 / 0.143 m at 0.01 s) with gravity tied to the accelerometer
// bias and relative noise 0.0015; 0.115 / 0.594 / 0.206 m before that, 0.283 /
// 0.717 m before the level-ground update (docs/method-smoothed.md, "Known limits").
TEST(SmoothedReal, XioShortWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "short_walk")), 0.08); }
TEST(SmoothedReal, XioLongWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "long_walk")), 0.45); }
TEST(SmoothedReal, OpenShoeFigureEightCloses) { EXPECT_LT(closure(real::read_openshoe(kRoot)), 0.2); }

TEST(SmoothedReal, GaitmapStrideLengthMatchesMocap) {
  const auto mocap = real::read_gaitmap_mocap(kRoot);
  const auto strides = real::read_gaitmap_strides(kRoot);
  real::StrideErrors e;
  for (bool left : {true, false}) {
    const Reconstruction r = reconstruct_smoothed(real::read_gaitmap(kRoot, left), SmoothedSettings{});
    real::compare_strides(r.trajectory, mocap, strides, left, e);
  }
  ASSERT_GE(e.length_error_m.size(), 50u);
  EXPECT_LT(std::abs(real::mean(e.length_error_m)), 0.05);
  EXPECT_LT(real::stddev(e.length_error_m), 0.05);
  EXPECT_LT(std::abs(real::mean(e.clearance_error_m)), 0.05);
}

}  // namespace
}  // namespace kt
