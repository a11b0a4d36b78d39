// detect_saturation (sensor/saturation.hpp): plateaus without a known full scale (runs of
// >= min_run samples at an axis's recording-wide extreme), the full-scale rule, and rail touches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "kicktrack/sensor/saturation.hpp"

namespace {

using kt::ImuRecording;
using kt::Vec3;

ImuRecording recording_of(std::size_t n) {
  ImuRecording rec;
  for (std::size_t k = 0; k < n; ++k) rec.t_s.push_back(0.001 * static_cast<double>(k));
  rec.accel_mps2.assign(n, Vec3(0.1, 0.2, 9.8));
  rec.gyro_radps.assign(n, Vec3(0.01, -0.02, 0.03));
  return rec;
}

/// The definition, axis by axis and run by run (the straightforward form).
std::vector<std::uint8_t> reference(const ImuRecording& rec, const kt::SaturationSettings& s) {
  std::vector<std::uint8_t> mask(rec.size(), 0);
  for (int sensor = 0; sensor < 2; ++sensor) {
    const std::vector<Vec3>& x = sensor == 0 ? rec.accel_mps2 : rec.gyro_radps;
    for (int axis = 0; axis < 3; ++axis) {
      const auto bit = static_cast<std::uint8_t>(1u << (axis + 3 * sensor));
      double hi = x[0][axis], lo = x[0][axis];
      for (const Vec3& v : x) hi = std::max(hi, v[axis]), lo = std::min(lo, v[axis]);
      const double min_level = sensor == 0 ? s.min_plateau_accel_mps2 : s.min_plateau_gyro_radps;
      for (const double e : {hi, lo}) {
        if (e == 0.0 || std::abs(e) < min_level) continue;
        for (std::size_t k = 0; k < x.size();) {
          std::size_t end = k;
          while (end < x.size() && std::abs(x[end][axis] - e) <= std::abs(e) * s.plateau_rel_tol) ++end;
          if (end - k >= static_cast<std::size_t>(s.min_run))
            for (std::size_t j = k; j < end; ++j) mask[j] |= bit;
          k = end > k ? end : k + 1;
        }
      }
    }
  }
  return mask;
}

TEST(Saturation, PlateausAtTheExtremesOfLengthMinRunOrMoreAreMarked) {
  ImuRecording rec = recording_of(40);
  // accel x: a plateau of 5 samples at its maximum 150 (10..14), a touch of 2 samples at its minimum -150 (20, 21)
  for (std::size_t k = 10; k < 15; ++k) rec.accel_mps2[k].x() = 150.0;
  rec.accel_mps2[20].x() = rec.accel_mps2[21].x() = -150.0;
  // gyro z: a ramp (its maximum, at the last sample, is touched once), and exactly
  // 3 samples (min_run) at its minimum, one of them within the relative tolerance
  for (std::size_t k = 0; k < rec.size(); ++k) rec.gyro_radps[k].z() = 0.001 * static_cast<double>(k);
  rec.gyro_radps[30].z() = rec.gyro_radps[31].z() = -30.0;
  rec.gyro_radps[32].z() = -30.0 * (1.0 + 0.5e-6);
  const auto mask = kt::detect_saturation(rec, {});
  for (std::size_t k = 0; k < rec.size(); ++k) {
    std::uint8_t expected = 0;
    if (k >= 10 && k < 15) expected |= 1u;       // accel x
    if (k >= 30 && k < 33) expected |= 1u << 5;  // gyro z
    // accel y, z and gyro x, y are constant (every sample sits at the extreme, a run of 40)
    // but below the smallest full scale there is (2 g, 125 deg/s): not a clip
    EXPECT_EQ(int(mask[k]), int(expected)) << "sample " << k;
  }
}

TEST(Saturation, AConstantAxisIsAPlateauOnlyAtAPlausibleFullScale) {
  // Noise-free still data: the z axis sits at 1 g, its extreme, in every sample.
  ImuRecording rec = recording_of(100);
  const auto still = kt::detect_saturation(rec, {});
  EXPECT_TRUE(std::all_of(still.begin(), still.end(), [](std::uint8_t b) { return b == 0; }));
  // The same with a clip at +16 g (a +-16 g sensor) for 10 samples and a gyro clip at 2000 deg/s.
  for (std::size_t k = 40; k < 50; ++k) {
    rec.accel_mps2[k].x() = 16.0 * 9.80665;
    rec.gyro_radps[k].z() = 2000.0 * 0.017453292519943295;
  }
  const auto clipped = kt::detect_saturation(rec, {});
  for (std::size_t k = 0; k < rec.size(); ++k)
    EXPECT_EQ(int(clipped[k]), (k >= 40 && k < 50) ? int(1u | (1u << 5)) : 0) << "sample " << k;
  // Below the floor (a plateau at 1.5 g) only when the floor is lowered.
  for (std::size_t k = 40; k < 50; ++k) rec.accel_mps2[k].x() = 1.5 * 9.80665;
  EXPECT_EQ(kt::detect_saturation(rec, {})[45] & 1u, 0);
  kt::SaturationSettings low;
  low.min_plateau_accel_mps2 = 0.0;
  EXPECT_NE(kt::detect_saturation(rec, low)[45] & 1u, 0);
}

TEST(Saturation, OneSampleLessThanMinRunIsNotAPlateau) {
  ImuRecording rec = recording_of(20);
  for (std::size_t k = 0; k < rec.size(); ++k) rec.gyro_radps[k] = Vec3(std::sin(0.3 * k), std::cos(0.2 * k), 0.1 * k);
  rec.gyro_radps[5].x() = rec.gyro_radps[6].x() = 2.0;  // the maximum, twice
  kt::SaturationSettings s;
  s.min_plateau_gyro_radps = 0.0;  // 2 rad/s is below the smallest gyro range; the run length is tested here
  s.min_run = 3;
  EXPECT_EQ(kt::detect_saturation(rec, s)[5] & (1u << 3), 0);
  s.min_run = 2;
  EXPECT_NE(kt::detect_saturation(rec, s)[5] & (1u << 3), 0);
  EXPECT_NE(kt::detect_saturation(rec, s)[6] & (1u << 3), 0);
  EXPECT_EQ(kt::detect_saturation(rec, s)[7] & (1u << 3), 0);
}

TEST(Saturation, EqualsTheRunByRunDefinitionOnClippedNoise) {
  // Coarsely quantised noise clipped at +-limit: many plateaus of every length at both extremes.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  ImuRecording rec = recording_of(20000);
  for (std::size_t k = 0; k < rec.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      const double limit = 0.5 + 0.25 * a;  // (in standard deviations: 30 % to 14 % of the samples at each limit)
      rec.accel_mps2[k][a] = std::clamp(std::round(4.0 * noise(rng)) / 4.0, -limit, limit) * 9.8;
      rec.gyro_radps[k][a] = std::clamp(std::round(8.0 * noise(rng)) / 8.0, -limit, limit + 0.25);
    }
  for (const int min_run : {1, 2, 3, 5}) {
    kt::SaturationSettings s;
    s.min_run = min_run;
    s.min_plateau_accel_mps2 = s.min_plateau_gyro_radps = 0.0;  // the run logic, at any level
    s.standard_accel_ranges_g.clear();                          // the plateau rule alone (no rail touches)
    s.standard_gyro_ranges_dps.clear();
    const auto got = kt::detect_saturation(rec, s);
    const auto want = reference(rec, s);
    std::size_t marked = 0;
    for (std::size_t k = 0; k < rec.size(); ++k) {
      ASSERT_EQ(int(got[k]), int(want[k])) << "sample " << k << ", min_run " << min_run;
      marked += got[k] != 0;
    }
    EXPECT_GT(marked, 100u) << "the test data should hold plateaus; min_run " << min_run;
  }
}

// Recordings where few samples come near the extremes (the one-pass candidate search)
// and where many do (a ramp: every sample is a new maximum; long clipped stretches), each
// against the definition, at the default tolerance, at zero tolerance and at a wide one.
TEST(Saturation, EqualsTheRunByRunDefinitionOnSparseAndDensePlateaus) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::size_t n = 60000;
  std::vector<ImuRecording> cases;
  {  // a random walk with bursts clipped at +-full scale (a few % of the samples), values with 7 digits
    ImuRecording rec = recording_of(n);
    Vec3 a(0.1, 0.2, 9.8), g(0.0, 0.0, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const bool burst = (k / 2000) % 7 == 3;
      for (int i = 0; i < 3; ++i) {
        a[i] += (burst ? 40.0 : 0.3) * noise(rng) - 0.01 * a[i];
        g[i] += (burst ? 5.0 : 0.05) * noise(rng) - 0.01 * g[i];
        rec.accel_mps2[k][i] = std::round(std::clamp(a[i], -156.9064, 156.9064) * 1e4) / 1e4;
        rec.gyro_radps[k][i] = std::round(std::clamp(g[i], -34.9066, 34.9066) * 1e5) / 1e5;
      }
    }
    cases.push_back(rec);
  }
  {  // short stretches hovering at the edge of the default tolerance band (0.999 in, 1.001 out)
    ImuRecording rec = recording_of(n);
    const double f[8] = {0.0, 0.5, 0.999, 0.2, 1.001, 0.0, 0.3, 0.9};  // runs of 4 and 3 at the default band
    for (std::size_t k = 0; k < n; ++k)
      for (int i = 0; i < 3; ++i) {
        const double e = 50.0 * (i + 1);
        const std::size_t j = (k + 100 * i) % 997;
        const double u = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
        rec.accel_mps2[k][i] = j < 8 ? e - e * 1e-6 * f[j] : j >= 400 && j < 408 ? -e + e * 1e-6 * f[j - 400] : e * u;
        rec.gyro_radps[k][i] = rec.accel_mps2[k][i] / 10.0;
      }
    cases.push_back(rec);
  }
  {  // a ramp: every sample a new maximum (too many candidates: the two-pass search)
    ImuRecording rec = recording_of(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double x = 30.0 * static_cast<double>(k) / static_cast<double>(n);
      rec.accel_mps2[k] = Vec3(x, -x, k > n - 10 ? 30.0 : x);
      rec.gyro_radps[k] = Vec3(x / 5.0, std::min(x / 5.0, 4.0), -x / 5.0);
    }
    cases.push_back(rec);
  }
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (const double tol : {1e-6, 0.0, 1e-3, 0.2})
      for (const int min_run : {1, 3}) {
        kt::SaturationSettings s;
        s.plateau_rel_tol = tol;
        s.min_run = min_run;
        s.standard_accel_ranges_g.clear();  // the plateau rule alone (no rail touches)
        s.standard_gyro_ranges_dps.clear();
        const auto got = kt::detect_saturation(cases[i], s);
        const auto want = reference(cases[i], s);
        std::size_t marked = 0;
        for (std::size_t k = 0; k < n; ++k) {
          ASSERT_EQ(int(got[k]), int(want[k]))
              << "case " << i << ", sample " << k << ", tol " << tol << ", min_run " << min_run;
          marked += got[k] != 0;
        }
        if (tol == 1e-6 && min_run == 3) {
          EXPECT_GT(marked, i == 2 ? 5u : 100u) << "case " << i << " should hold plateaus";
        }
      }
}

