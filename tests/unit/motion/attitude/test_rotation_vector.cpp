// Attitude integration against closed-form rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kicktrack/motion/attitude/rotation_vector.hpp"

namespace kt {
namespace {

double angle_between(const Quat& a, const Quat& b) { return quat_log(a.inverse() * b).norm(); }

/// A random gyro record: time steps of dt_s with a repeated stamp every
/// `repeat_every` samples, and a rate that follows w <- decay w + scale N(0, I).
struct RandomRates {
  std::vector<double> t;
  std::vector<Vec3> g;
};
RandomRates random_rates(unsigned seed, std::size_t n, double dt_s, std::size_t repeat_every, double decay,
                         double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  RandomRates r{std::vector<double>(n), std::vector<Vec3>(n)};
  Vec3 w = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    r.t[k] = k == 0 ? 0.0 : r.t[k - 1] + (k % repeat_every == 0 ? 0.0 : dt_s);
    w = decay * w + Vec3(n01(rng), n01(rng), n01(rng)) * scale;
    r.g[k] = w;
  }
  return r;
}

TEST(RotationVector, ConstantRateIsExactAboutEachAxis) {
  for (int axis = 0; axis < 4; ++axis) {
    const Vec3 w = axis < 3 ? Vec3(Vec3::Unit(axis) * 20.0)
                            : Vec3(Vec3(1, -2, 0.5).normalized() * 20.0);  // 20 rad/s: 11.5 deg per sample
    const std::size_t n = 101;
    std::vector<double> t(n);
    std::vector<Vec3> g(n, w);
    for (std::size_t k = 0; k < n; ++k) t[k] = 0.01 * static_cast<double>(k);
    const Quat q0(Eigen::AngleAxisd(0.7, Vec3(1, 1, 0).normalized()));
    for (auto u : {AttitudeUpdate::RotationVector, AttitudeUpdate::ConingCorrected}) {
      const AttitudeTrack tr = integrate_attitude(t, g, Vec3::Zero(), q0, u);
      const Quat truth = q0 * quat_exp(w * 1.0);
      EXPECT_LT(angle_between(tr.q_world_sensor.back(), truth), 1e-12);
      EXPECT_LT(angle_between(tr.q_mid[50], q0 * quat_exp(w * 0.495)), 1e-12);
    }
    // The paper's first-order update is far off at this rate.
    const AttitudeTrack fo = integrate_attitude(t, g, Vec3::Zero(), q0, AttitudeUpdate::FirstOrder);
    EXPECT_GT(angle_between(fo.q_world_sensor.back(), q0 * quat_exp(w * 1.0)), 0.05);
  }
}

TEST(RotationVector, BiasIsRemovedAndRepeatedTimestampIsNoStep) {
  const Vec3 bias(0.01, -0.02, 0.03);
  std::vector<double> t = {0.0, 0.01, 0.01, 0.02};
  std::vector<Vec3> g(4, Vec3(1.0, 0.0, 0.0) + bias);
  const AttitudeTrack tr = integrate_attitude(t, g, bias, Quat::Identity());
  EXPECT_LT(angle_between(tr.q_world_sensor[2], tr.q_world_sensor[1]), 1e-15);
  EXPECT_LT(angle_between(tr.q_world_sensor[3], quat_exp(Vec3(0.02, 0, 0))), 1e-12);
}

// Coning: a rate whose axis turns (w = [cos(ct), sin(ct), 0] * W) has no closed
// form for the attitude, so the truth is a 100x finer rotation-vector integration
// of the exact interval means; coning correction must beat the plain update.
TEST(RotationVector, ConingCorrectionReducesErrorForATurningAxis) {
  const double W = 15.0, c = 8.0, dt = 0.01;
  auto mean_rate = [&](double a, double b) {  // exact interval mean of w(t)
    return Vec3(W * (std::sin(c * b) - std::sin(c * a)) / (c * (b - a)),
                W * (std::cos(c * a) - std::cos(c * b)) / (c * (b - a)), 0.0);
  };
  std::vector<double> t;
  std::vector<Vec3> g;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(k * dt);
    g.push_back(k == 0 ? mean_rate(-dt, 0) : mean_rate((k - 1) * dt, k * dt));
  }
  std::vector<double> tf;
  std::vector<Vec3> gf;
  const int m = 100;
  for (int k = 0; k <= 100 * m; ++k) {
    const double tt = k * dt / m;
    tf.push_back(tt);
    gf.push_back(k == 0 ? Vec3::Zero() : mean_rate(tt - dt / m, tt));
  }
  const Quat truth =
      integrate_attitude(tf, gf, Vec3::Zero(), Quat::Identity(), AttitudeUpdate::ConingCorrected).q_world_sensor.back();
  const double e_rv = angle_between(
      integrate_attitude(t, g, Vec3::Zero(), Quat::Identity(), AttitudeUpdate::RotationVector).q_world_sensor.back(),
      truth);
  const double e_cc = angle_between(
      integrate_attitude(t, g, Vec3::Zero(), Quat::Identity(), AttitudeUpdate::ConingCorrected).q_world_sensor.back(),
      truth);
  const double e_fo = angle_between(
      integrate_attitude(t, g, Vec3::Zero(), Quat::Identity(), AttitudeUpdate::FirstOrder).q_world_sensor.back(),
      truth);
  EXPECT_LT(e_cc, 0.2 * e_rv);
  EXPECT_LT(e_rv, e_fo);
  EXPECT_LT(e_cc, 2e-3);
}

