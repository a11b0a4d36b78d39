#pragma once
// Settings of the reference paper's pipeline (Yu, Huang & Ma 2022, section 2),
// every constant named, with the paper's value as its default.
// Choices where the paper is ambiguous are documented in docs/method-paper.md.
#include <string>

namespace kt {

/// Where the acceleration dead-band and the velocity threshold apply.
enum class ThresholdMode {
  PerAxis,  ///< each world axis separately (the paper integrates "separately on the three-axis data")
  Norm,     ///< on the norm of the vector
};

/// What the 0.196 m/s velocity threshold acts on.
enum class VelocityThresholdUse {
  PositionInput,  ///< velocities below it are taken as zero when integrating position (default)
  VelocityState,  ///< velocities below it are set to zero in the velocity state itself
  Off,
};

/// How eq. (8) is evaluated.
enum class LevellingFormula {
  PaperEq8,  ///< roll = atan(oy/oz), pitch = -atan(ox/oz): literal, valid for a z-up start only
  Exact,     ///< roll = atan2(oy, oz), pitch = -atan2(ox, sqrt(oy^2+oz^2)): any mounting (default)
};

struct PaperSettings {
  /// Gravity offset = mean of the rotated acceleration over this many seconds
  /// from the start (the paper: 500 samples at 100 Hz = 5 s).
  double gravity_window_s = 5.0;
  /// Acceleration dead-band: |a| below it is set to 0 before integration (0.392 m/s^2 = 0.04 g).
  double accel_deadband_mps2 = 0.392;
  ThresholdMode deadband_mode = ThresholdMode::PerAxis;
  /// Velocity is reset to 0 after this many consecutive zero-acceleration samples (paper: 15 at 100 Hz).
  int reset_after_zero_samples = 15;
  /// Scale the reset count with the sample rate (15 samples at 100 Hz = 0.15 s)?
  bool reset_count_scales_with_rate = true;
  /// Velocity threshold (0.196 m/s = 0.02 g*s).
  double velocity_threshold_mps = 0.196;
  VelocityThresholdUse velocity_threshold_use = VelocityThresholdUse::PositionInput;
  LevellingFormula levelling = LevellingFormula::Exact;
  /// Fill trajectory.q_world_sensor, the attitude of every sample (32 B/sample: 115 MB
  /// per hour at 1 kHz); false leaves it empty (`analyze` without --attitude or --report,
  /// which write nothing that needs it). Nothing else in the result depends on it.
  bool attitude_per_sample = true;

  void validate() const;
};

}  // namespace kt
