// calibrate() on simulated calibration recordings: still poses, round trip
// of known sensor errors within the targets of docs/calibration.md, apply/JSON round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/sensor/saturation.hpp"
#include "support/calib_test_util.hpp"

namespace kt::calib {
namespace {
using test::kG;
using test::kMg;

TEST(StillPoses, FindsEverySimulatedPose) {
  const SimulatedCalibration s = test::sim(3, 18);
  const StillPoseDetection d = detect_still_poses(s.recording);
  ASSERT_EQ(d.poses.size(), 18u);
  for (std::size_t i = 0; i < d.poses.size(); ++i) {
    EXPECT_GE(d.poses[i].start_s, s.pose_start_s[i] - 1e-9);
    EXPECT_LE(d.poses[i].start_s, s.pose_start_s[i] + 0.4);
    EXPECT_LE(d.poses[i].end_s, s.pose_end_s[i] + 1e-9);
    EXPECT_GE(d.poses[i].end_s, s.pose_end_s[i] - 0.4);
  }
}

TEST(StillPoses, NoPoseInContinuousMotion) {
  ImuRecording rec;
  rec.nominal_rate_hz = 100;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 0.01;
    rec.t_s.push_back(t);
    rec.accel_mps2.push_back(kG * Vec3(std::sin(t), std::cos(t), 0.1));
    rec.gyro_radps.push_back(Vec3(0, 0, 1.0));
  }
  EXPECT_TRUE(detect_still_poses(rec).poses.empty());
}

// Round trip: the simulator applies known errors (bias ±50 mg, scale ±2 %,
// misalignment ±1°, ICM-20649 noise and quantisation); calibrate recovers
// them within the targets of docs/calibration.md: bias 3 mg, scale 0.1 %, misalignment 0.1°.
class RoundTrip : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(RoundTrip, FullModelRecoversErrorsWithinTargets) {
  const SimulatedCalibration s = test::sim(GetParam(), 18);
  const Calibration c = calibrate(s.recording);
  EXPECT_EQ(c.poses_found, 18u);
  EXPECT_EQ(c.poses_used, 18u);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front().message;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c.accel.bias_mps2(i), s.truth.bias_mps2(i), 3.0 * kMg);
    EXPECT_NEAR(c.accel.scale(i), s.truth.scale(i), 1e-3);
    EXPECT_NEAR(c.accel.misalignment(i), s.truth.misalignment(i), 0.1 * kDegToRad);
    EXPECT_NEAR(c.gyro_bias_radps(i), s.errors.gyro_bias_radps(i), 0.02 * kDegToRad);
    // The stated uncertainty is consistent with the actual error (5 sigma).
    EXPECT_LT(std::abs(c.accel.bias_mps2(i) - s.truth.bias_mps2(i)), 5.0 * c.accel_bias_sigma_mps2(i) + 0.1 * kMg);
  }
  // Residual at the noise floor after, far above it before.
  EXPECT_LT(c.residual_rms_after_mps2, 2.0 * c.residual_noise_floor_mps2);
  EXPECT_GT(c.residual_rms_before_mps2, 20.0 * c.residual_noise_floor_mps2);
  EXPECT_LT(c.sample_residual_rms_after_mps2, 1.2 * c.sample_noise_mps2);
  EXPECT_EQ(c.accel_range_g, 30);
  EXPECT_EQ(c.gyro_range_dps, 4000);
}
INSTANTIATE_TEST_SUITE_P(Seeds, RoundTrip, ::testing::Values(1, 2, 3, 4, 5, 6));

/// What the gyro fit can recover: the correction into the corrected
/// accelerometer frame, M_g = Q^T D_w^-1 with D_a^-1 = Q (T K) (simulate_calibration.hpp).
Mat3 true_gyro_matrix(const SimulatedCalibration& s) {
  const Mat3 Q = s.errors.accel_matrix().inverse() * s.truth.matrix().inverse();
  return Q.transpose() * s.errors.gyro_matrix().inverse();
}

