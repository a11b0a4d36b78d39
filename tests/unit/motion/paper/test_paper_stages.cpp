// The paper's pipeline against analytic truth (Yu, Huang & Ma 2022, section 2).
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/paper/paper_stages.hpp"
#include "support/ideal_imu.hpp"

namespace kt {
namespace {

constexpr double kPi = 3.14159265358979323846;

class ConstantRateAboutAxis : public ::testing::TestWithParam<int> {};

// Constant body rate ω about a fixed axis: the exact attitude is Exp(ω t).
// The first-order step of eq. (6) followed by normalisation turns by exactly
// 2 atan(|ω| Δt / 2) per step about the same axis, so both are known in closed form.
TEST_P(ConstantRateAboutAxis, FirstOrderUpdateMatchesClosedForm) {
  const int axis = GetParam();
  const double rate_hz = 100.0, w = 2.0 * kPi;  // 360 deg/s: 3.6 deg per sample
  Vec3 omega = Vec3::Zero();
  omega[axis] = w;
  std::vector<double> t;
  std::vector<Vec3> gyro;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(k / rate_hz);
    gyro.push_back(omega);
  }
  const std::vector<Quat> q = paper::integrate_attitude(t, gyro);
  const double dt = 1.0 / rate_hz;
  for (int k : {1, 10, 57, 100}) {
    const double angle_paper = k * 2.0 * std::atan(w * dt / 2.0);
    const Quat expected(Eigen::AngleAxisd(angle_paper, omega.normalized()));
    EXPECT_LT(q[k].angularDistance(expected), 1e-12) << "sample " << k;
    // ... and it stays close to the true rotation Exp(ω t): error (ω Δt)^3 / 12 per step.
    const Quat truth(Eigen::AngleAxisd(w * t[k], omega.normalized()));
    const double bound = k * std::pow(w * dt, 3) / 12.0 * 1.01 + 1e-12;
    EXPECT_LE(q[k].angularDistance(truth), bound) << "sample " << k;
  }
}
INSTANTIATE_TEST_SUITE_P(EachAxis, ConstantRateAboutAxis, ::testing::Values(0, 1, 2));

TEST(PaperLevelling, ExactFormulaPutsGravityOnZForAnyMounting) {
  for (const Vec3& up_sensor : {Vec3(0.1, -0.2, 0.97), Vec3(0.7, 0.5, -0.5), Vec3(-0.9, 0.0, 0.1), Vec3(0, 0, -1)}) {
    const Vec3 offset = up_sensor.normalized() * 9.80665;
    const Mat3 T = paper::levelling_rotation(offset, LevellingFormula::Exact);
    EXPECT_LT((T * offset - Vec3(0, 0, 9.80665)).norm(), 1e-9) << up_sensor.transpose();
    EXPECT_LT((T.transpose() * T - Mat3::Identity()).norm(), 1e-12);
  }
}

TEST(PaperLevelling, PaperEq8EqualsExactWhenOnlyRolled) {
  const Vec3 offset(0.0, 3.0, 9.3);
  const Mat3 a = paper::levelling_rotation(offset, LevellingFormula::PaperEq8);
  const Mat3 b = paper::levelling_rotation(offset, LevellingFormula::Exact);
  EXPECT_LT((a - b).norm(), 1e-12);
}

TEST(PaperDeadband, PerAxisAndNorm) {
  const std::vector<Vec3> a{{0.3, -0.5, 0.1}, {0.2, 0.2, 0.2}};
  const auto per_axis = paper::apply_deadband(a, 0.392, ThresholdMode::PerAxis);
  EXPECT_EQ(per_axis[0], Vec3(0.0, -0.5, 0.0));
  EXPECT_EQ(per_axis[1], Vec3::Zero());
  const auto norm = paper::apply_deadband(a, 0.392, ThresholdMode::Norm);
  EXPECT_EQ(norm[0], a[0]);
  EXPECT_EQ(norm[1], Vec3::Zero());  // |(0.2,0.2,0.2)| = 0.346 < 0.392
}

TEST(PaperResetRule, FifteenSamplesAt100HzScaleWithRate) {
  PaperSettings s;
  EXPECT_EQ(paper::reset_sample_count(s, 100.0), 15);
  EXPECT_EQ(paper::reset_sample_count(s, 1000.0), 150);
  s.reset_count_scales_with_rate = false;
  EXPECT_EQ(paper::reset_sample_count(s, 1000.0), 15);
}

// A still sensor in an arbitrary attitude: the pipeline must report no motion at all.
TEST(PaperPipeline, StillSensorInArbitraryAttitudeDoesNotMove) {
  const Quat q0 = Quat(Eigen::AngleAxisd(2.1, Vec3(0.3, -0.8, 0.5).normalized()));
  const ImuRecording rec = test::ideal_recording(
      100.0, 9.0, [&](double) { return q0; }, [](double) { return Vec3::Zero(); }, [](double) { return Vec3::Zero(); });
  const Reconstruction r = reconstruct_paper(rec, PaperSettings{});
  for (std::size_t k = 0; k < rec.size(); ++k) {
    ASSERT_LT(r.trajectory.p_world_m[k].norm(), 1e-9) << k;
    ASSERT_LT(r.trajectory.v_world_mps[k].norm(), 1e-9) << k;
  }
  // Gravity is along -z of the output frame: the attitude maps the specific force to +z.
  EXPECT_LT((r.trajectory.q_world_sensor[0] * rec.accel_mps2[0] - Vec3(0, 0, 9.80665)).norm(), 1e-9);
  // The output x axis is the horizontal direction of the sensor's x axis.
  const Vec3 x_world = r.trajectory.q_world_sensor[0] * Vec3::UnitX();
  EXPECT_NEAR(x_world.y(), 0.0, 1e-12);
  EXPECT_GT(x_world.x(), 0.0);
  EXPECT_EQ(r.stationary.back(), 1);
}

// Constant world acceleration after 5 s of stillness: x = 1/2 a t^2.
TEST(PaperPipeline, ConstantAccelerationGivesHalfATSquared) {
  const double a = 2.0, t0 = 5.0;
  const Quat q0 = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));  // sensor yawed: output x is its heading
  const ImuRecording rec = test::ideal_recording(
      1000.0, 6.0, [&](double) { return q0; }, [](double) { return Vec3::Zero(); },
      [&](double t) { return t > t0 ? Vec3(a * std::cos(0.4), a * std::sin(0.4), 0.0) : Vec3::Zero(); });
  PaperSettings s;
  s.velocity_threshold_use = VelocityThresholdUse::Off;
  const Reconstruction r = reconstruct_paper(rec, s);
  const double t = rec.t_s.back() - t0;
  const Vec3 p = r.trajectory.p_world_m.back();
  // The trapezoid smears the step of acceleration over one sample: error <= a dt t.
  EXPECT_NEAR(p.x(), 0.5 * a * t * t, a * 1e-3 * t + 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.z(), 0.0, 1e-9);
  EXPECT_NEAR(r.trajectory.v_world_mps.back().x(), a * t, a * 1e-3);
}

