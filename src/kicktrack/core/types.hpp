#pragma once
// The values that flow between the stages of kicktrack. All SI.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/rotation.hpp"

namespace kt {

/// A non-fatal finding about the input or the result (a gap in the time
/// stamps, saturated samples, no kick found...). Returned as data, never
/// printed by the library.
struct Warning {
  std::string code;     ///< stable machine-readable id, e.g. "time_gap", "saturation", "no_kick"
  std::string message;  ///< human sentence, includes times in s where relevant
  std::optional<double> time_s;  ///< where in the recording, if it has one place
};

/// One IMU recording in SI units, sensor frame, structure of arrays.
/// accel_mps2 is specific force (what an accelerometer measures: +9.81 on the
/// axis pointing up when still), gyro_radps the body angular rate.
struct ImuRecording {
  std::string source;                 ///< file path or a description, for messages
  std::string format;                 ///< "icm20649-hex", "xio-csv", "csv", "simulated"
  std::vector<double> t_s;            ///< sample times as in the input (non-decreasing)
  std::vector<Vec3> accel_mps2;       ///< specific force, sensor frame
  std::vector<Vec3> gyro_radps;       ///< angular rate, sensor frame
  double nominal_rate_hz = 0.0;       ///< from --rate-hz, or the median of the time steps
  /// Full-scale limits when known (hex input knows them from the range setting);
  /// samples at or beyond them are saturated.
  std::optional<double> accel_full_scale_mps2;
  std::optional<double> gyro_full_scale_radps;
  std::vector<Warning> warnings;      ///< found while reading (gaps, repeated time stamps)
  /// Per-sample saturation bits of the RAW sensor axes (bits 0-2 accel, 3-5 gyro),
  /// set by a transformation that moves the values off their clip levels (the
  /// calibration, calib::apply_calibration); empty: kt::detect_saturation looks at the values.
  std::vector<std::uint8_t> saturated_mask;

  std::size_t size() const { return t_s.size(); }
};

/// Position and velocity of the sensor in the world frame (z up, origin at the
/// first sample, see rotation.hpp), one entry per input sample.
struct Trajectory {
  std::vector<double> t_s;
  std::vector<Vec3> p_world_m;
  std::vector<Vec3> v_world_mps;
  std::vector<Quat> q_world_sensor;  ///< attitude per sample (may be empty)

  std::size_t size() const { return t_s.size(); }
};

/// The reconstruction methods (motion/method.hpp dispatches; to_string gives
/// the names used on the command line and in kicks.json).
enum class Method {
  Paper,     ///< Yu, Huang & Ma 2022, section 2, step by step (docs/method-paper.md)
  Smoothed,  ///< ESKF + ZUPT + RTS smoother (docs/method-smoothed.md); the default
};

/// What every reconstruction method returns.
struct Reconstruction {
  /// The method that made it; empty for a trajectory no method made (the simulator's truth).
  std::optional<Method> method;
  Trajectory trajectory;
  /// Per sample: 1 when the method judged the sensor still (its zero-velocity
  /// or velocity-reset rule fired), 2 on the stance of a running foot (the
  /// smoothed method's accepted candidate stances: short, and always a
  /// boundary between motions), 0 otherwise. Kick detection segments on it.
  std::vector<std::uint8_t> stationary;
  /// Per sample bit mask of saturated axes: bits 0-2 accel x,y,z; bits 3-5 gyro x,y,z.
  std::vector<std::uint8_t> saturated;
  /// Optional 1-sigma uncertainties per sample (empty when the method has none):
  std::vector<double> speed_sigma_mps;  ///< of |v_world|
  /// Of each position axis RELATIVE to the position at the start of the
  /// current motion (the last still sample before it), so that the kick
  /// metrics can turn p_sigma_m[backswing_top].z() into backswing_height_sigma_m.
  std::vector<Vec3> p_sigma_m;
  /// The zero-velocity detector's statistics over its threshold per sample
  /// (empty when the method has none): still_test < 1 is a still sample,
  /// stance_test the candidate-stance statistic over the same threshold (a
  /// candidate below its stride's own threshold, 1 to stance_max_threshold;
  /// motion/stationary/shoe_detector.hpp).
  std::vector<float> still_test, stance_test;
  std::vector<Warning> warnings;
};

}  // namespace kt
