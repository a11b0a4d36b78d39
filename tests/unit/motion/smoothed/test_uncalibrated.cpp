// The smoothed method on an uncalibrated sensor, against analytic truth
// (tests/support/analytic_motion.hpp): the accelerometer bias along the
// first rest's up direction (absorbed by the gravity that rest measures) and
// the gyro bias refined by the rest after the motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "support/analytic_motion.hpp"

namespace kt {
namespace {

using test::AnalyticMotion;

/// Largest position error after turning the reconstruction about the vertical
/// onto the truth (the heading angle psi = atan2(sum x y' - y x', sum x x' + y y')
/// of least horizontal squared error, as bench/accuracy scores): a tilt error at
/// the first rest also turns the output frame's x axis (the horizontal sensor x)
/// a little, which is a choice of frame, not an error of the track.
double max_position_error(const AnalyticMotion& m, const Reconstruction& r) {
  const Mat3 Ro = m.output_rotation();
  double sn = 0.0, cs = 0.0;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const Vec3 a = r.trajectory.p_world_m[k], b = Ro * m.p(r.trajectory.t_s[k]);
    sn += a.x() * b.y() - a.y() * b.x();
    cs += a.x() * b.x() + a.y() * b.y();
  }
  const Mat3 Rz = rot_z(std::atan2(sn, cs));
  double e = 0.0;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k)
    e = std::max(e, (Rz * r.trajectory.p_world_m[k] - Ro * m.p(r.trajectory.t_s[k])).norm());
  return e;
}

/// Dead reckoning's position error from a constant accelerometer bias b once
/// the level has been taken from the first rest (which hides b there): the
/// world acceleration error is (R(t) - R0) b, integrated twice to the end of
/// the motion (trapezoid rule on 1 ms steps).
double dead_reckoning_error_m(const AnalyticMotion& m, const Vec3& b) {
  const Mat3 R0 = m.q(0.0).toRotationMatrix();
  Vec3 dv = Vec3::Zero(), dp = Vec3::Zero();
  const double h = 1e-3;
  for (double t = m.t0(); t < m.t0() + m.motion_s; t += h) {
    const Vec3 a0 = (m.q(t).toRotationMatrix() - R0) * b, a1 = (m.q(t + h).toRotationMatrix() - R0) * b;
    dp += dv * h + (a0 / 3.0 + a1 / 6.0) * h * h;
    dv += 0.5 * (a0 + a1) * h;
  }
  return dp.norm();
}

/// The alignment the first rest would give with exact knowledge: the true
/// attitude and gravity, the gyro bias as given with its 1-sigma.
InitialAlignment true_alignment(const AnalyticMotion& m, const Vec3& gyro_bias_radps, double gyro_bias_sigma_radps) {
  InitialAlignment al;
  al.q_world_sensor = m.q(0.0);
  al.gravity_mps2 = m.g_mps2;
  al.from_still_period = true;
  al.gyro_bias_radps = gyro_bias_radps;
  al.gyro_bias_sigma_radps = gyro_bias_sigma_radps;
  return al;
}

std::vector<std::uint8_t> true_stationary(const AnalyticMotion& m, const ImuRecording& rec) {
  std::vector<std::uint8_t> still(rec.size());
  const double dt = 1.0 / m.rate_hz;
  for (std::size_t k = 0; k < rec.size(); ++k)
    still[k] = (rec.t_s[k] + dt < m.t0() || rec.t_s[k] - dt > m.t0() + m.motion_s) ? 1 : 0;
  return still;
}

