#include <gtest/gtest.h>

#include "kicktrack/kick/kick_frame.hpp"
#include "kicktrack/motion/method.hpp"
#include "support/analytic_motion.hpp"

namespace kt {
namespace {

TEST(KickFrame, XAlongTheSwingYLeftZUp) {
  const Vec3 d = Vec3(1.0, 1.0, 0.0).normalized();
  const Mat3 R = kick_rotation(d);
  EXPECT_LT((R * d - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((R * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_LT((R * Vec3(-1.0, 1.0, 0.0).normalized() - Vec3::UnitY()).norm(), 1e-12);  // left of the kick
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(KickFrame, DirectionFromForwardSwingAndTransform) {
  Reconstruction r;
  for (int k = 0; k < 5; ++k) {
    r.trajectory.t_s.push_back(k);
    r.trajectory.p_world_m.push_back(Vec3(0.0, -0.1 * k, 0.3 * k));  // swing along -y, rising
    r.trajectory.v_world_mps.push_back(Vec3(0.0, -0.1, 0.3));
  }
  r.p_sigma_m.assign(5, Vec3(0.01, 0.02, 0.03));
  const Vec3 d = kick_direction_world(r.trajectory, 1, 4);
  EXPECT_LT((d - Vec3(0.0, -1.0, 0.0)).norm(), 1e-12);
  std::vector<KickMetrics> kicks(1);
  kicks[0].kick_direction_world = d;
  kicks[0].peak_speed_position_m = r.trajectory.p_world_m[3];
  to_kick_frame(r, kicks);
  EXPECT_LT((r.trajectory.p_world_m[4] - Vec3(0.4, 0.0, 1.2)).norm(), 1e-12);
  EXPECT_LT((kicks[0].peak_speed_position_m - Vec3(0.3, 0.0, 0.9)).norm(), 1e-12);
  EXPECT_LT((r.p_sigma_m[0] - Vec3(0.02, 0.01, 0.03)).norm(), 1e-12);
}

// End to end on the analytic kick: a swing along a known horizontal direction
// with a backswing, reconstructed by the smoothed method, put in the kick frame:
// the whole straight horizontal displacement D lies along +x (the analytic
// swing peaks in speed and height together, so the direction comes from the
// velocity at the peak), with no y; heights unchanged.
TEST(KickFrame, SmoothedAnalyticKickInTheKickFrame) {
  test::AnalyticMotion m;
  m.displacement_m = Vec3(2.0, 1.2, 0.0);
  Reconstruction r = reconstruct_smoothed(m.record(), SmoothedSettings{});
  KickSettings ks;
  ks.min_backswing_retreat_m = 0.0;  // the analytic swing goes forward only
  ks.min_peak_speed_mps = 1.0;
  ks.min_peak_to_mean_speed = 0.0;  // a straight swing: its peak is ~2x its mean speed
  std::vector<KickMetrics> kicks = detect_kicks(r, ks).kicks;
  ASSERT_EQ(kicks.size(), 1u);
  const double height = kicks[0].backswing_height_m;
  const Vec3 top_world = kicks[0].backswing_top_position_m;
  to_kick_frame(r, kicks);
  const Vec3 end = r.trajectory.p_world_m.back();
  EXPECT_NEAR(end.x(), m.displacement_m.norm(), 0.01);
  EXPECT_NEAR(end.y(), 0.0, 0.01);
  EXPECT_NEAR(end.z(), 0.0, 0.01);
  EXPECT_NEAR(kicks[0].backswing_top_position_m.z(), top_world.z(), 1e-12);
  EXPECT_NEAR(kicks[0].backswing_height_m, height, 1e-12);
  EXPECT_NEAR(kicks[0].backswing_top_position_m.norm(), top_world.norm(), 1e-9);
  EXPECT_NEAR(r.trajectory.p_world_m[kicks[0].backswing_top_index].x(), kicks[0].backswing_top_position_m.x(), 1e-9);
}

}  // namespace
}  // namespace kt
