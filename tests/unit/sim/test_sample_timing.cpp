// The simulated sensor's sample timing and clipping (sim/sensor_model.hpp
// stages 1-2): each recorded sample is the mean of the true signals over the
// interval ENDING at its stamp, [t_k - Δt, t_k], after the optional low-pass,
// with the accelerometer clipped at its analogue range before that average.
// References: fine midpoint sums of the exact signals (ideal_signals).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {
namespace {

SimulationSettings noiseless(const char* scenario) {
  SimulationSettings s = scenario_settings(scenario);
  s.sensor.with_errors = false;
  s.sensor.accel_noise_density_mps2_per_rthz = 0.0;
  s.sensor.gyro_noise_density_radps_per_rthz = 0.0;
  return s;
}

/// Mean of the exact signals over [a, b] (4000-node midpoint rule), the
/// specific force clipped per axis at `clip` first.
void mean_over(const MotionPlan& plan, double a, double b, const Vec3& clip, Vec3& f_mean, Vec3& w_mean) {
  constexpr int kNodes = 4000;
  f_mean.setZero();
  w_mean.setZero();
  Vec3 f, w;
  for (int j = 0; j < kNodes; ++j) {
    ideal_signals(plan, a + (j + 0.5) * (b - a) / kNodes, f, w);
    f_mean += f.cwiseMax(-clip).cwiseMin(clip) / kNodes;
    w_mean += w / kNodes;
  }
}

TEST(SampleTiming, SamplesAreMeansOverTheIntervalEndingAtTheStamp) {
  SimulationSettings s = noiseless("hard");                                     // fast swing: the window matters
  s.sensor.accel_analog_clip_min_g = s.sensor.accel_analog_clip_max_g = 500.0;  // only the 16-bit limit
  const Simulation sim = simulate(31, s);
  const double dt = 1.0 / s.sensor.rate_hz;
  const double lsb_a = s.sensor.accel_lsb_mps2(), lsb_g = s.sensor.gyro_lsb_radps();
  const double fs_a = s.sensor.accel_full_scale_mps2();
  const Vec3 no_clip = Vec3::Constant(1e30);
  const TrueKick& kick = sim.kicks.at(0);
  std::size_t checked = 0;
  double max_centred_gap_lsb = 0.0;
  for (std::size_t k = kick.start_index; k <= kick.end_index; ++k) {
    const double t = sim.truth_t_s[k];
    Vec3 f, w, f_c, w_c;
    mean_over(sim.plan, t - dt, t, no_clip, f, w);
    if (f.cwiseAbs().maxCoeff() > 0.99 * fs_a) continue;  // at the 16-bit limit
    ++checked;
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(std::abs(sim.recording.accel_mps2[k][a] - f[a]), 0.5 * lsb_a + 2e-3) << "sample " << k;
      EXPECT_LE(std::abs(sim.recording.gyro_radps[k][a] - w[a]), 0.5 * lsb_g + 1e-4) << "sample " << k;
    }
    // a window centred on the stamp, which no sensor can average, gives other values
    mean_over(sim.plan, t - 0.5 * dt, t + 0.5 * dt, no_clip, f_c, w_c);
    max_centred_gap_lsb = std::max(max_centred_gap_lsb, (f_c - f).cwiseAbs().maxCoeff() / lsb_a);
  }
  EXPECT_GT(checked, 50u);
  EXPECT_GT(max_centred_gap_lsb, 200.0);
}

TEST(SampleTiming, TheLowPassDelaysTheSamplesByItsGroupDelay) {
  SimulationSettings s = noiseless("paper");
  s.sensor.lowpass_group_delay_s = 2e-3;
  const Simulation sim = simulate(12, s);
  const Simulation plain = simulate(12, noiseless("paper"));
  const double dt = 1.0 / s.sensor.rate_hz, tau = 2e-3, lsb_a = s.sensor.accel_lsb_mps2();
  const TrueKick& kick = sim.kicks.at(0);
  std::size_t checked = 0;
  double max_gap_lsb = 0.0;
  for (std::size_t k = kick.start_index; k <= kick.end_index; k += 3) {
    // reference: the first-order filter as a recursion on 20 µs steps (exact
    // for piecewise-constant input at the step midpoints), then the interval mean
    const double t = sim.truth_t_s[k], h = 2e-5;
    Vec3 y, w, f;
    ideal_signals(sim.plan, t - dt - 20.0 * tau, y, w);
    Vec3 mean = Vec3::Zero();
    const double decay = std::exp(-h / tau);
    for (double u = t - dt - 20.0 * tau; u < t - 0.5 * h; u += h) {
      ideal_signals(sim.plan, u + 0.5 * h, f, w);
      const Vec3 y1 = decay * y + (1.0 - decay) * f;
      if (u >= t - dt - 0.5 * h) mean += 0.5 * (y + y1) * h / dt;
      y = y1;
    }
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(sim.recording.accel_mps2[k][a], mean[a], 0.5 * lsb_a + 0.02) << "sample " << k;
    max_gap_lsb = std::max(max_gap_lsb,
                           (sim.recording.accel_mps2[k] - plain.recording.accel_mps2[k]).cwiseAbs().maxCoeff() / lsb_a);
    ++checked;
  }
  EXPECT_GT(checked, 20u);
  EXPECT_GT(max_gap_lsb, 30.0);  // 2 ms of delay shows in a kick
}