// Known answer: a constant bias with 0.15 m/s^2 along the first rest's up
// direction and 0.1 m/s^2 across it (1-2 sigma of an ICM-20649). The rest hides all of it (level and
// gravity magnitude come from the mean specific force); half a turn in the
// motion shows it, as (R(t) - R0) b. With gravity tied to the bias
// (g = g_m - u . b_a) the smoother, knowing both rests, must recover the
// truth (to a fifth of the drift; the bias-free track is right to 0.5 mm), and
// the known local gravity must measure u . b from the first rest alone.
TEST(SmoothedUncalibrated, AccelBiasAlongTheRestsUpIsRecovered) {
  AnalyticMotion m;
  const Vec3 u = m.q(0.0).inverse() * Vec3::UnitZ();  // world up in the sensor frame at rest
  Vec3 across = u.cross(Vec3::UnitX()).normalized();
  m.accel_bias_mps2 = 0.15 * u + 0.1 * across;
  const double drift = dead_reckoning_error_m(m, m.accel_bias_mps2);
  ASSERT_GT(drift, 0.008);  // the error to remove: a centimetre
  const ImuRecording rec = m.record();

  SmoothedSettings bias_only;  // the bias is the only error source left in the model
  bias_only.noise.accel_relative_noise_per_sqrthz = 0.0;
  bias_only.noise.gyro_relative_noise_per_sqrthz = 0.0;
  SmoothedSettings no_prior;
  no_prior.noise.gravity_sigma_mps2 = 0.0;
  const double e_default = max_position_error(m, reconstruct_smoothed(rec, SmoothedSettings{}));
  EXPECT_LT(e_default, 0.2 * drift);
  EXPECT_LT(max_position_error(m, reconstruct_smoothed(rec, bias_only)), 0.2 * drift);
  // Without the known gravity, the bias along up shows only through the turn,
  // where it competes with the other error sources: a worse answer.
  EXPECT_GT(max_position_error(m, reconstruct_smoothed(rec, no_prior)), 2.0 * e_default);

  // The gravity prior measures the bias along up from the first rest alone.
  const SmoothedSettings s;
  const ShoeResult shoe = detect_stationary(rec, m.rate_hz, {}, s.stationary);
  const InitialAlignment al = initial_alignment(rec, shoe.stationary, 25, 25);
  ASSERT_TRUE(al.from_still_period);
  EXPECT_NEAR(al.gravity_mps2, m.g_mps2 + 0.15, 0.01);
  const SmoothedTrack tr = eskf_smooth(rec, true_stationary(m, rec), {}, FullScale{}, al, m.rate_hz, s);
  EXPECT_NEAR(tr.final_accel_bias_mps2.dot(u), 0.15, 0.02);
}

// Known answer: a gyro bias the first rest got wrong by 0.03 rad/s per axis
// (as after a rest too short for it) turns the attitude 1 degree over the
// motion. The rest after the motion measures the bias (zero-angular-rate
// updates) and the smoother carries it back into the motion: the final bias
// must be right, and the attitude in the motion better than with the rest after
// it unused for the bias.
TEST(SmoothedUncalibrated, GyroBiasIsRefinedByTheRestAfterTheMotion) {
  AnalyticMotion m;
  m.still_before_s = 0.4;  // shorter than zaru_min_still_s: the first rest cannot correct the bias
  m.still_after_s = 2.0;
  m.gyro_bias_radps = Vec3(0.02, -0.01, 0.015);
  const ImuRecording rec = m.record();
  const std::vector<std::uint8_t> still = true_stationary(m, rec);
  const InitialAlignment al = true_alignment(m, m.gyro_bias_radps + Vec3(0.03, -0.03, 0.03), 0.05);

  // The bias alone: without the error-matrix states, which would otherwise
  // explain part of a bias in a one-axis turn as a cross-axis error (E w with
  // w along the axis) in the run without the rest's bias information.
  SmoothedSettings s;
  s.noise.zaru_min_still_s = 0.5;
  s.noise.gyro_scale_sigma_fraction = 0.0;
  s.noise.gyro_cross_axis_sigma_fraction = 0.0;
  SmoothedSettings unused = s;
  unused.noise.zaru_min_still_s = 1e9;
  const SmoothedTrack refined = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, s);
  const SmoothedTrack plain = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, unused);
  EXPECT_LT((refined.final_gyro_bias_radps - m.gyro_bias_radps).norm(), 2e-3);
  EXPECT_GT(refined.zaru_updates, 0u);
  // With the defaults (error-matrix states on) the rest after the motion still
  // gives the bias.
  SmoothedSettings defaults;
  defaults.noise.zaru_min_still_s = 0.5;
  const SmoothedTrack with_matrix = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, defaults);
  EXPECT_LT((with_matrix.final_gyro_bias_radps - m.gyro_bias_radps).norm(), 2e-3);

  auto attitude_error_in_motion = [&](const SmoothedTrack& t) {
    double e = 0.0;
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const double tau = m.tau(rec.t_s[k]);
      if (tau < 0.0 || tau > 1.0) continue;
      // Both in the alignment's world frame (the output frame is not applied by eskf_smooth).
      const Quat dq = m.q(rec.t_s[k] + 0.5 / m.rate_hz) * t.trajectory.q_world_sensor[k].inverse();
      e = std::max(e, 2.0 * std::asin(std::min(1.0, dq.vec().norm())));
    }
    return e;
  };
  const double e_refined = attitude_error_in_motion(refined), e_plain = attitude_error_in_motion(plain);
  EXPECT_LT(e_refined, 0.5 * e_plain);
  EXPECT_LT(e_refined, 0.005);  // rad
  EXPECT_LT(attitude_error_in_motion(with_matrix), 0.005);
}

