// The pairing checks (pairing.hpp) on constructed speed profiles: the fast part's
// duration, and the checks that refuse or flag a video of another kick.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/pairing.hpp"

namespace kt::validate {
namespace {

/// A raised-cosine speed bump of the given peak and full width (s), centred at 0.5 s, sampled at 100 Hz over
/// [0, 1] s, along x; all instants in the kick.
void bump(std::vector<double>& t, std::vector<Vec3>& v, std::vector<std::uint8_t>& in_kick, double peak_mps,
          double width_s) {
  t.clear(), v.clear(), in_kick.clear();
  for (int i = 0; i <= 100; ++i) {
    const double ti = 0.01 * i, x = (ti - 0.5) / width_s;
    t.push_back(ti);
    v.push_back(Vec3(std::abs(x) < 0.5 ? peak_mps * 0.5 * (1.0 + std::cos(2.0 * std::numbers::pi * x)) : 0.0, 0, 0));
    in_kick.push_back(1);
  }
}

TEST(Pairing, TheFastPartIsTheTimeBetweenTheHalfPeakCrossings) {
  std::vector<double> t;
  std::vector<Vec3> v;
  std::vector<std::uint8_t> in;
  bump(t, v, in, 20.0, 0.4);
  ASSERT_TRUE(fast_part_s(t, v, in).has_value());
  EXPECT_NEAR(*fast_part_s(t, v, in), 0.2, 0.002);  // a raised cosine is above half its peak for half its width
  // the kick cut by the end of the common instants (a video ending mid-kick): unset
  for (std::size_t i = 55; i < in.size(); ++i) in[i] = 0;
  EXPECT_FALSE(fast_part_s(t, v, in).has_value());
}

KickValidation pair(double imu_width_s, double video_width_s) {
  KickValidation r;
  std::vector<double> t;
  std::vector<std::uint8_t> in;
  bump(t, r.v_video_mps, in, 20.0, video_width_s);
  bump(r.t_s, r.v_imu_mps, r.in_kick, 20.0, imu_width_s);
  r.imu.peak_speed_mps = r.video.peak_speed_mps = 20.0;
  return r;
}

TEST(Pairing, FastPartsThatDisagreeFlagOrRefuseTheVideo) {
  const ValidationSettings s;
  KickValidation same = pair(0.30, 0.31);
  check_pairing(same, s, "side.txt", "kick 1");
  EXPECT_TRUE(same.warnings.empty());
  ASSERT_TRUE(same.fast_part_imu_s && same.fast_part_video_s);
  EXPECT_NEAR(*same.fast_part_video_s - *same.fast_part_imu_s, 0.005, 0.002);

  KickValidation doubtful = pair(0.30, 0.42);  // 29 % shorter in the IMU than in the video
  check_pairing(doubtful, s, "side.txt", "kick 1");
  ASSERT_EQ(doubtful.warnings.size(), 1u);
  EXPECT_EQ(doubtful.warnings[0].code, "pairing_fast_part");

  KickValidation other = pair(0.20, 0.42);
  try {
    check_pairing(other, s, "side.txt", "kick 1");
    ADD_FAILURE() << "a video whose kick lasts twice as long was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("side.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not of kick 1"), std::string::npos) << e.what();
  }
}

TEST(Pairing, PeakSpeedsAndClockOffsetMustAgree) {
  const ValidationSettings s;
  KickValidation r = pair(0.3, 0.3);
  r.imu.peak_speed_mps = 20.0, r.video.peak_speed_mps = 12.0, r.peak_speed_error_pct = 66.7;
  EXPECT_THROW(check_pairing(r, s, "side.txt", "kick 1"), InputError);
  r.peak_speed_error_pct = 25.0;
  check_pairing(r, s, "side.txt", "kick 1");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].code, "pairing_peak_speed");
  r.peak_speed_error_pct = 0.0, r.time_offset_s = 7200.0;
  EXPECT_THROW(check_pairing(r, s, "side.txt", "kick 1"), InputError);
}

}  // namespace
}  // namespace kt::validate
