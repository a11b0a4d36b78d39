#pragma once
// The IMU's own behaviour, applied to the ideal signals of the motion.
//
// Deterministic errors (SensorErrors, reused by the calibration work):
//     accel_meas = T_a · f_true + b_a        gyro_meas = T_g · ω_true + b_g
// with T = (I + diag(s)) (I + N): s the scale-factor errors, N the
// off-diagonal axis misalignment / non-orthogonality (cross-axis
// sensitivity), b the turn-on bias. remove_sensor_errors() inverts it.
//
// Stages, in order, per output sample k stamped t_k = k Δt:
//  1. the accelerometer's deterministic errors above, T_a f + b_a: the sensing
//     element's response (scale, cross-axis sensitivity from the proof mass's
//     misalignment, zero-g offset) arises before the converter, so a clipped
//     axis holds one level; then the analogue clip: each axis is clipped at
//     the accelerometer's analogue range (front end and ADC input), drawn per axis
//     and recording within [accel_analog_clip_min_g, accel_analog_clip_max_g]
//     (ICM-20649 at ±30 g: specified range 30 g, 16-bit codes reach 32 g; where
//     between the chain saturates is not published, docs/simulator.md);
//  2. causal sample timing (causal_sampling.hpp): an optional first-order
//     low-pass of group delay τ = `lowpass_group_delay_s`, then the mean over
//     the sample interval that ENDS at the time stamp, [t_k - Δt, t_k];
//     integrated by Gauss-Legendre quadrature on sub-steps of `antialias_substep_s`.
//     A clip before the average shows as a single sample near the extreme, or
//     none at it; a clip after it (stage 5) as a plateau at the 16-bit limit;
//  3. the gyroscope's deterministic errors (the accelerometer's where the
//     caller did not apply them in stage 1);
//  4. white noise: the average over Δt of white noise with one-sided density
//     N has standard deviation σ = N sqrt(f_s / 2)   (f_s = 1/Δt);
//  5. quantisation to the LSB of the full-scale setting (ICM-20649:
//     1024 LSB/g at ±30 g, 8.2 LSB/(deg/s) at ±4000 deg/s), and saturation
//     at the 16-bit limit ±32767 LSB (the largest value the sensor reports;
//     io/hex_codec.hpp): the digital full scale;
//  6. timestamps: the sample instants are exact multiples of Δt; the
//     recorded time stamp adds Gaussian jitter (σ, clamped to ±0.4 Δt);
//     each sample is dropped with a given probability.
// Stages 1-2 need the motion and are done by the simulator (simulate.hpp,
// sampled_signals, with the errors it draws first); sense() does 3-6. With `ideal` every stage is skipped:
// instantaneous exact values.
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/sim/causal_sampling.hpp"
#include "kicktrack/sim/random.hpp"

