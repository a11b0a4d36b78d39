// The saturation bridge (motion/saturation_bridge.hpp) against analytic truth:
// signals the models represent exactly are clipped, bridged and compared with
// the unclipped values; a signal they do not represent exactly within a derived
// bound; the edge cases (a clip at the first or last sample, a run too long,
// the clip constraint, the cap, both signs, every axis).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/high_g_fill.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"

namespace kt {
namespace {

constexpr double kRateHz = 100.0;
constexpr double kDt = 1.0 / kRateHz;

struct Clipped {
  ImuRecording rec;                ///< clipped at the levels
  ImuRecording truth;              ///< unclipped
  std::vector<std::uint8_t> mask;  ///< detect_saturation's layout
};

/// n samples at 100 Hz of accel(t), gyro(t), each axis clipped at +-level (accel, gyro).
Clipped make(std::size_t n, const std::function<Vec3(double)>& accel, const std::function<Vec3(double)>& gyro,
             double accel_level, double gyro_level) {
  Clipped c;
  c.mask.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    c.truth.t_s.push_back(t);
    c.truth.accel_mps2.push_back(accel(t));
    c.truth.gyro_radps.push_back(gyro(t));
  }
  c.truth.nominal_rate_hz = kRateHz;
  c.rec = c.truth;
  for (std::size_t k = 0; k < n; ++k)
    for (int axis = 0; axis < 6; ++axis) {
      double& v = axis < 3 ? c.rec.accel_mps2[k][axis] : c.rec.gyro_radps[k][axis - 3];
      const double level = axis < 3 ? accel_level : gyro_level;
      if (std::abs(v) >= level) {
        v = std::copysign(level, v);
        c.mask[k] |= static_cast<std::uint8_t>(1u << axis);
      }
    }
  return c;
}

std::size_t clipped_samples(const Clipped& c, int axis) {
  std::size_t m = 0;
  for (std::uint8_t b : c.mask) m += (b >> axis) & 1u;
  return m;
}

const Vec3 kBigScale = Vec3::Constant(1e6);

/// 1.6 x the clip level 100 at t0, a parabola within 0.05 s of it (5 samples
/// clipped, |t - t0| <= 0.02 s; the 3 context samples on each side inside the
/// parabola), constant beyond.
double parabola(double t, double t0) {
  const double u = std::min(std::abs(t - t0), 0.05);
  return 160.0 - 1.0e5 * u * u;
}

SaturationBridgeSettings polynomial_settings() {
  SaturationBridgeSettings s;
  s.accel_model = AccelBridgeModel::Polynomial;
  return s;
}

// A quadratic is fitted exactly by the degree-2 polynomial (the header: exact for
// degree <= d), on every axis and with both signs: bridged = unclipped to rounding.
TEST(SaturationBridge, PolynomialIsExactForAQuadraticOnEveryAxisAndSign) {
  for (int axis = 0; axis < 6; ++axis)
    for (double sign : {1.0, -1.0}) {
      auto q = [sign](double t) { return sign * parabola(t, 0.2); };
      auto accel = [&](double t) {
        Vec3 v(1.0, 2.0, 3.0);
        if (axis < 3) v[axis] = q(t);
        return v;
      };
      auto gyro = [&](double t) {
        Vec3 v(0.1, 0.2, 0.3);
        if (axis >= 3) v[axis - 3] = q(t);
        return v;
      };
      const Clipped c = make(41, accel, gyro, 100.0, 100.0);
      ASSERT_GE(clipped_samples(c, axis), 5u);
      const SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, polynomial_settings());
      EXPECT_EQ(r.runs_bridged, 1u) << "axis " << axis;
      EXPECT_EQ(r.runs_left, 0u);
      const ImuRecording b = apply_bridge(c.rec, r);
      for (std::size_t k = 0; k < b.size(); ++k) {
        const double got = axis < 3 ? b.accel_mps2[k][axis] : b.gyro_radps[k][axis - 3];
        const double want = axis < 3 ? c.truth.accel_mps2[k][axis] : c.truth.gyro_radps[k][axis - 3];
        EXPECT_NEAR(got, want, 1e-9 * 160.0) << "axis " << axis << " sample " << k << " sign " << sign;
      }
      ASSERT_EQ(r.bridged.size(), c.rec.size());
      for (std::size_t k = 0; k < b.size(); ++k) EXPECT_EQ(r.bridged[k], c.mask[k]);
    }
}

