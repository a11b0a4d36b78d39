#pragma once
// Saturated accelerometer samples filled from a high-g accelerometer on the same
// axes (ImuRecording::high_g_accel_mps2; e.g. an ADXL375, ±200 g, 49 mg/LSB,
// beside a ±30 g main part). Where the main accelerometer is saturated on axis
// a and the high-g one is not (|h| < full_scale_fraction x its full scale, when
// known), the value is taken from it:
//
//   x̂_k,a = (h_k,a − o_a) / (1 + s_a)
//
// with the high-g axis's offset o_a and scale error s_a fitted by least squares
// against the main accelerometer over the samples where both are valid and
// |x_a| >= min_fit_accel_mps2 (the main part is the precise one; a high-g part's
// sensitivity tolerance is ~±10 %), when at least min_fit_samples of them span
// both signs; else o = s = 0. The value's 1-sigma is
//
//   σ = sqrt( σ_n² + σ_fit² + (σ_s x̂)² ),   σ_n² = density² · rate/2 + lsb²/12,
//
// σ_n the part's white noise over the output bandwidth (rate/2) and its
// quantisation, σ_fit the rms residual of the fit (what noise and misfit the
// samples show), σ_s the standard error of s_a.
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"

namespace kt {

struct HighGSettings {
  /// White-noise density of the high-g part (ADXL375 datasheet: 5 mg/sqrt(Hz)).
  double noise_density_mps2_per_sqrthz = 5e-3 * 9.80665;
  /// Its resolution (ADXL375: 49 mg/LSB).
  double lsb_mps2 = 49e-3 * 9.80665;
  /// The part's own saturation: |h| >= this fraction of its full scale (when known).
  double full_scale_fraction = 0.999;
  /// Samples used for the offset and scale fit: |main| at least this (well above
  /// the high-g part's resolution) ...
  double min_fit_accel_mps2 = 2.0 * 9.80665;
  /// ... and at least this many of them.
  int min_fit_samples = 20;

  void validate() const;
};

struct HighGFill {
  std::vector<BridgedValue> values;    ///< filled samples with their sigma, by sample
  std::vector<SaturationMask> filled;  ///< per sample the channels filled (empty: none)
  Vec3 offset_mps2 = Vec3::Zero();     ///< o per axis
  Vec3 scale_error = Vec3::Zero();     ///< s per axis
};

/// The fill above; nothing when the recording has no high-g channel.
HighGFill fill_from_high_g(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                           const HighGSettings& settings);

}  // namespace kt
