// estimate_rows (io/text_scan.hpp): the row count the readers reserve for.
#include <gtest/gtest.h>

#include <string>

#include "kicktrack/io/text_scan.hpp"

namespace {

using kt::io::detail::count_lines;
using kt::io::detail::estimate_rows;

TEST(EstimateRows, IsExactForSmallTexts) {
  EXPECT_EQ(estimate_rows(""), 1u);
  EXPECT_EQ(estimate_rows("a\nb\nc"), 3u);
  EXPECT_EQ(estimate_rows("a\nb\nc\n"), 4u);
}

TEST(EstimateRows, CoversALargeRecordingWhoseRowsGrowLonger) {
  // x-io-like rows whose time stamps gain digits as the recording goes on (as a real one's do).
  std::string text;
  for (int k = 0; text.size() < (3u << 20); ++k)
    text += std::to_string(k * 0.001) + ",0.2509459,-0.2747676,0.2215545,-0.3716461,0.3461154,0.8569804\n";
  const std::size_t rows = count_lines(text);
  const std::size_t estimate = estimate_rows(text);
  EXPECT_GE(estimate, rows);
  EXPECT_LE(estimate, rows + rows / 2);  // not wildly more (address space only, but still)
}

}  // namespace
