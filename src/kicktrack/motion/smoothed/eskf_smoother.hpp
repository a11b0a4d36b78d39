#pragma once
// Error-state Kalman filter with zero-velocity (and zero-angular-rate) updates,
// and a Rauch-Tung-Striebel smoother over each motion between still phases.
//
// Forward pass (error model: error_state.hpp; 15 states, plus 9 for each
// sensor error matrix that has a prior: the gyro's by default). The nominal
// state is integrated at every sample with the corrected measurements
// f = (I - M_a)(a - b_a), w = (I - M_g)(g - b_g): attitude by the
// coning-corrected rotation vector (attitude/rotation_vector.hpp), specific
// force rotated by the mid-interval attitude, then
//   v_k = v_{k-1} + (R_mid f_k - g e_z) dt,  p_k = p_{k-1} + v_{k-1} dt + 1/2 (R_mid f_k - g e_z) dt^2.
// Gravity is the first rest's, tied to the accelerometer bias (and matrix),
//   g = g_m - u . b_a - g_m u^T M_a u  (g_m = |mean accel| there, u = world up in the sensor frame),
// so the bias along u that the rest hides shows up as soon as the sensor turns
// (error_state.hpp); the known local gravity (noise.gravity_mps2 +-
// gravity_sigma_mps2) measures u . b_a once, before the first sample.
// The covariance is propagated once per block of samples (~covariance_step_s,
// never spanning a still/motion boundary): P- = Phi P+ Phi^T + Q, with Phi
// accumulated per sub-step (~transition_substep_s) of mean R, f, w. At the end of
// every still block:
//   ZUPT  y = -v_nom,               H on dv,   R = zupt_sigma^2 I
//   ZARU  y = mean(gyro) - b_g,nom,  H on db_g, R = zaru_sigma^2 I  (long rests only)
// and the correction dx = K y is injected into the nominal state (reset).
//
// Backward pass: a window ends at the last block of a still phase (the motion
// before it, and the still phase, are smoothed together; the terminal
// condition is the filtered state there). For the error-state form with
// resets (Colomar, Nilsson & Handel, "Smoothing for ZUPT-aided INSs", IPIN
// 2012; Rauch, Tung & Striebel 1965), with e_j the smoothed error relative to
// the posterior nominal state at node j and dx_j the correction injected there:
//   C_{j-1} = P+_{j-1} Phi_j^T (P-_j)^-1
//   e_{j-1} = C_{j-1} (e_j + dx_j),  e_J = 0
//   Ps_{j-1} = P+_{j-1} + C_{j-1} (Ps_j - P-_j) C_{j-1}^T
// (the gain rows of the constant error-matrix states are [0 I]: not computed,
// eskf_smoother.cpp). Between nodes the error is interpolated linearly in
// time. Only the nodes of the current window are stored, so memory is bounded
// by the longest motion; once a rest has lasted smoothing_rest_s the window is
// closed and the rest of it is filtered only.
//
// Position is never measured, so its covariance is reset to a floor at the
// start of each window: p_sigma is the 1-sigma of the position relative to the
// rest position before the motion (what backswing height needs).
//
// The parts: filter_state.hpp (nominal state, covariance, nodes, Kalman
// updates), propagation.hpp (nominal integration and the block transition),
// still_updates.hpp (ZUPT, gated ZARU, level ground, noise adaptation),
// rts_smoother.hpp (the backward pass) and eskf_smoother.cpp (the driver).
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/smoothed/smoothed_settings.hpp"

namespace kt {

struct SmoothedTrack {
  Trajectory trajectory;  ///< world frame of the alignment, origin at sample 0
  std::vector<double> speed_sigma_mps;
  std::vector<Vec3> p_sigma_m;
  /// Per sample where the filter applied the still-phase updates: 1 on still
  /// samples, 2 on the candidate stances it accepted (StillKind,
  /// stationary/shoe_detector.hpp); else 0.
  std::vector<std::uint8_t> stationary;
  Vec3 final_accel_bias_mps2 = Vec3::Zero();
  Vec3 final_gyro_bias_radps = Vec3::Zero();
  Mat3 final_accel_matrix =
      Mat3::Zero();  ///< error matrices at the end (zero without their states): f = (I - M)(a - b)
  Mat3 final_gyro_matrix = Mat3::Zero();
  std::size_t windows = 0;  ///< smoothing windows
  std::size_t zupt_updates = 0;
  std::size_t zaru_updates = 0;
  double velocity_noise_scale =
      1.0;  ///< the adapted velocity process-noise scale at the end (SmoothedNoise::velocity_noise_batch)
};

struct FullScale {
  Vec3 accel_mps2 = Vec3::Constant(1e9);
  Vec3 gyro_radps = Vec3::Constant(1e9);
};

/// A saturated sample's axis that the saturation bridge reconstructed
/// (saturation_bridge.hpp): the 1-sigma of what the reconstruction may still
/// miss (m/s^2 or rad/s), used there instead of saturation_excess_fraction x full scale.
struct BridgedNoise {
  std::size_t sample = 0;
  int axis = 0;  ///< 0-2 accel x,y,z; 3-5 gyro x,y,z; kImpactAxis: every accelerometer direction (below)
  double sigma = 0.0;
};
/// BridgedNoise::axis of a sample at a ball impact inside a clip (saturation_bridge.hpp,
/// impact_samples): sigma is added on every direction of the velocity increment, on top of
/// whatever else the sample carries.
inline constexpr int kImpactAxis = -1;

/// The reported speed sigma of every motion (the samples between still phases, `stationary` 0) with
/// clipped accelerometer samples: sigma = hypot(sigma, fraction x A), A = sum over the motion's
/// samples with an accelerometer axis clipped (`saturated`) and not filled from the high-g channel
/// of the largest full scale among those axes x dt_s (m/s: the clipped area, the rail's level times
/// the time spent on it; SmoothedNoise::saturation_clip_speed_sigma_fraction). Nothing changes in a
/// motion without such samples.
void widen_speed_sigma_for_clips(const std::vector<SaturationMask>& saturated, const HighGFill& high_g,
                                 const std::vector<std::uint8_t>& stationary, const Vec3& accel_full_scale_mps2,
                                 double fraction, double dt_s, std::vector<double>& speed_sigma_mps);

/// `stationary`: StillKind per sample (stationary/shoe_detector.hpp);
/// `bridged`: sorted by sample (may be empty).
SmoothedTrack eskf_smooth(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary,
                          const std::vector<std::uint8_t>& saturated, const FullScale& full_scale,
                          const InitialAlignment& alignment, double rate_hz, const SmoothedSettings& settings,
                          const std::vector<BridgedNoise>& bridged = {});

}  // namespace kt