class GyroRoundTrip : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(GyroRoundTrip, TurnsBetweenPosesGiveTheGyroMatrix) {
  const SimulatedCalibration s = test::sim(GetParam(), 18);
  const Calibration c = calibrate(s.recording);
  ASSERT_TRUE(c.gyro_matrix_estimated);
  EXPECT_EQ(c.gyro_turns_used, 17u);
  const Mat3 truth = true_gyro_matrix(s);
  const Mat3 err = c.gyro_matrix - truth;
  // Errors up to ±2 % scale and ±1 deg misalignment; recovered to 0.1 % and 0.06 deg.
  EXPECT_GT((truth - Mat3::Identity()).cwiseAbs().maxCoeff(), 5e-3);
  EXPECT_LT(err.cwiseAbs().maxCoeff(), 1e-3) << "error\n" << err << "\ntruth\n" << truth;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(err(r, k)), 5.0 * c.gyro_matrix_sigma(r, k) + 1e-4);
  EXPECT_LT(c.gyro_residual_rms_after_rad, 0.1 * c.gyro_residual_rms_before_rad);
  // Applied, a turn integrates to the rotation between the poses' gravity directions.
  const ImuRecording fixed = apply_calibration(s.recording, c);
  EXPECT_LT((fixed.gyro_radps[s.recording.size() / 2] -
             c.gyro_matrix * (s.recording.gyro_radps[s.recording.size() / 2] - c.gyro_bias_radps))
                .norm(),
            1e-12);
}
INSTANTIATE_TEST_SUITE_P(Seeds, GyroRoundTrip, ::testing::Values(1, 2, 3));

TEST(GyroRoundTrip, BiasOnlyModelLeavesTheIdentity) {
  const SimulatedCalibration s = test::sim(2, 18);
  CalibrationSettings set;
  set.gyro_model = GyroModelKind::Bias;
  const Calibration c = calibrate(s.recording, set);
  EXPECT_FALSE(c.gyro_matrix_estimated);
  EXPECT_EQ(c.gyro_matrix, Mat3::Identity());
  EXPECT_TRUE(c.warnings.empty());
}

TEST(GyroRoundTrip, TooFewTurnsIsAWarning) {
  const SimulatedCalibration s = test::sim(22, 10);  // 9 turns
  CalibrationSettings set;
  set.gyro_fit.min_turns = 10;
  const Calibration c = calibrate(s.recording, set);
  EXPECT_FALSE(c.gyro_matrix_estimated);
  EXPECT_EQ(c.gyro_matrix, Mat3::Identity());
  EXPECT_TRUE(std::any_of(c.warnings.begin(), c.warnings.end(),
                          [](const Warning& w) { return w.code == "gyro_scale_not_estimated"; }));
}

TEST(RoundTrip, PaperModelLeavesMisalignmentResidual) {
  const SimulatedCalibration s = test::sim(7, 18);
  CalibrationSettings set;
  set.model = AccelModelKind::Paper;
  const Calibration c = calibrate(s.recording, set);
  EXPECT_EQ(c.model, "paper");
  EXPECT_LT(c.residual_rms_after_mps2, 0.5 * c.residual_rms_before_mps2);
  // The paper model has no misalignment: the residual stays above the noise,
  // and calibrate says so.
  const Calibration full = calibrate(s.recording);
  EXPECT_GT(c.residual_rms_after_mps2, 2.0 * full.residual_rms_after_mps2);
}

TEST(Apply, CorrectedStillReadingsHaveMagnitudeG) {
  const SimulatedCalibration s = test::sim(11, 18);
  const Calibration c = calibrate(s.recording);
  const ImuRecording fixed = apply_calibration(s.recording, c);
  ASSERT_EQ(fixed.size(), s.recording.size());
  for (const PoseReport& p : c.poses) {
    Vec3 mean = Vec3::Zero(), gm = Vec3::Zero();
    for (std::size_t k = p.pose.first_sample; k < p.pose.end_sample; ++k) {
      mean += fixed.accel_mps2[k];
      gm += fixed.gyro_radps[k];
    }
    mean /= static_cast<double>(p.pose.count());
    gm /= static_cast<double>(p.pose.count());
    EXPECT_NEAR(mean.norm(), kG, 1.0 * kMg);
    EXPECT_LT(gm.norm(), 0.05 * kDegToRad);
  }
  // Full scale: no larger than before, and within the bias + scale change.
  ASSERT_TRUE(fixed.accel_full_scale_mps2.has_value());
  EXPECT_LE(*fixed.accel_full_scale_mps2, *s.recording.accel_full_scale_mps2 * 1.03);
  EXPECT_GE(*fixed.accel_full_scale_mps2, *s.recording.accel_full_scale_mps2 * 0.96);
  EXPECT_TRUE(fixed.warnings.empty());
}