namespace kt::sim {

struct SensorErrors {
  Vec3 accel_bias_mps2 = Vec3::Zero();
  Vec3 gyro_bias_radps = Vec3::Zero();
  Mat3 accel_matrix = Mat3::Identity();  ///< T_a: scale factor (diagonal) and misalignment
  Mat3 gyro_matrix = Mat3::Identity();   ///< T_g
};

/// accel_meas = T_a f + b_a, gyro_meas = T_g ω + b_g (no noise, no quantisation).
Vec3 apply_accel_errors(const SensorErrors& e, const Vec3& accel_true_mps2);
Vec3 apply_gyro_errors(const SensorErrors& e, const Vec3& gyro_true_radps);
/// The same on every sample of a recording.
ImuRecording apply_sensor_errors(const ImuRecording& rec, const SensorErrors& e);
/// The inverse: f = T_a⁻¹ (accel_meas - b_a), ω = T_g⁻¹ (gyro_meas - b_g).
ImuRecording remove_sensor_errors(const ImuRecording& rec, const SensorErrors& e);

/// Bounds of the deterministic errors; each axis is drawn from a normal
/// distribution with σ = bound / 3, truncated at the bound.
struct SensorErrorRanges {
  double accel_bias_mps2 = 0.050 * 9.80665;             ///< ±50 mg zero-g initial tolerance (board level)
  double gyro_bias_radps = 5.0 * 0.017453292519943295;  ///< ±5 deg/s ZRO initial tolerance
  double accel_scale = 0.005;                           ///< ±0.5 % sensitivity initial tolerance
  double gyro_scale = 0.01;                             ///< ±1 %
  double cross_axis = 0.02;                             ///< ±2 % cross-axis sensitivity, each off-diagonal entry
  void validate() const;
};
SensorErrors draw_sensor_errors(const SensorErrorRanges& ranges, Rng& rng);

struct SensorSettings {
  double rate_hz = 100.0;
  int accel_range_g = 30;     ///< 4, 8, 16, 30 (ICM-20649)
  int gyro_range_dps = 4000;  ///< 500, 1000, 2000, 4000
  bool ideal = false;         ///< instantaneous exact values, nothing else
  /// ICM-20649 datasheet noise spectral densities (docs/simulator.md).
  double accel_noise_density_mps2_per_rthz = 285e-6 * 9.80665;
  double gyro_noise_density_radps_per_rthz = 0.0175 * 0.017453292519943295;
  SensorErrorRanges errors;
  bool with_errors = true;              ///< draw and apply SensorErrors
  double antialias_substep_s = 2.5e-4;  ///< largest quadrature sub-step of stage 2 (s)
  /// τ of stage 2's first-order low-pass (s): its group delay; 0 = none.
  double lowpass_group_delay_s = 0.0;
  /// Stage 1: the accelerometer's analogue clip level, drawn per axis and recording within [min, max] (g).
  double accel_analog_clip_min_g = 30.0;
  double accel_analog_clip_max_g = 33.0;
  double timestamp_jitter_s = 0.0;  ///< 1-sigma of the recorded time stamp
  double drop_probability = 0.0;    ///< per sample

  void validate() const;
  double accel_lsb_mps2() const;  ///< quantisation step
  double gyro_lsb_radps() const;
  /// The digital full scale: the 16-bit limit ±32767 LSB (ICM-20649 at ±30 g:
  /// 32.0 g), recorded as ImuRecording::*_full_scale as the hex reader does.
  double accel_full_scale_mps2() const { return 32767.0 * accel_lsb_mps2(); }
  double gyro_full_scale_radps() const { return 32767.0 * gyro_lsb_radps(); }
  /// The sampling kernel of stage 2 at this rate.
  CausalSampling sampling() const { return {1.0 / rate_hz, lowpass_group_delay_s, antialias_substep_s}; }
};

/// The true signals of a motion after stages 1-2, one entry per sample instant.
struct TrueSignal {
  std::vector<Vec3> accel_mps2;  ///< specific force, sensor frame
  std::vector<Vec3> gyro_radps;
};

/// Quantise to `lsb` and saturate at ±max_counts LSB (default: the 16-bit limit).
double quantise(double value, double lsb, double max_counts = 32767.0);

/// What the sensor records from the true signals sampled at `t_true_s`.
struct SensedRecording {
  ImuRecording recording;         ///< format "simulated", errors applied, dropped samples removed
  std::vector<std::size_t> kept;  ///< for each recorded sample, its index in t_true_s
  SensorErrors errors;            ///< the errors drawn (zero when ideal)
};

/// Stages 3-6 above (stages 1-2 are done by the caller that owns the motion),
/// with the errors drawn here (when settings.with_errors) and applied to both sensors.
/// Deterministic given the Rng state.
SensedRecording sense(const std::vector<double>& t_true_s, const TrueSignal& truth, const SensorSettings& settings,
                      Rng& rng);
/// The same with the errors given (draw_sensor_errors on the same Rng first gives
/// sense()'s stream); `accel_errors_applied`: `truth.accel_mps2` holds them
/// already (stage 1), only the gyro's are applied here.
SensedRecording sense(const std::vector<double>& t_true_s, const TrueSignal& truth, const SensorSettings& settings,
                      const SensorErrors& errors, bool accel_errors_applied, Rng& rng);

}  // namespace kt::sim