// The rigid-body model (f = c0 + c1 tau + ([w']x + [w]x^2) r) is exact when r is
// constant, c is linear and w is quadratic in time (its central difference is then
// exact): a foot turning at up to 35 rad/s, 0.45 m from the pivot, clipping on two
// axes with opposite signs.
TEST(SaturationBridge, RigidBodyIsExactForAQuadraticRateAboutAFixedPivot) {
  const Vec3 r(0.35, 0.1, -0.3);
  const Vec3 c0(1.0, -2.0, 9.8), c1(8.0, 3.0, -5.0);
  auto w = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(1.0 + 2.0 * u, 35.0 * (1.0 - u * u), -3.0 * u);
  };
  auto wdot = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(2.0 / 0.25, -70.0 * u / 0.25, -3.0 / 0.25);
  };
  auto f = [&](double t) { return Vec3(c0 + c1 * t + wdot(t).cross(r) + w(t).cross(w(t).cross(r))); };
  const Clipped c = make(51, f, w, 330.0, 1e9);
  ASSERT_GE(clipped_samples(c, 0), 3u);
  ASSERT_GE(clipped_samples(c, 2), 3u);
  SaturationBridgeSettings s;  // defaults (rigid body, pivot degree 1) but a longer cluster (18 samples here)
  s.max_run_s = 0.20;
  const SaturationBridgeResult res = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s);
  EXPECT_EQ(res.runs_rigid_body, res.runs_bridged);
  EXPECT_EQ(res.runs_left, 0u);
  const ImuRecording b = apply_bridge(c.rec, res);
  for (std::size_t k = 0; k < b.size(); ++k) EXPECT_LT((b.accel_mps2[k] - c.truth.accel_mps2[k]).norm(), 1e-7) << k;
}

// A whipping leg: the lever arm grows through the clip, r(t) = r0 + r1 t (0.45 -> 0.7 m over
// the 0.5 s window), with the Coriolis term 2 w x r'. The lever-arm model (the default, degree 1)
// is exact for it; the rigid body (degree 0) is not, and leaves a large part of the clip wrong.
TEST(SaturationBridge, LeverArmModelIsExactForAnExtendingLeg) {
  const Vec3 r0(0.35, 0.1, -0.3), r1(0.4, 0.05, -0.2);
  const Vec3 c0(1.0, -2.0, 9.8), c1(8.0, 3.0, -5.0);
  auto w = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(1.0 + 2.0 * u, 35.0 * (1.0 - u * u), -3.0 * u);
  };
  auto wdot = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(2.0 / 0.25, -70.0 * u / 0.25, -3.0 / 0.25);
  };
  auto f = [&](double t) {
    const Vec3 r = r0 + r1 * t;
    return Vec3(c0 + c1 * t + wdot(t).cross(r) + w(t).cross(w(t).cross(r)) + 2.0 * w(t).cross(r1));
  };
  const Clipped c = make(51, f, w, 330.0, 1e9);
  ASSERT_GE(clipped_samples(c, 0) + clipped_samples(c, 2), 6u);
  SaturationBridgeSettings s;
  s.max_run_s = 0.30;
  const SaturationBridgeResult res = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s);
  ASSERT_GE(res.runs_rigid_body, 1u);
  EXPECT_EQ(res.runs_rigid_body, res.runs_bridged);
  const ImuRecording b = apply_bridge(c.rec, res);
  double missing = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    EXPECT_LT((b.accel_mps2[k] - c.truth.accel_mps2[k]).norm(), 1e-6) << k;
    missing = std::max(missing, (c.rec.accel_mps2[k] - c.truth.accel_mps2[k]).norm());
  }
  for (const BridgedValue& v : res.values) EXPECT_GT(v.sigma, 0.0);  // the fit's sigma (at the 1 m/s^2 floor here)
  s.rigid_lever_degree = 0;
  const ImuRecording rigid = apply_bridge(c.rec, bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s));
  double worst_rigid = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k)
    worst_rigid = std::max(worst_rigid, (rigid.accel_mps2[k] - c.truth.accel_mps2[k]).norm());
  EXPECT_GT(worst_rigid, 0.05 * missing) << "the constant lever cannot follow the extension";
}

