// The generic table reader: separators, decimal comma, headers, comments,
// time units, column choice, unit inference, and the time warnings.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {
namespace {

std::size_t count_warnings(const ImuRecording& rec, const std::string& code) {
  return static_cast<std::size_t>(
      std::count_if(rec.warnings.begin(), rec.warnings.end(), [&](const Warning& w) { return w.code == code; }));
}

ReadSettings si_at(double rate_hz) {
  ReadSettings s;
  s.rate_hz = rate_hz;
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Radps;
  return s;
}

void expect_sample(const ImuRecording& rec, std::size_t i, double az, double gz) {
  ASSERT_GT(rec.size(), i);
  EXPECT_NEAR(rec.accel_mps2[i].x(), 0.25, 1e-12);
  EXPECT_NEAR(rec.accel_mps2[i].y(), -0.5, 1e-12);
  EXPECT_NEAR(rec.accel_mps2[i].z(), az, 1e-12);
  EXPECT_NEAR(rec.gyro_radps[i].x(), 0.01, 1e-12);
  EXPECT_NEAR(rec.gyro_radps[i].z(), gz, 1e-12);
}

TEST(CsvDialects, SeparatorsAndDecimalComma) {
  const ReadSettings s = si_at(100.0);
  const char* texts[] = {
      "0.25,-0.5,9.75,0.01,0.02,-0.03\n0.25,-0.5,9.8,0.01,0.02,0.03\n",                // comma
      "0.25, -0.5, 9.75, 0.01, 0.02, -0.03\r\n0.25, -0.5, 9.8, 0.01, 0.02, 0.03\r\n",  // comma + blank, CRLF
      "0,25;-0,5;9,75;0,01;0,02;-0,03\n0,25;-0,5;9,8;0,01;0,02;0,03\n",                // semicolon, decimal comma
      "0.25\t-0.5\t9.75\t0.01\t0.02\t-0.03\n0.25\t-0.5\t9.8\t0.01\t0.02\t0.03\n",      // tab
      "0,25\t-0,5\t9,75\t0,01\t0,02\t-0,03\n0,25\t-0,5\t9,8\t0,01\t0,02\t0,03\n",      // tab, decimal comma
      "  0.25   -0.5 9.75 0.01 0.02 -0.03\n0.25 -0.5 9.8   0.01 0.02 0.03  \n",        // blanks
      "0,25 -0,5 9,75 0,01 0,02 -0,03\n0,25 -0,5 9,8 0,01 0,02 0,03\n",                // blanks, decimal comma
      "+0.25,-0.5,+9.75,1e-2,0.02,-3E-2\n0.25,-0.5,9.8,0.01,0.02,0.03\n",              // signs and exponents
  };
  for (const char* text : texts) {
    SCOPED_TRACE(text);
    const ImuRecording rec = parse_recording(text, "dialect", s);
    EXPECT_EQ(rec.format, "csv");
    expect_sample(rec, 0, 9.75, -0.03);
    expect_sample(rec, 1, 9.8, 0.03);
    EXPECT_DOUBLE_EQ(rec.t_s[1], 0.01);
  }
}

TEST(CsvDialects, HeadersCommentsAndBlankLinesSkipped) {
  const std::string text =
      "sensor,left,left,left,left,left,left\n"
      "axis,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n"
      "# recorded by hand\n"
      "0,0.25,-0.5,9.75,0.01,0.02,-0.03\n"
      "\n"
      "0.5,0.25,-0.5,9.8,0.01,0.02,0.03\n"
      "   # trailing comment\n";
  ReadSettings s = si_at(2.0);
  const ImuRecording rec = parse_recording(text, "hdr", s);
  ASSERT_EQ(rec.size(), 2u);
  expect_sample(rec, 1, 9.8, 0.03);
  EXPECT_DOUBLE_EQ(rec.t_s[1], 0.5);
}

TEST(CsvDialects, TimeUnitsAndColumnOrder) {
  ReadSettings s = si_at(100.0);
  s.rate_hz.reset();
  s.columns = "gz,gy,gx,-,az,ay,ax,t";
  s.time_unit = TimeUnit::Ms;
  const ImuRecording rec =
      parse_recording("-0.03,0.02,0.01,77,9.75,-0.5,0.25,1000\n0.03,0.02,0.01,77,9.8,-0.5,0.25,1002.5\n", "ms", s);
  expect_sample(rec, 1, 9.8, 0.03);
  EXPECT_DOUBLE_EQ(rec.t_s[0], 1.0);
  EXPECT_DOUBLE_EQ(rec.t_s[1], 1.0025);
  EXPECT_NEAR(rec.nominal_rate_hz, 400.0, 1e-6);
  s.time_unit = TimeUnit::Ns;
  EXPECT_NEAR(parse_recording("0,0,0,0,9.8,0,0,0\n0,0,0,0,9.8,0,0,1000000\n", "ns", s).t_s[1], 1e-3, 1e-15);
  // 7+ columns without --columns: t,ax,ay,az,gx,gy,gz and the rest ignored
  ReadSettings d = si_at(100.0);
  d.rate_hz.reset();
  const ImuRecording extra =
      parse_recording("0,0.25,-0.5,9.75,0.01,0.02,-0.03,5,6\n0.01,0.25,-0.5,9.8,0.01,0.02,0.03,5,6\n", "x", d);
  expect_sample(extra, 1, 9.8, 0.03);
  EXPECT_NEAR(extra.nominal_rate_hz, 100.0, 1e-9);
}

TEST(CsvUnits, InferredFromTheMagnitudesWithAWarning) {
  ReadSettings s;
  s.rate_hz = 100.0;
  // accel about 1 -> g, then gyro small -> deg/s (goes with g)
  const ImuRecording g = parse_recording("0,0,1,0.5,0,0\n0,0,1.01,0.5,0,0\n", "g", s);
  EXPECT_NEAR(g.accel_mps2[0].z(), kStandardGravity_mps2, 1e-12);
  EXPECT_NEAR(g.gyro_radps[0].x(), 0.5 * kDegToRad, 1e-15);
  EXPECT_EQ(count_warnings(g, "inferred_unit"), 2u);
  // accel about 9.8 -> m/s^2, gyro small -> rad/s (SI)
  const ImuRecording si = parse_recording("0,0,9.8,0.5,0,0\n0,0,9.81,0.5,0,0\n", "si", s);
  EXPECT_NEAR(si.accel_mps2[0].z(), 9.8, 1e-12);
  EXPECT_NEAR(si.gyro_radps[0].x(), 0.5, 1e-12);
  // accel 9.8 but gyro in the hundreds -> deg/s whatever the accelerometer says
  std::string text;
  for (int i = 0; i < 100; ++i) text += "0,0,9.8,300,0,0\n";
  const ImuRecording dps = parse_recording(text, "dps", s);
  EXPECT_NEAR(dps.gyro_radps[0].x(), 300.0 * kDegToRad, 1e-12);
  // a declared unit is used and not reported
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Dps;
  const ImuRecording declared = parse_recording("0,0,9.8,0.5,0,0\n0,0,9.81,0.5,0,0\n", "d", s);
  EXPECT_NEAR(declared.gyro_radps[0].x(), 0.5 * kDegToRad, 1e-15);
  EXPECT_EQ(count_warnings(declared, "inferred_unit"), 0u);
}

TEST(TimeWarnings, RepeatedTimestampsCountedOnce) {
  ReadSettings s;
  const std::string h =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y (g),"
      "Accelerometer Z (g)\n";
  const ImuRecording rec = parse_recording(
      h + "0,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n0.02,0,0,0,0,0,1\n0.02,0,0,0,0,0,1\n0.03,0,0,0,0,0,1\n",
      "rep", s);
  ASSERT_EQ(rec.size(), 6u);  // kept
  ASSERT_EQ(count_warnings(rec, "repeated_timestamps"), 1u);
  const Warning& w = rec.warnings.front();
  EXPECT_NE(w.message.find("2 repeated time stamps"), std::string::npos) << w.message;
  EXPECT_DOUBLE_EQ(*w.time_s, 0.01);
  EXPECT_NEAR(rec.nominal_rate_hz, 100.0, 1e-9);
  EXPECT_EQ(count_warnings(rec, "time_gap"), 0u);
}

TEST(TimeWarnings, GapsListedThenAggregated) {
  ReadSettings s;
  s.rate_hz = 100.0;
  s.accel_unit = AccelUnit::G;
  s.gyro_unit = GyroUnit::Dps;
  auto table = [](int gaps) {
    std::string text;
    double t = 0.0;
    for (int i = 0; i < 50; ++i) {
      t += (i % 5 == 4 && i / 5 < gaps) ? 0.05 : 0.01;  // a 5-period step every 5 samples
      text += std::to_string(t) + ",0,0,1,0,0,0\n";
    }
    return text;
  };
  const ImuRecording one = parse_recording(table(1), "gap1", s);
  ASSERT_EQ(count_warnings(one, "time_gap"), 1u);
  EXPECT_NEAR(*one.warnings.front().time_s, 0.04, 1e-9);
  EXPECT_NE(one.warnings.front().message.find("5.0 sample periods"), std::string::npos) << one.warnings.front().message;
  const ImuRecording many = parse_recording(table(8), "gap8", s);
  ASSERT_EQ(count_warnings(many, "time_gap"), 6u);  // five listed + one summary
  EXPECT_NE(many.warnings.back().message.find("8 time gaps in all"), std::string::npos) << many.warnings.back().message;
  // with a threshold of 6 periods the 5-period steps are not gaps
  s.gap_warning_periods = 6.0;
  EXPECT_EQ(count_warnings(parse_recording(table(8), "gap8", s), "time_gap"), 0u);
}

}  // namespace
}  // namespace kt::io
