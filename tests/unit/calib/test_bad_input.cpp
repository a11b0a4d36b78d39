// Each bad input of a calibration recording: a clear error, or a warning that the fit is not
// to be trusted, never a silently bad calibration.
#include <gtest/gtest.h>

#include <algorithm>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "support/calib_test_util.hpp"

namespace kt::calib {
namespace {
using test::kG;
using test::kMg;

bool has_warning(const Calibration& c, const std::string& code) {
  return std::any_of(c.warnings.begin(), c.warnings.end(), [&](const Warning& w) { return w.code == code; });
}

void expect_within_targets(const Calibration& c, const SimulatedCalibration& s) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.accel.bias_mps2(i), s.truth.bias_mps2(i), 3.0 * kMg);
    EXPECT_NEAR(c.accel.scale(i), s.truth.scale(i), 1e-3);
    EXPECT_NEAR(c.accel.misalignment(i), s.truth.misalignment(i), 0.1 * kDegToRad);
  }
}

/// Sample range of simulated pose i.
std::pair<std::size_t, std::size_t> pose_samples(const SimulatedCalibration& s, std::size_t i) {
  const double rate = s.recording.nominal_rate_hz;
  return {static_cast<std::size_t>(std::lround(s.pose_start_s[i] * rate)),
          static_cast<std::size_t>(std::lround(s.pose_end_s[i] * rate)) + 1};
}

TEST(BadInput, EightPosesIsAnError) {
  const SimulatedCalibration s = test::sim(21, 8);
  try {
    calibrate(s.recording);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 9"), std::string::npos) << e.what();
  }
}

TEST(BadInput, TenPosesIsAWarning) {
  const SimulatedCalibration s = test::sim(22, 10);
  const Calibration c = calibrate(s.recording);
  EXPECT_EQ(c.poses_used, 10u);
  EXPECT_TRUE(has_warning(c, "few_poses"));
}

TEST(BadInput, PosesInOnePlaneIsAnError) {
  CalibrationSimSettings set;
  set.seed = 23;
  for (int i = 0; i < 14; ++i) set.up_sensor.emplace_back(std::cos(i * 0.45), std::sin(i * 0.45), 0.02 * (i % 3 - 1));
  const SimulatedCalibration s = simulate_calibration(set);
  try {
    calibrate(s.recording);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("near one plane"), std::string::npos) << e.what();
  }
}

TEST(BadInput, PosesInOneHemisphereWarn) {
  CalibrationSimSettings set;
  set.seed = 24;
  for (const Vec3& d : fibonacci_sphere(30))
    if (d.z() > 0.1) set.up_sensor.push_back(d);
  const SimulatedCalibration s = simulate_calibration(set);
  const Calibration c = calibrate(s.recording);
  EXPECT_TRUE(has_warning(c, "empty_hemisphere") || has_warning(c, "poor_coverage"));
}

TEST(BadInput, SlowRotationInsideAPoseIsRejected) {
  SimulatedCalibration s = test::sim(25, 18);
  // Pose 5 turns slowly (1.5 deg/s about an axis normal to gravity): the
  // windowed detector takes it for stillness, the pose checks must not.
  const auto [first, end] = pose_samples(s, 5);
  const Vec3 up = s.recording.accel_mps2[first].normalized();
  const Vec3 axis = up.unitOrthogonal();
  const double rate = 1.5 * kDegToRad;
  for (std::size_t k = first; k < end; ++k) {
    const double th = rate * (s.recording.t_s[k] - s.recording.t_s[first]);
    s.recording.accel_mps2[k] = Eigen::AngleAxisd(-th, axis) * s.recording.accel_mps2[k];
    s.recording.gyro_radps[k] += rate * axis;
  }
  const Calibration c = calibrate(s.recording);
  EXPECT_EQ(c.poses_found, 18u);
  EXPECT_EQ(c.poses_used, 17u);
  EXPECT_TRUE(has_warning(c, "pose_moving") || has_warning(c, "pose_rotating"));
  expect_within_targets(c, s);
}