// A high-g channel with a 5 % scale error and an offset fills the clipped samples: its
// scale and offset are fitted against the unclipped main accelerometer, so the filled values
// are the truth (to rounding here, no noise), and a sample where it is clipped too stays unfilled.
TEST(HighGFill, ClippedSamplesTakeTheCorrectedHighGValues) {
  auto accel = [](double t) { return Vec3(400.0 * std::sin(6.0 * t), 150.0 * std::cos(5.0 * t), 9.8); };
  auto gyro = [](double) { return Vec3::Zero().eval(); };
  Clipped c = make(200, accel, gyro, 300.0, 1e9);
  c.rec.high_g_accel_mps2.resize(c.rec.size());
  for (std::size_t k = 0; k < c.rec.size(); ++k)
    c.rec.high_g_accel_mps2[k] = 1.05 * c.truth.accel_mps2[k] + Vec3(0.3, -0.2, 0.1);
  c.rec.high_g_full_scale_mps2 = 395.0;  // clipped itself near the top of the sine
  const HighGFill fill = fill_from_high_g(c.rec, c.mask, {});
  EXPECT_NEAR(fill.scale_error.x(), 0.05, 1e-9);
  EXPECT_NEAR(fill.offset_mps2.x(), 0.3, 1e-6);
  std::size_t filled = 0, left = 0;
  for (std::size_t k = 0; k < c.rec.size(); ++k) {
    if (!(c.mask[k] & 1u)) continue;
    const bool high_g_clipped = std::abs(c.rec.high_g_accel_mps2[k].x()) >= 0.999 * 395.0;
    (high_g_clipped ? left : filled) += 1;
    EXPECT_EQ(!fill.filled.empty() && (fill.filled[k] & 1u), !high_g_clipped) << k;
  }
  EXPECT_GT(filled, 5u);
  EXPECT_GT(left, 0u);
  for (const BridgedValue& v : fill.values) {
    EXPECT_NEAR(v.value, c.truth.accel_mps2[v.sample][v.axis], 1e-6);
    EXPECT_GT(v.sigma, 0.1);  // the part's noise and LSB at least (~0.5 m/s^2 at 100 Hz)
  }
}

