// The sensor model's statistics match its settings.
#include <gtest/gtest.h>

#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/sensor_model.hpp"

namespace kt::sim {
namespace {

struct Stats {
  Vec3 mean = Vec3::Zero(), sd = Vec3::Zero();
};
Stats stats(const std::vector<Vec3>& x) {
  Stats s;
  for (const Vec3& v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (const Vec3& v : x) s.sd += (v - s.mean).cwiseAbs2();
  s.sd = (s.sd / static_cast<double>(x.size() - 1)).cwiseSqrt();
  return s;
}

TrueSignal constant(std::size_t n, const Vec3& f, const Vec3& w, std::vector<double>& t, double rate) {
  TrueSignal s;
  s.accel_mps2.assign(n, f);
  s.gyro_radps.assign(n, w);
  t.resize(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) / rate;
  return s;
}

TEST(SensorModel, NoiseStandardDeviationIsDensityTimesRootHalfRate) {
  for (double rate : {100.0, 1000.0}) {
    SensorSettings s;
    s.rate_hz = rate;
    s.with_errors = false;
    std::vector<double> t;
    const TrueSignal sig = constant(40000, Vec3(0.3, -1.0, 9.80665), Vec3(0.01, 0.02, -0.03), t, rate);
    Rng rng(7);
    const SensedRecording out = sense(t, sig, s, rng);
    const double sa = s.accel_noise_density_mps2_per_rthz * std::sqrt(rate / 2.0);
    const double sg = s.gyro_noise_density_radps_per_rthz * std::sqrt(rate / 2.0);
    const Stats a = stats(out.recording.accel_mps2), g = stats(out.recording.gyro_radps);
    for (int k = 0; k < 3; ++k) {
      // quantisation adds lsb²/12 of variance
      const double qa = s.accel_lsb_mps2(), qg = s.gyro_lsb_radps();
      EXPECT_NEAR(a.sd[k], std::sqrt(sa * sa + qa * qa / 12.0), 0.03 * sa) << "rate " << rate;
      EXPECT_NEAR(g.sd[k], std::sqrt(sg * sg + qg * qg / 12.0), 0.03 * std::sqrt(sg * sg + qg * qg / 12.0));
      EXPECT_NEAR(a.mean[k], sig.accel_mps2[0][k], 5.0 * sa / std::sqrt(40000.0) + qa);
    }
  }
}

TEST(SensorModel, QuantisesToTheLsbAndSaturatesAtThe16BitLimit) {
  SensorSettings s;
  s.with_errors = false;
  s.accel_noise_density_mps2_per_rthz = 0.0;
  s.gyro_noise_density_radps_per_rthz = 0.0;
  EXPECT_NEAR(s.accel_lsb_mps2(), kStandardGravity_mps2 / 1024.0, 1e-15);
  EXPECT_NEAR(s.gyro_lsb_radps(), kDegToRad / 8.2, 1e-15);
  std::vector<double> t;
  const TrueSignal sig =
      constant(3, Vec3(40.0 * kStandardGravity_mps2, -0.12345, 3.0), Vec3(-5000.0 * kDegToRad, 1.0, 0.001), t, 100.0);
  Rng rng(1);
  const ImuRecording r = sense(t, sig, s, rng).recording;
  EXPECT_DOUBLE_EQ(r.accel_mps2[0].x(), 32767.0 * s.accel_lsb_mps2());  // 32 g: saturated
  EXPECT_DOUBLE_EQ(r.gyro_radps[0].x(), -32767.0 * s.gyro_lsb_radps());
  EXPECT_NEAR(*r.accel_full_scale_mps2, 32767.0 / 1024.0 * kStandardGravity_mps2, 1e-9);
  for (int k = 1; k < 3; ++k) {
    const double ca = r.accel_mps2[0][k] / s.accel_lsb_mps2(), cg = r.gyro_radps[0][k] / s.gyro_lsb_radps();
    EXPECT_NEAR(ca, std::round(ca), 1e-9);
    EXPECT_NEAR(cg, std::round(cg), 1e-9);
    EXPECT_LE(std::abs(r.accel_mps2[0][k] - sig.accel_mps2[0][k]), 0.5 * s.accel_lsb_mps2() + 1e-12);
    EXPECT_LE(std::abs(r.gyro_radps[0][k] - sig.gyro_radps[0][k]), 0.5 * s.gyro_lsb_radps() + 1e-12);
  }
}

TEST(SensorModel, BiasScaleAndMisalignmentAreDrawnWithinTheirBoundsAndInvert) {
  SensorErrorRanges r;
  Rng rng(3);
  std::vector<Vec3> ab, gb, sc;
  for (int i = 0; i < 4000; ++i) {
    const SensorErrors e = draw_sensor_errors(r, rng);
    ab.push_back(e.accel_bias_mps2);
    gb.push_back(e.gyro_bias_radps);
    sc.push_back(e.accel_matrix.diagonal() - Vec3::Ones());
    EXPECT_LE(e.accel_bias_mps2.cwiseAbs().maxCoeff(), r.accel_bias_mps2);
    EXPECT_LE(e.gyro_bias_radps.cwiseAbs().maxCoeff(), r.gyro_bias_radps);
  }
  // a normal with sigma = bound/3 truncated at 3 sigma keeps 98.6 % of sigma
  const double shrink = 0.9866;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(stats(ab).sd[k], shrink * r.accel_bias_mps2 / 3.0, 0.05 * r.accel_bias_mps2 / 3.0);
    EXPECT_NEAR(stats(gb).sd[k], shrink * r.gyro_bias_radps / 3.0, 0.05 * r.gyro_bias_radps / 3.0);
    EXPECT_NEAR(stats(sc).sd[k], shrink * r.accel_scale / 3.0, 0.05 * r.accel_scale / 3.0);
  }
  // apply then remove is the identity; a still sensor measures T f + b
  const SensorErrors e = draw_sensor_errors(r, rng);
  ImuRecording rec;
  rec.t_s = {0.0, 0.01};
  rec.accel_mps2 = {Vec3(0.0, 0.0, 9.8), Vec3(50.0, -20.0, 3.0)};
  rec.gyro_radps = {Vec3::Zero(), Vec3(10.0, -3.0, 1.0)};
  const ImuRecording back = remove_sensor_errors(apply_sensor_errors(rec, e), e);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(back.accel_mps2[i].isApprox(rec.accel_mps2[i], 1e-12));
    EXPECT_LT((back.gyro_radps[i] - rec.gyro_radps[i]).norm(), 1e-12);
  }
  EXPECT_TRUE(apply_sensor_errors(rec, e).gyro_radps[0].isApprox(e.gyro_bias_radps, 1e-15));
}

TEST(SensorModel, JitterAndDropsKeepTimeOrder) {
  SensorSettings s;
  s.timestamp_jitter_s = 0.003;  // clamped to 0.4 of the 10 ms period
  s.drop_probability = 0.1;
  std::vector<double> t;
  const TrueSignal sig = constant(5000, Vec3(0, 0, 9.8), Vec3::Zero(), t, 100.0);
  Rng rng(11);
  const SensedRecording out = sense(t, sig, s, rng);
  const double kept = static_cast<double>(out.recording.size()) / 5000.0;
  EXPECT_NEAR(kept, 0.9, 0.015);
  for (std::size_t i = 1; i < out.recording.size(); ++i) {
    EXPECT_GT(out.recording.t_s[i], out.recording.t_s[i - 1]);
    EXPECT_LE(std::abs(out.recording.t_s[i] - t[out.kept[i]]), 0.004 + 1e-12);
  }
}

TEST(SensorModel, RejectsBadSettings) {
  SensorSettings s;
  s.accel_range_g = 12;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.rate_hz = 0.0;
  EXPECT_THROW(s.validate(), InputError);
}

}  // namespace
}  // namespace kt::sim
