#pragma once
// An optional high-g accelerometer beside the main IMU, modelled on the
// ADXL375 (Analog Devices, ±200 g; docs/simulator.md, "High-g channel"), as
// sports IMUs pair one with a precise low-g part for impacts.
//
// It senses the same specific force (the same point and axes as the main part,
// up to its own misalignment), on the same sample instants and time stamps:
//   1. analogue clip at ±range_g per axis, before the averaging;
//   2. the causal sample timing of the main sensor (causal_sampling.hpp), with
//      its own low-pass group delay;
//   3. its own deterministic errors a = T_h f + b_h (SensorErrors accel part,
//      drawn within HighGSettings' bounds, σ = bound/3 truncated);
//   4. white noise σ = N sqrt(f_s / 2);
//   5. quantisation to lsb_g, saturated at ±range_g.
#include <vector>

#include "kicktrack/sim/sensor_model.hpp"

namespace kt::sim {

struct HighGSettings {
  bool enabled = false;
  double range_g = 200.0;                  ///< ±200 g (ADXL375)
  double lsb_g = 0.049;                    ///< 49 mg/LSB (20.5 LSB/g typical)
  double noise_density_g_per_rthz = 5e-3;  ///< 5 mg/√Hz
  double lowpass_group_delay_s = 0.0;      ///< τ of its first-order low-pass (s)
  double bias_bound_g = 0.4;               ///< ±, each axis (model choice, docs/simulator.md)
  double scale_bound = 0.10;               ///< ±10 %: 18.4-22.6 LSB/g around 20.5 (ADXL375 datasheet)
  double cross_axis_bound = 0.02;          ///< ±2 %, each off-diagonal entry
  void validate() const;
};

/// What the high-g part records.
struct SensedHighG {
  std::vector<Vec3> accel_mps2;  ///< one per kept sample of the main recording
  SensorErrors errors;           ///< its deterministic errors (accel part)
};

/// Stages 3-5 on the averaged, clipped true specific force at every sample
/// instant (`averaged_mps2`), keeping the samples `kept` of the main recording.
/// Deterministic given the Rng state (its own stream, so the main sensor's
/// noise does not change when the channel is on).
SensedHighG sense_high_g(const std::vector<Vec3>& averaged_mps2, const std::vector<std::size_t>& kept, double rate_hz,
                         const HighGSettings& settings, Rng& rng);

}  // namespace kt::sim