TEST(Saturation, AKnownFullScaleMarksEverySampleBeyondItsFraction) {
  ImuRecording rec = recording_of(10);
  rec.accel_full_scale_mps2 = 100.0;
  rec.accel_mps2[3].y() = -99.95;  // >= 0.999 * 100
  rec.accel_mps2[4].y() = 96.0;    // below, and not within 3 % of the full scale (a rail touch)
  const auto mask = kt::detect_saturation(rec, {});
  EXPECT_EQ(mask[3] & 0x7, 1u << 1);
  EXPECT_EQ(mask[4] & 0x7, 0);
  EXPECT_EQ(mask[0] & 0x7, 0);  // with a full scale, a constant axis is not a plateau
  // the gyro (no full scale) still by plateaus: a constant x at a plausible clip level
  for (std::size_t k = 0; k < rec.size(); ++k) rec.gyro_radps[k].x() = 35.0;
  EXPECT_NE(kt::detect_saturation(rec, {})[0] & (1u << 3), 0);
}

// Rail touches (rule 2 of sensor/saturation.hpp): a fast peak clipped for a single sample.
// A Gaussian pulse of the given peak (g) on accel x, sampled at 100 Hz, clipped at `clip_g`
// after an averaging stage (the touch comes out a little below the rail), or digitally.
ImuRecording pulse(double peak_g, double clip_g, bool analogue) {
  constexpr double g = 9.80665;
  ImuRecording rec = recording_of(200);
  for (std::size_t k = 0; k < rec.size(); ++k) {
    double mean = 0.0;  // interval mean of the clipped signal over 8 sub-samples
    for (int j = 0; j < 8; ++j) {
      const double t = 0.01 * (static_cast<double>(k) - 1.0 + (j + 0.5) / 8.0);
      const double f = peak_g * std::exp(-0.5 * std::pow((t - 1.0037) / 0.012, 2));
      mean += (analogue ? std::min(f, clip_g) : f) / 8.0;
    }
    rec.accel_mps2[k].x() = (analogue ? mean : std::min(mean, clip_g)) * g;
  }
  return rec;
}

