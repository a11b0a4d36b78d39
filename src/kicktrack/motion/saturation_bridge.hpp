#pragma once
// Bridging saturated ("clipped") samples before the filter ("declipping"):
// each clipped run is replaced by a model fitted to the unclipped samples
// around it. Two models:
//
// Polynomial (every gyro run; accelerometer runs when the rigid-body model
// cannot be used). A sample is the mean of the true signal over its sample
// interval (the anti-alias filter); the mean of a degree-d polynomial over an
// interval of fixed length is again a degree-d polynomial of the interval's
// centre, so fitting the samples themselves is exact for a true signal of
// degree <= d. For a run k = a..b on one axis x, clipped with sign s:
//
//   context  C = { a-c .. a-1 } ∪ { b+1 .. b+c }   (c = context_samples; a side
//              stops early at the recording's ends or at a sample clipped on that axis)
//   fit      p = argmin_{deg p <= d} Σ_{i∈C} (p(τ_i) − x_i)²,  τ_i = (t_i − t_mid)/h,
//              t_mid = (t_a + t_b)/2, h = half the span of C (conditioning only),
//              d = min(polynomial_degree, |C| − 1)
//
// Lever arm (accelerometer, default). A kick's specific force past ±30 g is
// almost all rotation: the foot turns about the knee at 20-40 rad/s. For a
// point at r (sensor frame) from a point O whose specific force in the sensor
// frame is c (Titterton & Weston 2004, §2.3, the transport of acceleration in a
// rotating frame),
//
//   f_k = c(τ_k) + M_k r(τ_k) + 2 [ω_k]× ṙ + r̈,   M_k = [ω̇_k]× + [ω_k]×²,
//   ω̇_k = (ω_{k+1} − ω_{k−1}) / (t_{k+1} − t_{k−1}).
//
// A kicking leg is a whip, not one rigid body: through contact the knee extends
// and the instep's effective radius |v|/|ω| grows from ~0.6 to ~0.85 m within the
// 30-50 ms of a clip. The lever arm is therefore r(τ) = r0 + r1 τ (τ = (t − t_mid)/h,
// ṙ = r1 / h; rigid_lever_degree = 1; 0 is the rigid body, r constant), with
// the Coriolis term 2 [ω]× ṙ; a constant r̈ is absorbed by c. c(τ) = Σ_{q<=Q} c_q τ^q
// is the slowly varying specific force of O (Q = rigid_pivot_degree). The gyro
// is not clipped in a maximal kick (±4000 deg/s, peak ~2700) and gives M_k; the
// 3 (L + 1) + 3 (Q + 1) unknowns θ = (r0, r1, c_0..c_Q) are fitted to every
// unclipped accelerometer axis sample of the window [a − C, b + C]
// (C = rigid_context_s in samples; a, b the first and last sample of a cluster of
// clipped accelerometer samples, runs closer than C merged), including the
// unclipped axes inside the cluster, with every clipped axis sample constrained
// to at least its clip level,
//
//   θ = argmin Σ_i w_i (A_i θ − x_i)²   subject to   s_k A_k θ >= |x_k| (clipped k),
//
// an inequality-constrained least squares solved by an active-set method
// (constrained_lsq.hpp). A ball impact inside the window is an outlier of the
// model: the fit is iteratively reweighted with Huber weights (Huber 1964),
// w_i = min(1, k σ / |e_i|), k = 2, σ = max(1.4826 · median|e|, 1 m/s²),
// `rigid_robust_iterations` passes. The model is exact for a point at
// r0 + r1 τ from O, polynomial c, and ω quadratic in time.
//
// Uncertainty: Σ_θ = σ² (Aᵀ W A)⁺ from the residual scatter σ. The errors of
// one run's bridged values are one error of θ, so they are correlated; the
// filter takes white noise per sample, so each sample of a run gets the
// variance var_k = Σ_kk · (1ᵀ Σ_run 1) / tr Σ_run (the run's sum then has the
// variance of the correlated sum), plus σ² for what the model misses at that
// sample. The truth is at least the clip level |x_k|, so the fitted value p_k with that
// sigma σ_k is read as a normal truncated there (Johnson, Kotz & Balakrishnan 1994, §10.1):
// α = (|x_k| − s p_k) / σ_k, λ = φ(α) / (1 − Φ(α)),
//   s x̂_k = s p_k + σ_k λ,   σ̂_k = σ_k √(1 + α λ − λ²),
// unchanged where the fit is well above the clip (α → −∞), and the value a little above
// the clip level with a smaller sigma where the fit dips to or below it (a rail touch the
// model does not explain, e.g. a heel strike); only where the residual scatter exceeds its floor,
// so that an exact model stays exact. σ̂_k is BridgedValue::sigma, which the
// smoothed method scales into its process noise (SmoothedNoise::saturation_bridged_sigma_scale).
//
// Both models then clamp on the clipped samples:
//
//   x̂_k = s · min( max( s·p_k, |x_k| ), m · F )      k = a..b
//
// the max() is the clip constraint (the true value is at least the clip level:
// where the fit dips below it, the recorded value stays), the min() bounds an
// extrapolation that runs away (F = full scale of the axis, m = max_full_scales).
//
// A run is left as it is (and counted in `runs_left`) when it is longer than
// `max_run_s`, when a side has no context (a clip at the first or last
// sample), or when the context holds fewer than `min_context_samples`. The
// rigid-body model falls back to the polynomial when its window reaches an end
// of the recording, holds a gyro sample that is clipped and not bridged, or
// does not determine θ (no rotation: rank < 3(Q+1) + 2; a rotation about one
// fixed axis leaves r's component along it free and without effect, the
// minimum-norm solution is taken). What the fit cannot know (an impact
// inside the run, the model error) stays for the filter: eskf_smoother keeps
// extra process noise on the bridged samples
// (SmoothedNoise::saturation_bridged_excess_fraction).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

