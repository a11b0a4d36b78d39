// The sample rate and the gyroscope unit checked against the still phases
// (kick/rate_check.hpp), through kt::analyze as the CLI runs it: simulated
// sessions and a single gentle kick, as read and with the usual slips, and a
// real walk (OpenShoe) at its rate and at twice it.
#include <gtest/gtest.h>

#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/kick/rate_check.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "support/real_data.hpp"

namespace kt {
namespace {

ImuRecording simulated(const std::string& scenario, std::uint64_t seed) {
  return sim::simulate(seed, sim::scenario_settings(scenario)).recording;
}

/// The time stamps as a reader would give them had the rate been read `factor` times too high.
ImuRecording rate_times(ImuRecording rec, double factor) {
  for (double& t : rec.t_s) t /= factor;
  rec.nominal_rate_hz *= factor;
  return rec;
}

/// The error message analyze gives, or "" when it accepts the recording.
std::string refusal(const ImuRecording& rec) {
  try {
    analyze(rec, AnalyzeSettings{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RateCheck, SimulatedRecordingsAtTheirRatePass) {
  for (const char* scenario : {"session", "training", "paper", "hard", "runup"})
    for (std::uint64_t seed : {11u, 12u}) {
      const ImuRecording rec = simulated(scenario, seed);
      EXPECT_EQ(refusal(rec), "") << scenario << " seed " << seed;
    }
}

TEST(RateCheck, ARateTwiceOrHalfTheTrueOneIsRefusedNamingTheRate) {
  for (std::uint64_t seed : {21u, 22u}) {
    const ImuRecording rec = simulated("session", seed);
    const std::string doubled = refusal(rate_times(rec, 2.0));
    EXPECT_NE(doubled.find("a sample rate of half the one used"), std::string::npos) << doubled;
    EXPECT_NE(doubled.find("--rate-hz"), std::string::npos) << doubled;
    const std::string halved = refusal(rate_times(rec, 0.5));
    EXPECT_NE(halved.find("a sample rate of twice the one used"), std::string::npos) << halved;
  }
}

TEST(RateCheck, ASingleGentleKickAtTheWrongRateIsRefused) {
  const ImuRecording rec = simulated("paper", 31);
  EXPECT_EQ(refusal(rec), "");
  const std::string doubled = refusal(rate_times(rec, 2.0));
  EXPECT_NE(doubled.find("half the one used"), std::string::npos) << doubled;
}

TEST(RateCheck, AGyroscopeInTheWrongUnitIsRefused) {
  ImuRecording rec = simulated("session", 41);
  for (Vec3& w : rec.gyro_radps) w *= 3.14159265358979323846 / 180.0;  // rad/s values taken as deg/s
  const std::string text = refusal(rec);
  EXPECT_NE(text.find("rad/s read as deg/s"), std::string::npos) << text;
  // the other way round the detector finds no rest at all: refused before the check
  rec = simulated("session", 41);
  for (Vec3& w : rec.gyro_radps) w *= 180.0 / 3.14159265358979323846;
  EXPECT_NE(refusal(rec), "");
}

TEST(RateCheck, ARealWalkAtItsRatePassesAndAtTwiceItIsRefused) {
  ImuRecording walk = real::read_openshoe(KICKTRACK_SHARED_DATA);
  EXPECT_EQ(refusal(walk), "");
  const std::string doubled = refusal(rate_times(walk, 2.0));
  EXPECT_NE(doubled.find("half the one used"), std::string::npos) << doubled;
}

TEST(RateCheck, ARecordingWithoutMotionsIsNotJudged) {
  ImuRecording rec;
  rec.nominal_rate_hz = 100.0;
  for (int i = 0; i < 300; ++i) {
    rec.t_s.push_back(0.01 * i);
    rec.accel_mps2.push_back(Vec3(0.0, 0.0, 9.81));
    rec.gyro_radps.push_back(Vec3::Zero());
  }
  const RateCheckResult r = check_rate_against_rests(rec, std::vector<std::uint8_t>(300, 1));
  EXPECT_EQ(r.strides, 0u);
  EXPECT_FALSE(r.median_closure_share);
}

TEST(RateCheck, BadSettingsAreRefused) {
  RateCheckSettings s;
  s.fit_ratio = 1.5;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.max_fit_share = 0.9;  // above max_closure_share
  EXPECT_THROW(s.validate(), InputError);
}

}  // namespace
}  // namespace kt
