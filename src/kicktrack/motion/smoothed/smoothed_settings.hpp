#pragma once
// Settings of the default method (error-state Kalman filter with zero-velocity
// updates and a Rauch-Tung-Striebel smoother). See docs/method-smoothed.md for
// the maths and for where each default comes from.
#include "kicktrack/motion/high_g_fill.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"
#include "kicktrack/motion/stationary/gravity_check.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {

/// Process and measurement noise of the error-state filter (15 states, or up to
/// 33 with the error-matrix states).
/// Densities are one-sided white-noise densities (sigma of a 1 s average).
struct SmoothedNoise {
  /// Accelerometer white noise. ICM-20649 datasheet: 285 ug/sqrt(Hz)
  /// (2.8e-3 m/s^2/sqrt(Hz)); raised for vibration of a foot-mounted unit.
  double accel_noise_density_mps2_per_sqrthz = 0.01;
  /// Gyro white noise. ICM-20649 datasheet: 0.0175 dps/sqrt(Hz) (3.1e-4 rad/s/sqrt(Hz)),
  /// raised likewise.
  double gyro_noise_density_radps_per_sqrthz = 1.0e-3;
  /// Uncalibrated scale factor / misalignment / g-sensitivity modelled as white
  /// noise proportional to the signal: density = fraction * |signal|.
  /// A 1 % constant scale error over a 0.3 s swing has the same variance as
  /// 0.01 * sqrt(0.3 s) = 0.0055 /sqrt(Hz). But most of a constant scale /
  /// cross-axis error integrates to R dT R^T v, zero at every rest, which no
  /// zero-velocity update can see; what the smoother can fix is mostly the bias,
  /// and a smaller white-noise level leaves the end-of-motion velocity error to
  /// the bias states. 0.0015 for both: tuned on simulator seeds disjoint from the
  /// reported ones and on the real walks (docs/method-smoothed.md section 5).
  double accel_relative_noise_per_sqrthz = 0.0015;
  double gyro_relative_noise_per_sqrthz = 0.0015;
  /// Bias random walks (in-run instability, temperature).
  double accel_bias_walk_mps3_per_sqrthz = 1.0e-3;
  double gyro_bias_walk_radps2_per_sqrthz = 1.0e-5;
  /// Initial 1-sigma of the accelerometer bias: an uncalibrated MEMS unit has a
  /// zero-g offset of up to ~50 mg on the board (ICM-20649): 1-sigma a third of it.
  double accel_bias_sigma_mps2 = 0.16;
  /// Error-matrix states (error_state.hpp): initial 1-sigma of each
  /// scale-factor error (diagonal of M) and each cross-axis sensitivity
  /// (off-diagonal), as fractions. They are constants of the sensor, estimated
  /// over the whole recording from every still phase after a motion. 0 for
  /// both of a sensor drops its 9 states (the 15-state filter for both).
  /// Defaults: about half the datasheet tolerances of a consumer MEMS unit
  /// (ICM-20649: accel sensitivity +-0.5 %, gyro +-1 %, cross-axis +-2 %).
  double accel_scale_sigma_fraction = 0.0;
  double accel_cross_axis_sigma_fraction = 0.0;
  double gyro_scale_sigma_fraction = 0.005;
  double gyro_cross_axis_sigma_fraction = 0.01;
  /// Gravity. The filter's gravity is what the first rest measured, consistent
  /// with the accelerometer bias, g = g_m - u . b_a (error_state.hpp); this
  /// known local value then measures the bias component along the rest's up
  /// direction u: y = gravity_mps2 - g_m + u . b_a with 1-sigma gravity_sigma_mps2
  /// (0 turns the measurement off). Local gravity is 9.780-9.832 m/s^2
  /// (equator to pole), and an uncalibrated vertical scale factor adds
  /// ~0.016 m/s^2 (ICM-20649, 0.5 % / 3): 0.02 m/s^2.
  double gravity_mps2 = 9.80665;
  double gravity_sigma_mps2 = 0.02;
  /// Floor of the initial gyro-bias 1-sigma (added to the standard error of the
  /// still-period mean).
  double gyro_bias_sigma_floor_radps = 2.0e-3;
  /// Zero-velocity pseudo-measurement 1-sigma, per update...
  double zupt_sigma_mps = 0.01;
  /// ... plus |w| * this: a planted foot rolling about its ground contact at
  /// rate w moves the sensor at |w x r|, r ~ 0.1 m for a sensor on the instep.
  double zupt_lever_arm_m = 0.1;
  /// Zero-angular-rate pseudo-measurement 1-sigma, per update (block mean of the gyro).
  double zaru_sigma_radps = 5.0e-3;
  /// A zero-angular-rate update is used only once a still phase has lasted
  /// this long (a planted foot in walking still rolls a little).
  double zaru_min_still_s = 0.5;
  /// ... and only when its innovation is consistent with a zero rate:
  /// y^T S^-1 y <= this (chi-square, 3 degrees of freedom, 16.27 = 0.1 %
  /// false rejection; 0 = no gate). The detector's "still" is zero velocity to
  /// within a planted foot's roll (up to ~0.3 rad/s), not zero rate: an
  /// ungated ZARU takes a foot that turns while the detector calls it still
  /// (a pivot, the onset of the next motion) for gyro bias and removes that
  /// turn from the heading (test SmoothedUncalibrated.ZaruGateKeepsATurnDuringARest:
  /// 0.10 of 0.15 rad lost, 0.001 with the gate). On gaitmap the ungated ZARU
  /// on the last block of the first rest (0.126 rad/s) made a 0.03 rad/s bias
  /// and ~1 deg/s of heading drift. The same gate picks the blocks of the
  /// first rest that give the initial gyro bias and level (initial_alignment.hpp).
  double zaru_gate_chi2 = 16.27;
  /// 1-sigma of the unmeasured part of a saturated sample, as a fraction of the
  /// full scale: the saturated axis gets this much extra noise (velocity or
  /// attitude) along its own direction, so the smoother, constrained by the
  /// still phase after the gap, places the missing change there. A clipped
  /// axis can hide several full scales (a maximal kick reaches 2-3x +-30 g),
  /// so 1-sigma = 2 full scales; on the `hard` simulator scenario 0.6 / 2 / 4
  /// gave median peak-speed errors of 10.5 / 5.5 / 6.0 % (docs/method-smoothed.md).
  double saturation_excess_fraction = 2.0;
  /// The same for a sample bridged by the saturation bridge
  /// (saturation_bridge.hpp): the reconstruction is close but not exact (on the
  /// `hard` scenario it leaves a median 43 % of the missing part wrong), so the
  /// smoother may still move velocity there. 1-sigma = hypot(this x full scale,
  /// saturation_bridged_relative x |bridged - recorded|); tuned on hard seeds
  /// 2500-2599 (bench_saturation --seed-offset 500, docs/method-smoothed.md §5).
  double saturation_bridged_excess_fraction = 0.5;
  double saturation_bridged_relative = 0.5;
  /// A sample bridged by the lever-arm model carries the fit's own 1-sigma
  /// (BridgedValue::sigma: the scatter of the unclipped samples about the model,
  /// carried to the run, saturation_bridge.hpp); the filter uses
  /// hypot(this x that sigma, saturation_bridged_relative x |bridged - recorded|).
  double saturation_bridged_sigma_scale = 1.0;
  /// Level ground: at the first block of every still phase the sensor's height
  /// is measured to be the height of the first rest, with this 1-sigma (0 turns
  /// it off). A football pitch (and a level floor) is flat: a foot that is flat
  /// on it again puts the sensor back at the same height to within the turf and
  /// the foot placement, ~1 cm. See docs/method-smoothed.md §5.
  double level_ground_sigma_m = 0.01;
  /// Adaptive velocity process noise. At the first block of each still phase
  /// after a motion the zero-velocity innovation y = -v is checked against
  /// its predicted covariance S: NIS = y^T S^-1 y / 3 averages 1 when the
  /// noise model is right. Every `velocity_noise_batch` still phases the
  /// accelerometer's noise variance (white and relative) is multiplied by
  /// their mean NIS, kept within [velocity_noise_min_scale, velocity_noise_max_scale]
  /// = [1, 100]: never below the model, so a recording the model fits is unchanged (the simulator's
  /// kicks: NIS ~0.5; the x-io and OpenShoe walks: 0.2-0.6). gaitmap's
  /// NilsPods give NIS 11-14 at the model (0.36 m/s rms at the end of each
  /// stride against a predicted 0.1): an over-confident filter whose
  /// corrections then turned the heading by ~1 deg/s. Only the velocity
  /// noise is scaled: it is what the innovation measures, and a larger
  /// attitude noise would let the same innovations move the heading more.
  /// 0 = off.
  int velocity_noise_batch = 5;
  double velocity_noise_max_scale = 100.0;
  /// Below 1 the noise would also shrink where the model is conservative (NIS
  /// < 1): xio short_walk 0.082 -> 0.097 m with 0.1, the simulator no better.
  double velocity_noise_min_scale = 1.0;

