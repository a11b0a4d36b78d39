// The smoothed method against analytic truth (tests/support/analytic_motion.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/smoothed/output_frame.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"
#include "support/analytic_motion.hpp"

namespace kt {
namespace {

using test::AnalyticMotion;

struct Errors {
  double p_max = 0.0, v_max = 0.0, p_end = 0.0, peak_speed_rel = 0.0, height = 0.0;
};

Errors compare(const AnalyticMotion& m, const Reconstruction& r) {
  Errors e;
  const Mat3 Ro = m.output_rotation();
  double peak_t = 0.0, peak_r = 0.0, top_r = 0.0;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const double t = r.trajectory.t_s[k];
    e.p_max = std::max(e.p_max, (r.trajectory.p_world_m[k] - Ro * m.p(t)).norm());
    e.v_max = std::max(e.v_max, (r.trajectory.v_world_mps[k] - Ro * m.v(t)).norm());
    peak_t = std::max(peak_t, m.v(t).norm());
    peak_r = std::max(peak_r, r.trajectory.v_world_mps[k].norm());
    top_r = std::max(top_r, r.trajectory.p_world_m[k].z());
  }
  e.p_end = (r.trajectory.p_world_m.back() - Ro * m.p(m.duration())).norm();
  e.peak_speed_rel = std::abs(peak_r - peak_t) / peak_t;
  e.height = std::abs(top_r - m.height_m);
  return e;
}

TEST(SmoothedMethod, NoiseFreeFastKickAt100HzIsReproduced) {
  AnalyticMotion m;  // 0.6 s, half a turn, up to ~8 rad/s: ~4.5 deg per sample
  const ImuRecording rec = m.record();
  const Reconstruction r = reconstruct_smoothed(rec, SmoothedSettings{});
  const Errors e = compare(m, r);
  EXPECT_LT(e.p_max, 0.005);
  EXPECT_LT(e.v_max, 0.02);
  EXPECT_LT(e.peak_speed_rel, 0.003);
  EXPECT_LT(e.height, 0.003);
  EXPECT_EQ(r.method, Method::Smoothed);
  ASSERT_EQ(r.stationary.size(), rec.size());
  EXPECT_EQ(r.stationary[10], 1);
  EXPECT_EQ(r.stationary[130], 0);
  EXPECT_EQ(r.stationary.back(), 1);
  EXPECT_NEAR(r.trajectory.p_world_m[0].norm(), 0.0, 1e-12);
}

TEST(SmoothedMethod, SamplesClosingTheirIntervalAreReproducedToo) {
  AnalyticMotion m;
  m.centred = false;
  const Errors e = compare(m, reconstruct_smoothed(m.record(), SmoothedSettings{}));
  EXPECT_LT(e.p_max, 0.005);
  EXPECT_LT(e.v_max, 0.02);
  // The wrong assumption costs half a sample of time: centimetres at 100 Hz.
  ImuRecording taken_as_instants = m.record();
  taken_as_instants.sample_timing = SampleTiming::Instant;
  const Errors wrong = compare(m, reconstruct_smoothed(taken_as_instants, SmoothedSettings{}));
  EXPECT_GT(wrong.p_max, 3.0 * e.p_max);
}

// A sensor whose output lags by a filter's group delay (here 2.5 samples, interval-end
// and instant samples): with the delay stated, every output refers to the true instant of
// its time stamp; without it the whole reconstruction is late by the delay.
TEST(SmoothedMethod, AStatedSensorDelayPutsTheOutputsAtTheTrueInstants) {
  for (const bool centred : {false, true}) {
    AnalyticMotion m;
    m.centred = centred;
    m.delay_s = 0.025;
    const Errors e = compare(m, reconstruct_smoothed(m.record(), SmoothedSettings{}));
    EXPECT_LT(e.p_max, 0.005) << "centred " << centred;
    EXPECT_LT(e.v_max, 0.02) << "centred " << centred;
    ImuRecording undelayed = m.record();
    undelayed.sensor_delay_s = 0.0;
    const Errors wrong = compare(m, reconstruct_smoothed(undelayed, SmoothedSettings{}));
    EXPECT_GT(wrong.v_max, 10.0 * e.v_max) << "centred " << centred;
  }
}

// Without the attitude and the detector's statistics per sample the rest is bit for bit the
// same (the output frame's heading comes from the first samples' attitude, kept for it), with
// and without a sensor delay (which interpolates that attitude), for both sample timings.
TEST(SmoothedMethod, WithoutTheAttitudePerSampleTheRestIsUnchanged) {
  for (const double delay_s : {0.0, 0.025})
    for (const bool centred : {false, true}) {
      AnalyticMotion m;
      m.centred = centred;
      m.delay_s = delay_s;
      const ImuRecording rec = m.record();
      SmoothedSettings without;
      without.attitude_per_sample = false;
      without.still_test_per_sample = false;
      const Reconstruction a = reconstruct_smoothed(rec, SmoothedSettings{});
      const Reconstruction b = reconstruct_smoothed(rec, without);
      const std::string where = "delay " + std::to_string(delay_s) + " centred " + std::to_string(centred);
      EXPECT_EQ(a.trajectory.q_world_sensor.size(), rec.size()) << where;
      EXPECT_EQ(a.still_test.size(), rec.size()) << where;
      EXPECT_TRUE(b.trajectory.q_world_sensor.empty()) << where;
      EXPECT_TRUE(b.still_test.empty() && b.stance_test.empty()) << where;
      EXPECT_EQ(a.trajectory.t_s, b.trajectory.t_s) << where;
      EXPECT_EQ(a.trajectory.p_world_m, b.trajectory.p_world_m) << where;
      EXPECT_EQ(a.trajectory.v_world_mps, b.trajectory.v_world_mps) << where;
      EXPECT_EQ(a.speed_sigma_mps, b.speed_sigma_mps) << where;
      EXPECT_EQ(a.p_sigma_m, b.p_sigma_m) << where;
      EXPECT_EQ(a.stationary, b.stationary) << where;
      EXPECT_EQ(a.saturated, b.saturated) << where;
      EXPECT_GT(a.trajectory.p_world_m.back().norm() + a.trajectory.v_world_mps[rec.size() / 2].norm(), 0.1)
          << where;  // it moved
    }
}

TEST(SmoothedMethod, NoiseFreeAt1kHzIsReproducedToAMillimetre) {
  AnalyticMotion m;
  m.rate_hz = 1000.0;
  m.rotation_rad = 2.0 * M_PI;
  const Errors e = compare(m, reconstruct_smoothed(m.record(), SmoothedSettings{}));
  EXPECT_LT(e.p_max, 0.001);
  EXPECT_LT(e.v_max, 0.005);
}

// Known answer: an accelerometer bias that appears only during the motion makes
// dead reckoning end b T^2 / 2 off. The velocity error it causes grows linearly
// (a Brownian-bridge shape the smoother's random-walk model reproduces), so the
// smoother, knowing the foot is still after the motion, must recover the truth.
TEST(SmoothedMethod, SmootherRemovesATransientAccelBias) {
  AnalyticMotion m;
  m.rotation_rad = 0.0;
  m.motion_accel_bias_mps2 = Vec3(0.5, -0.3, 0.2);
  const double drift = 0.5 * m.motion_accel_bias_mps2.norm() * m.motion_s * m.motion_s;  // 0.1 m
  const Errors e = compare(m, reconstruct_smoothed(m.record(), SmoothedSettings{}));
  EXPECT_LT(e.p_max, 0.1 * drift);
  EXPECT_LT(e.p_end, 0.1 * drift);
}

// Known answer: a vertical acceleration error of +e in the first half of the
// motion and -e in the second leaves the velocity right at the end (no ZUPT can
// see it) but the foot e T^2 / 4 = 4.5 cm too high when it lands. On level
// ground the height of the landing is known: the level-ground update (1 cm)
// must take most of it out, and without it the error must stay.
TEST(SmoothedMethod, LevelGroundRemovesAHeightErrorTheZuptCannotSee) {
  AnalyticMotion m;
  m.rotation_rad = 0.0;
  m.motion_accel_doublet_world_mps2 = Vec3(0.0, 0.0, 0.5);
  const double rise = 0.25 * 0.5 * m.motion_s * m.motion_s;  // 0.045 m
  SmoothedSettings off;
  off.noise.level_ground_sigma_m = 0.0;
  const Reconstruction r_off = reconstruct_smoothed(m.record(), off);
  const Reconstruction r_on = reconstruct_smoothed(m.record(), SmoothedSettings{});
  const double z_off = r_off.trajectory.p_world_m.back().z(), z_on = r_on.trajectory.p_world_m.back().z();
  EXPECT_NEAR(z_off, rise, 0.2 * rise);
  EXPECT_LT(std::abs(z_on), 0.3 * rise);
  EXPECT_LT(compare(m, r_on).p_max, compare(m, r_off).p_max);
}

TEST(SmoothedMethod, SigmasAreSmallAtRestAndGrowInMotion) {
  AnalyticMotion m;
  const Reconstruction r = reconstruct_smoothed(m.record(), SmoothedSettings{});
  ASSERT_EQ(r.speed_sigma_mps.size(), r.trajectory.size());
  ASSERT_EQ(r.p_sigma_m.size(), r.trajectory.size());
  const std::size_t mid = static_cast<std::size_t>((m.t0() + 0.5 * m.motion_s) * m.rate_hz);
  EXPECT_LT(r.speed_sigma_mps[50], 0.02);
  EXPECT_GT(r.speed_sigma_mps[mid], r.speed_sigma_mps[50]);
  EXPECT_GT(r.p_sigma_m[mid].norm(), r.p_sigma_m[50].norm());
  EXPECT_LT(r.p_sigma_m[mid].norm(), 0.05);
}

// Saturation: clip the accelerometer at a full scale below the kick's peak.
// With the clip's process noise the smoother puts the missing velocity change into
// the saturated samples; without it the error is far larger. (The runs are left
// unbridged: this smooth translation is no lever arm, and what is tested is the noise.)
TEST(SmoothedMethod, SaturationIsReportedAndBridged) {
  AnalyticMotion m;
  m.displacement_m = Vec3(3.0, 0.5, 0.0);
  m.rotation_rad = 0.5;
  ImuRecording rec = m.record();
  const double fs = 30.0;
  rec.accel_full_scale_mps2 = fs;
  for (auto& a : rec.accel_mps2) a = a.cwiseMax(-fs).cwiseMin(fs);
  SmoothedSettings noisy;
  noisy.saturation_bridge.max_run_s = 0.0;
  const Reconstruction bridged = reconstruct_smoothed(rec, noisy);
  SmoothedSettings off = noisy;
  off.noise.saturation_excess_fraction = 0.0;
  const Reconstruction plain = reconstruct_smoothed(rec, off);
  const std::size_t saturated = static_cast<std::size_t>(
      std::count_if(bridged.saturated.begin(), bridged.saturated.end(), [](auto s) { return s != 0; }));
  EXPECT_GT(saturated, 3u);
  EXPECT_TRUE(std::any_of(bridged.warnings.begin(), bridged.warnings.end(),
                          [](const Warning& w) { return w.code == "saturation"; }));
  const Errors eb = compare(m, bridged), ep = compare(m, plain);
  EXPECT_LT(eb.p_max, 0.5 * ep.p_max);
  EXPECT_LT(eb.peak_speed_rel, 0.5 * ep.peak_speed_rel);
}

// The reported peak-speed sigma of a clipped kick grows with its clipped area: it is
// hypot(the smoother's, saturation_clip_speed_sigma_fraction x A), A = the clipped samples'
// full scale x dt (one motion here); harder kicks on the same sensor clip longer. An
// unclipped kick keeps the smoother's sigma, and the speeds stay as they are. (Unbridged
// runs: the smoother's own sigma then grows with the clip too.)
TEST(SmoothedMethod, ClippedKickSigmaGrowsWithTheClippedArea) {
  SmoothedSettings settings;
  settings.saturation_bridge.max_run_s = 0.0;
  SmoothedSettings off = settings;
  off.noise.saturation_clip_speed_sigma_fraction = 0.0;
  const double fraction = settings.noise.saturation_clip_speed_sigma_fraction;
  double previous_sigma = 0.0, previous_area = 0.0;
  for (const double displacement_m : {0.0, 2.0, 3.0, 4.5}) {
    AnalyticMotion m;
    m.displacement_m = Vec3(displacement_m == 0.0 ? 3.0 : displacement_m, 0.5, 0.0);
    m.rotation_rad = 0.5;
    ImuRecording rec = m.record();
    const double fs = displacement_m == 0.0 ? 1000.0 : 30.0;  // 0: a range no sample reaches
    rec.accel_full_scale_mps2 = fs;
    for (auto& a : rec.accel_mps2) a = a.cwiseMax(-fs).cwiseMin(fs);
    const Reconstruction on = reconstruct_smoothed(rec, settings), plain = reconstruct_smoothed(rec, off);
    ASSERT_EQ(on.trajectory.v_world_mps, plain.trajectory.v_world_mps);
    std::size_t peak = 0;
    for (std::size_t k = 0; k < on.trajectory.size(); ++k)
      if (on.trajectory.v_world_mps[k].norm() > on.trajectory.v_world_mps[peak].norm()) peak = k;
    double area_mps = 0.0;
    for (const SaturationMask s : on.saturated)
      area_mps += (s & kAccelSaturationBits) ? fs * (rec.t_s[1] - rec.t_s[0]) : 0.0;
    const double expected = std::hypot(plain.speed_sigma_mps[peak], fraction * area_mps);
    EXPECT_NEAR(on.speed_sigma_mps[peak], expected, 1e-9 * expected) << "displacement " << displacement_m;
    if (displacement_m == 0.0) {
      EXPECT_EQ(area_mps, 0.0);
      EXPECT_EQ(on.speed_sigma_mps, plain.speed_sigma_mps);
    } else {
      EXPECT_GT(area_mps, previous_area) << "displacement " << displacement_m;
      EXPECT_GT(on.speed_sigma_mps[peak], previous_sigma + 0.5 * fraction * (area_mps - previous_area))
          << "displacement " << displacement_m;
    }
    previous_sigma = on.speed_sigma_mps[peak];
    previous_area = area_mps;
  }
}

TEST(SmoothedMethod, RepeatedTimestampsAndGapsAreHandled) {
  AnalyticMotion m;
  m.rate_hz = 400.0;
  ImuRecording rec = m.record();
  // Duplicate every 50th sample's time stamp (a dt = 0 row carrying the same data)...
  ImuRecording dup = rec;
  dup.t_s.clear();
  dup.accel_mps2.clear();
  dup.gyro_radps.clear();
  for (std::size_t k = 0; k < rec.size(); ++k) {
    dup.t_s.push_back(rec.t_s[k]);
    dup.accel_mps2.push_back(rec.accel_mps2[k]);
    dup.gyro_radps.push_back(rec.gyro_radps[k]);
    if (k % 50 == 25) {
      dup.t_s.push_back(rec.t_s[k]);
      dup.accel_mps2.push_back(rec.accel_mps2[k]);
      dup.gyro_radps.push_back(rec.gyro_radps[k]);
    }
  }
  const Reconstruction r = reconstruct_smoothed(dup, SmoothedSettings{});
  ASSERT_EQ(r.trajectory.size(), dup.size());
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    ASSERT_TRUE(r.trajectory.p_world_m[k].allFinite());
    EXPECT_LT((r.trajectory.p_world_m[k] - m.output_rotation() * m.p(r.trajectory.t_s[k])).norm(), 0.01);
  }
  EXPECT_THROW(reconstruct_smoothed(ImuRecording{}, SmoothedSettings{}), InputError);
}

