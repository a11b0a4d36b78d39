// ICM-20649 hex decoding at the edge words, for every full-scale setting,
// against hand-computed values (datasheet sensitivities, hex_codec.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kicktrack/core/units.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {
namespace {

TEST(HexCodec, DecodesTwosComplementBigEndian) {
  EXPECT_EQ(*decode_hex_word("0000"), 0);
  EXPECT_EQ(*decode_hex_word("7FFF"), 32767);
  EXPECT_EQ(*decode_hex_word("8000"), -32768);
  EXPECT_EQ(*decode_hex_word("FFFF"), -1);
  EXPECT_EQ(*decode_hex_word("FFC4"), -60);
  EXPECT_EQ(*decode_hex_word("ffc4"), -60);
  EXPECT_EQ(*decode_hex_word("0100"), 256);  // high byte first
  EXPECT_FALSE(decode_hex_word("FFG4").has_value());
  EXPECT_FALSE(decode_hex_word("-001").has_value());
}

TEST(HexCodec, EncodesUppercaseAndClamps) {
  char w[5] = {};
  for (const int v : {0, 32767, -32768, -1, -60, 4660}) {
    encode_hex_word(static_cast<std::int16_t>(v), w);
    EXPECT_EQ(*decode_hex_word(w), v) << w;
  }
  encode_hex_word(-60, w);
  EXPECT_EQ(std::string(w), "FFC4");
  EXPECT_EQ(to_raw_clamped(1.49, 1.0), 1);
  EXPECT_EQ(to_raw_clamped(-1.5, 1.0), -2);  // round half away from zero
  EXPECT_EQ(to_raw_clamped(1e9, 1.0), 32767);
  EXPECT_EQ(to_raw_clamped(-1e9, 1.0), -32768);
}

struct AccelCase {
  int range_g;
  // hand-computed raw/sensitivity in g for 7FFF, 8000, FFFF, FFC4
  double max_g, min_g, minus1_g, minus60_g;
};
struct GyroCase {
  int range_dps;
  double max_dps, min_dps, minus1_dps, minus60_dps;
};

constexpr AccelCase kAccelCases[] = {
    {30, 31.9990234375, -32.0, -0.0009765625, -0.05859375},        // 1024 LSB/g
    {16, 15.99951171875, -16.0, -0.00048828125, -0.029296875},     // 2048 LSB/g
    {8, 7.999755859375, -8.0, -0.000244140625, -0.0146484375},     // 4096 LSB/g
    {4, 3.9998779296875, -4.0, -0.0001220703125, -0.00732421875},  // 8192 LSB/g
};
constexpr GyroCase kGyroCases[] = {
    {4000, 3995.975609756098, -3996.097560975610, -0.121951219512195, -7.317073170731707},  // 8.2 LSB/dps
    {2000, 1997.987804878049, -1998.048780487805, -0.060975609756098, -3.658536585365854},  // 16.4
    {1000, 998.993902439024, -999.024390243902, -0.030487804878049, -1.829268292682927},    // 32.8
    {500, 500.259541984733, -500.274809160305, -0.015267175572519, -0.916030534351145},     // 65.5
};

TEST(HexCodec, ReaderConvertsEdgeWordsForEveryRange) {
  // Each line puts the word on all six registers.
  const std::string text =
      "0000 0000 0000 0000 0000 0000\n"
      "7FFF 7FFF 7FFF 7FFF 7FFF 7FFF\n"
      "8000 8000 8000 8000 8000 8000\n"
      "FFFF FFFF FFFF FFFF FFFF FFFF\n"
      "FFC4 FFC4 FFC4 FFC4 FFC4 FFC4\n";
  for (const AccelCase& a : kAccelCases) {
    for (const GyroCase& g : kGyroCases) {
      ReadSettings s;
      s.format = Format::Icm20649Hex;
      s.accel_range_g = a.range_g;
      s.gyro_range_dps = g.range_dps;
      const ImuRecording rec = parse_recording(text, "edge.hex", s);
      ASSERT_EQ(rec.size(), 5u);
      const double expected_g[] = {0.0, a.max_g, a.min_g, a.minus1_g, a.minus60_g};
      const double expected_dps[] = {0.0, g.max_dps, g.min_dps, g.minus1_dps, g.minus60_dps};
      for (std::size_t i = 0; i < 5; ++i) {
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(rec.accel_mps2[i][k] / kStandardGravity_mps2, expected_g[i], 1e-12)
              << a.range_g << " g, line " << i + 1;
          EXPECT_NEAR(rec.gyro_radps[i][k] * kRadToDeg, expected_dps[i], 1e-9) << g.range_dps << " dps, line " << i + 1;
        }
      }
      EXPECT_NEAR(*rec.accel_full_scale_mps2 / kStandardGravity_mps2, a.max_g, 1e-12);
      EXPECT_NEAR(*rec.gyro_full_scale_radps * kRadToDeg, g.max_dps, 1e-9);
    }
  }
}

