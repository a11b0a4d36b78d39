// The sensor checks judge |accel| where the foot is still: a recording that is mostly
// running (median |accel| over all samples 3-4 g) is a foot IMU's, a unit slip is not.
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/recording_checks.hpp"
#include "kicktrack/io/sensor_checks.hpp"

namespace kt::io {
namespace {

constexpr double kG = 9.80665;

/// 10 s at 100 Hz: a quarter still at 1 g, the rest a run whose samples read 4 g and
/// turn at 6 rad/s. Values scaled by accel_scale (1: m/s^2; 1/g: the same data in g).
ImuRecording mostly_running(double accel_scale) {
  ImuRecording rec;
  rec.source = "run.csv";
  rec.nominal_rate_hz = 100.0;
  for (int k = 0; k < 1000; ++k) {
    const bool still = k % 4 == 0;
    rec.t_s.push_back(k * 0.01);
    const double a = (still ? 1.0 : 4.0) * kG * accel_scale;
    const double phase = 0.1 * k;
    rec.accel_mps2.push_back(Vec3(a * std::cos(phase), a * std::sin(phase), 0.0));
    rec.gyro_radps.push_back(still ? Vec3(0.001 * std::sin(phase), 0.0, 0.0) : Vec3(0.0, 6.0, 0.0));
  }
  return rec;
}

TEST(RestGravity, AMostlyRunningRecordingReadsOneGAtItsStillestSamples) {
  ImuRecording rec = mostly_running(1.0);
  EXPECT_NEAR(detail::median_accel_norm(rec), kG, 1e-9);
  EXPECT_NO_THROW(check_sensor_alive(rec));
}

TEST(RestGravity, TheSameRunWithTheUnitSlippedIsRefused) {
  ImuRecording rec = mostly_running(kG);  // m/s^2 values taken for g: 9.8 "g" at rest
  try {
    check_sensor_alive(rec);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("median |accel| is 9.81 g"), std::string::npos) << e.what();
  }
}

TEST(RestGravity, WithoutAGyroscopeEverySampleCounts) {
  ImuRecording rec = mostly_running(1.0);
  rec.gyro_radps.clear();
  EXPECT_NEAR(detail::median_accel_norm(rec), 4.0 * kG, 1e-9);
}

}  // namespace
}  // namespace kt::io
