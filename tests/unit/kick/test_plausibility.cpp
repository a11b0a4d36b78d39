// Per-kick plausibility flags (kick/plausibility.hpp) on constructed recordings
// whose still phases and kicks are known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/kick/plausibility.hpp"
#include "kicktrack/kick/session_info.hpp"

namespace kt {
namespace {

/// 100 Hz; still (gravity along `g_sensor`) except in the kicks' [start, end] samples.
struct Built {
  ImuRecording rec;
  Reconstruction recon;
};

Built build(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& moving,
            const std::vector<std::pair<std::size_t, Vec3>>& tilt_from) {
  Built b;
  b.rec.nominal_rate_hz = 100.0;
  b.recon.stationary.assign(n, 1);
  Vec3 g = Vec3::UnitZ();
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (next < tilt_from.size() && i == tilt_from[next].first) g = tilt_from[next++].second.normalized();
    b.rec.t_s.push_back(0.01 * static_cast<double>(i));
    b.rec.accel_mps2.push_back(9.81 * g);
    b.rec.gyro_radps.push_back(Vec3::Zero());
  }
  for (const auto& [s, e] : moving)
    for (std::size_t i = s; i <= e; ++i) {
      b.recon.stationary[i] = 0;
      b.rec.accel_mps2[i] = Vec3(20.0, 5.0, -3.0);  // the swing: nothing like gravity
    }
  return b;
}

KickMetrics kick(std::size_t s, std::size_t e, double peak_mps) {
  KickMetrics k;
  k.start_index = s;
  k.end_index = e;
  k.start_s = 0.01 * static_cast<double>(s);
  k.end_s = 0.01 * static_cast<double>(e);
  k.peak_speed_mps = peak_mps;
  k.peak_speed_time_s = 0.5 * (k.start_s + k.end_s);
  return k;
}

TEST(Plausibility, HumanKicksAtOneRestTiltAreNotFlagged) {
  const Built b = build(1000, {{200, 300}, {600, 700}}, {});
  const auto r = check_plausibility(b.rec, b.recon, {kick(200, 300, 25.0), kick(600, 700, 8.0)});
  ASSERT_EQ(r.kicks.size(), 2u);
  for (const auto& k : r.kicks) {
    EXPECT_TRUE(k.flags.empty());
    ASSERT_TRUE(k.rest_tilt_change_deg);
    EXPECT_LT(*k.rest_tilt_change_deg, 1e-6);
  }
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Plausibility, FootSpeedAboveTheHumanLimitIsFlaggedWithItsNumber) {
  const Built b = build(1000, {{200, 300}, {600, 700}}, {});
  const auto r = check_plausibility(b.rec, b.recon, {kick(200, 300, 12.0), kick(600, 700, 87.0)});
  EXPECT_TRUE(r.kicks[0].flags.empty());
  ASSERT_EQ(r.kicks[1].flags, std::vector<std::string>{"foot_speed_above_human_limit"});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].message.rfind("kick 2 (at 0:06): peak foot speed 87.0 m/s (313 km/h)", 0), 0u)
      << r.warnings[0].message;
  // NaN is no foot speed either
  const auto n = check_plausibility(b.rec, b.recon, {kick(200, 300, std::nan(""))});
  EXPECT_EQ(n.kicks[0].flags, std::vector<std::string>{"foot_speed_above_human_limit"});
}

TEST(Plausibility, RestTiltJumpBetweenKicksFlagsTheNextKick) {
  // the sensor is turned by 35 deg in the rest between the kicks (samples 450..)
  const Vec3 turned(0.0, std::sin(35.0 * M_PI / 180.0), std::cos(35.0 * M_PI / 180.0));
  const Built b = build(1000, {{200, 300}, {600, 700}}, {{450, turned}});
  const auto r = check_plausibility(b.rec, b.recon, {kick(200, 300, 10.0), kick(600, 700, 10.0)});
  EXPECT_TRUE(r.kicks[0].flags.empty());
  EXPECT_EQ(r.kicks[1].flags, std::vector<std::string>{"sensor_moved"});
  ASSERT_TRUE(r.kicks[1].rest_tilt_change_deg);
  EXPECT_NEAR(*r.kicks[1].rest_tilt_change_deg, 35.0, 1e-6);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].message.find("kick 2"), std::string::npos);
  EXPECT_NE(r.warnings[0].message.find("kick 1 and this kick"), std::string::npos) << r.warnings[0].message;
  // below the threshold: 15 deg is a foot placed differently, not a moved sensor
  const Vec3 small(0.0, std::sin(15.0 * M_PI / 180.0), std::cos(15.0 * M_PI / 180.0));
  const Built c = build(1000, {{200, 300}, {600, 700}}, {{450, small}});
  EXPECT_TRUE(check_plausibility(c.rec, c.recon, {kick(200, 300, 10.0), kick(600, 700, 10.0)}).kicks[1].flags.empty());
}

TEST(Plausibility, TiltJumpAcrossOneKickIsFlagged) {
  const Vec3 turned(std::sin(60.0 * M_PI / 180.0), 0.0, std::cos(60.0 * M_PI / 180.0));
  const Built b = build(600, {{200, 300}}, {{301, turned}});
  const auto r = check_plausibility(b.rec, b.recon, {kick(200, 300, 10.0)});
  EXPECT_EQ(r.kicks[0].flags, std::vector<std::string>{"sensor_moved"});
  EXPECT_NE(r.warnings[0].message.find("before and after this kick"), std::string::npos) << r.warnings[0].message;
}

TEST(Plausibility, NoStillPhaseGivesNoTiltAndNoFlag) {
  Built b = build(600, {{0, 599}}, {});
  const auto r = check_plausibility(b.rec, b.recon, {kick(100, 300, 10.0)});
  EXPECT_FALSE(r.kicks[0].rest_tilt_change_deg);
  EXPECT_TRUE(r.kicks[0].flags.empty());
}

TEST(Plausibility, SettingsAreValidated) {
  PlausibilitySettings s;
  s.max_foot_speed_mps = 0.0;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.max_rest_tilt_change_deg = 200.0;
  EXPECT_THROW(s.validate(), InputError);
}

TEST(SessionInfo, DatesFootAndClock) {
  SessionInfo s;
  s.session_date = "2026-03-01T10:15:30";
  s.foot = "right";
  EXPECT_NO_THROW(s.validate());
  ASSERT_TRUE(s.start_clock_s());
  EXPECT_DOUBLE_EQ(*s.start_clock_s(), 10 * 3600 + 15 * 60 + 30);
  s.session_date = "2026-03-01";
  EXPECT_NO_THROW(s.validate());
  EXPECT_FALSE(s.start_clock_s());
  for (const char* bad : {"2026-13-01", "01.03.2026", "2026-03-01T25:00", "2026-03-01 10"}) {
    s.session_date = bad;
    EXPECT_THROW(s.validate(), InputError) << bad;
  }
  s.session_date.clear();
  s.foot = "both";
  EXPECT_THROW(s.validate(), InputError);
  EXPECT_EQ(clock_text(10 * 3600 + 61.7), "10:01:01");
  EXPECT_EQ(elapsed_text(125.9), "2:05");
  EXPECT_EQ(elapsed_text(3725.0), "1:02:05");
}

}  // namespace
}  // namespace kt
