#pragma once
// Per-axis saturation detection.
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct SaturationSettings {
  /// A sample is saturated on an axis when |value| >= fraction * full scale
  /// (full scale known: hex input); the last LSB step of a 16-bit ADC is 0.99997.
  double full_scale_fraction = 0.999;
  /// Without a known full scale: an axis is saturated where it sits at its
  /// recording-wide extreme value (within this relative tolerance) for at least
  /// `min_run` consecutive samples, and that extreme is reached in >= min_run samples.
  double plateau_rel_tol = 1e-6;
  int min_run = 3;  // 3: duplicated rows (repeated time stamps) must not look like a plateau
  /// ... and that extreme is at least this large: no accelerometer has a range
  /// below +-2 g and no gyro one below +-125 deg/s, so a plateau below 95 % of
  /// those is a still axis of noise-free or coarsely rounded data, not a clip.
  double min_plateau_accel_mps2 = 0.95 * 2.0 * 9.80665;
  double min_plateau_gyro_radps = 0.95 * 125.0 * 0.017453292519943295;
};

/// Bit mask per sample: bits 0-2 accel x,y,z; bits 3-5 gyro x,y,z.
std::vector<std::uint8_t> detect_saturation(const ImuRecording& rec, const SaturationSettings& settings = {});

}  // namespace kt
