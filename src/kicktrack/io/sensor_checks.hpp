#pragma once
// Recording-level plausibility of the sensor, judged before an analysis (the
// readers themselves parse any well-formed table): a foot IMU reads about 1 g
// while it is still (at rest, in a stance), so the median |accel| over its
// stillest samples (detail::median_accel_norm) lies within [kMinMedianAccel_g,
// kMaxMedianAccel_g]; outside, the unit is
// wrong (m/s^2 read as g), the sensor is dead (all zeros) or saturated
// throughout, or the data are noise. An axis that never changes is stuck.
#include <cstddef>

#include "kicktrack/core/types.hpp"

namespace kt::io {

inline constexpr double kMinMedianAccel_g = 0.3;
inline constexpr double kMaxMedianAccel_g = 3.0;
/// Recordings shorter than this (or than 1 s) are not judged: a snippet says nothing about the sensor.
inline constexpr std::size_t kMinSamplesToJudgeSensor = 50;

/// Values in SI. Throws kt::InputError (naming rec.source) for a median |accel|
/// outside the range above; adds a "stuck_axis" warning to rec.warnings for
/// every accelerometer or gyroscope axis with one value over all samples.
void check_sensor_alive(ImuRecording& rec);

}  // namespace kt::io
