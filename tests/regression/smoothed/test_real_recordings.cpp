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

// Regression bounds at the measured closure plus ~20-40 % (the openshoe one at
// its issue-4 target). Measured with the gyro error-matrix states and 0.1 s
// still blocks (session 4): short_walk 0.121 m (target 0.04: NOT met),
// long_walk 0.094 m (target 0.2), openshoe 0.267 m (target 0.3); 0.129 /
// 0.050 / 0.243 m with 0.02 s still blocks, 0.051 / 0.321 / 0.141 m without the
// matrix states.
// The closures of these loops are dominated by heading error, which no
// zero-velocity update observes; they move by +-0.1-0.3 m with any change that
// touches the heading (docs/method-smoothed.md, "Known limits").
TEST(SmoothedReal, XioShortWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "short_walk")), 0.16); }
TEST(SmoothedReal, XioLongWalkCloses) { EXPECT_LT(closure(real::read_xio(kRoot, "long_walk")), 0.12); }
TEST(SmoothedReal, OpenShoeFigureEightCloses) { EXPECT_LT(closure(real::read_openshoe(kRoot)), 0.3); }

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