// Exp(phi) and Exp(phi/2) by the series (<= 2 rad) and by quat_exp (above):
// the same quaternions as quat_exp to rounding, at and around the switch.
TEST(RotationVector, ExpFullAndHalfMatchesQuatExp) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  double worst = 0.0, worst_norm = 0.0;
  for (double a : {0.0, 1e-300, 1e-12, 1e-8, 1e-6, 1e-4, 1e-2, 0.1, 0.35, 0.7, 1.0, 1.5, 1.9, 1.999999, 2.0, 2.000001,
                   2.5, 3.1, 3.14159}) {
    for (int r = 0; r < 50; ++r) {
      const Vec3 phi = Vec3(n01(rng), n01(rng), n01(rng)).normalized() * a;
      const ExpFullHalf e = exp_full_and_half(phi);
      worst = std::max({worst, (e.full.coeffs() - quat_exp(phi).coeffs()).cwiseAbs().maxCoeff(),
                        (e.half.coeffs() - quat_exp(0.5 * phi).coeffs()).cwiseAbs().maxCoeff()});
      worst_norm = std::max({worst_norm, std::abs(e.full.norm() - 1.0), std::abs(e.half.norm() - 1.0)});
    }
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(worst_norm, 1e-15);
  // exactly the identity for a zero increment (a repeated time stamp)
  const ExpFullHalf z = exp_full_and_half(Vec3::Zero());
  EXPECT_EQ(z.full.coeffs(), Quat::Identity().coeffs());
  EXPECT_EQ(z.half.coeffs(), Quat::Identity().coeffs());
}

// Constant rate, per-sample angles from tiny to beyond the series' 2 rad, and
// lengths that end anywhere in a block of the batch integration: the closed
// form q0 (x) Exp(w t).
TEST(RotationVector, ConstantRateIsExactAcrossTheSeriesSwitch) {
  const Vec3 axis = Vec3(0.2, -0.9, 0.4).normalized();
  const Quat q0(Eigen::AngleAxisd(-1.1, Vec3(0.3, 0.1, 1.0).normalized()));
  for (double per_sample : {1e-9, 1e-3, 0.2, 1.0, 1.99, 2.01, 2.8}) {
    for (std::size_t n : {1u, 2u, 3u, 128u, 129u, 130u, 300u}) {
      const double dt = 0.01;
      const Vec3 w = axis * (per_sample / dt);
      std::vector<double> t(n);
      for (std::size_t k = 0; k < n; ++k) t[k] = dt * static_cast<double>(k);
      const std::vector<Vec3> g(n, w);
      for (auto u : {AttitudeUpdate::RotationVector, AttitudeUpdate::ConingCorrected}) {
        const AttitudeTrack tr = integrate_attitude(t, g, Vec3::Zero(), q0, u);
        ASSERT_EQ(tr.q_world_sensor.size(), n);
        EXPECT_EQ(tr.q_world_sensor[0].coeffs(), q0.coeffs());
        double worst = 0.0;
        for (std::size_t k = 1; k < n; ++k) {
          worst = std::max(worst, angle_between(tr.q_world_sensor[k], q0 * quat_exp(w * t[k])));
          worst = std::max(worst, angle_between(tr.q_mid[k], q0 * quat_exp(w * (t[k] - 0.5 * dt))));
        }
        EXPECT_LT(worst, 1e-14 * std::max(1.0, static_cast<double>(n) * per_sample))
            << per_sample << " rad/sample, n " << n;
      }
    }
  }
}