std::size_t marked_x(const std::vector<kt::SaturationMask>& m) {
  return static_cast<std::size_t>(std::count_if(m.begin(), m.end(), [](kt::SaturationMask b) { return b & 1u; }));
}

TEST(Saturation, ASingleSampleAtAPlausibleRailIsClippedWithoutAKnownRange) {
  // Analogue clip at 30 g, the peak 31.5 g: the rail is touched by one sample, below 30 g.
  ImuRecording rec = pulse(31.5, 30.0, true);
  double top = 0.0;
  std::size_t at_top = 0;
  for (std::size_t k = 0; k < rec.size(); ++k)
    if (rec.accel_mps2[k].x() > top) top = rec.accel_mps2[k].x(), at_top = k;
  ASSERT_LT(top, 30.0 * 9.80665);  // the touch is below the rail ...
  ASSERT_GT(top, 0.97 * 30.0 * 9.80665);
  const auto mask = kt::detect_saturation(rec, {});
  EXPECT_NE(mask[at_top] & 1u, 0) << "the single-sample touch";
  EXPECT_GE(marked_x(mask), 1u);
  EXPECT_LE(marked_x(mask), 3u);
  // ... and the plateau rule alone misses it
  kt::SaturationSettings plateau_only;
  plateau_only.standard_accel_ranges_g.clear();
  EXPECT_EQ(marked_x(kt::detect_saturation(rec, plateau_only)), 0u);
  // A digital clip at 32 g (the ICM-20649's 16-bit rail at +-30 g), one sample.
  const auto digital = kt::detect_saturation(pulse(40.0, 32.0, false), {});
  EXPECT_GE(marked_x(digital), 1u);
}

