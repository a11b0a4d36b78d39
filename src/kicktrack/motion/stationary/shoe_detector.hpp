#pragma once
// Stationary detector: the SHOE generalised likelihood ratio test of
// Skog, Handel, Nilsson & Rantakokko, "Zero-velocity detection - an algorithm
// evaluation", IEEE Trans. Biomed. Eng. 57(11), 2010, eq. (11).
//
// Over a window Omega_k of W samples centred on sample k,
//
//   T_k = 1/W * sum_{i in Omega_k} [ |a_i - g * abar/|abar||^2 / sigma_a^2 + |w_i - b_g|^2 / sigma_w^2 ]
//
// (a = specific force, w = angular rate, abar = window mean of a, g = local
// gravity magnitude, b_g = gyro bias of the initial still period). The sensor
// is declared still when T_k < gamma.
//
// Thresholds are derived, not tuned per file:
//  * sigma_a^2 = s_a^2 + tol_a^2 and sigma_w^2 = s_w^2 + tol_w^2, where s is the
//    per-sample sensor noise (estimated from the initial still period when it
//    looks still, else datasheet density * sqrt(rate/2)) and tol the residual
//    motion of a planted foot (physical constants, see docs/method-smoothed.md).
//  * Under "still", W*T_k is chi-square with 6W-2 degrees of freedom (3W gyro
//    terms, 3W accelerometer terms less the 2 of the fitted direction); gamma is
//    its quantile at the false-alarm z-score, by the Wilson-Hilferty
//    approximation: chi2_q(k) ~ k (1 - 2/(9k) + z sqrt(2/(9k)))^3.
//  * W = max(min_window_samples, round(window_s * rate)).
// Saturated samples are never still. Linear time (running window sums).
//
// Stance of a running foot: a running stance lasts 0.1-0.2 s and the foot rolls
// heel to toe through it; its stillest 30 ms still turns at 0.4-0.9 rad/s
// with |f| off g by 1-4 m/s^2 (pyshoe-vicon's runs against Vicon), far outside
// the planted-foot tolerances. A second statistic T'_k, the same sum with the
// running-stance tolerances (stance_*_tolerance), judged against the stillest
// window of the stride around it, marks a candidate stance: a maximal run of
//   T'_k < clamp(c min_{|j-k| <= H} T'_j, gamma, gamma_max)
// that comes no closer than stance_exclusion_s to a still run of at least
// stance_min_still_run_s (shorter ones are the stillest moment of a running stance; a walk's
// stance is found by T_k and is not widened by T'_k). A candidate is
// only what the sensor alone cannot tell from a slow foot in the air (the top
// of a follow-through): the reconstruction accepts it as a stance only when
// the foot is back on the ground (motion/smoothed/still_updates.hpp).
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct ShoeSettings {
  double window_s = 0.03;  ///< window length (3 samples at 100 Hz)
  int min_window_samples = 3;
  /// Datasheet white-noise densities (ICM-20649), used when the recording does
  /// not start still.
  double accel_noise_density_mps2_per_sqrthz = 2.8e-3;
  double gyro_noise_density_radps_per_sqrthz = 3.1e-4;
  /// Residual motion of a planted / resting foot, 1-sigma per sample.
  double plant_accel_tolerance_mps2 = 0.6;
  double plant_gyro_tolerance_radps = 0.1;
  /// Residual motion of a running foot's stance (1-sigma per sample) for the
  /// candidate-stance statistic T'_k; 0 turns candidate stances off.
  double stance_accel_tolerance_mps2 = 1.2;
  double stance_gyro_tolerance_radps = 0.3;
  /// A sample is a candidate when T'_k < c m_k, clamped to [gamma,
  /// stance_max_threshold gamma], with m_k the smallest T' within
  /// +-stance_half_stride_s (s) and c = stance_relative_threshold.
  double stance_half_stride_s = 0.2;
  double stance_relative_threshold = 3.0;
  double stance_max_threshold = 6.0;
  /// A candidate run within this (s) of a still sample is not a candidate:
  /// that stride's stance was found (the slow foot just before heel strike
  /// and just after toe-off of a walk is in the air).
  double stance_exclusion_s = 0.25;
  /// ... where that still sample belongs to a still run at least this long (s): a
  /// shorter one is the stillest moment of a running stance, and the candidate
  /// around it is the stance (its still samples stay still).
  double stance_min_still_run_s = 0.05;
  /// One-sided normal quantile of the false-alarm rate of the test (2.33 = 1 %).
  double false_alarm_z = 2.33;
  /// Length of the start of the recording used to estimate noise, gravity and
  /// gyro bias when it looks still.
  double noise_estimate_s = 0.25;

  void validate() const;
};

/// Values of ShoeResult::stationary.
enum StillKind : std::uint8_t { kMoving = 0, kStill = 1, kCandidateStance = 2 };

struct ShoeResult {
  std::vector<std::uint8_t> stationary;  ///< StillKind per sample
  std::vector<float> stance_statistic;   ///< T'_k per sample (empty when candidate stances are off)
  std::vector<float> test_statistic;     ///< T_k per sample
  double threshold = 0.0;                ///< gamma
  int window_samples = 0;                ///< W
  double accel_sigma_mps2 = 0.0;         ///< sigma_a used (noise and tolerance)
  double gyro_sigma_radps = 0.0;         ///< sigma_w used
  double stance_accel_sigma_mps2 = 0.0;  ///< sigma_a of T'_k
  double gravity_mps2 = 9.80665;         ///< g used
  bool noise_from_recording = false;     ///< s_a, s_w, g, b_g estimated from the initial still period
};

/// Runs the detector. `saturated` (bit mask per sample, may be empty) excludes samples.
/// `rate_hz` is the nominal sample rate.
ShoeResult detect_stationary(const ImuRecording& rec, double rate_hz, const std::vector<std::uint8_t>& saturated,
                             const ShoeSettings& settings);

/// Wilson-Hilferty approximation of the chi-square quantile with `dof` degrees
/// of freedom at the one-sided normal quantile `z`.
double chi_square_quantile(double dof, double z);

}  // namespace kt
