// Warnings in plain language (report/plain_words.hpp): the kick named by its
// number from 1, no filter jargon, each warning once.
#include <gtest/gtest.h>

#include "kicktrack/report/plain_words.hpp"

namespace kt::report {
namespace {

std::vector<KickMetrics> two_kicks() {
  KickMetrics a, b;
  a.start_s = 10.0, a.end_s = 11.5;
  b.start_s = 75.0, b.end_s = 76.2;
  return {a, b};
}

TEST(PlainWords, NamesTheKickItsTimeFallsIn) {
  const Warning sat{
      "saturation",
      "kick at 75.000000 s: 3 samples are saturated (at the sensor's full scale); the peak speed is less certain",
      75.4};
  const std::string t = plain_warning(sat, two_kicks(), 0.0);
  EXPECT_EQ(t.rfind("kick 2 (at 1:15): 3 samples reached the sensor's full scale", 0), 0u) << t;
  EXPECT_NE(t.find("larger range"), std::string::npos) << t;  // what to do
  const Warning outside{"time_gap", "a gap of 0.5 s at t = 30 s", 30.0};
  EXPECT_EQ(plain_warning(outside, two_kicks(), 0.0), "a gap of 0.5 s at t = 30 s");
}

TEST(PlainWords, NoFilterJargonAndEachOnce) {
  const Warning w{
      "noise_model_inflated",
      "the velocity at the start of the still phases was off by 6.8x (in sigma) what the sensor noise model "
      "predicts; the velocity process noise was raised to match",
      std::nullopt};
  const std::string t = plain_warning(w);
  EXPECT_EQ(t.find("process noise"), std::string::npos) << t;
  EXPECT_NE(t.find("6.8 times"), std::string::npos) << t;
  EXPECT_NE(t.find("calibrate"), std::string::npos) << t;
  EXPECT_EQ(plain_warnings({w, w}).size(), 1u);
  // a message that names its kick already is left as it is
  const Warning named{"sensor_moved", "kick 2 (at 1:15): the sensor's resting tilt changed", 75.0};
  EXPECT_EQ(plain_warning(named, two_kicks(), 0.0), named.message);
}

}  // namespace
}  // namespace kt::report
