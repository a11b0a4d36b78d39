#pragma once
// Settings of the default method (error-state Kalman filter with zero-velocity
// updates and a Rauch-Tung-Striebel smoother). See docs/method-smoothed.md for
// the maths and for where each default comes from.
#include "kicktrack/motion/high_g_fill.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"
#include "kicktrack/motion/stationary/gravity_check.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {

/// Process and measurement noise of the error-state filter (15 states, 24 with
/// the gyro error matrix, 33 with the accelerometer's too). Densities are
/// one-sided white-noise densities (sigma of a 1 s average). Each default and
/// its reason: docs/method-smoothed.md section 5, "Process and measurement noise".
struct SmoothedNoise {
  /// Accelerometer white noise, m/s^2/sqrt(Hz) (ICM-20649 datasheet: 2.8e-3;
  /// raised for the vibration of a foot-mounted unit).
  double accel_noise_density_mps2_per_sqrthz = 0.01;
  /// Gyro white noise, rad/s/sqrt(Hz) (ICM-20649 datasheet: 3.1e-4; raised likewise).
  double gyro_noise_density_radps_per_sqrthz = 1.0e-3;
  /// Scale-factor / misalignment errors not in the states, as white noise
  /// proportional to the signal: density = this * |f| (accelerometer) and
  /// this * |w| (gyro), 1/sqrt(Hz).
  double accel_relative_noise_per_sqrthz = 0.0015;
  double gyro_relative_noise_per_sqrthz = 0.0015;
  /// Bias random walks (in-run instability, temperature): m/s^3/sqrt(Hz) and rad/s^2/sqrt(Hz).
  double accel_bias_walk_mps3_per_sqrthz = 1.0e-3;
  double gyro_bias_walk_radps2_per_sqrthz = 1.0e-5;
  /// Initial 1-sigma of the accelerometer bias, m/s^2 (a third of the
  /// ICM-20649's +-50 mg board-level zero-g offset).
  double accel_bias_sigma_mps2 = 0.16;
  /// Error-matrix states (error_state.hpp): initial 1-sigma of each
  /// scale-factor error (diagonal of M) and each cross-axis sensitivity
  /// (off-diagonal), as fractions; constants of the sensor, estimated over the
  /// whole recording. 0 for both of a sensor drops its 9 states. Defaults:
  /// half the ICM-20649 tolerances for the gyro (+-1 %, +-2 %); the
  /// accelerometer's are off.
  double accel_scale_sigma_fraction = 0.0;
  double accel_cross_axis_sigma_fraction = 0.0;
  double gyro_scale_sigma_fraction = 0.005;
  double gyro_cross_axis_sigma_fraction = 0.01;
  /// Local gravity, m/s^2, and its 1-sigma: one update before the first sample
  /// measures the accelerometer bias along the first rest's up direction u,
  /// y = gravity_mps2 - g_m + u . b_a (error_state.hpp). 0 sigma turns it off.
  double gravity_mps2 = 9.80665;
  double gravity_sigma_mps2 = 0.02;
  /// Floor of the initial gyro-bias 1-sigma, rad/s (added to the standard
  /// error of the first rest's mean rate).
  double gyro_bias_sigma_floor_radps = 2.0e-3;
  /// Zero-velocity update 1-sigma per update, m/s ...
  double zupt_sigma_mps = 0.01;
  /// ... plus |w| * this lever arm, m: a planted foot rolling about its ground
  /// contact at rate w moves the sensor at |w x r|.
  double zupt_lever_arm_m = 0.1;
  /// Height of the sensor above the ground contact of the foot, m: a foot on the
  /// ground that rolls at rate w (world frame) about its contact point moves the
  /// sensor at w x (0, 0, h), which the zero-velocity update measures (the
  /// contact's unknown place along the sole stays in zupt_lever_arm_m). 0: the
  /// update measures zero velocity.
  double zupt_contact_height_m = 0.1;
  /// Zero-angular-rate update 1-sigma per update (block mean of the gyro), rad/s.
  double zaru_sigma_radps = 5.0e-3;
  /// Zero-angular-rate updates only in still phases at least this long, s.
  double zaru_min_still_s = 0.5;
  /// ... and only when the innovation is consistent with a zero rate:
  /// y^T S^-1 y <= this (chi-square, 3 degrees of freedom; 16.27 = 0.1 % false
  /// rejection; 0 = no gate). The same gate picks the blocks of the first rest
  /// that give the initial gyro bias and level (initial_alignment.hpp).
  double zaru_gate_chi2 = 16.27;
  /// 1-sigma of the unmeasured part of a saturated sample that was not
  /// bridged (or of a partly clipped interval kept as recorded), in full scales
  /// of its axis: extra process noise along the clipped axis's direction, so the
  /// smoother can place the missing change there.
  double saturation_excess_fraction = 0.5;
  /// The same for a sample bridged by saturation_bridge.hpp: 1-sigma =
  /// hypot(this x full scale, saturation_bridged_relative x |bridged - recorded|).
  double saturation_bridged_excess_fraction = 0.5;
  double saturation_bridged_relative = 0.5;
  /// A sample bridged by the lever-arm model carries the fit's own 1-sigma
  /// (BridgedValue::sigma: the scatter of the unclipped samples about the model,
  /// carried to the run, saturation_bridge.hpp); the filter uses
  /// hypot(this x that sigma, saturation_bridged_relative x |bridged - recorded|).
  double saturation_bridged_sigma_scale = 1.0;
  /// 1-sigma, in full scales of the accelerometer (its largest axis), of the specific force
  /// a ball impact inside a clip leaves unmeasured: extra process noise on every direction
  /// at the samples where the gyro's rate falls fastest within each clipped cluster
  /// (saturation_bridge.hpp, impact_samples), so that the smoother can place the impact's
  /// missing velocity change there instead of spreading it over the swing before it. Not
  /// where a high-g channel fills the clip; 0 = off.
  double saturation_impact_fraction = 2.0;
  /// 1-sigma of the speed a clip leaves unknown after the bridge, per m/s of
  /// clipped area (dimensionless): in every motion (the samples between two still
  /// phases) with clipped accelerometer samples not filled from a high-g channel,
  /// the reported speed sigma becomes hypot(the smoother's, this x A), A = sum over
  /// those samples of the clip level (full scale) x dt, m/s. The smoother's own sigma
  /// treats a bridged sample's error as white noise that the zero velocity after the
  /// kick largely cancels; the bridge's error is one error per run
  /// (docs/clipping-and-timing.md). Only the reported sigmas change; 0 = off.
  double saturation_clip_speed_sigma_fraction = 0.04;
  /// Level ground, m: at the first block of every still phase after a motion
  /// the sensor's height is measured to be the first rest's, with this 1-sigma
  /// (0 turns it off: stairs, slopes).
  double level_ground_sigma_m = 0.01;
  /// Adaptive velocity process noise: every this many still phases the
  /// accelerometer's noise variance (white and relative) is multiplied by the
  /// mean normalised zero-velocity innovation (NIS = y^T S^-1 y / 3) of those
  /// still phases, kept within [velocity_noise_min_scale,
  /// velocity_noise_max_scale] (variance factors). 0 = off.
  int velocity_noise_batch = 5;
  double velocity_noise_max_scale = 100.0;
  double velocity_noise_min_scale = 1.0;