TEST(SampleTiming, TheAnalogueClipActsBeforeTheAverage) {
  const SimulationSettings s = noiseless("hard");
  const double dt = 1.0 / s.sensor.rate_hz, lsb_a = s.sensor.accel_lsb_mps2();
  std::size_t partial = 0;  // samples the clip moved, which do not sit at the clip level
  for (std::uint64_t seed = 40; seed < 46; ++seed) {
    const Simulation sim = simulate(seed, s);
    const Vec3 clip = sim.accel_analog_clip_mps2;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(clip[a], 30.0 * kStandardGravity_mps2);
      EXPECT_LE(clip[a], 33.0 * kStandardGravity_mps2);
    }
    const TrueKick& kick = sim.kicks.at(0);
    for (std::size_t k = kick.start_index; k <= kick.end_index; ++k) {
      if ((sim.truth.saturated[k] & 7u) == 0) continue;
      Vec3 f, w;
      mean_over(sim.plan, sim.truth_t_s[k] - dt, sim.truth_t_s[k], clip, f, w);
      for (int a = 0; a < 3; ++a) {
        const double fs = std::min(clip[a], s.sensor.accel_full_scale_mps2());
        EXPECT_LE(std::abs(sim.recording.accel_mps2[k][a]), fs + 0.5 * lsb_a + 1e-9)
            << "seed " << seed << " sample " << k;
        // (the clip's kink costs the quadratures ~0.01 m/s², a tenth of the noise σ)
        if (std::abs(f[a]) < s.sensor.accel_full_scale_mps2()) {
          EXPECT_NEAR(sim.recording.accel_mps2[k][a], f[a], 0.5 * lsb_a + 0.03) << "seed " << seed << " sample " << k;
        }
        if (std::abs(f[a]) < clip[a] - 20.0 * lsb_a && (sim.truth.saturated[k] >> a & 1u)) ++partial;
      }
    }
  }
  EXPECT_GT(partial, 5u);
}

// With noise after the analogue clip, a clipped axis does not sit on one value:
// its recording-wide extreme is often a single sample. Where the chain clips
// above 32 g, the 16-bit limit gives the plateau instead.
TEST(SampleTiming, ClipsShowAsSingleSampleRailTouchesAndAsPlateaus) {
  const SimulationSettings s = scenario_settings("hard");
  int single = 0, plateau = 0, runs = 0;
  for (std::uint64_t seed = 60; seed < 90; ++seed) {
    const Simulation sim = simulate(seed, s);
    const ImuRecording& rec = sim.recording;
    for (int a = 0; a < 3; ++a) {
      bool clipped = false;
      for (std::uint8_t m : sim.truth.saturated) clipped = clipped || (m >> a & 1u);
      if (!clipped) continue;
      ++runs;
      double hi = 0.0;
      for (const Vec3& v : rec.accel_mps2) hi = std::max(hi, std::abs(v[a]));
      int at_extreme = 0;
      for (const Vec3& v : rec.accel_mps2) at_extreme += std::abs(v[a]) == hi;
      if (at_extreme == 1) ++single;
      if (at_extreme >= 2 && hi >= s.sensor.accel_full_scale_mps2() * (1.0 - 1e-9)) ++plateau;
    }
  }
  EXPECT_GT(runs, 20);
  EXPECT_GT(single, 5) << runs << " clipped axes";
  EXPECT_GT(plateau, 1) << runs << " clipped axes";
}

// The accelerometer's scale, cross-axis and offset errors arise in its sensing element,
// before the analogue front end clips: an axis clipped over a whole sample interval
// records its clip level, within the noise and half an LSB, whatever the other axes do
// (a cross-axis term applied after the clip would move it by 2 % of theirs, ~0.5 g).
TEST(SampleTiming, AnAxisClippedOverItsWholeIntervalRecordsOneLevel) {
  const SimulationSettings s = scenario_settings("hard");
  const double sigma = s.sensor.accel_noise_density_mps2_per_rthz * std::sqrt(0.5 * s.sensor.rate_hz);
  const double lsb = s.sensor.accel_lsb_mps2();
  int whole = 0;
  for (std::uint64_t seed = 60; seed < 75; ++seed) {
    const Simulation sim = simulate(seed, s);
    const Vec3& clip = sim.accel_analog_clip_mps2;
    for (std::size_t k = 0; k < sim.recording.size(); ++k) {
      if (!(sim.truth.saturated[k] & 7u)) continue;
      const SampledSignals x = sampled_signals(sim.plan, sim.truth_t_s[k], s.sensor.sampling(), clip, sim.errors);
      for (int a = 0; a < 3; ++a) {
        if (std::abs(x.accel_mps2[a]) < clip[a] * (1.0 - 1e-12) ||
            clip[a] >= s.sensor.accel_full_scale_mps2())  // the 16-bit limit clips it again
          continue;
        ++whole;
        EXPECT_NEAR(std::abs(sim.recording.accel_mps2[k][a]), clip[a], 5.0 * sigma + 0.5 * lsb)
            << "seed " << seed << " sample " << k << " axis " << a;
      }
    }
  }
  EXPECT_GT(whole, 20);
}

}  // namespace
}  // namespace kt::sim