// Not exact: the rate is a Gaussian pulse, so the central difference errs by
// Dt^2/6 |w'''| (Taylor), i.e. |r| Dt^2/6 max|w'''| in f. The least-squares fit
// spreads that model error over r and c; 2x that bound is asserted (measured:
// 0.57 against a bound of 0.71 m/s^2), and < 10 % of what the clip removed (146 m/s^2).
TEST(SaturationBridge, RigidBodyErrorOnAGaussianPulseIsWithinTheCentralDifferenceBound) {
  const double A = 35.0, s = 0.08, t0 = 0.3;  // rad/s, s, s
  const Vec3 r(0.45, 0.0, 0.05), axis(0.1, 1.0, 0.0);
  const Vec3 u = axis.normalized();
  auto w = [&](double t) { return Vec3(A * std::exp(-0.5 * std::pow((t - t0) / s, 2)) * u); };
  auto wdot = [&](double t) { return Vec3(-(t - t0) / (s * s) * w(t)); };
  auto f = [&](double t) { return Vec3(Vec3(0.0, 0.0, 9.81) + wdot(t).cross(r) + w(t).cross(w(t).cross(r))); };
  const Clipped c = make(61, f, w, 400.0, 1e9);
  ASSERT_GE(clipped_samples(c, 0), 4u);
  // max |w'''| of a Gaussian pulse: A/s^3 max_x |x^3 - 3x| e^{-x^2/2} = 1.38 A / s^3
  const double bound = r.norm() * kDt * kDt / 6.0 * 1.38 * A / (s * s * s);
  const SaturationBridgeResult res = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, {});
  ASSERT_EQ(res.runs_rigid_body, res.runs_bridged);
  ASSERT_GE(res.runs_bridged, 1u);
  const ImuRecording b = apply_bridge(c.rec, res);
  double worst = 0.0, missing = 0.0;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (c.mask[k] & 1u) {
      worst = std::max(worst, std::abs(b.accel_mps2[k].x() - c.truth.accel_mps2[k].x()));
      missing = std::max(missing, std::abs(c.rec.accel_mps2[k].x() - c.truth.accel_mps2[k].x()));
    }
  EXPECT_LT(worst, 2.0 * bound) << "bound " << bound;
  EXPECT_LT(worst, 0.1 * missing);
}

// A clipped accelerometer with a gyro that does not turn: the rigid-body model
// cannot determine r and the polynomial takes over (exact on the quadratic).
TEST(SaturationBridge, RigidBodyFallsBackToThePolynomialWithoutRotation) {
  auto accel = [](double t) { return Vec3(0.0, 0.0, parabola(t, 0.25)); };
  auto gyro = [](double) { return Vec3::Zero().eval(); };
  const Clipped c = make(51, accel, gyro, 100.0, 1e9);
  const SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, {});
  EXPECT_EQ(r.runs_bridged, 1u);
  EXPECT_EQ(r.runs_rigid_body, 0u);
  const ImuRecording b = apply_bridge(c.rec, r);
  for (std::size_t k = 0; k < b.size(); ++k) EXPECT_NEAR(b.accel_mps2[k].z(), c.truth.accel_mps2[k].z(), 1e-9 * 160.0);
}

// A clip at the first or the last sample has no context on one side: left as recorded.
TEST(SaturationBridge, RunsAtTheEndsAreLeftAsRecorded) {
  for (bool at_start : {true, false}) {
    auto accel = [at_start](double t) { return Vec3(0.0, 200.0 - 1000.0 * (at_start ? t : 0.3 - t), 9.8); };
    const Clipped c = make(
        31, accel, [](double) { return Vec3(0.0, 0.0, 1.0); }, 150.0, 1e9);
    ASSERT_GE(clipped_samples(c, 1), 3u);
    ASSERT_TRUE(c.mask[at_start ? 0 : 30] & 2u);
    for (const SaturationBridgeSettings& s : {SaturationBridgeSettings{}, polynomial_settings()}) {
      const SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s);
      EXPECT_EQ(r.runs_bridged, 0u);
      EXPECT_EQ(r.runs_left, 1u);
      EXPECT_EQ(r.samples_left, clipped_samples(c, 1));
      EXPECT_TRUE(r.values.empty());
      EXPECT_TRUE(r.bridged.empty());
    }
  }
}