TEST(SmoothedSettings, ValidateRejectsNonsense) {
  SmoothedSettings s;
  s.noise.zupt_sigma_mps = 0.0;
  EXPECT_THROW(s.validate(), InputError);
  SmoothedSettings t;
  t.stationary.window_s = -1.0;
  EXPECT_THROW(t.validate(), InputError);
  SmoothedSettings u;
  u.noise.gyro_cross_axis_sigma_fraction = -0.01;
  EXPECT_THROW(u.validate(), InputError);
  SmoothedSettings w;
  w.transition_substep_s = std::nan("");
  EXPECT_THROW(w.validate(), InputError);
  SmoothedSettings x;
  x.smoothing_rest_s = -1.0;
  EXPECT_THROW(x.validate(), InputError);
}

// Known answer: the integration gives the state at the end of each sample's
// centred interval, t_k + dt/2; to_sample_instants must give the state at t_k.
// For a cubic position (linear acceleration, constant jerk) the velocity at
// t_k is the mean of the two interval ends minus jerk dt^2/8 (the jerk from
// the neighbouring intervals' mean accelerations), and the position formula is
// exact as well: both must come out to rounding, and the plain mean of the ends
// must not (the test would pass trivially otherwise).
TEST(OutputFrame, SampleInstantsAreExactForConstantJerk) {
  const double c = 7.0, d = -3.0, dt = 0.01;  // p = c t^3 + d t^2 along x, jerk 6c
  auto p = [&](double t) { return c * t * t * t + d * t * t; };
  auto v = [&](double t) { return 3 * c * t * t + 2 * d * t; };
  Trajectory tr;
  for (int k = 0; k < 40; ++k) {
    const double t = k * dt;
    tr.t_s.push_back(t);
    tr.p_world_m.push_back(Vec3(p(t + 0.5 * dt), 0.0, 0.0));
    tr.v_world_mps.push_back(Vec3(v(t + 0.5 * dt), 0.0, 0.0));
  }
  const Trajectory ends = tr;
  to_sample_instants(tr);
  double e_v = 0.0, e_p = 0.0, e_plain = 0.0;
  for (std::size_t k = 2; k + 1 < tr.size(); ++k) {  // interior: both neighbours exist
    e_v = std::max(e_v, std::abs(tr.v_world_mps[k].x() - v(tr.t_s[k])));
    e_p = std::max(e_p, std::abs(tr.p_world_m[k].x() - p(tr.t_s[k])));
    e_plain = std::max(e_plain, std::abs(0.5 * (ends.v_world_mps[k - 1].x() + ends.v_world_mps[k].x()) - v(tr.t_s[k])));
  }
  EXPECT_LT(e_v, 1e-12);
  EXPECT_LT(e_p, 1e-12);
  EXPECT_NEAR(e_plain, 6.0 * c * dt * dt / 8.0, 1e-12);
}

}  // namespace
}  // namespace kt
