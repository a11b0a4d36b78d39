// The optional high-g channel (sim/high_g_sensor.hpp): an ADXL375-class part
// beside the main IMU, written as recording.highg.csv, a plain generic CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/sim/write_simulation.hpp"
#include "support/temp_dir.hpp"

namespace kt::sim {
namespace {

namespace fs = std::filesystem;

SimulationSettings hard_with_high_g() {
  SimulationSettings s = scenario_settings("hard");
  s.high_g.enabled = true;
  return s;
}

io::ReadSettings csv_columns(const std::string& columns) {
  io::ReadSettings r;
  r.format = io::Format::Csv;
  r.columns = columns;
  r.accel_unit = io::AccelUnit::G;
  r.gyro_unit = io::GyroUnit::Dps;
  return r;
}

TEST(HighG, FileIsAPlainCsvOfBothAccelerometersOnOneTimeBase) {
  const Simulation sim = simulate(21, hard_with_high_g());
  ASSERT_EQ(sim.high_g_accel_mps2.size(), sim.recording.size());
  const fs::path dir = kt::test::fresh_temp_dir("kicktrack-highg-", "a", false);
  write_simulation(sim, dir);
  const fs::path file = dir / "recording.highg.csv";
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,ax,ay,az,gx,gy,gz,hax,hay,haz");
  // read with today's generic CSV reader: the main part's columns, then the high-g ones in their place
  const ImuRecording low = io::read_recording(file.string(), csv_columns("t,ax,ay,az,gx,gy,gz,-,-,-"));
  const ImuRecording high = io::read_recording(file.string(), csv_columns("t,-,-,-,gx,gy,gz,ax,ay,az"));
  ASSERT_EQ(low.size(), sim.recording.size());
  ASSERT_EQ(high.size(), sim.recording.size());
  for (std::size_t k = 0; k < low.size(); ++k) {
    EXPECT_NEAR(low.t_s[k], sim.recording.t_s[k], 1e-9);
    EXPECT_NEAR((low.accel_mps2[k] - sim.recording.accel_mps2[k]).norm(), 0.0, 1e-7);
    EXPECT_NEAR((low.gyro_radps[k] - sim.recording.gyro_radps[k]).norm(), 0.0, 1e-8);
    EXPECT_NEAR((high.accel_mps2[k] - sim.high_g_accel_mps2[k]).norm(), 0.0, 1e-7);
  }
  // without the channel there is no such file
  const fs::path plain = kt::test::fresh_temp_dir("kicktrack-highg-", "b", false);
  write_simulation(simulate(21, scenario_settings("hard")), plain);
  EXPECT_FALSE(fs::exists(plain / "recording.highg.csv"));
}

TEST(HighG, SeesThePeakTheMainAccelerometerClipsWithinItsOwnErrors) {
  const SimulationSettings s = hard_with_high_g();
  const double sigma = s.high_g.noise_density_g_per_rthz * kStandardGravity_mps2 * std::sqrt(0.5 * s.sensor.rate_hz);
  const double lsb = s.high_g.lsb_g * kStandardGravity_mps2;
  int clipped_seen = 0;
  for (std::uint64_t seed = 30; seed < 36; ++seed) {
    const Simulation sim = simulate(seed, s);
    ImuRecording h = sim.recording;
    h.accel_mps2 = sim.high_g_accel_mps2;
    const ImuRecording corrected = remove_sensor_errors(h, sim.high_g_errors);
    const Vec3 clip = Vec3::Constant(s.high_g.range_g * kStandardGravity_mps2);
    double high_peak = 0.0;
    bool low_clipped = false;
    for (std::size_t k = 0; k < h.size(); ++k) {
      const SampledSignals x = sampled_signals(sim.plan, sim.truth_t_s[k], s.sensor.sampling(), clip);
      // noise (4σ) and the half LSB, passed through the inverse of the small error matrix
      EXPECT_LE((corrected.accel_mps2[k] - x.accel_mps2).cwiseAbs().maxCoeff(), 1.2 * (4.0 * sigma + 0.5 * lsb))
          << "seed " << seed << " sample " << k;
      high_peak = std::max(high_peak, h.accel_mps2[k].cwiseAbs().maxCoeff());
      low_clipped = low_clipped || (sim.truth.saturated[k] & 7u);
    }
    // where the main part clips (30-33 g), the high-g part records beyond it
    if (low_clipped) {
      ++clipped_seen;
      EXPECT_GT(high_peak, 35.0 * kStandardGravity_mps2) << "seed " << seed;
    }
  }
  EXPECT_GE(clipped_seen, 4);
}

TEST(HighG, NoiseResolutionAndErrorsFollowTheDatasheet) {
  HighGSettings s;
  s.enabled = true;
  const std::size_t n = 40000;
  std::vector<Vec3> f(n, Vec3(0.3, -2.0, 9.80665));
  std::vector<std::size_t> kept(n);
  for (std::size_t i = 0; i < n; ++i) kept[i] = i;
  Rng rng(5);
  const SensedHighG out = sense_high_g(f, kept, 100.0, s, rng);
  const double lsb = s.lsb_g * kStandardGravity_mps2;
  const double sigma = s.noise_density_g_per_rthz * kStandardGravity_mps2 * std::sqrt(50.0);
  const Vec3 expected_mean = apply_accel_errors(out.errors, f[0]);
  for (int a = 0; a < 3; ++a) {
    double mean = 0.0, sq = 0.0;
    for (const Vec3& v : out.accel_mps2) {
      EXPECT_NEAR(v[a] / lsb, std::round(v[a] / lsb), 1e-9);
      mean += v[a] / n;
    }
    for (const Vec3& v : out.accel_mps2) sq += (v[a] - mean) * (v[a] - mean) / (n - 1);
    const double expected_sd = std::sqrt(sigma * sigma + lsb * lsb / 12.0);
    EXPECT_NEAR(std::sqrt(sq), expected_sd, 0.04 * expected_sd) << "axis " << a;
    EXPECT_NEAR(mean, expected_mean[a], 4.0 * expected_sd / std::sqrt(double(n)) + 0.05 * lsb) << "axis " << a;
    EXPECT_LE(std::abs(out.errors.accel_bias_mps2[a]), s.bias_bound_g * kStandardGravity_mps2);
    EXPECT_LE(std::abs(out.errors.accel_matrix(a, a) - 1.0), 1.02 * s.scale_bound + 0.02);
  }
  // saturates at its range
  std::vector<Vec3> big(1, Vec3(300.0, -300.0, 10.0) * kStandardGravity_mps2);
  const SensedHighG sat = sense_high_g(big, {0}, 100.0, s, rng);
  EXPECT_LE(sat.accel_mps2[0].x(), s.range_g * kStandardGravity_mps2);
  EXPECT_GT(sat.accel_mps2[0].x(), (s.range_g - s.lsb_g) * kStandardGravity_mps2);
  EXPECT_LT(sat.accel_mps2[0].y(), -(s.range_g - s.lsb_g) * kStandardGravity_mps2);
}

TEST(HighG, TheMainRecordingDoesNotChangeWithTheChannel) {
  const Simulation with = simulate(8, hard_with_high_g());
  const Simulation without = simulate(8, scenario_settings("hard"));
  ASSERT_EQ(with.recording.size(), without.recording.size());
  for (std::size_t k = 0; k < with.recording.size(); ++k) {
    EXPECT_EQ(with.recording.accel_mps2[k], without.recording.accel_mps2[k]);
    EXPECT_EQ(with.recording.gyro_radps[k], without.recording.gyro_radps[k]);
  }
  EXPECT_TRUE(without.high_g_accel_mps2.empty());
}

}  // namespace
}  // namespace kt::sim
