// The SHOE stationary detector on constructed still/motion boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {
namespace {

TEST(ChiSquare, WilsonHilfertyMatchesTables) {
  EXPECT_NEAR(chi_square_quantile(16, 2.3263), 32.000, 0.15);   // chi2_0.99(16) = 32.000
  EXPECT_NEAR(chi_square_quantile(100, 2.3263), 135.807, 0.2);  // chi2_0.99(100) = 135.807
}

/// Still (noise only) except in the given [begin, end) sample ranges, where the
/// sensor spins at 4 rad/s and accelerates at 15 m/s^2.
ImuRecording make(double rate_hz, std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& motions) {
  std::mt19937 rng(7);
  std::normal_distribution<double> na(0.0, 0.03), ng(0.0, 0.003);
  ImuRecording rec;
  rec.nominal_rate_hz = rate_hz;
  for (std::size_t k = 0; k < n; ++k) {
    rec.t_s.push_back(static_cast<double>(k) / rate_hz);
    Vec3 a(na(rng), na(rng), 9.81 + na(rng)), g(ng(rng) + 0.01, ng(rng), ng(rng));
    for (auto [b, e] : motions) {
      if (k >= b && k < e) {
        a += Vec3(15.0, 0.0, 5.0);
        g += Vec3(0.0, 4.0, 0.0);
      }
    }
    rec.accel_mps2.push_back(a);
    rec.gyro_radps.push_back(g);
  }
  return rec;
}

TEST(ShoeDetector, FindsBoundariesWithinHalfAWindow) {
  for (double rate : {100.0, 400.0, 1000.0}) {
    const auto r = [&](double s) { return static_cast<std::size_t>(s * rate); };
    const ImuRecording rec =
        make(rate, r(3.0), {{r(1.0), r(1.5)}, {r(1.56), r(2.0)}});  // a 60 ms plant between two motions
    const ShoeResult res = detect_stationary(rec, rate, {}, ShoeSettings{});
    EXPECT_TRUE(res.noise_from_recording);
    const std::size_t w = static_cast<std::size_t>(res.window_samples);
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const bool moving = (k >= r(1.0) && k < r(1.5)) || (k >= r(1.56) && k < r(2.0));
      const auto dist = [&](std::size_t b) { return k > b ? k - b : b - k; };
      const bool near = dist(r(1.0)) <= w / 2 + 1 || dist(r(1.5)) <= w / 2 + 1 || dist(r(1.56)) <= w / 2 + 1 ||
                        dist(r(2.0)) <= w / 2 + 1;
      if (!near) {
        EXPECT_EQ(res.stationary[k], moving ? 0 : 1) << "rate " << rate << " sample " << k;
      }
    }
    // The short plant is found.
    std::size_t plant = 0;
    for (std::size_t k = r(1.5); k < r(1.56); ++k) plant += res.stationary[k];
    EXPECT_GE(plant, 1u) << rate;
  }
}

TEST(ShoeDetector, SaturatedSamplesAreNeverStill) {
  const ImuRecording rec = make(100.0, 300, {});
  std::vector<std::uint8_t> sat(300, 0);
  sat[150] = 1;
  const ShoeResult res = detect_stationary(rec, 100.0, sat, ShoeSettings{});
  EXPECT_EQ(res.stationary[150], 0);
  EXPECT_EQ(res.stationary[149], 1);
}

TEST(ShoeDetector, TooShortRecordingIsAnInputError) {
  const ImuRecording rec = make(100.0, 2, {});
  EXPECT_THROW(detect_stationary(rec, 100.0, {}, ShoeSettings{}), InputError);
}

}  // namespace
}  // namespace kt