// Known answer: a gyro cross-axis error of 1.5 % that couples the rotation
// axis n into a perpendicular axis m (E = 0.015 m n^T) tilts the attitude by
// 0.015 pi = 2.7 degrees over the half turn. The rest after the motion sees
// the tilt; with the error-matrix states (the default) the smoother explains it
// by E w, which grows with the turn as the true error does, instead of by
// rate-proportional white noise: the tilt in the motion must be much smaller,
// and the learnt matrix must give the same rate error along n.
TEST(SmoothedUncalibrated, GyroCrossAxisErrorIsLearntFromTheTiltAfterTheMotion) {
  AnalyticMotion m;
  m.still_after_s = 1.5;
  const Vec3 n = m.axis_sensor;
  const Vec3 across = n.cross(m.q(0.0).inverse() * Vec3::UnitZ()).normalized();  // tilts: horizontal at the first rest
  m.gyro_error_matrix = 0.015 * across * n.transpose();
  const ImuRecording rec = m.record();
  const std::vector<std::uint8_t> still = true_stationary(m, rec);
  const InitialAlignment al = true_alignment(m, Vec3::Zero(), 1e-3);

  const SmoothedSettings with_matrix;
  ASSERT_GT(with_matrix.noise.gyro_cross_axis_sigma_fraction, 0.0);  // on by default
  SmoothedSettings without = with_matrix;
  without.noise.gyro_scale_sigma_fraction = 0.0;
  without.noise.gyro_cross_axis_sigma_fraction = 0.0;
  const SmoothedTrack learnt = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, with_matrix);
  const SmoothedTrack plain = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, without);
  EXPECT_EQ(plain.final_gyro_matrix, Mat3::Zero());

  auto tilt_error_in_motion = [&](const SmoothedTrack& t) {  // angle between the true and estimated up, sensor frame
    double e = 0.0;
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const double tau = m.tau(rec.t_s[k]);
      if (tau < 0.0 || tau > 1.0) continue;
      const Vec3 up_true = m.q(rec.t_s[k] + 0.5 / m.rate_hz).inverse() * Vec3::UnitZ();
      const Vec3 up = t.trajectory.q_world_sensor[k].inverse() * Vec3::UnitZ();
      e = std::max(e, std::acos(std::clamp(up_true.dot(up), -1.0, 1.0)));
    }
    return e;
  };
  const double e_learnt = tilt_error_in_motion(learnt), e_plain = tilt_error_in_motion(plain);
  EXPECT_GT(e_plain, 0.004);  // rad: there is an error to remove
  EXPECT_LT(e_learnt, 0.5 * e_plain);
  // (I - M)(I + E) w = w to first order: M n = E n = 0.015 across, in the
  // directions the tilt shows (across; n itself only turns about n).
  EXPECT_NEAR((learnt.final_gyro_matrix * n).dot(across), 0.015, 0.005);
}

