#pragma once
// The simulator's top level: draw a motion, sense it, and keep the truth.
//
//   simulate(seed, settings):
//     plan  = draw_motion_plan(settings.motion, rng)        motion_plan.hpp
//     truth = plan sampled at t_k = k / rate                 (true pose, exact)
//     f, ω  = ideal signals at t_k, or their causal sample: f with the
//             accelerometer's errors, clipped at the analogue range, both
//             low-passed, averaged over [t_k - Δt, t_k]
//                                                            causal_sampling.hpp
//     rec   = sense(f, ω)                                    sensor_model.hpp
//     high-g channel (optional) = sense_high_g(f)            high_g_sensor.hpp
//     kicks = kt::kick_metrics(truth, start, end) per kick   kick/metrics.hpp
//
// The ideal signals follow from the pose jets (jet.hpp):
//     f_sensor = R_world_sensorᵀ (a_world - g_world),  g_world = (0, 0, -9.80665) m/s²
//     [ω_sensor]x = R_world_sensorᵀ dR_world_sensor/dt
// Truth is expressed in the frame of every kicktrack output (core/rotation.hpp):
// z up, origin at the sensor position at the first sample, x the horizontal
// direction of the sensor's x axis at the first sample.
#include <cstdint>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/sim/high_g_sensor.hpp"
#include "kicktrack/sim/motion_plan.hpp"
#include "kicktrack/sim/sensor_model.hpp"

namespace kt::sim {

struct SimulationSettings {
  std::string scenario = "paper";  ///< name, for the record only
  MotionSettings motion;
  SensorSettings sensor;
  HighGSettings high_g;  ///< the optional high-g accelerometer (off by default)
  void validate() const {
    motion.validate();
    sensor.validate();
    if (high_g.enabled) high_g.validate();
  }
};

struct TrueKick {
  double start_s = 0.0, end_s = 0.0;           ///< motion start and end (true sample time line)
  std::size_t start_index = 0, end_index = 0;  ///< recorded samples: last still before, first still after
  double target_peak_speed_mps = 0.0;
  Approach approach = Approach::Rest;  ///< what the kick comes out of
  KickMetrics metrics;                 ///< kt::kick_metrics on the true trajectory over [start_index, end_index]
};

struct Simulation {
  std::uint64_t seed = 0;
  SimulationSettings settings;
  MotionPlan plan;
  ImuRecording recording;
  /// The truth as a reconstruction (method "truth"): trajectory and attitude
  /// at every recorded sample (at its true instant), stationary = the foot is
  /// truly at rest, saturated = the recorded value is clipped (bit mask): at the
  /// 16-bit limit, or moved by more than half an LSB by the analogue clip.
  Reconstruction truth;
  std::vector<double> truth_t_s;  ///< true instant of each recorded sample (time stamps carry jitter)
  std::vector<TrueKick> kicks;
  SensorErrors errors;
  Vec3 accel_analog_clip_mps2 = Vec3::Zero();  ///< stage 1 clip level per axis (0 when ideal)
  /// The high-g channel, one value per recorded sample (empty when it is off).
  std::vector<Vec3> high_g_accel_mps2;
  SensorErrors high_g_errors;
};

Simulation simulate(std::uint64_t seed, const SimulationSettings& settings);

/// Specific force and body rate of the plan at t (instantaneous, exact).
void ideal_signals(const MotionPlan& plan, double t_s, Vec3& accel_mps2, Vec3& gyro_radps);

/// Stages 1-2 of the sensor model at the sample stamped t_s (causal_sampling.hpp): the
/// accelerometer's `accel_errors` (T_a f + b_a, default none) and the analogue clip, then the sampling.
struct SampledSignals {
  Vec3 accel_mps2 = Vec3::Zero();            ///< specific force with the errors, clipped per axis, then sampled
  Vec3 accel_unclipped_mps2 = Vec3::Zero();  ///< the same without the clip
  Vec3 gyro_radps = Vec3::Zero();            ///< ideal body rate, sampled (no errors)
};
SampledSignals sampled_signals(const MotionPlan& plan, double t_s, const CausalSampling& sampling,
                               const Vec3& accel_clip_mps2, const SensorErrors& accel_errors = {});

/// The named scenarios (docs/simulator.md): paper, hard, fast-rate, any-mount, session, runup, training.
struct Scenario {
  std::string name;
  std::string description;
  SimulationSettings settings;
};
const std::vector<Scenario>& scenarios();
/// Settings of a scenario by name; throws kt::InputError listing the names.
SimulationSettings scenario_settings(const std::string& name);

}  // namespace kt::sim