// A fixed axis with a varying rate theta(t) = A sin(W t) + B t and jittered
// time steps: the rotation-vector update of the exact interval means is exact
// (the coning term of parallel increments is zero), q(t_k) = q0 (x) Exp(u theta(t_k)).
TEST(RotationVector, FixedAxisVaryingRateIsExact) {
  const Vec3 u = Vec3(1.0, 2.0, -0.5).normalized();
  const double A = 3.0, W = 9.0, B = 4.0;
  auto theta = [&](double t) { return A * std::sin(W * t) + B * t; };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.7, 1.3);
  std::vector<double> t = {0.0};
  while (t.back() < 2.0) t.push_back(t.back() + 0.01 * jitter(rng));
  std::vector<Vec3> g(t.size(), Vec3::Zero());
  for (std::size_t k = 1; k < t.size(); ++k) g[k] = u * ((theta(t[k]) - theta(t[k - 1])) / (t[k] - t[k - 1]));
  const Quat q0(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const AttitudeTrack tr = integrate_attitude(t, g, Vec3::Zero(), q0);
  double worst = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    worst = std::max(worst, angle_between(tr.q_world_sensor[k], q0 * quat_exp(u * theta(t[k]))));
    worst = std::max(worst, angle_between(tr.q_mid[k], q0 * quat_exp(u * (0.5 * (theta(t[k]) + theta(t[k - 1]))))));
  }
  EXPECT_LT(worst, 1e-13);
}

// Classic coning: q(t) = [cos(b/2), sin(b/2) cos(W t), sin(b/2) sin(W t), 0], whose
// body rate is w = (-W sin b sin Wt, W sin b cos Wt, -2 W sin^2(b/2)) (from
// w = 2 q* (x) dq/dt), sampled as exact interval means. The rotation-vector
// update drifts about z (the coning error); the coning correction removes most of it.
TEST(RotationVector, ClassicConingAgainstItsClosedForm) {
  const double b = 0.3, W = 2.0 * M_PI * 4.0, dt = 0.01;
  auto truth = [&](double t) {
    return Quat(std::cos(b / 2), std::sin(b / 2) * std::cos(W * t), std::sin(b / 2) * std::sin(W * t), 0.0);
  };
  const std::size_t n = 201;  // 2 s, 8 cones
  std::vector<double> t(n);
  std::vector<Vec3> g(n, Vec3::Zero());
  for (std::size_t k = 0; k < n; ++k) t[k] = dt * static_cast<double>(k);
  for (std::size_t k = 1; k < n; ++k) {
    const double a = t[k - 1], c = t[k];
    g[k] = Vec3(-std::sin(b) * (std::cos(W * a) - std::cos(W * c)), std::sin(b) * (std::sin(W * c) - std::sin(W * a)),
                -2.0 * W * std::sin(b / 2) * std::sin(b / 2) * dt) /
           dt;
  }
  const Quat q0 = truth(0.0);
  const double e_rv =
      angle_between(integrate_attitude(t, g, Vec3::Zero(), q0, AttitudeUpdate::RotationVector).q_world_sensor.back(),
                    truth(t.back()));
  const double e_cc =
      angle_between(integrate_attitude(t, g, Vec3::Zero(), q0, AttitudeUpdate::ConingCorrected).q_world_sensor.back(),
                    truth(t.back()));
  EXPECT_GT(e_rv, 1e-2);
  EXPECT_LT(e_cc, 0.05 * e_rv);
  EXPECT_LT(e_cc, 1e-3);
}

