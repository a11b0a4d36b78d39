// Each reader on the real recordings in data/real (SOURCE.md of each
// folder gives the counts, rates and units checked here).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {
namespace {

const std::string kData = KICKTRACK_SHARED_DATA;

bool has_warning(const ImuRecording& rec, const std::string& code) {
  return std::any_of(rec.warnings.begin(), rec.warnings.end(), [&](const Warning& w) { return w.code == code; });
}

/// Mean |specific force| over the first `seconds` (each recording starts still).
double still_gravity_mps2(const ImuRecording& rec, double seconds) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < rec.size() && rec.t_s[i] - rec.t_s[0] < seconds; ++i, ++n)
    sum += rec.accel_mps2[i].norm();
  return sum / static_cast<double>(n);
}

// The recordings are part of the repository: a missing one is a failure.
// ASSERT returns from the function it is in: a macro, so that it ends the test itself.
#define REQUIRE_DATA(path) ASSERT_TRUE(std::filesystem::exists(path)) << "real recording missing: " << (path)

TEST(RealFiles, XioGaitTrackingShortWalk) {
  const std::string path = kData + "/xio-gait-tracking/short_walk.csv";
  REQUIRE_DATA(path);
  const ImuRecording rec = read_recording(path, {});
  EXPECT_EQ(rec.format, "xio-csv");
  EXPECT_EQ(rec.size(), 16539u);
  EXPECT_NEAR(rec.t_s.back(), 41.6, 0.05);
  EXPECT_NEAR(rec.nominal_rate_hz, 1.0 / 0.00251, 2.0);  // SOURCE.md: median dt 2.51 ms
  EXPECT_TRUE(has_warning(rec, "repeated_timestamps"));  // ~1.2 % of rows
  EXPECT_TRUE(has_warning(rec, "time_gap"));             // gaps of 2-3 samples
  EXPECT_NEAR(still_gravity_mps2(rec, 0.5), kStandardGravity_mps2, 0.2);
  EXPECT_FALSE(rec.accel_full_scale_mps2.has_value());
}

TEST(RealFiles, XioGaitTrackingLongWalk) {
  const std::string path = kData + "/xio-gait-tracking/long_walk.csv";
  REQUIRE_DATA(path);
  const ImuRecording rec = read_recording(path, {});
  EXPECT_EQ(rec.size(), 28132u);
  EXPECT_NEAR(rec.t_s.back(), 70.7, 0.05);
  EXPECT_NEAR(still_gravity_mps2(rec, 0.5), kStandardGravity_mps2, 0.2);
  // peak |gyro| 629 deg/s (SOURCE.md): deg/s converted to rad/s once
  double peak = 0.0;
  for (const Vec3& w : rec.gyro_radps) peak = std::max(peak, w.norm());
  EXPECT_NEAR(peak * kRadToDeg, 629.0, 10.0);
}

TEST(RealFiles, XioFusionWithMagnetometerColumns) {
  const std::string path = kData + "/xio-fusion/sensor_data.csv";
  REQUIRE_DATA(path);
  const ImuRecording rec = read_recording(path, {});
  EXPECT_EQ(rec.format, "xio-csv");
  EXPECT_EQ(rec.size(), 13514u);
  EXPECT_NEAR(rec.t_s.back(), 135.3, 0.05);
  EXPECT_NEAR(rec.nominal_rate_hz, 100.0, 1.5);
  EXPECT_NEAR(still_gravity_mps2(rec, 0.5), kStandardGravity_mps2, 0.2);
}

TEST(RealFiles, OpenShoeHeaderlessSi) {
  const std::string path = kData + "/openshoe/OpenShoeDataSet.txt";
  REQUIRE_DATA(path);
  ReadSettings s;
  s.rate_hz = 820.0;
  const ImuRecording rec = read_recording(path, s);
  EXPECT_EQ(rec.format, "csv");
  EXPECT_EQ(rec.size(), 51055u);
  EXPECT_DOUBLE_EQ(rec.nominal_rate_hz, 820.0);
  EXPECT_NEAR(rec.t_s.back(), 51054.0 / 820.0, 1e-9);
  EXPECT_NEAR(still_gravity_mps2(rec, 0.5), 9.8, 0.2);     // "+9.77 m/s^2 at rest"
  EXPECT_NEAR(rec.accel_mps2[0].z(), 9.86250782, 1e-12);   // m/s^2 inferred, not scaled
  EXPECT_NEAR(rec.gyro_radps[0].z(), -0.02443448, 1e-12);  // rad/s inferred
  EXPECT_TRUE(has_warning(rec, "inferred_unit"));
  // the same with the units given: no inference warning
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Radps;
  EXPECT_FALSE(has_warning(read_recording(path, s), "inferred_unit"));
}

TEST(RealFiles, GaitmapLeftFootWithTwoHeaderRows) {
  const std::string path = kData + "/gaitmap/example_data/imu_sample.csv";
  REQUIRE_DATA(path);
  ReadSettings s;
  s.rate_hz = 204.8;
  s.columns = "-,ax,-,ay,-,az,-,gx,-,gy,-,gz,-";
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Dps;
  const ImuRecording rec = read_recording(path, s);
  EXPECT_EQ(rec.size(), 7928u);
  EXPECT_NEAR(rec.t_s.back(), 38.7, 0.01);
  EXPECT_NEAR(rec.accel_mps2[0].x(), 0.8808107066241624, 1e-12);  // left acc_x
  EXPECT_NEAR(rec.accel_mps2[0].z(), 9.408650477990726, 1e-12);   // left acc_z
  EXPECT_NEAR(rec.gyro_radps[0].x(), -0.11240170597252427 * kDegToRad, 1e-15);
  EXPECT_NEAR(still_gravity_mps2(rec, 0.3), 9.8, 0.3);
  // the units inferred agree with SOURCE.md (m/s^2, deg/s)
  s.accel_unit = AccelUnit::Auto;
  s.gyro_unit = GyroUnit::Auto;
  const ImuRecording inferred = read_recording(path, s);
  EXPECT_NEAR(inferred.accel_mps2[0].z(), 9.408650477990726, 1e-12);
  EXPECT_NEAR(inferred.gyro_radps[0].x(), -0.11240170597252427 * kDegToRad, 1e-15);
  // the right foot through its own columns
  s.columns = "-,-,ax,-,ay,-,az,-,gx,-,gy,-,gz";
  EXPECT_NEAR(read_recording(path, s).accel_mps2[0].x(), 0.3115525903932168, 1e-12);
}

TEST(RealFiles, GaitmapDefaultColumnsWarnAboutTheIndexColumn) {
  const std::string path = kData + "/gaitmap/example_data/imu_sample.csv";
  REQUIRE_DATA(path);
  // Without --columns, 13 columns read as t,ax,...: the sample index is taken
  // for a time in s, and the 1 Hz rate is flagged.
  const ImuRecording rec = read_recording(path, {});
  EXPECT_TRUE(has_warning(rec, "low_rate"));
}

}  // namespace
}  // namespace kt::io