TEST(Saturation, AGenuinePeakAwayFromEveryStandardRangeIsNotClipped) {
  // 27 g, 24 g and 20 g peaks (sampled a little lower): not within 3 % of 16 or 30 g
  for (const double peak : {27.0, 24.0, 20.0})
    EXPECT_EQ(marked_x(kt::detect_saturation(pulse(peak, 1e9, false), {})), 0u) << peak;
  // a peak sampled within 3 % of 16 g is taken for a rail, by design ...
  EXPECT_GE(marked_x(kt::detect_saturation(pulse(16.3, 1e9, false), {})), 1u);
  // ... unless another axis of the same sensor went beyond it (one range for all axes)
  ImuRecording two = pulse(16.3, 1e9, false);
  two.accel_mps2[150].y() = -22.0 * 9.80665;
  EXPECT_EQ(marked_x(kt::detect_saturation(two, {})), 0u);
}

TEST(Saturation, AKnownRangeGivesTheRailItsOwnLevel) {
  constexpr double g = 9.80665;
  // CSV with --accel-range-g 30 and an analogue clip at 30 g: the touch below 0.999 x 30 g is found.
  ImuRecording rec = pulse(31.5, 30.0, true);
  rec.accel_full_scale_mps2 = 30.0 * g;
  EXPECT_GE(marked_x(kt::detect_saturation(rec, {})), 1u);
  // Hex at +-30 g (digital full scale 32 g): an analogue clip at 30 g is found too ...
  rec.accel_full_scale_mps2 = 32767.0 / 1024.0 * g;
  EXPECT_GE(marked_x(kt::detect_saturation(rec, {})), 1u);
  // ... a 25 g peak is not, and a range of 100 g makes a 30 g touch an ordinary value.
  ImuRecording gentle = pulse(27.0, 1e9, false);
  gentle.accel_full_scale_mps2 = 32767.0 / 1024.0 * g;
  EXPECT_EQ(marked_x(kt::detect_saturation(gentle, {})), 0u);
  rec.accel_full_scale_mps2 = 100.0 * g;
  EXPECT_EQ(marked_x(kt::detect_saturation(rec, {})), 0u);
}

TEST(Saturation, ARailBetweenTheSpecifiedRangeAndTheDigitalFullScaleIsFoundOnEachAxis) {
  constexpr double g = 9.80665;
  // An ICM-20649 at +-30 g whose x front end saturates at 31.0 g (its codes reach 32 g):
  // one sample touches the rail, more than 3 % from 30 g and from 32 g.
  ImuRecording rec = pulse(36.0, 31.0, true);
  double top = 0.0;
  std::size_t at_top = 0;
  for (std::size_t k = 0; k < rec.size(); ++k)
    if (rec.accel_mps2[k].x() > top) top = rec.accel_mps2[k].x(), at_top = k;
  ASSERT_GT(top, 1.03 * 30.0 * g);
  ASSERT_LT(top, 0.97 * 32.0 * g);
  const auto mask = kt::detect_saturation(rec, {});
  EXPECT_NE(mask[at_top] & 1u, 0) << "the touch at " << top / g << " g";
  // Another axis clipped at the 16-bit 32 g: each axis saturates at its own level, x is still a rail ...
  for (std::size_t k = 60; k < 63; ++k) rec.accel_mps2[k].y() = -32.0 * g;
  const auto both = kt::detect_saturation(rec, {});
  EXPECT_NE(both[at_top] & 1u, 0);
  EXPECT_NE(both[61] & 2u, 0);
  // ... and the same with the range known from the format (hex: digital full scale 32 g).
  rec.accel_full_scale_mps2 = 32767.0 / 1024.0 * g;
  EXPECT_NE(kt::detect_saturation(rec, {})[at_top] & 1u, 0);
  // A standard range is one level: a peak near 8 g is no 8 g rail once another axis reached 8.3 g.
  ImuRecording eight = pulse(8.1, 1e9, false);
  EXPECT_GE(marked_x(kt::detect_saturation(eight, {})), 1u);
  eight.accel_mps2[150].z() = -8.3 * g;
  EXPECT_EQ(marked_x(kt::detect_saturation(eight, {})), 0u);
}