  void validate() const;
};

/// The samples' timing is the recording's (ImuRecording::sample_timing,
/// sensor_delay_s): the integration runs on interval ends; Instant samples are
/// moved back to their time stamps (output_frame.hpp, to_sample_instants) and
/// every output forward by the delay (sample_timing.hpp).
/// The filter's structure (docs/method-smoothed.md section 5, "Filter structure").
struct SmoothedSettings {
  ShoeSettings stationary;
  /// World-frame check of each candidate still phase (stationary/gravity_check.hpp).
  GravityCheckSettings gravity_check;
  /// A candidate stance (a running foot's, stationary/shoe_detector.hpp) is
  /// taken as a stance when, at its first block, the filtered foot is back on
  /// the ground: its speed below stance_gate_speed_mps (m/s) and, with the
  /// level-ground prior, its height within stance_gate_height_m (m) plus 3
  /// sigma of the first rest's (docs/method-smoothed.md, "Running stances").
  double stance_gate_speed_mps = 1.5;
  double stance_gate_speed_sigmas = 5.0;
  double stance_gate_height_m = 0.04;
  double stance_gate_height_sigmas = 1.0;
  SmoothedNoise noise;
  /// Clipped runs are reconstructed from their neighbours before the filter
  /// (saturation_bridge.hpp); max_run_s = 0 bridges nothing.
  SaturationBridgeSettings saturation_bridge;
  /// Where the main accelerometer saturates and a high-g one is recorded, its
  /// values are used first (high_g_fill.hpp); the bridge fills the rest.
  HighGSettings high_g;
  /// Axes next to a clip that may hide one inside their interval (sensor/saturation.hpp,
  /// rule 4): with a high-g channel they take its values; without one, those with
  /// |value| >= this fraction of the clip level keep the recorded value with the
  /// process noise of a clip left as recorded (SmoothedNoise::saturation_excess_fraction),
  /// where the samples are interval means (SampleTiming::IntervalEnd). 0: none.
  double partial_clip_noise_fraction = 0.5;
  /// Length of a block, s: covariance propagation and pseudo-measurements
  /// happen once per block (the nominal state is integrated at every sample).
  double covariance_step_s = 0.02;
  /// Sub-step of the error-state transition inside a block, s, each with the
  /// sub-step's mean attitude, specific force and rate. 0 = every sample.
  double transition_substep_s = 0.005;
  /// Length of a block inside a still phase, s (at least covariance_step_s),
  /// with the zero-velocity and zero-rate sigmas divided by sqrt(length /
  /// covariance_step_s): the same information in fewer updates and nodes.
  double still_covariance_step_s = 0.1;
  /// A smoothing window (motion + the still phase after it) is closed after
  /// this long even without a still phase, s (bounds memory).
  double max_window_s = 60.0;
  /// A window is also closed once the still phase after a motion has lasted
  /// this long, s; the rest of a longer still phase is filtered only, block by
  /// block. 0 smooths whole still phases.
  double smoothing_rest_s = 2.0;
  /// The initial still period (gyro bias, roll, pitch) must last at least this
  /// long, s; otherwise the first `fallback_initial_s` of samples are used and a
  /// warning is returned.
  double min_initial_still_s = 0.25;
  double fallback_initial_s = 0.25;
  /// Fill trajectory.q_world_sensor, the attitude of every sample (32 B/sample); false: the
  /// attitude is kept only for the first samples the output frame's heading needs, and the
  /// result's q_world_sensor is empty (the smoother then skips the attitude correction).
  bool attitude_per_sample = true;
  /// Fill Reconstruction::still_test and stance_test, the detector's statistics per sample
  /// (8 B/sample; signals.csv writes them); false: both empty.
  bool still_test_per_sample = true;

  /// Throws kt::InputError explaining the first invalid field.
  void validate() const;
};

}  // namespace kt
