// format_fixed (io/csv_out.hpp) must give exactly fmt's "{:.Nf}" text: the
// writers of trajectory.csv, attitude.csv and signals.csv use it for speed.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "kicktrack/io/csv_out.hpp"

namespace {

std::string fast(double v, int d) {
  char buf[400];
  return std::string(buf, kt::io::format_fixed(buf, v, d));
}

TEST(FormatFixed, EqualsFmtOnRandomValuesOfEveryMagnitude) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 17);
  for (int i = 0; i < 200000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = i % 10;
    ASSERT_EQ(fast(v, d), fmt::format("{:.{}f}", v, d)) << "v = " << fmt::format("{:.17g}", v) << ", decimals " << d;
  }
}

TEST(FormatFixed, EqualsFmtOnTiesGridValuesAndSpecials) {
  const double inf = std::numeric_limits<double>::infinity();
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.5,
                             1.5,
                             2.5,
                             -2.5,
                             0.0078125,
                             -0.0078125,
                             1.0 / 1024,
                             0.125,
                             -1e-9,
                             1e-9,
                             0.0000005,
                             0.0000015,
                             9.80665,
                             123456.789,
                             8.9e15,
                             9e15,
                             1e20,
                             -1e20,
                             std::nan(""),
                             inf,
                             -inf,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max()};
  for (const double v : specials)
    for (int d = 0; d <= 9; ++d)
      EXPECT_EQ(fast(v, d), fmt::format("{:.{}f}", v, d)) << fmt::format("{:.17g}", v) << " with " << d;
  // Time stamps on a 1 kHz grid and quantised sensor values: many near half-way points.
  for (int k = 0; k < 100000; ++k) {
    const double t = k * 0.001, q = (k - 50000) * (9.80665 / 1024.0);
    ASSERT_EQ(fast(t, 6), fmt::format("{:.6f}", t)) << k;
    ASSERT_EQ(fast(q, 5), fmt::format("{:.5f}", q)) << k;
  }
}

}  // namespace
