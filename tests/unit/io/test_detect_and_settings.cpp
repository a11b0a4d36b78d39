// Format auto-detection from content, the option-name parsers, and
// ReadSettings::validate().
#include <gtest/gtest.h>

#include <limits>

#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/read.hpp"
#include "support/io_test_util.hpp"

namespace kt::io {
namespace {

TEST(DetectFormat, EachFormatByItsContent) {
  EXPECT_EQ(detect_format("Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
                          "Accelerometer Y (g),Accelerometer Z (g)\n0,0,0,0,0,0,1\n",
                          "x"),
            Format::XioCsv);
  EXPECT_EQ(detect_format("Timestamp (us),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                          "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n",
                          "x"),
            Format::XioCsv);
  EXPECT_EQ(detect_format("FFC4 0000 0400 0000 0001 FFFF\n0000 0000 0400 0000 0001 FFFF\n", "h"), Format::Icm20649Hex);
  EXPECT_EQ(detect_format("# log\n\nffc400000400000000010000\n", "h"), Format::Icm20649Hex);
  EXPECT_EQ(detect_format("0.01 FFC4 0000 0400 0000 0001 FFFF\r\n0.02 FFC4 0000 0400 0000 0001 FFFF\r\n", "h"),
            Format::Icm20649Hex);
  EXPECT_EQ(detect_format("12.5,FFC400000400000000010000\n", "h"), Format::Icm20649Hex);
  EXPECT_EQ(detect_format("0.19594386,-0.42454505,9.86250782,-0.00349064,-0.01745320,-0.02443448\r\n", "c"),
            Format::Csv);
  EXPECT_EQ(detect_format("ax;ay;az;gx;gy;gz\n0,1;0,2;9,8;0;0;0\n", "c"), Format::Csv);
  // hex when at least half of the first ten lines are: a malformed hex line
  // is then reported by the hex reader
  EXPECT_EQ(detect_format("FFC4 0000 0400 0000 0001 FFFF\nFFC 0000 0400 0000 0001 FFFF\n", "h"), Format::Icm20649Hex);
  EXPECT_EQ(detect_format("FFC4 0000 0400 0000 0001 FFFF\n1234 5678 9.81 0 0 0\n1 2 3 4 5 6\n", "c"), Format::Csv);
}

TEST(DetectFormat, EmptyTextThrows) {
  test::expect_input_error([] { (void)detect_format("\n\n# nothing\n", "empty.txt"); }, "empty.txt", 0, "empty");
}

TEST(DetectFormat, ForcedFormatOverridesDetection) {
  ReadSettings s;
  s.format = Format::Csv;
  s.rate_hz = 10.0;
  s.accel_unit = AccelUnit::G;
  s.gyro_unit = GyroUnit::Dps;
  // all-digit hex words read as numbers when the table format is forced
  const ImuRecording rec = parse_recording("0000 0000 0001 0000 0000 0000\n", "forced", s);
  EXPECT_EQ(rec.format, "csv");
  EXPECT_DOUBLE_EQ(rec.accel_mps2[0].z(), 9.80665);
}

TEST(OptionNames, ParseAndPrintEveryValue) {
  for (const Format f : {Format::Auto, Format::Icm20649Hex, Format::XioCsv, Format::Csv})
    EXPECT_EQ(parse_format(to_string(f)), f);
  for (const AccelUnit u : {AccelUnit::Auto, AccelUnit::G, AccelUnit::Mps2})
    EXPECT_EQ(parse_accel_unit(to_string(u)), u);
  for (const GyroUnit u : {GyroUnit::Auto, GyroUnit::Dps, GyroUnit::Radps}) EXPECT_EQ(parse_gyro_unit(to_string(u)), u);
  for (const TimeUnit u : {TimeUnit::S, TimeUnit::Ms, TimeUnit::Us, TimeUnit::Ns})
    EXPECT_EQ(parse_time_unit(to_string(u)), u);
  EXPECT_EQ(to_string(Format::Icm20649Hex), "icm20649-hex");
  EXPECT_EQ(to_string(AccelUnit::Mps2), "mps2");
  EXPECT_DOUBLE_EQ(seconds_per(TimeUnit::Us), 1e-6);
  EXPECT_DOUBLE_EQ(seconds_per(TimeUnit::Ns), 1e-9);
  test::expect_input_error([] { (void)parse_format("hex"); }, "", 0,
                           "unknown --format 'hex'; expected one of auto, icm20649-hex");
  test::expect_input_error([] { (void)parse_accel_unit("m/s2"); }, "", 0, "expected one of auto, g, mps2");
  test::expect_input_error([] { (void)parse_gyro_unit("deg"); }, "", 0, "expected one of auto, dps, radps");
  test::expect_input_error([] { (void)parse_time_unit("sec"); }, "", 0, "expected one of s, ms, us, ns");
}

TEST(ReadSettingsValidate, RejectsEachBadField) {
  EXPECT_NO_THROW(ReadSettings{}.validate());
  auto with = [](auto&& change) {
    ReadSettings s;
    change(s);
    return s;
  };
  auto rejects = [](const ReadSettings& s, const std::string& text) {
    test::expect_input_error([&] { s.validate(); }, "", 0, text);
  };
  for (const int g : {4, 8, 16, 30}) EXPECT_NO_THROW(with([&](ReadSettings& r) { r.accel_range_g = g; }).validate());
  for (const int d : {500, 1000, 2000, 4000})
    EXPECT_NO_THROW(with([&](ReadSettings& r) { r.gyro_range_dps = d; }).validate());
  // Hex input knows only the ICM-20649's ranges; CSV input takes any positive range.
  auto hex = [](ReadSettings r) {
    r.format = kt::io::Format::Icm20649Hex;
    return r;
  };
  rejects(hex(with([](ReadSettings& r) { r.accel_range_g = 2; })), "--accel-range-g 2");
  rejects(hex(with([](ReadSettings& r) { r.accel_range_g = 32; })), "4, 8, 16 or 30 g");
  rejects(hex(with([](ReadSettings& r) { r.gyro_range_dps = 250; })), "--gyro-range-dps 250");
  EXPECT_NO_THROW(with([](ReadSettings& r) { r.accel_range_g = 2; }).validate());
  EXPECT_NO_THROW(with([](ReadSettings& r) { r.gyro_range_dps = 245; }).validate());
  rejects(with([](ReadSettings& r) { r.accel_range_g = -30; }), "positive range");
  rejects(with([](ReadSettings& r) { r.high_g_range_g = 0; }), "--high-g-range-g");
  rejects(with([](ReadSettings& r) { r.sensor_delay_s = -0.01; }), "--sensor-delay-s");
  rejects(with([](ReadSettings& r) { r.rate_hz = 0.0; }), "--rate-hz 0");
  rejects(with([](ReadSettings& r) { r.rate_hz = -100.0; }), "positive sample rate");
  rejects(with([](ReadSettings& r) { r.rate_hz = std::numeric_limits<double>::quiet_NaN(); }), "positive sample rate");
  rejects(with([](ReadSettings& r) { r.columns = "ax,ay,az,gx,gy,gq"; }), "unknown column name 'gq'");
  rejects(with([](ReadSettings& r) { r.columns = "t,ax,ay,az,gx,gy,gz,ax"; }), "column 'ax' given twice");
  rejects(with([](ReadSettings& r) { r.columns = "t,ax,ay,gx,gy,gz"; }), "missing 'az'");
  rejects(with([](ReadSettings& r) { r.columns = "ax,ay,az"; }), "missing 'gx'");
  rejects(with([](ReadSettings& r) { r.gap_warning_periods = 0.5; }), "gap_warning_periods");
}

TEST(ColumnSpec, SkipsAndDefaults) {
  const ColumnSpec spec = parse_column_spec("-, ax ,-,ay,-,az,-,gx,-,gy,-,gz,-");
  ASSERT_EQ(spec.slot_of_column.size(), 13u);
  EXPECT_EQ(spec.slot_of_column[0], kSkip);
  EXPECT_EQ(spec.slot_of_column[1], kAx);
  EXPECT_EQ(spec.slot_of_column[11], kGz);
  EXPECT_FALSE(spec.has_time);
  EXPECT_TRUE(parse_column_spec("gx,gy,gz,t,ax,ay,az").has_time);
  EXPECT_TRUE(default_column_spec(10, "f", 1).has_time);
  EXPECT_EQ(default_column_spec(10, "f", 1).slot_of_column[9], kSkip);
  EXPECT_FALSE(default_column_spec(6, "f", 1).has_time);
  test::expect_input_error([] { (void)default_column_spec(4, "f.csv", 3); }, "f.csv", 3, "found 4 numeric columns");
}

}  // namespace
}  // namespace kt::io

