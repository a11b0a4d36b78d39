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
  std::string code;              ///< stable machine-readable id, e.g. "time_gap", "saturation", "no_kick"
  std::string message;           ///< human sentence, includes times in s where relevant
  std::optional<double> time_s;  ///< where in the recording, if it has one place
};

/// Which axes of one sample are saturated (at or beyond the sensor's full
/// scale, so the recorded value is not the true one). Channel c = 0, 1, 2 is the
/// accelerometer's x, y, z axis and c = 3, 4, 5 the gyroscope's; bit c is set
/// when channel c is saturated. This is the one definition of the layout:
/// ImuRecording::saturated_mask, Reconstruction::saturated, detect_saturation
/// (sensor/saturation.hpp) and the saturation bridge all use it.
using SaturationMask = std::uint8_t;
inline constexpr SaturationMask kAccelSaturationBits = 0x07;  ///< channels 0-2
inline constexpr SaturationMask kGyroSaturationBits = 0x38;   ///< channels 3-5
/// The bit of channel c (0-5).
constexpr SaturationMask saturation_bit(int channel) { return static_cast<SaturationMask>(1u << channel); }

/// How a sample relates to its time stamp (the sensor's output filter).
enum class SampleTiming {
  /// The sample is the signal at its time stamp (or the mean over an interval
  /// centred on it, which is the same to second order).
  Instant,
  /// The sample is the mean over the interval that ends at its time stamp,
  /// (t_{k-1}, t_k]: a decimating sensor that averages its internal samples
  /// over each output period; its centre is half a sample earlier.
  IntervalEnd,
};

/// One IMU recording in SI units, sensor frame, structure of arrays.
/// accel_mps2 is specific force (what an accelerometer measures: +9.81 on the
/// axis pointing up when still), gyro_radps the body angular rate.
struct ImuRecording {
  std::string source;            ///< file path or a description, for messages
  std::string format;            ///< "icm20649-hex", "xio-csv", "csv", "simulated"
  std::vector<double> t_s;       ///< sample times as in the input (non-decreasing)
  std::vector<Vec3> accel_mps2;  ///< specific force, sensor frame
  std::vector<Vec3> gyro_radps;  ///< angular rate, sensor frame
  double nominal_rate_hz = 0.0;  ///< from --rate-hz, or the median of the time steps
  /// Full-scale limits when known (hex input: the range setting's 32767 LSB;
  /// CSV: --accel-range-g / --gyro-range-dps); samples at or beyond them are
  /// saturated (sensor/saturation.hpp).
  std::optional<double> accel_full_scale_mps2;
  std::optional<double> gyro_full_scale_radps;
  /// The samples' relation to their time stamps and the output filter's group
  /// delay (s): sample k describes the signal around t_k - sensor_delay_s (its
  /// instant, or the end of its interval). Set by the reader from the format's
  /// default or --sample-timing / --sensor-delay-s (docs/input-formats.md).
  SampleTiming sample_timing = SampleTiming::Instant;
  double sensor_delay_s = 0.0;
  /// Optional second, high-g accelerometer on the same axes (CSV columns
  /// hax,hay,haz): specific force, sensor frame, one per sample; empty when absent.
  /// Where the main accelerometer saturates, the methods use these values.
  std::vector<Vec3> high_g_accel_mps2;
  std::optional<double> high_g_full_scale_mps2;  ///< its full scale when known (--high-g-range-g)
  std::vector<Warning> warnings;                 ///< found while reading (gaps, repeated time stamps)
  /// Per-sample saturation of the RAW sensor axes, set by a transformation that
  /// moves the values off their clip levels (the calibration,
  /// calib::apply_calibration); empty: kt::detect_saturation looks at the values.
  std::vector<SaturationMask> saturated_mask;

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
  /// Per sample: the saturated axes of the input (SaturationMask).
  std::vector<SaturationMask> saturated;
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