// The batch integration against the formula it replaced (one quat_exp per
// step, exact normalisation) and against chaining attitude_step (the ESKF's
// path): fast rotation at 100 Hz with steps beyond 2 rad, a bias and repeated
// time stamps, over 20 000 samples (157 blocks).
TEST(RotationVector, BatchEqualsPreviousFormulaAndAttitudeStep) {
  const std::size_t n = 20000;
  // a repeated time stamp now and then, |w| up to ~100 rad/s
  auto [t, g] = random_rates(11, n, 0.01, 997, 0.98, 6.0);
  for (std::size_t k = 0; k < n; k += 1500) g[k] = Vec3(250.0, -80.0, 30.0);  // 2.7 rad in one sample
  const Vec3 bias(0.05, -0.02, 0.01);
  const Quat q0(Eigen::AngleAxisd(2.0, Vec3(1, -1, 2).normalized()));
  for (auto u : {AttitudeUpdate::RotationVector, AttitudeUpdate::ConingCorrected}) {
    const AttitudeTrack tr = integrate_attitude(t, g, bias, q0, u);
    Quat q_ref = q0, q_step = q0;
    Vec3 alpha_prev = Vec3::Zero(), alpha_step = Vec3::Zero();
    double d_ref = 0.0, d_step = 0.0, d_norm = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const double dt = t[k] - t[k - 1];
      if (dt > 0.0) {
        const Vec3 alpha = (g[k] - bias) * dt;
        const Vec3 phi = u == AttitudeUpdate::ConingCorrected ? Vec3(alpha + alpha_prev.cross(alpha) / 12.0) : alpha;
        const Quat mid = q_ref * quat_exp(0.5 * phi);
        q_ref = (q_ref * quat_exp(phi)).normalized();
        alpha_prev = alpha;
        d_ref = std::max(d_ref, angle_between(tr.q_mid[k], mid));
      }
      d_ref = std::max(d_ref, angle_between(tr.q_world_sensor[k], q_ref));
      const AttitudeStep st = attitude_step(q_step, g[k] - bias, dt, alpha_step, u);
      q_step = st.q_end;
      alpha_step = st.alpha;
      d_step = std::max({d_step, angle_between(tr.q_world_sensor[k], st.q_end), angle_between(tr.q_mid[k], st.q_mid)});
      d_norm = std::max({d_norm, std::abs(tr.q_world_sensor[k].norm() - 1.0), std::abs(tr.q_mid[k].norm() - 1.0)});
    }
    EXPECT_LT(d_ref, 1e-13);
    EXPECT_LT(d_step, 1e-13);
    EXPECT_LT(d_norm, 1e-15);
    std::printf("%s: max angle to the previous formula %.2e rad, to attitude_step %.2e rad, max ||q|-1| %.2e\n",
                u == AttitudeUpdate::ConingCorrected ? "coning" : "rotation vector", d_ref, d_step, d_norm);
  }
}

// Stretches chained with integrate_attitude_span (as the smoothed filter calls
// it, one stretch per block between its nodes, with its own bias) must give the
// whole-recording batch's values to rounding, across repeated time stamps and
// stretches of 1 to 300 samples (shorter and longer than the batch's 128).
TEST(RotationVector, ChainedStretchesEqualTheWholeBatch) {
  const std::size_t n = 5000;
  const auto [t, g] = random_rates(5, n, 0.004, 331, 0.95, 3.0);
  const Vec3 bias(0.02, 0.01, -0.03);
  const Quat q0(Eigen::AngleAxisd(0.7, Vec3(1, 2, -1).normalized()));
  const AttitudeTrack whole = integrate_attitude(t, g, bias, q0);
  std::vector<Vec3> w_unbiased(n);
  for (std::size_t k = 0; k < n; ++k) w_unbiased[k] = g[k] - bias;
  std::vector<Quat> q_end(n), q_mid(n);
  Quat q = q0;
  Vec3 alpha_prev = Vec3::Zero();
  double d = 0.0;
  const std::size_t lengths[] = {1, 2, 20, 127, 128, 129, 300, 7};
  std::size_t start = 0;  // the sample before the stretch
  for (std::size_t i = 0; start + 1 < n; ++i) {
    const std::size_t m = std::min(lengths[i % 8], n - 1 - start);
    const Quat last = integrate_attitude_span(&t[start], &w_unbiased[start + 1], m, q, alpha_prev, &q_end[start + 1],
                                              &q_mid[start + 1]);
    EXPECT_EQ(last.coeffs(), q_end[start + m].coeffs());
    q = last;
    start += m;
  }
  for (std::size_t k = 1; k < n; ++k)
    d = std::max({d, angle_between(q_end[k], whole.q_world_sensor[k]), angle_between(q_mid[k], whole.q_mid[k])});
  EXPECT_LT(d, 1e-13);
  Vec3 unchanged = Vec3::Ones();
  EXPECT_EQ(integrate_attitude_span(&t[0], &w_unbiased[1], 0, q0, unchanged, nullptr, nullptr).coeffs(), q0.coeffs());
  EXPECT_EQ(unchanged, Vec3::Ones());
}

}  // namespace
}  // namespace kt