TEST(PaperPipeline, VelocityResetsAfterTheStillRun) {
  // Accelerate for 0.5 s, decelerate unevenly (leaves residual velocity), then still:
  // the reset rule must bring the velocity to zero within 15 samples at 100 Hz.
  const ImuRecording rec = test::ideal_recording(
      100.0, 8.0, [](double) { return Quat::Identity(); }, [](double) { return Vec3::Zero(); },
      [](double t) {
        if (t > 5.0 && t <= 5.5) return Vec3(3.0, 0, 0);
        if (t > 5.5 && t <= 5.9) return Vec3(-3.0, 0, 0);
        return Vec3(0, 0, 0);
      });
  const Reconstruction r = reconstruct_paper(rec, PaperSettings{});
  EXPECT_GT(r.trajectory.v_world_mps[595].x(), 0.2);  // residual velocity before the reset
  const std::size_t reset_by = 590 + 16;
  EXPECT_EQ(r.trajectory.v_world_mps[reset_by].norm(), 0.0);
  EXPECT_EQ(r.stationary[reset_by], 1);
  EXPECT_EQ(r.stationary[560], 0);
}

// A tumbling sensor (rates up to ~10 rad/s about a moving axis, uneven time steps):
// the one-pass attitude + rotation gives bit for bit integrate_attitude then rotate_to_initial.
TEST(PaperStages, OnePassAttitudeAndRotationEqualsTheTwoStages) {
  const std::size_t n = 5000;
  std::vector<double> t(n);
  std::vector<Vec3> gyro(n), accel(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = static_cast<double>(k);
    t[k] = 0.001 * x + 0.0002 * std::sin(0.37 * x);  // jittered 1 kHz
    gyro[k] = Vec3(8.0 * std::sin(0.011 * x), -5.0 * std::cos(0.007 * x + 1.0),
                   10.0 * std::sin(0.003 * x) * std::cos(0.02 * x));
    accel[k] = Vec3(3.0 * std::cos(0.013 * x), 9.8 + std::sin(0.05 * x), -20.0 * std::sin(0.002 * x));
  }
  const std::vector<Quat> q = paper::integrate_attitude(t, gyro);
  const std::vector<Vec3> a = paper::rotate_to_initial(q, accel);
  const paper::InitialFrameAccel kept = paper::integrate_and_rotate_to_initial(t, gyro, accel, true);
  const paper::InitialFrameAccel bare = paper::integrate_and_rotate_to_initial(t, gyro, accel, false);
  ASSERT_EQ(kept.q_init_sensor.size(), n);
  ASSERT_EQ(kept.accel_init_mps2.size(), n);
  EXPECT_TRUE(bare.q_init_sensor.empty());
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_EQ(kept.q_init_sensor[k].coeffs(), q[k].coeffs()) << k;
    ASSERT_EQ(kept.accel_init_mps2[k], a[k]) << k;
    ASSERT_EQ(bare.accel_init_mps2[k], a[k]) << k;
  }
  // it did turn: the last attitude is far from the first
  EXPECT_LT(std::abs(q.back().w()), 0.99);
}