// A clipped axis no longer sits at one level once scale, cross-axis and bias
// are corrected: the raw recording's saturation mask must go along, so the
// methods see exactly the raw clipped samples (and nothing else).
TEST(Apply, SaturationMaskOfTheRawSensorGoesAlong) {
  ImuRecording rec;
  rec.source = "constructed";
  rec.accel_full_scale_mps2 = 30.0 * kG;
  rec.gyro_full_scale_radps = 4000.0 * kDegToRad;
  for (int k = 0; k < 200; ++k) {
    rec.t_s.push_back(0.01 * k);
    // a burst that clips y at +30 g around sample 100 while x swings to -10 g
    const double shape = std::exp(-0.5 * std::pow((k - 100) / 6.0, 2));
    rec.accel_mps2.push_back(Vec3(-10.0 * kG * shape, std::min(40.0 * kG * shape, *rec.accel_full_scale_mps2), kG));
    rec.gyro_radps.push_back(Vec3(0.1, -0.2, 0.05));
  }
  const std::vector<std::uint8_t> raw = detect_saturation(rec);
  const auto clipped = std::count(raw.begin(), raw.end(), 2);  // bit 1: accel y
  ASSERT_GE(clipped, 5);
  ASSERT_EQ(clipped, std::count_if(raw.begin(), raw.end(), [](std::uint8_t b) { return b != 0; }));
  Calibration c;
  c.accel.bias_mps2 = Vec3(0.3, -0.2, 0.4);
  c.accel.scale = Vec3(1.004, 0.997, 1.002);
  c.accel.misalignment = Vec3(0.015, -0.01, 0.02);
  const ImuRecording fixed = apply_calibration(rec, c);
  EXPECT_EQ(detect_saturation(fixed), raw);
  // Without the mask the corrected values are off the full scale: the cross-axis
  // term t_yx k_x a_x (-1.5 m/s^2 here) pulls y below it, so only the rail-touch
  // rule (within 3 % of the full scale, sensor/saturation.hpp) finds them, and
  // only while the correction stays that small; the mask makes it exact.
  ImuRecording values_only = fixed;
  values_only.saturated_mask.clear();
  const std::vector<std::uint8_t> from_values = detect_saturation(values_only);
  EXPECT_LE(std::count(from_values.begin(), from_values.end(), 2), clipped);
  values_only.accel_full_scale_mps2 = 60.0 * kG;  // a range the clip is far from: found by nothing
  const std::vector<std::uint8_t> far = detect_saturation(values_only);
  EXPECT_EQ(std::count(far.begin(), far.end(), 2), 0);
}

TEST(Json, RoundTripThroughFile) {
  const SimulatedCalibration s = test::sim(12, 14);
  const Calibration c = calibrate(s.recording);
  const std::string path = ::testing::TempDir() + "/kt_calib_roundtrip.json";
  write_calibration(c, path);
  const Calibration back = load_calibration(path);
  EXPECT_EQ(back.model, c.model);
  EXPECT_EQ(back.accel_range_g, c.accel_range_g);
  EXPECT_FALSE(back.temperature_c.has_value());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(back.accel.bias_mps2(i), c.accel.bias_mps2(i));
    EXPECT_DOUBLE_EQ(back.accel.scale(i), c.accel.scale(i));
    EXPECT_DOUBLE_EQ(back.accel.misalignment(i), c.accel.misalignment(i));
    EXPECT_DOUBLE_EQ(back.gyro_bias_radps(i), c.gyro_bias_radps(i));
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(back.gyro_matrix(i, k), c.gyro_matrix(i, k));
  }
  const nlohmann::json j = to_json(c);
  EXPECT_TRUE(j["temperature_c"].is_null());
  EXPECT_EQ(j["poses"].size(), c.poses_found);
  EXPECT_EQ(j["poses_used"], c.poses_used);
  std::filesystem::remove(path);
}

TEST(Json, BadFilesAreInputErrors) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THROW(load_calibration(dir + "/does-not-exist.json"), InputError);
  const std::string bad = dir + "/kt_calib_bad.json";
  { std::ofstream(bad) << "{ not json"; }
  EXPECT_THROW(load_calibration(bad), InputError);
  { std::ofstream(bad) << R"({"kicktrack_calibration": 1, "accel": {"bias_mps2": [0, 0]}})"; }
  try {
    load_calibration(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, bad);
    EXPECT_NE(std::string(e.what()).find("bias_mps2"), std::string::npos);
  }
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace kt::calib