TEST(Saturation, AChannelAtTheDigitalFullScaleKeepsItsAnalogueClipsBelowIt) {
  constexpr double g = 9.80665;
  // Hex at +-30 g: x clipped in its analogue chain at ~31.8 g (a scale trim after the clip moves it a
  // little per sample), and once at the 16-bit limit. All five clipped samples are saturated.
  ImuRecording rec = recording_of(20);
  rec.accel_full_scale_mps2 = 32767.0 / 1024.0 * g;
  const double x_g[] = {-27.0, -31.80, -31.84, -31.87, -31.999, -31.83, -25.0};
  for (std::size_t i = 0; i < 7; ++i) rec.accel_mps2[5 + i].x() = x_g[i] * g;
  const auto mask = kt::detect_saturation(rec, {});
  for (std::size_t k = 6; k < 11; ++k) EXPECT_NE(mask[k] & 1u, 0) << "sample " << k;
  EXPECT_EQ(mask[5] & 1u, 0);
  EXPECT_EQ(mask[11] & 1u, 0);
}

}  // namespace

namespace {

// A ball impact at 100 Hz on a +-30 g part: x at the rail for three samples; the sample
// after them reads -19 g on z (its interval held a clip), the sample before 27 g on x.
TEST(PartlyClipped, MarksTheAxesNextToAClipThatReachAShareOfItsLevel) {
  ImuRecording rec = recording_of(12);
  const double g = 9.80665;
  rec.accel_mps2[3] = Vec3(27.0 * g, 2.0 * g, 5.0 * g);
  rec.accel_mps2[4] = Vec3(30.0 * g, 1.0 * g, 4.0 * g);
  rec.accel_mps2[5] = Vec3(30.0 * g, 12.0 * g, 3.0 * g);
  rec.accel_mps2[6] = Vec3(30.0 * g, 2.0 * g, 2.0 * g);
  rec.accel_mps2[7] = Vec3(8.0 * g, 0.5 * g, -19.0 * g);
  rec.accel_mps2[10] = Vec3(20.0 * g, 0.0, 0.0);  // far from the clip: left alone
  std::vector<kt::SaturationMask> clipped(rec.size(), 0);
  clipped[4] = clipped[5] = clipped[6] = kt::saturation_bit(0);
  const auto partial = kt::partly_clipped(rec, clipped);  // default: 0.3 x 30 g = 9 g
  ASSERT_EQ(partial.size(), rec.size());
  EXPECT_EQ(partial[3], kt::saturation_bit(0));  // 27 g on x before the run
  EXPECT_EQ(partial[4], 0);                      // 1 g and 4 g: too small
  EXPECT_EQ(partial[5], kt::saturation_bit(1));  // 12 g on y inside the run; x is clipped already
  EXPECT_EQ(partial[7], kt::saturation_bit(2));  // -19 g on z after the run; 8 g on x is below 9 g
  for (std::size_t k : {0u, 1u, 2u, 6u, 8u, 9u, 10u, 11u}) EXPECT_EQ(partial[k], 0) << k;
  kt::SaturationSettings off;
  off.partial_interval_fraction = 0.0;
  for (kt::SaturationMask m : kt::partly_clipped(rec, clipped, off)) EXPECT_EQ(m, 0);
  // A run shorter than partial_min_run (a rail touch of rule 2 may be a genuine peak): nothing.
  clipped[6] = 0;
  for (kt::SaturationMask m : kt::partly_clipped(rec, clipped)) EXPECT_EQ(m, 0);
  // Nothing clipped, nothing partly clipped.
  for (kt::SaturationMask m : kt::partly_clipped(rec, std::vector<kt::SaturationMask>(rec.size(), 0))) EXPECT_EQ(m, 0);
}

}  // namespace