// attitude_per_sample = false leaves q_world_sensor empty and changes nothing else.
TEST(PaperPipeline, WithoutTheAttitudePerSampleTheRestIsUnchanged) {
  const ImuRecording rec = test::ideal_recording(
      100.0, 8.0,
      [](double t) { return Quat(Eigen::AngleAxisd(t > 5.0 ? 2.0 * (t - 5.0) : 0.0, Vec3(0.2, 1, 0.1).normalized())); },
      [](double t) { return t > 5.0 ? Vec3(0.4, 2.0, 0.2) : Vec3::Zero(); },
      [](double t) { return t > 5.0 && t < 6.0 ? Vec3(2.0, -1.0, 0.5) : Vec3::Zero(); });
  PaperSettings with, without;
  without.attitude_per_sample = false;
  const Reconstruction a = reconstruct_paper(rec, with), b = reconstruct_paper(rec, without);
  EXPECT_EQ(a.trajectory.q_world_sensor.size(), rec.size());
  EXPECT_TRUE(b.trajectory.q_world_sensor.empty());
  EXPECT_EQ(a.trajectory.t_s, b.trajectory.t_s);
  EXPECT_EQ(a.trajectory.p_world_m, b.trajectory.p_world_m);
  EXPECT_EQ(a.trajectory.v_world_mps, b.trajectory.v_world_mps);
  EXPECT_EQ(a.stationary, b.stationary);
  EXPECT_EQ(a.saturated, b.saturated);
  EXPECT_GT(a.trajectory.p_world_m.back().norm(), 0.1);  // it moved
}

TEST(PaperPipeline, TooShortForTheGravityWindowIsAnInputError) {
  const ImuRecording rec = test::ideal_recording(
      100.0, 2.0, [](double) { return Quat::Identity(); }, [](double) { return Vec3::Zero(); },
      [](double) { return Vec3::Zero(); });
  EXPECT_THROW(reconstruct_paper(rec, PaperSettings{}), InputError);
}

}  // namespace
}  // namespace kt