// Known answer for the optional accelerometer error-matrix states (off by
// default, docs/method-smoothed.md §5): a 2 % cross-axis error that couples
// the specific force along the rest's up into a horizontal axis is, at the
// first rest, only a tilt (the level absorbs it); once the foot turns it is a
// position error of a centimetre. With the states on, the smoother, knowing
// both rests, must remove more than half of it, and learn the entry.
TEST(SmoothedUncalibrated, AccelCrossAxisErrorIsLearntWithTheOptionalStates) {
  AnalyticMotion m;
  const Vec3 u = m.q(0.0).inverse() * Vec3::UnitZ();  // up at the first rest, sensor frame
  const Vec3 across = u.cross(m.axis_sensor).normalized();
  m.accel_error_matrix = 0.02 * across * u.transpose();
  const ImuRecording rec = m.record();
  const std::vector<std::uint8_t> still = true_stationary(m, rec);
  const InitialAlignment al = initial_alignment(rec, still, 25, 25);
  ASSERT_TRUE(al.from_still_period);
  SmoothedSettings plain;
  plain.noise.gyro_scale_sigma_fraction = plain.noise.gyro_cross_axis_sigma_fraction = 0.0;
  SmoothedSettings with_accel = plain;
  with_accel.noise.accel_scale_sigma_fraction = 0.0025;
  with_accel.noise.accel_cross_axis_sigma_fraction = 0.01;
  const Reconstruction r_plain = reconstruct_smoothed(rec, plain), r_accel = reconstruct_smoothed(rec, with_accel);
  const double e_plain = max_position_error(m, r_plain), e_accel = max_position_error(m, r_accel);
  std::printf("accel cross-axis 2 %%: max position error %.4f m without the accel matrix states, %.4f m with\n",
              e_plain, e_accel);
  EXPECT_GT(e_plain, 0.01);
  EXPECT_LT(e_accel, 0.5 * e_plain);
  const SmoothedTrack tr = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, with_accel);
  EXPECT_EQ(tr.final_gyro_matrix, Mat3::Zero());
  // One half turn between two rests shows about half of it against the 1 %
  // prior (0.0095 when written); the sign and the size must be right.
  const double learnt = across.dot(tr.final_accel_matrix * u);
  EXPECT_GT(learnt, 0.005);
  EXPECT_LT(learnt, 0.025);
}

// Known answer for the ZARU gate (zaru_gate_chi2): a foot that pivots slowly
// (0.1 rad/s about the sensor's up) through the rest after the motion, which
// the stationary mask calls still. A zero-rate update there would take the
// real turn for gyro bias, and the attitude would lose part of the 0.15 rad
// it turned in 1.5 s; gated, the update is refused and the turn kept.
TEST(SmoothedUncalibrated, ZaruGateKeepsATurnDuringARest) {
  AnalyticMotion m;
  m.still_after_s = 2.0;
  ImuRecording rec = m.record();
  const Vec3 up_sensor_end = m.q(m.duration()).inverse() * Vec3::UnitZ();
  const double pivot_start_s = m.t0() + m.motion_s + 0.5, pivot_radps = 0.1;
  for (std::size_t k = 0; k < rec.size(); ++k)
    if (rec.t_s[k] > pivot_start_s) rec.gyro_radps[k] += pivot_radps * up_sensor_end;
  const std::vector<std::uint8_t> still = true_stationary(m, rec);
  const InitialAlignment al = true_alignment(m, Vec3::Zero(), 1e-3);
  SmoothedSettings plain, gated;  // the default is gated (16.27: 3 degrees of freedom, 99.9 %)
  plain.noise.zaru_gate_chi2 = 0.0;
  ASSERT_GT(gated.noise.zaru_gate_chi2, 0.0);
  auto heading_turned = [&](const SmoothedSettings& s) {  // about the vertical, from the pivot's start to the end
    const SmoothedTrack t = eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, s);
    std::size_t k0 = 0;
    while (rec.t_s[k0] <= pivot_start_s) ++k0;
    const Vec3 x0 = t.trajectory.q_world_sensor[k0] * Vec3::UnitX(),
               x1 = t.trajectory.q_world_sensor.back() * Vec3::UnitX();
    return std::atan2(x0.x() * x1.y() - x0.y() * x1.x(), x0.x() * x1.x() + x0.y() * x1.y());
  };
  const double truth = pivot_radps * (rec.t_s.back() - pivot_start_s);
  const double e_plain = std::abs(heading_turned(plain) - truth), e_gated = std::abs(heading_turned(gated) - truth);
  std::printf("pivot of %.3f rad in a rest: heading error %.4f rad without the ZARU gate, %.4f rad with it\n", truth,
              e_plain, e_gated);
  EXPECT_GT(e_plain, 0.02);  // the ungated ZARU takes the turn for bias
  EXPECT_LT(e_gated, 0.25 * e_plain);
}