enum class AccelBridgeModel {
  RigidBody,   ///< specific force from the gyro and a fitted lever arm (above)
  Polynomial,  ///< per-axis polynomial through the neighbours (above)
};

struct SaturationBridgeSettings {
  AccelBridgeModel accel_model = AccelBridgeModel::RigidBody;
  /// Polynomial model: unclipped samples used on each side of a run.
  int context_samples = 3;
  /// Polynomial model: degree (lowered when the context is short).
  int polynomial_degree = 2;
  /// Rigid-body model: the window on each side of a cluster of clipped samples, s
  /// (the downswing's rise into the clip), in samples of the recording's rate (at least 2).
  double rigid_context_s = 0.12;
  /// Rigid-body model: degree Q of the pivot's specific force c(τ).
  int rigid_pivot_degree = 1;
  /// Lever-arm model: degree L of the lever arm r(τ): 1 = r0 + r1 τ with the
  /// Coriolis term (a whipping leg), 0 = constant r (one rigid body).
  int rigid_lever_degree = 1;
  /// Rigid-body model: reweighted least-squares passes (1 = plain least squares).
  int rigid_robust_iterations = 5;
  /// Longer runs (and rigid-body clusters), s, are not bridged by that model (0: none is bridged).
  double max_run_s = 0.2;
  /// Polynomial runs with fewer context samples (both sides together) are not bridged.
  int min_context_samples = 3;
  /// The bridged value never exceeds this many full scales of its axis.
  double max_full_scales = 8.0;

  /// Throws kt::InputError explaining the first invalid field.
  void validate() const;
};

/// One replaced value: sample index, channel (SaturationMask's: 0-2 accel, 3-5 gyro), bridged value (SI).
struct BridgedValue {
  std::size_t sample = 0;
  int axis = 0;
  double value = 0.0;
  double sigma = 0.0;  ///< 1-sigma of the value from the fit (lever-arm model; 0: not estimated)
};

struct SaturationBridgeResult {
  std::vector<BridgedValue> values;
  /// Per sample, the channels that were bridged;
  /// empty when nothing was bridged.
  std::vector<SaturationMask> bridged;
  std::size_t runs_bridged = 0;     ///< clipped runs (per axis) replaced by a fit
  std::size_t runs_rigid_body = 0;  ///< ... of which by the rigid-body model
  std::size_t runs_left = 0;        ///< clipped runs left as recorded (too long, or no context)
  std::size_t samples_left = 0;     ///< axis samples in those runs
};

/// Bridges every clipped run of `rec` marked in `saturated` (detect_saturation).
/// The full scales per axis
/// bound the bridged values (see above). Pure: `rec` is not changed.
/// Throws kt::InputError if the mask's size differs from the recording's.
SaturationBridgeResult bridge_saturation(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                                         const Vec3& accel_full_scale_mps2, const Vec3& gyro_full_scale_radps,
                                         const SaturationBridgeSettings& settings = {});

/// Where a ball impact inside a clip would sit: for each cluster of clipped accelerometer
/// samples a..b (any axis; clusters closer than 3 samples merged) holding a run of at least
/// `min_run` samples on one axis (a rail touch of one or two samples may be a genuine peak
/// near a standard range, sensor/saturation.hpp rule 2), the sample k in [a, b + 2] where the
/// gyro's magnitude falls most, |ω_{k-1}| − |ω_k|, when that fall is at least 15 % of the largest
/// |ω| there (a rate running out at the end of a turn falls by large shares of itself).
/// The foot meeting the ball loses 15-30 % of its speed, and the leg's rate with it, within
/// about 10 ms (Nunome et al. 2006): about one sample interval at 100 Hz, whose specific force
/// the clip hides on every axis (the clipped ones and the partly clipped intervals beside
/// them). A kick without a ball whose knee stops as sharply is taken too (its steepest braking
/// then gets the noise). Sorted, one sample per cluster.
std::vector<std::size_t> impact_samples(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                                        std::size_t min_run);

/// A copy of `rec` with the bridged values in place.
ImuRecording apply_bridge(const ImuRecording& rec, const SaturationBridgeResult& bridge);

}  // namespace kt
