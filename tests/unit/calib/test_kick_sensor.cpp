// A calibration recording made with the sensor of a simulated kick
// (calibration_settings_for): calibrating it and applying the result to the
// kick recording gives the true specific force, up to the rotation that no
// still-pose calibration can see, to the calibration's accuracy.
#include <gtest/gtest.h>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/calib/simulate_calibration.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "support/calib_test_util.hpp"

namespace kt::calib {
namespace {
using test::kMg;

TEST(KickSensor, SimErrorsConvertExactly) {
  sim::Rng rng(5);
  const sim::SensorErrors e = sim::draw_sensor_errors(sim::SensorErrorRanges{}, rng);
  const SensorErrorsTruth t = errors_from_sim(e);
  EXPECT_LT((t.accel_matrix() - e.accel_matrix).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((t.gyro_matrix() - e.gyro_matrix).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(t.accel_misalignment_rad.diagonal(), Vec3::Zero());
  const sim::SensorErrors back = errors_to_sim(t);
  EXPECT_LT((back.accel_matrix - e.accel_matrix).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(back.accel_bias_mps2, e.accel_bias_mps2);
  EXPECT_EQ(back.gyro_bias_radps, e.gyro_bias_radps);
}

TEST(KickSensor, CalibrationOfTheKickSensorRecoversTheSpecificForce) {
  const sim::Simulation kick = sim::simulate(41, sim::scenario_settings("paper"));
  const SimulatedCalibration cs = simulate_calibration(calibration_settings_for(kick.settings.sensor, kick.errors, 41));
  EXPECT_EQ(cs.errors.accel_bias_mps2, kick.errors.accel_bias_mps2);
  const Calibration c = calibrate(cs.recording);
  ASSERT_EQ(c.poses_used, 18u);
  const ImuRecording fixed = apply_calibration(kick.recording, c);
  const ImuRecording raw_true = sim::remove_sensor_errors(kick.recording, kick.errors);  // f + noise, exactly
  // a_c = L^ (a - b^) and f = D^-1 (a - b) = Q L (a - b) (equivalent_accel_model),
  // so a_c = Q^T f up to the calibration's error; Q = D^-1 (T K)^-1.
  const Mat3 Q = kick.errors.accel_matrix.inverse() * cs.truth.matrix().inverse();
  EXPECT_LT((Q.transpose() * Q - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  double worst_fixed = 0.0, worst_raw = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    const Vec3 f_c = Q.transpose() * raw_true.accel_mps2[k];
    const double tol = 3.0 * kMg + 1e-3 * f_c.norm();
    worst_fixed = std::max(worst_fixed, (fixed.accel_mps2[k] - f_c).norm() / tol);
    worst_raw = std::max(worst_raw, (kick.recording.accel_mps2[k] - f_c).norm() / tol);
    peak = std::max(peak, f_c.norm());
  }
  EXPECT_LT(worst_fixed, 1.0);
  EXPECT_GT(worst_raw, 3.0);        // without calibration the errors are far larger
  EXPECT_GT(peak, 5.0 * test::kG);  // a real kick, not only still samples
  // Gyro: the bias is removed (scale and misalignment are not estimated).
  EXPECT_LT((c.gyro_bias_radps - kick.errors.gyro_bias_radps).cwiseAbs().maxCoeff(), 0.02 * kDegToRad);
}

TEST(KickSensor, IdealKickSensorGivesAnIdentityCalibration) {
  sim::SimulationSettings s = sim::scenario_settings("paper");
  s.sensor.ideal = true;
  const SimulatedCalibration cs = simulate_calibration(calibration_settings_for(s.sensor, sim::SensorErrors{}, 3));
  const Calibration c = calibrate(cs.recording);
  EXPECT_LT(c.accel.bias_mps2.norm(), 1e-9);
  EXPECT_LT((c.accel.scale - Vec3::Ones()).norm(), 1e-9);
  EXPECT_LT(c.accel.misalignment.norm(), 1e-9);
  EXPECT_LT(c.gyro_bias_radps.norm(), 1e-9);
}

}  // namespace
}  // namespace kt::calib
