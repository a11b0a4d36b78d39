// kth_smallest_positive_step (io/recording_checks.hpp), behind the nominal rate
// of every recording: the same value as std::nth_element on the positive steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "kicktrack/io/recording_checks.hpp"

namespace {

using kt::io::detail::kth_smallest_positive_step;

double by_nth_element(const std::vector<double>& t, std::size_t k) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] - t[i - 1] > 0.0) steps.push_back(t[i] - t[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(k), steps.end());
  return steps[k];
}

TEST(MedianStep, EqualsNthElementOnJitteredClocksWithRepeatsAndGaps) {
  std::mt19937_64 rng(3);
  for (const double rate_hz : {100.0, 1000.0, 1125.0}) {
    std::normal_distribution<double> jitter(0.0, 0.2e-3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> t{12.5};
    std::size_t positive = 0;
    for (int i = 1; i < 30000; ++i) {
      double dt = 1.0 / rate_hz + jitter(rng) / 10.0;
      if (u(rng) < 0.01) dt = 0.0;    // repeated time stamp
      if (u(rng) < 0.002) dt *= 2.0;  // dropped sample
      if (i == 5000) dt = 3.0;        // a long gap
      t.push_back(t.back() + std::max(0.0, dt));
      positive += t[i] - t[i - 1] > 0.0;
    }
    for (const std::size_t k : {std::size_t{0}, positive / 4, (positive - 1) / 2, positive - 1}) {
      const double got = kth_smallest_positive_step(t, k), want = by_nth_element(t, k);
      EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << rate_hz << " Hz, k " << k << ": " << got << " vs " << want;
    }
  }
}

TEST(MedianStep, ARegularClockAndTinySteps) {
  std::vector<double> t;
  for (int i = 0; i < 1001; ++i) t.push_back(i * 0.001);  // steps equal up to rounding
  EXPECT_EQ(kth_smallest_positive_step(t, 500), by_nth_element(t, 500));
  const std::vector<double> two{1.0, 1.0 + 1e-15, 2.0};  // a step of ~1e-15 and one of ~1
  EXPECT_EQ(kth_smallest_positive_step(two, 0), two[1] - two[0]);
  EXPECT_EQ(kth_smallest_positive_step(two, 1), two[2] - two[1]);
}

}  // namespace
