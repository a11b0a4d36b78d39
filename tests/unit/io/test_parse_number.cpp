// The fast decimal path of the readers (io/text_scan.hpp parse_plain_decimal)
// must give exactly std::from_chars' value and end, or decline.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "kicktrack/io/text_scan.hpp"

namespace {

using kt::io::detail::parse_number;
using kt::io::detail::parse_plain_decimal;

void expect_same_as_from_chars(const std::string& s) {
  double fast = 0.0, ref = 0.0;
  const char* b = s.data();
  const char* e = b + s.size();
  const char* end_fast = parse_plain_decimal(b, e, fast);
  if (end_fast == nullptr) return;  // declined: from_chars is used
  const auto [end_ref, ec] = std::from_chars(b, e, ref);
  ASSERT_EQ(ec, std::errc()) << s;
  ASSERT_EQ(end_fast, end_ref) << s;
  ASSERT_EQ(std::memcmp(&fast, &ref, sizeof fast), 0) << s << ": " << fmt::format("{:.17g} vs {:.17g}", fast, ref);
}

TEST(ParseNumber, FastPathEqualsFromCharsOnWrittenNumbers) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-10, 12);
  for (int i = 0; i < 200000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    expect_same_as_from_chars(fmt::format("{:.9g}", v));  // as the x-io writer and most loggers
    expect_same_as_from_chars(fmt::format("{:.{}f}", v, i % 12));
    expect_same_as_from_chars(fmt::format("{}", v));  // shortest round trip (17 digits)
  }
}

TEST(ParseNumber, FastPathEqualsFromCharsInsideALongText) {
  // Numbers followed by more text (as in a file, where the short-decimal path can read ahead),
  // in the shapes recordings use: x-io's 7 significant digits, fixed decimals, shortest, integers.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-9, 9);
  std::string text;
  std::vector<std::size_t> starts;
  for (int i = 0; i < 200000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    starts.push_back(text.size());
    switch (i % 5) {
      case 0:
        text += fmt::format("{:.7g}", v);
        break;
      case 1:
        text += fmt::format("{:.{}f}", v, i % 10);
        break;
      case 2:
        text += fmt::format("{}", v);
        break;
      case 3:
        text += fmt::format("{:.0f}", v);
        break;
      default:
        text += fmt::format("{:.6f}", std::abs(v));
        break;
    }
    text += (i % 7 == 0) ? "\n" : ",";
  }
  const char* const end = text.data() + text.size();
  std::size_t fast_taken = 0;
  for (const std::size_t start : starts) {
    const char* b = text.data() + start;
    double fast = 0.0, ref = 0.0;
    const char* end_fast = parse_plain_decimal(b, end, fast);
    if (end_fast == nullptr) continue;
    const auto [end_ref, ec] = std::from_chars(b, end, ref);
    ASSERT_EQ(ec, std::errc()) << std::string(b, 20);
    ASSERT_EQ(end_fast, end_ref) << std::string(b, 20);
    ASSERT_EQ(std::memcmp(&fast, &ref, sizeof fast), 0) << std::string(b, 20);
    ++fast_taken;
  }
  EXPECT_GT(fast_taken, 150000u);
}

TEST(ParseNumber, FastPathEdgeCases) {
  // each also followed by enough text for the short-decimal path (>= 17 readable bytes)
  for (const char* s : {"0",
                        "-0",
                        "-0.0",
                        "1.",
                        ".5",
                        "-.5",
                        ".",
                        "-.",
                        "-",
                        "--5",
                        "1234567.1234567",
                        "12345678.5",
                        "1.12345678",
                        "0.1e5",
                        "3.25E2",
                        "7.5.5",
                        "-0.0000001",
                        "1234567.",
                        "9007199254740992",
                        "9007199254740993",
                        "0.1",
                        "123.456,7",
                        "12 ",
                        "1e5",
                        "1.5e-3",
                        "00012.50",
                        "1.5.3",
                        "0x1A",
                        "1234567890123456789",
                        "0.0000000000000000000001",
                        "99999999999999999999"}) {
    expect_same_as_from_chars(s);
    expect_same_as_from_chars(std::string(s) + ",0.25,1.5,2.75,9\n");
  }
  double v = 7.0;
  const std::string minus = "-";
  EXPECT_EQ(parse_plain_decimal(minus.data(), minus.data() + minus.size(), v), nullptr);
  const std::string exp = "2.5e3,";
  const char* end = parse_number(exp.data(), exp.data() + exp.size(), false, v);  // falls back to from_chars
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(*end, ',');
  EXPECT_EQ(v, 2500.0);
}

}  // namespace