  void validate() const;
};

/// The samples' timing is the recording's (ImuRecording::sample_timing,
/// sensor_delay_s): the integration runs on interval ends; Instant samples are
/// moved back to their time stamps (output_frame.hpp, to_sample_instants) and
/// every output forward by the delay (sample_timing.hpp).
struct SmoothedSettings {
  ShoeSettings stationary;
  /// World-frame check of each candidate still phase (stationary/gravity_check.hpp).
  GravityCheckSettings gravity_check;
  SmoothedNoise noise;
  /// Clipped runs are reconstructed from their neighbours before the filter
  /// (saturation_bridge.hpp); max_run_samples = 0 bridges nothing.
  SaturationBridgeSettings saturation_bridge;
  /// Where the main accelerometer saturates and a high-g one is recorded, its
  /// values are used first (high_g_fill.hpp); the bridge fills the rest.
  HighGSettings high_g;
  /// Covariance propagation and pseudo-measurements happen once per block of
  /// samples of about this length (the nominal state is integrated at every
  /// sample). 0.02 s = every 2nd sample at 100 Hz, every 20th at 1 kHz. 0.01 s
  /// gave the same simulator figures (bench_accuracy, every scenario within
  /// +-0.001 m / 0.002 m/s / 0.1 %) and real closures within +-5 cm (short_walk
  /// 0.045 vs 0.051 m, long_walk 0.366 vs 0.321 m) at 1.4x the filter's cost.
  double covariance_step_s = 0.02;
  /// Inside a block the error-state transition is accumulated over sub-steps
  /// of about this length, each with the sub-step's mean attitude, specific
  /// force and rate (one sample at 100 Hz, 5 at 1 kHz): the transition needs
  /// far less time resolution than the nominal integration, which runs at every
  /// sample. 0 = every sample.
  double transition_substep_s = 0.005;
  /// Blocks inside a still phase are this long (at least covariance_step_s),
  /// with the zero-velocity and zero-rate sigmas divided by sqrt(length /
  /// covariance_step_s): the same information in fewer updates and nodes.
  /// 0.1 s against 0.02 s: the same simulator medians (paper vel RMSE 0.038 vs
  /// 0.039 m/s on the tuning seeds), real closures within their noise, 40 %
  /// less CPU at 100 Hz and 17 % at 1 kHz (docs/method-smoothed.md §5).
  double still_covariance_step_s = 0.1;
  /// A smoothing window (motion + the still phase after it) is closed after
  /// this long even without a still phase, bounding memory.
  double max_window_s = 60.0;
  /// A window is also closed once the still phase after a motion has lasted
  /// this long; the rest of a longer still phase is filtered only, block by
  /// block. The smoother carries the rest's zero-velocity and zero-rate updates
  /// back into the motion; what the rest adds after its first seconds is
  /// little (the gyro bias to 1e-5 rad/s) and costs a smoother step per block.
  /// 0 smooths whole still phases.
  double smoothing_rest_s = 2.0;
  /// The initial still period (gyro bias, roll, pitch) must last at least this
  /// long; otherwise the first `fallback_initial_s` of samples are used and a
  /// warning is returned.
  double min_initial_still_s = 0.25;
  double fallback_initial_s = 0.25;

  /// Throws kt::InputError explaining the first invalid field.
  void validate() const;
};

}  // namespace kt