TEST(BadInput, SlowSwayInsideAPoseIsRejected) {
  SimulatedCalibration s = test::sim(30, 18);
  // Pose 9 sways (the hand holding it): 15 mg at 0.3 Hz along a horizontal
  // axis, no rotation. The 0.25 s window sees less than its noise floor
  // allows, the whole-pose deviation does not.
  const auto [first, end] = pose_samples(s, 9);
  const Vec3 dir = s.recording.accel_mps2[first].normalized().unitOrthogonal();
  for (std::size_t k = first; k < end; ++k)
    s.recording.accel_mps2[k] += 15.0 * kMg * std::sin(2.0 * 3.141592653589793 * 0.3 * s.recording.t_s[k]) * dir;
  const Calibration c = calibrate(s.recording);
  EXPECT_EQ(c.poses_found, 18u);
  EXPECT_EQ(c.poses_used, 17u);
  EXPECT_TRUE(has_warning(c, "pose_moving"));
  expect_within_targets(c, s);
}

TEST(BadInput, DisturbedPoseIsAResidualOutlier) {
  SimulatedCalibration s = test::sim(26, 18);
  // A steady extra 15 mg along one axis (the support accelerating) in pose 7:
  // invisible to variance checks, caught by the residual.
  const auto [first, end] = pose_samples(s, 7);
  const Vec3 up = s.recording.accel_mps2[first].normalized();
  for (std::size_t k = first; k < end; ++k) s.recording.accel_mps2[k] += 15.0 * kMg * up;
  const Calibration c = calibrate(s.recording);
  EXPECT_EQ(c.poses_used, 17u);
  EXPECT_TRUE(has_warning(c, "pose_outlier"));
  expect_within_targets(c, s);
}

TEST(BadInput, SaturatedPoseIsRejected) {
  SimulatedCalibration s = test::sim(27, 18);
  const auto [first, end] = pose_samples(s, 3);
  for (std::size_t k = first; k < end; ++k) s.recording.accel_mps2[k].x() = *s.recording.accel_full_scale_mps2;
  const Calibration c = calibrate(s.recording);
  EXPECT_TRUE(has_warning(c, "pose_saturated"));
  EXPECT_EQ(c.poses_used, 17u);
  expect_within_targets(c, s);
}

TEST(BadInput, WrongAccelUnitIsAnError) {
  SimulatedCalibration s = test::sim(28, 18);
  for (Vec3& a : s.recording.accel_mps2) a /= kG;  // read as g but labelled m/s^2
  s.recording.accel_full_scale_mps2.reset();
  try {
    calibrate(s.recording);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not_gravity"), std::string::npos) << e.what();
  }
}

TEST(BadInput, CalibrationForAnotherRangeIsAnError) {
  const SimulatedCalibration s = test::sim(29, 12);
  const Calibration c = calibrate(s.recording);
  ASSERT_EQ(c.accel_range_g, 30);
  ImuRecording hex = s.recording;
  hex.format = "icm20649-hex";
  io::ReadSettings rs;
  rs.accel_range_g = 16;
  EXPECT_THROW(check_compatible(c, hex, rs), InputError);
  rs.accel_range_g = 30;
  rs.gyro_range_dps = 2000;
  EXPECT_THROW(check_compatible(c, hex, rs), InputError);
  rs.gyro_range_dps = 4000;
  EXPECT_NO_THROW(check_compatible(c, hex, rs));
  // Range unknown on one side (e.g. CSV input): applied with a warning.
  ImuRecording csv = s.recording;
  csv.format = "xio-csv";
  csv.accel_full_scale_mps2.reset();
  csv.gyro_full_scale_radps.reset();
  EXPECT_NO_THROW(check_compatible(c, csv, io::ReadSettings{}));
  const ImuRecording fixed = apply_calibration(csv, c);
  ASSERT_FALSE(fixed.warnings.empty());
  EXPECT_EQ(fixed.warnings.back().code, "calibration_range_unknown");
}

TEST(BadInput, BadSettingsAreInputErrors) {
  CalibrationSettings s;
  s.min_poses = 3;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.still.window_s = 0.0;
  EXPECT_THROW(s.validate(), InputError);
  EXPECT_THROW(parse_accel_model("ellipsoid"), InputError);
}

}  // namespace
}  // namespace kt::calib
