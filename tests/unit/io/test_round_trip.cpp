// The recording writers round-trip through the readers: x-io CSV to 9
// significant digits, ICM-20649 hex to within half an LSB (and exactly for
// values on the LSB grid), with clamping at full scale.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "kicktrack/core/units.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "support/io_test_util.hpp"

namespace kt::io {
namespace {

/// 2 s of a smooth analytic motion at 400 Hz with a little time jitter:
/// accel = g on z plus sinusoids, gyro sinusoids up to ~10 rad/s.
ImuRecording analytic_recording() {
  ImuRecording rec;
  rec.source = "analytic";
  rec.format = "simulated";
  for (int i = 0; i < 800; ++i) {
    const double t = i / 400.0 + 1e-5 * std::sin(0.37 * i);
    rec.t_s.push_back(t);
    rec.accel_mps2.emplace_back(3.0 * std::sin(5.0 * t), -2.0 * std::cos(3.0 * t), kStandardGravity_mps2 + std::sin(t));
    rec.gyro_radps.emplace_back(10.0 * std::sin(7.0 * t), 0.1 * t, -4.0 * std::cos(2.0 * t));
  }
  rec.nominal_rate_hz = 400.0;
  return rec;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(RoundTrip, XioCsv) {
  const ImuRecording rec = analytic_recording();
  const test::TempFile f("rt.csv", "");
  write_xio_csv(rec, f.path());
  EXPECT_EQ(detect_format(read_text(f.path()), f.path()), Format::XioCsv);
  const ImuRecording back = read_recording(f.path(), {});
  EXPECT_EQ(back.format, "xio-csv");
  ASSERT_EQ(back.size(), rec.size());
  for (std::size_t i = 0; i < rec.size(); ++i) {
    EXPECT_EQ(back.t_s[i], rec.t_s[i]) << i;  // shortest exact form
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(back.accel_mps2[i][k], rec.accel_mps2[i][k], 1e-8 * (1.0 + std::abs(rec.accel_mps2[i][k])));
      EXPECT_NEAR(back.gyro_radps[i][k], rec.gyro_radps[i][k], 1e-8 * (1.0 + std::abs(rec.gyro_radps[i][k])));
    }
  }
  EXPECT_NEAR(back.nominal_rate_hz, 400.0, 1.0);
}

TEST(RoundTrip, HexToHalfAnLsbForEveryRange) {
  const ImuRecording rec = analytic_recording();
  for (const int range_g : {30, 16}) {
    for (const int range_dps : {4000, 2000, 1000}) {
      const test::TempFile f("rt.hex", "");
      write_icm20649_hex(rec, f.path(), range_g, range_dps);
      const std::string text = read_text(f.path());
      ASSERT_EQ(detect_format(text, f.path()), Format::Icm20649Hex);
      ReadSettings s;
      s.accel_range_g = range_g;
      s.gyro_range_dps = range_dps;
      const ImuRecording back = read_recording(f.path(), s);
      ASSERT_EQ(back.size(), rec.size());
      const double a_lsb = kStandardGravity_mps2 / *accel_lsb_per_g(range_g);
      const double w_lsb = kDegToRad / *gyro_lsb_per_dps(range_dps);
      for (std::size_t i = 0; i < rec.size(); ++i) {
        EXPECT_NEAR(back.t_s[i], rec.t_s[i], 0.5e-9);
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(std::abs(back.accel_mps2[i][k] - rec.accel_mps2[i][k]), 0.5 * a_lsb * (1 + 1e-9));
          EXPECT_LE(std::abs(back.gyro_radps[i][k] - rec.gyro_radps[i][k]), 0.5 * w_lsb * (1 + 1e-9));
        }
      }
      // writing what was read reproduces the file byte for byte (exact on the LSB grid)
      const test::TempFile g("rt2.hex", "");
      write_icm20649_hex(back, g.path(), range_g, range_dps);
      EXPECT_EQ(read_text(g.path()), text);
    }
  }
}

TEST(RoundTrip, HexLineFormatAndClamping) {
  ImuRecording rec;
  rec.t_s = {0.0, 0.01};
  rec.accel_mps2 = {Vec3(-60.0 / 1024.0 * kStandardGravity_mps2, 0.0, kStandardGravity_mps2), Vec3(1e3, -1e3, 0.0)};
  rec.gyro_radps = {Vec3(0.0, -1.0 / 8.2 * kDegToRad, 0.0), Vec3(100.0, -100.0, 0.0)};
  const test::TempFile f("fmt.hex", "");
  write_icm20649_hex(rec, f.path());
  EXPECT_EQ(read_text(f.path()),
            "0.000000000 FFC4 0000 0400 0000 FFFF 0000\n"
            "0.010000000 7FFF 8000 0000 7FFF 8000 0000\n");
  const ImuRecording back = read_recording(f.path(), {});
  EXPECT_NEAR(back.accel_mps2[1].x(), *back.accel_full_scale_mps2, 1e-12);
  EXPECT_NEAR(back.gyro_radps[1].y(), -32768.0 / 8.2 * kDegToRad, 1e-12);
}

TEST(RoundTrip, WriterErrors) {
  ImuRecording rec = analytic_recording();
  test::expect_input_error([&] { write_icm20649_hex(rec, "/tmp/x.hex", 12, 4000); }, "", 0, "4, 8, 16 or 30 g");
  try {  // an output that cannot be written is kt::OutputError (exit status 4), not bad input
    write_xio_csv(rec, "/nonexistent-kicktrack/x.csv");
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-kicktrack/x.csv: cannot open the file for writing"),
              std::string::npos)
        << e.what();
  }
  rec.gyro_radps.pop_back();
  test::expect_input_error([&] { write_xio_csv(rec, "/tmp/x.csv"); }, "/tmp/x.csv", 0, "equal lengths expected");
}

}  // namespace
}  // namespace kt::io