// A run longer than max_run_s is left as recorded, a shorter one is bridged.
TEST(SaturationBridge, ARunTooLongIsLeftAsRecorded) {
  auto q = [](double t) { return Vec3(parabola(t, 0.3), 0.0, 9.8); };
  const Clipped c = make(
      61, q, [](double) { return Vec3::Zero().eval(); }, 100.0, 1e9);
  const std::size_t run = clipped_samples(c, 0);
  SaturationBridgeSettings s = polynomial_settings();
  s.max_run_s = (static_cast<double>(run) - 1.0) / kRateHz;
  SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s);
  EXPECT_EQ(r.runs_left, 1u);
  EXPECT_EQ(r.samples_left, run);
  EXPECT_TRUE(r.values.empty());
  s.max_run_s = static_cast<double>(run) / kRateHz;
  r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, s);
  EXPECT_EQ(r.runs_bridged, 1u);
  EXPECT_EQ(r.values.size(), run);
}

// impact_samples: in a clipped cluster, the sample where the gyro's rate falls most when it
// falls by at least 15 % of the peak rate in one sample (a ball impact); a rate that winds
// down gently, or a cluster without a run of min_run samples, gives none.
TEST(SaturationBridge, AnImpactIsTheSampleWhereTheRateFallsMostInsideAClip) {
  const std::size_t n = 40, a = 18, b = 22;  // clipped on x over a..b
  auto recording = [&](double fall_share) {
    ImuRecording rec;
    for (std::size_t k = 0; k < n; ++k) {
      rec.t_s.push_back(static_cast<double>(k) * kDt);
      // rising to 30 rad/s at sample 21, then the fall at 22, then a slow decay
      double w = k <= 21 ? 30.0 * static_cast<double>(k) / 21.0 : 30.0 * (1.0 - fall_share) - 0.5 * (k - 22.0);
      rec.gyro_radps.push_back(Vec3(0.0, w, 0.0));
      rec.accel_mps2.push_back(Vec3(k >= a && k <= b ? 300.0 : 10.0, 0.0, 9.8));
    }
    return rec;
  };
  std::vector<SaturationMask> mask(n, 0);
  for (std::size_t k = a; k <= b; ++k) mask[k] = saturation_bit(0);
  EXPECT_EQ(impact_samples(recording(0.25), mask, 3), std::vector<std::size_t>{22});
  EXPECT_TRUE(impact_samples(recording(0.05), mask, 3).empty());  // a gentle slowing: no impact
  EXPECT_TRUE(impact_samples(recording(0.25), mask, 6).empty());  // the cluster's run is too short
  EXPECT_TRUE(impact_samples(recording(0.25), std::vector<SaturationMask>(n, 0), 3).empty());
}

// The clip constraint: where the fit dips below the clip level the recorded
// (clip) value stays; the cap: never beyond max_full_scales full scales.
TEST(SaturationBridge, NeverBelowTheClipNorBeyondTheCap) {
  // a V-shaped notch up into the clip: the parabola through the flanks stays below the level
  auto v = [](double t) { return Vec3(0.0, 0.0, std::abs(t - 0.2) < 0.011 ? 110.0 : 90.0); };
  const Clipped c = make(
      41, v, [](double) { return Vec3::Zero().eval(); }, 100.0, 1e9);
  ASSERT_EQ(clipped_samples(c, 2), 3u);
  const SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, polynomial_settings());
  ASSERT_EQ(r.values.size(), 3u);
  for (const BridgedValue& b : r.values) EXPECT_DOUBLE_EQ(b.value, 100.0);

  auto q = [](double t) { return Vec3(-parabola(t, 0.2), 0.0, 9.8); };
  const Clipped d = make(
      41, q, [](double) { return Vec3::Zero().eval(); }, 100.0, 1e9);
  SaturationBridgeSettings s = polynomial_settings();
  s.max_full_scales = 1.2;  // full scale 100: the bridged values (up to -160) stop at -120
  const SaturationBridgeResult rc = bridge_saturation(d.rec, d.mask, Vec3::Constant(100.0), Vec3::Constant(1e9), s);
  ASSERT_FALSE(rc.values.empty());
  double lowest = 0.0;
  for (const BridgedValue& b : rc.values) {
    EXPECT_GE(b.value, -120.0);
    EXPECT_LE(b.value, -100.0);
    lowest = std::min(lowest, b.value);
  }
  EXPECT_DOUBLE_EQ(lowest, -120.0);
}