namespace kt::io {
namespace {

// The high-g columns, their unit and range, the CSV ranges and the sample timing per format.
TEST(ReadSettings, HighGColumnsRangesAndTiming) {
  const std::string csv =
      "t,ax,ay,az,gx,gy,gz,hax,hay,haz\n0,0,0,1,0,0,0,0.1,0,1.1\n0.01,0,0,1,0,0,0,45,-3,1\n0.02,0,0,1,0,0,0,0,0,1\n";
  ReadSettings s;
  s.format = Format::Csv;
  s.columns = "t,ax,ay,az,gx,gy,gz,hax,hay,haz";
  s.accel_unit = AccelUnit::G;
  s.gyro_unit = GyroUnit::Dps;
  s.accel_range_g = 30.0;
  s.high_g_range_g = 200.0;
  const ImuRecording rec = parse_recording(csv, "highg", s);
  ASSERT_EQ(rec.high_g_accel_mps2.size(), 3u);
  EXPECT_NEAR(rec.high_g_accel_mps2[1].x(), 45.0 * 9.80665, 1e-9);  // in the accelerometer's unit (g) by default
  EXPECT_NEAR(*rec.high_g_full_scale_mps2, 200.0 * 9.80665, 1e-9);
  EXPECT_NEAR(*rec.accel_full_scale_mps2, 30.0 * 9.80665, 1e-9);
  EXPECT_FALSE(rec.gyro_full_scale_radps.has_value());  // not given: unknown
  EXPECT_EQ(rec.sample_timing, SampleTiming::Instant);  // generic CSV's default
  s.high_g_unit = AccelUnit::Mps2;
  s.sample_timing = SampleTiming::IntervalEnd;
  s.sensor_delay_s = 0.004;
  const ImuRecording si = parse_recording(csv, "highg", s);
  EXPECT_NEAR(si.high_g_accel_mps2[1].x(), 45.0, 1e-12);
  EXPECT_EQ(si.sample_timing, SampleTiming::IntervalEnd);
  EXPECT_DOUBLE_EQ(si.sensor_delay_s, 0.004);
  // hax without hay, haz is an error naming the option
  s.columns = "t,ax,ay,az,gx,gy,gz,hax,-,-";
  test::expect_input_error([&] { (void)parse_recording(csv, "highg", s); }, "", 0, "hax, hay, haz");
  // hex and x-io default to interval-end samples
  ReadSettings h;
  EXPECT_EQ(parse_recording("0000 0000 0400 0000 0000 0000\n0000 0000 0400 0000 0000 0000\n", "hex", h).sample_timing,
            SampleTiming::IntervalEnd);
  EXPECT_EQ(default_sample_timing(Format::XioCsv), SampleTiming::IntervalEnd);
  EXPECT_EQ(parse_sample_timing("interval-end"), SampleTiming::IntervalEnd);
  EXPECT_EQ(to_string(SampleTiming::Instant), "instant");
}

}  // namespace
}  // namespace kt::io