// Known answer for the robust initial alignment (initial_alignment.hpp): the
// stationary mask calls the last 0.06 s of the first rest still although the
// foot already turns at 0.25 rad/s there (as gaitmap's first rest, where the
// detector's window smears the onset of the first step into it). The plain
// mean takes 0.015 rad/s of that for gyro bias; with the blocks gated as the
// zero-rate update is, the bias is right to its noise and the level too.
TEST(SmoothedUncalibrated, InitialAlignmentLeavesOutAMotionOnsetInTheRest) {
  AnalyticMotion m;
  m.gyro_bias_radps = Vec3(0.002, -0.001, 0.0015);
  ImuRecording rec = m.record();
  std::vector<std::uint8_t> still = true_stationary(m, rec);
  const double onset_s = m.t0() - 0.06;
  std::size_t end = 0;
  while (end < rec.size() && rec.t_s[end] < m.t0()) ++end;
  for (std::size_t k = 0; k < end; ++k) {
    still[k] = 1;
    if (rec.t_s[k] >= onset_s) rec.gyro_radps[k] += 0.25 * m.axis_sensor;
  }
  const SmoothedSettings s;
  StillConsistency c;
  c.block_samples = 10;  // 0.1 s at 100 Hz, the default still block
  c.block_rate_sigma_radps = s.noise.zaru_sigma_radps / std::sqrt(5.0);
  c.gate_chi2 = s.noise.zaru_gate_chi2;
  const InitialAlignment plain = initial_alignment(rec, still, 25, 25),
                         robust = initial_alignment(rec, still, 25, 25, c);
  ASSERT_TRUE(plain.from_still_period);
  ASSERT_TRUE(robust.from_still_period);
  const double e_plain = (plain.gyro_bias_radps - m.gyro_bias_radps).norm(),
               e_robust = (robust.gyro_bias_radps - m.gyro_bias_radps).norm();
  std::printf(
      "motion onset in the first rest: gyro bias error %.5f rad/s plain, %.5f rad/s gated (%zu samples left out)\n",
      e_plain, e_robust, robust.rejected_samples);
  EXPECT_GT(e_plain, 0.01);
  EXPECT_LT(e_robust, 1e-4);  // noise-free record: only the kept samples' exact bias
  EXPECT_GE(robust.rejected_samples, 6u);
  EXPECT_LE(robust.rejected_samples, 20u);  // the onset's block (and a short tail), not the rest
  // Level: the kept blocks are truly still, so up is exact.
  const Vec3 up_true = m.q(0.0).inverse() * Vec3::UnitZ(), up = robust.q_world_sensor.inverse() * Vec3::UnitZ();
  EXPECT_LT(std::acos(std::clamp(up_true.dot(up), -1.0, 1.0)), 1e-6);
}

// Known answer for the adaptive velocity noise (SmoothedNoise::velocity_noise_batch):
// ten identical motions with an unmodelled acceleration error (a sensor-frame
// bias of 1.4 m/s^2 present only while the foot moves, which no bias state
// can hold: the rests contradict it) leave velocity errors at each rest far
// larger than the filter predicts. The scale must grow; on the same motions
// without the error it must stay 1.
TEST(SmoothedUncalibrated, VelocityNoiseScaleGrowsOnlyWhenTheInnovationsSaySo) {
  auto run = [](const Vec3& motion_bias) {
    AnalyticMotion m;
    m.rotation_rad = 0.0;  // each copy ends in the attitude the next starts in
    m.motion_accel_bias_mps2 = motion_bias;
    const ImuRecording one = m.record();
    ImuRecording rec = one;  // ten copies, back to back, each starting and ending still
    for (int r = 1; r < 10; ++r)
      for (std::size_t k = 0; k < one.size(); ++k) {
        rec.t_s.push_back(one.t_s[k] + r * (one.t_s.back() + 1.0 / m.rate_hz));
        rec.accel_mps2.push_back(one.accel_mps2[k]);
        rec.gyro_radps.push_back(one.gyro_radps[k]);
      }
    std::vector<std::uint8_t> still;
    const std::vector<std::uint8_t> still_one = true_stationary(m, one);
    for (int r = 0; r < 10; ++r) still.insert(still.end(), still_one.begin(), still_one.end());
    const InitialAlignment al = true_alignment(m, Vec3::Zero(), 1e-3);
    return eskf_smooth(rec, still, {}, FullScale{}, al, m.rate_hz, SmoothedSettings{}).velocity_noise_scale;
  };
  const double clean = run(Vec3::Zero()), biased = run(Vec3(1.0, -0.8, 0.5));
  std::printf("velocity noise scale: %.2f on clean motions, %.2f with a 1.4 m/s^2 unmodelled error\n", clean, biased);
  EXPECT_EQ(clean, 1.0);
  EXPECT_GT(biased, 3.0);
}

}  // namespace
}  // namespace kt
