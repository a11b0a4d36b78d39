#pragma once
// Simulated calibration recordings with known sensor errors.
//
// The sensor is turned by hand through `poses` still orientations whose
// gravity directions are a Fibonacci lattice on the sphere (randomly rotated,
// random roll about gravity), held `pose_duration_s` each, with minimum-jerk
// rotations of `move_duration_s` between them:
//     q(t) = q_i ⊗ Exp(s(τ) φ),  φ = Log(q_i^-1 q_{i+1}),  s = 10τ^3 - 15τ^4 + 6τ^5
//     ω_sensor(t) = ds/dt φ        (exact: φ commutes with Exp(sφ))
//     f_sensor(t) = R(t)^T (0, 0, g)   (rotation about the sensor origin)
// The sensor then reads (errors drawn uniformly within the settings' bounds)
//     a = D_a f + b_a + n_a,   D_a = (I + A_a) diag(1 + s_a)
//     w = D_w ω + b_w + n_w,   D_w = (I + A_w) diag(1 + s_w)
// with A the six off-diagonal misalignment angles (rad), white noise of the
// ICM-20649 densities over the Nyquist band (σ = density * sqrt(rate / 2)),
// and quantisation to the LSB of the range (1024 LSB/g at ±30 g, 8.2 LSB/dps
// at ±4000 dps; TDK DS-000192 tables 1-2), clamped to the 16-bit range.
//
// The errors are any matrices D_a, D_w with a non-zero diagonal: the kick
// simulator's sim::SensorErrors (T = (I + diag(s))(I + N), sensor_model.hpp)
// converts exactly (errors_from_sim), so a calibration recording can be made
// with the very sensor of a simulated kick (calibration_settings_for).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "kicktrack/calib/accel_fit.hpp"
#include "kicktrack/core/types.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/sim/sensor_model.hpp"

namespace kt::calib {

struct SensorErrorsTruth {
  Vec3 accel_bias_mps2 = Vec3::Zero();
  Vec3 accel_scale_error = Vec3::Zero();       ///< s_a: reads (1 + s) times the truth
  Mat3 accel_misalignment_rad = Mat3::Zero();  ///< A_a, zero diagonal
  Vec3 gyro_bias_radps = Vec3::Zero();
  Vec3 gyro_scale_error = Vec3::Zero();
  Mat3 gyro_misalignment_rad = Mat3::Zero();

  Mat3 accel_matrix() const;  ///< D_a
  Mat3 gyro_matrix() const;   ///< D_w
};

/// The correction (accel_fit.hpp eq. (1)) that undoes D_a, b_a up to a
/// rotation: the lower-triangular L with D_a^-1 = Q L (Q orthogonal), from
/// L^T L = (D_a D_a^T)^-1 by a reversed Cholesky factorisation. This is what a
/// still-pose fit can recover; the rotation Q is unobservable.
AccelModel equivalent_accel_model(const SensorErrorsTruth& e);

struct CalibrationSimSettings {
  std::uint64_t seed = 1;
  int poses = 18;
  double pose_duration_s = 3.0;
  double move_duration_s = 1.5;
  double rate_hz = 100.0;
  double max_accel_bias_mps2 = 0.050 * kStandardGravity_mps2;  ///< ±50 mg
  double max_accel_scale_error = 0.02;                         ///< ±2 %
  double max_accel_misalignment_rad = 1.0 * kDegToRad;         ///< ±1 deg
  double max_gyro_bias_radps = 2.0 * kDegToRad;
  double max_gyro_scale_error = 0.02;
  double max_gyro_misalignment_rad = 1.0 * kDegToRad;
  double accel_noise_density_mps2_per_rthz = 285e-6 * kStandardGravity_mps2;  ///< ICM-20649
  double gyro_noise_density_radps_per_rthz = 0.0175 * kDegToRad;
  bool quantise = true;
  int accel_range_g = 30;
  int gyro_range_dps = 4000;
  /// Use these errors instead of drawing them.
  std::optional<SensorErrorsTruth> errors;
  /// When non-empty: the poses' "up" directions in the sensor frame (one pose
  /// each, instead of the rotated lattice of `poses` directions).
  std::vector<Vec3> up_sensor;

  void validate() const;
};

struct SimulatedCalibration {
  ImuRecording recording;
  SensorErrorsTruth errors;
  AccelModel truth;                       ///< equivalent_accel_model(errors)
  std::vector<Quat> q_world_sensor_pose;  ///< per pose
  std::vector<double> pose_start_s, pose_end_s;
};

SimulatedCalibration simulate_calibration(const CalibrationSimSettings& settings);

/// The same errors in this header's form: for D = T_a of `e`,
///     s_j = D_jj - 1,   A_ij = D_ij / D_jj (i != j)      (exact: D = (I + A) diag(1 + s)).
SensorErrorsTruth errors_from_sim(const sim::SensorErrors& e);
/// And back: T_a = D_a, T_g = D_w.
sim::SensorErrors errors_to_sim(const SensorErrorsTruth& e);

/// Settings for a calibration recording made with the sensor of a simulated
/// kick (sim::Simulation::settings.sensor and ::errors): the same errors,
/// sample rate, range settings and noise densities; with `sensor.ideal` no
/// errors, noise or quantisation. Pose count and timing stay the defaults.
CalibrationSimSettings calibration_settings_for(const sim::SensorSettings& sensor, const sim::SensorErrors& errors,
                                                std::uint64_t seed);

/// Truth file contents (errors, equivalent correction, pose times).
nlohmann::json truth_json(const SimulatedCalibration& sim, const CalibrationSimSettings& settings);

/// The folder `kicktrack simulate --scenario calibration` writes (atomically):
///   recording.xio.csv   x-io CSV (deg/s, g)
///   recording.hex.txt   ICM-20649 raw hex at the simulated range setting
///   truth.json          truth_json(): the errors, their equivalent correction, the pose times
void write_calibration_simulation(const SimulatedCalibration& sim, const CalibrationSimSettings& settings,
                                  const std::filesystem::path& dir);

}  // namespace kt::calib