namespace kt {
namespace {

/// A foot that rests 0.5 s, then `strides` strides of a swing of `swing_s`
/// (rates of 6-8 rad/s, 15-25 m/s^2 off gravity) and a stance of `stance_s`
/// whose foot rolls at `roll_radps` with `stance_accel_noise` m/s^2 of
/// residual motion. Returns the recording and the stance intervals.
struct Gait {
  ImuRecording rec;
  std::vector<std::pair<double, double>> stances;
};
Gait make_gait(double rate_hz, int strides, double swing_s, double stance_s, double roll_radps,
               double stance_accel_noise, double still_middle_s = 0.0) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  Gait g;
  g.rec.nominal_rate_hz = rate_hz;
  const double cycle = swing_s + stance_s, t_end = 0.5 + strides * cycle + 0.5;
  for (double t = 0.0; t < t_end; t += 1.0 / rate_hz) {
    Vec3 a(0.03 * n01(rng), 0.03 * n01(rng), 9.81 + 0.03 * n01(rng)),
        w(0.003 * n01(rng), 0.003 * n01(rng), 0.003 * n01(rng));
    const double u = t - 0.5;
    const int i = static_cast<int>(std::floor(u / cycle));
    if (u >= 0.0 && i < strides) {
      const double s = u - i * cycle;
      if (s < swing_s) {  // swing: fast rotation and large specific force
        const double ph = 3.14159265358979 * s / swing_s;
        w += Vec3(0.5, 8.0 * std::sin(2 * ph), 0.3);
        a += Vec3(25.0 * std::sin(ph), 0.0, 15.0 * std::cos(ph));
      } else if (std::abs(s - swing_s - 0.5 * stance_s) < 0.5 * still_middle_s) {  // a still moment mid-stance
      } else {                                                                     // stance: the foot rolls heel to toe
        w += Vec3(0.1 * n01(rng), roll_radps + 0.1 * n01(rng), 0.1 * n01(rng));
        a += stance_accel_noise * Vec3(n01(rng), n01(rng), n01(rng));
      }
    }
    g.rec.t_s.push_back(t);
    g.rec.accel_mps2.push_back(a);
    g.rec.gyro_radps.push_back(w);
  }
  for (int i = 0; i < strides; ++i) g.stances.push_back({0.5 + i * cycle + swing_s, 0.5 + (i + 1) * cycle});
  return g;
}

/// Per stance: how many samples of each kind; and the kinds outside stances and the rests.
struct Found {
  std::vector<int> still, candidate;
  int swing_marked = 0;
};
Found count(const Gait& g, const ShoeResult& r) {
  Found f;
  f.still.assign(g.stances.size(), 0);
  f.candidate.assign(g.stances.size(), 0);
  for (std::size_t k = 0; k < r.stationary.size(); ++k) {
    const double t = g.rec.t_s[k];
    bool in_stance = false;
    for (std::size_t i = 0; i < g.stances.size(); ++i)
      if (t >= g.stances[i].first && t < g.stances[i].second) {
        in_stance = true;
        f.still[i] += r.stationary[k] == kStill;
        f.candidate[i] += r.stationary[k] == kCandidateStance;
      }
    const bool rest = t < 0.5 || t >= g.stances.back().second;
    if (!in_stance && !rest && r.stationary[k] != kMoving) ++f.swing_marked;
  }
  return f;
}

// Running: 120 ms stances rolling at 0.7 rad/s with 1.5 m/s^2 of residual
// motion, far outside the planted-foot tolerance: no still sample there, but
// every stance is a candidate and no swing sample is, at 100 Hz to 1 kHz.
TEST(ShoeDetector, FindsEveryStanceOfARunningFootAsACandidate) {
  for (double rate : {100.0, 200.0, 1000.0}) {
    const Gait g = make_gait(rate, 10, 0.4, 0.12, 0.7, 1.5);
    const ShoeResult r = detect_stationary(g.rec, rate, {}, ShoeSettings{});
    const Found f = count(g, r);
    // (the last stance runs into the final rest: it is that rest's start)
    for (std::size_t i = 0; i + 1 < g.stances.size(); ++i) {
      EXPECT_EQ(f.still[i], 0) << rate << " Hz, stance " << i;
      EXPECT_GT(f.candidate[i], 0) << rate << " Hz, stance " << i;
    }
    EXPECT_EQ(f.swing_marked, 0) << rate << " Hz";
    EXPECT_EQ(r.stationary[0], kStill);
  }
}

// A running stance whose middle 40 ms is planted (still samples): the candidate
// around that short still run is the stance, its still samples stay still, at
// 100 Hz and 1 kHz; the swing is never marked.
TEST(ShoeDetector, AShortStillMomentOfARunningStanceKeepsItsCandidate) {
  for (double rate : {100.0, 1000.0}) {
    const Gait g = make_gait(rate, 10, 0.4, 0.16, 0.7, 1.5, 0.04);
    const ShoeResult r = detect_stationary(g.rec, rate, {}, ShoeSettings{});
    const Found f = count(g, r);
    int with_still = 0;
    for (std::size_t i = 0; i + 1 < g.stances.size(); ++i) {
      EXPECT_GT(f.candidate[i], 0) << rate << " Hz, stance " << i;
      EXPECT_LT(f.still[i], 0.05 * rate) << rate << " Hz, stance " << i;
      with_still += f.still[i] > 0;
    }
    EXPECT_GT(with_still, 0) << rate << " Hz: the still moments must be still samples for this test";
    EXPECT_EQ(f.swing_marked, 0) << rate << " Hz";
    // Were every still run to exclude the candidates around it, those stances would be lost.
    ShoeSettings every_run;
    every_run.stance_min_still_run_s = 0.0;
    const Found lost = count(g, detect_stationary(g.rec, rate, {}, every_run));
    for (std::size_t i = 0; i + 1 < g.stances.size(); ++i)
      if (lost.still[i] > 0) {
        EXPECT_EQ(lost.candidate[i], 0) << rate << " Hz, stance " << i;
      }
  }
}

// Slow walking with the same settings: long, nearly still stances are still
// samples, never widened by candidates, and the swing stays moving.
TEST(ShoeDetector, SlowWalkingStancesStayStillWithTheSameSettings) {
  for (double rate : {100.0, 1000.0}) {
    const Gait g = make_gait(rate, 6, 0.6, 0.6, 0.02, 0.05);
    const ShoeResult r = detect_stationary(g.rec, rate, {}, ShoeSettings{});
    const Found f = count(g, r);
    for (std::size_t i = 0; i < g.stances.size(); ++i) {
      EXPECT_GT(f.still[i], 0.8 * 0.6 * rate) << rate << " Hz, stance " << i;
      EXPECT_EQ(f.candidate[i], 0) << rate << " Hz, stance " << i;
    }
    EXPECT_EQ(f.swing_marked, 0) << rate << " Hz";
  }
}

// With the candidate tolerances at 0 the running stances are not found at
// all: the test above needs the second statistic.
TEST(ShoeDetector, WithoutTheStanceStatisticARunHasNoStance) {
  const Gait g = make_gait(100.0, 10, 0.4, 0.12, 0.7, 1.5);
  ShoeSettings s;
  s.stance_accel_tolerance_mps2 = 0.0;
  const Found f = count(g, detect_stationary(g.rec, 100.0, {}, s));
  for (std::size_t i = 0; i < g.stances.size(); ++i) EXPECT_EQ(f.still[i] + f.candidate[i], 0);
}

}  // namespace
}  // namespace kt