// A rail touch the model does not explain (an impact spike on a noisy swing): the fit stays
// below the clip level, the truth is above it. The constrained fit then sits on the level
// (alpha = 0), and the value is the mean of its normal truncated there: the level +
// sigma_in lambda(0), lambda(0) = sqrt(2 / pi), with sigma_out = sigma_in sqrt(1 - 2 / pi).
TEST(SaturationBridge, AFitBelowTheClipGivesTheTruncatedMeanAboveIt) {
  const Vec3 r(0.35, 0.1, -0.3);
  auto w = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(1.0 + 2.0 * u, 20.0 * (1.0 - u * u), -3.0 * u);
  };
  auto wdot = [](double t) {
    const double u = (t - 0.25) / 0.25;
    return Vec3(2.0 / 0.25, -40.0 * u / 0.25, -3.0 / 0.25);
  };
  auto f = [&](double t) {
    const auto k = static_cast<int>(std::lround(t / kDt));
    const double noise = 6.0 * std::sin(1.7 * k) * std::cos(0.37 * k * k);  // deterministic, |.| <= 6 m/s^2
    Vec3 a = Vec3(1.0, -2.0, 9.8) + wdot(t).cross(r) + w(t).cross(w(t).cross(r)) + Vec3::Constant(noise);
    if (k == 25) a.z() = 400.0;  // the impact
    return a;
  };
  const Clipped c = make(51, f, w, 250.0, 1e9);
  ASSERT_EQ(clipped_samples(c, 2), 1u);
  ASSERT_EQ(clipped_samples(c, 0) + clipped_samples(c, 1), 0u);
  const SaturationBridgeResult res = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, {});
  ASSERT_EQ(res.runs_rigid_body, 1u);
  ASSERT_EQ(res.values.size(), 1u);
  const BridgedValue& b = res.values[0];
  EXPECT_EQ(b.sample, 25u);
  ASSERT_GT(b.sigma, 0.0);
  EXPECT_GT(b.value, 250.0);
  const double lambda0 = std::sqrt(2.0 / std::numbers::pi);
  EXPECT_NEAR((b.value - 250.0) / b.sigma, lambda0 / std::sqrt(1.0 - lambda0 * lambda0), 1e-6);
}

TEST(SaturationBridge, NothingSaturatedNothingChanged) {
  const Clipped c = make(
      20, [](double t) { return Vec3(t, 0.0, 9.8); }, [](double) { return Vec3::Zero().eval(); }, 1e9, 1e9);
  const SaturationBridgeResult r = bridge_saturation(c.rec, c.mask, kBigScale, kBigScale, {});
  EXPECT_TRUE(r.values.empty());
  EXPECT_TRUE(r.bridged.empty());
  EXPECT_EQ(r.runs_bridged + r.runs_left, 0u);
}

TEST(SaturationBridge, BadInputAndSettingsThrow) {
  const Clipped c = make(
      20, [](double t) { return Vec3(t, 0.0, 9.8); }, [](double) { return Vec3::Zero().eval(); }, 1e9, 1e9);
  std::vector<std::uint8_t> short_mask(19, 0);
  EXPECT_THROW(bridge_saturation(c.rec, short_mask, kBigScale, kBigScale, {}), InputError);
  SaturationBridgeSettings s;
  s.polynomial_degree = -1;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.min_context_samples = 7;  // > 2 * context_samples
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.max_full_scales = 0.5;
  EXPECT_THROW(s.validate(), InputError);
  s = {};
  s.rigid_robust_iterations = 0;
  EXPECT_THROW(s.validate(), InputError);
  EXPECT_NO_THROW(SaturationBridgeSettings{}.validate());
}

}  // namespace
}  // namespace kt
