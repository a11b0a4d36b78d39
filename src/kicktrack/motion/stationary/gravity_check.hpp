#pragma once
// Second stage of the stationary detector: is a candidate still phase still
// in the world frame?
//
// SHOE (shoe_detector.hpp) compares the specific force with gravity along the
// window's own mean direction, so a short window in which the foot
// accelerates with |f| ~ g and a slowly turning f (the top of a backswing at
// 100 Hz: 3 samples, 14 m/s^2 of real acceleration) passes it. The attitude
// tells them apart: integrating the gyro from the last accepted still phase
// (attitude/rotation_vector.hpp, mid-interval attitude), the mean world-frame
// acceleration of a candidate run of m samples,
//   abar = 1/m sum_i (R_mid,i (f_i) - g e_z),
// is zero when the foot is still. Under "still", each axis of abar has the
// variance  var = sigma_a^2 + g^2 sigma_theta^2, with sigma_a the detector's
// per-sample sigma (noise and the residual motion of a planted foot, which is
// correlated over a run, so not divided by m) and sigma_theta the tilt error
// accumulated since the last accepted still phase:
//   sigma_theta^2 = P_0 + (k_g * integral |w| dt)^2 + (sigma_bg * elapsed)^2
// (k_g = gyro scale/misalignment uncertainty, sigma_bg = gyro bias
// uncertainty, P_0 the tilt variance after the last levelling). The run is
// kept when |abar|^2 / var < chi2_3 quantile at the detector's false-alarm z
// (Wilson-Hilferty). A kept run re-levels the attitude (roll and pitch, yaw
// kept) towards the level of its mean specific force, whose variance is
// r = sigma_a^2/g^2 + sigma_theta0^2, by the gain K = sigma_theta^2 /
// (sigma_theta^2 + r), and P_0 = sigma_theta^2 r / (sigma_theta^2 + r).
//
// The propagated attitude can be lost: the gyro bias changes (a sensor that
// was restarted, recordings of two sensors joined, a large temperature
// change), a gyro clips or the sensor is knocked. Its tilt error then grows
// faster than sigma_theta, and every later run would fail, leaving the filter
// without a zero-velocity update for the rest of the recording. A still-kind
// run (not a candidate stance) lasting at least reacquire_min_still_s that
// fails is therefore taken as still and re-acquires the attitude: the gyro bias
// becomes the run's mean rate and the attitude is levelled on its mean specific
// force (K = 1, P_0 = r). A foot that passes SHOE for that long (|f| ~ g,
// near-zero rate, seconds) yet accelerates in the world frame is far less
// likely than a lost attitude.
// Linear time.
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct GravityCheckSettings {
  /// Gyro scale-factor and misalignment uncertainty (fraction of the rotation angle).
  double gyro_relative_sigma = 0.01;
  /// Gyro bias uncertainty after the initial alignment.
  double gyro_bias_sigma_radps = 2.0e-3;
  /// Tilt uncertainty right after a still phase (levelling from the mean specific force).
  double tilt_sigma0_rad = 5.0e-3;
  /// A still run at least this long that fails the check re-acquires the
  /// attitude and the gyro bias (see above), s; 0 = never.
  double reacquire_min_still_s = 2.0;
  void validate() const;
};

struct GravityCheckResult {
  std::vector<std::uint8_t> stationary;  ///< the candidates that passed
  std::size_t rejected_runs = 0;
  std::size_t reacquired_runs = 0;    ///< runs that failed but re-acquired the attitude (kept)
  double first_reacquired_t_s = 0.0;  ///< the start of the first of them
};

/// `candidates`: the SHOE mask (StillKind per sample, shoe_detector.hpp; a run
/// keeps its kind or becomes 0); `q0`: initial attitude; `gyro_bias_radps`;
/// `gravity_mps2`; `accel_sigma_mps2` / `stance_accel_sigma_mps2`: the
/// detector's per-sample sigma of still samples / of candidate stances;
/// `false_alarm_z` as in ShoeSettings.
GravityCheckResult gravity_check(const ImuRecording& rec, const std::vector<std::uint8_t>& candidates, const Quat& q0,
                                 const Vec3& gyro_bias_radps, double gravity_mps2, double accel_sigma_mps2,
                                 double stance_accel_sigma_mps2, double false_alarm_z,
                                 const GravityCheckSettings& settings);

}  // namespace kt