TEST(HexCodec, SensitivityTables) {
  EXPECT_EQ(*accel_lsb_per_g(30), 1024.0);
  EXPECT_EQ(*accel_lsb_per_g(16), 2048.0);
  EXPECT_EQ(*accel_lsb_per_g(8), 4096.0);
  EXPECT_EQ(*accel_lsb_per_g(4), 8192.0);
  EXPECT_FALSE(accel_lsb_per_g(2).has_value());
  EXPECT_EQ(*gyro_lsb_per_dps(4000), 8.2);
  EXPECT_EQ(*gyro_lsb_per_dps(2000), 16.4);
  EXPECT_EQ(*gyro_lsb_per_dps(1000), 32.8);
  EXPECT_EQ(*gyro_lsb_per_dps(500), 65.5);
  EXPECT_FALSE(gyro_lsb_per_dps(250).has_value());
}

TEST(HexReader, PackedWordsTimeColumnAndDefaultRate) {
  ReadSettings s;
  // 24 digits in a row, no time: 100 Hz by default
  const ImuRecording packed = parse_recording("FFC4000004000000FFC40000\n0000000004000000FFC40000\n", "p.hex", s);
  ASSERT_EQ(packed.size(), 2u);
  EXPECT_EQ(packed.format, "icm20649-hex");
  EXPECT_DOUBLE_EQ(packed.nominal_rate_hz, 100.0);
  EXPECT_DOUBLE_EQ(packed.t_s[1], 0.01);
  EXPECT_NEAR(packed.accel_mps2[0].x(), -60.0 / 1024.0 * kStandardGravity_mps2, 1e-12);
  EXPECT_NEAR(packed.accel_mps2[0].z(), 1.0 * kStandardGravity_mps2, 1e-12);  // 0400 = 1024 = 1 g
  EXPECT_NEAR(packed.gyro_radps[0].y(), -60.0 / 8.2 * kDegToRad, 1e-12);
  // --rate-hz without a time column
  s.rate_hz = 50.0;
  EXPECT_DOUBLE_EQ(parse_recording("0000 0000 0400 0000 0000 0000\n0000 0000 0400 0000 0000 0000\n", "r.hex", s).t_s[1],
                   0.02);
  // a leading time column is used as given, the rate measured from it
  ReadSettings t;
  const ImuRecording timed = parse_recording(
      "# time and six words\n0.000 0000 0000 0400 0000 0000 0000\n0.004 0000 0000 0400 0000 0000 0000\n\n"
      "0.008 0000 0000 0400 0000 0000 0000\n",
      "t.hex", t);
  ASSERT_EQ(timed.size(), 3u);
  EXPECT_DOUBLE_EQ(timed.t_s[2], 0.008);
  EXPECT_NEAR(timed.nominal_rate_hz, 250.0, 1e-9);
}

}  // namespace
}  // namespace kt::io
