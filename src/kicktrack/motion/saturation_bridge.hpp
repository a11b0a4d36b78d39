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
// Rigid body (accelerometer, default). A kick's specific force past ±30 g is
// almost all rotation: the foot turns about the knee at 20-40 rad/s. For a
// point fixed on a rigid body (Titterton & Weston 2004, §2.3, the transport
// of acceleration between two points of one body),
//
//   f_k = c(τ_k) + M_k r,   M_k = [ω̇_k]× + [ω_k]×²,   ω̇_k = (ω_{k+1} − ω_{k−1}) / (t_{k+1} − t_{k−1})
//
// with r (sensor frame) the vector from a point O of the foot-shank unit to the
// sensor, constant while the ankle is locked, and c(τ) = Σ_{q<=Q} c_q τ^q the
// specific force of O in the sensor frame, slowly varying compared with the
// rotation terms (Q = rigid_pivot_degree). The gyro is not clipped in a maximal
// kick (±4000 deg/s, peak ~2700) and gives M_k; the 3 + 3(Q+1) unknowns
// θ = (r, c_0..c_Q) are fitted by least squares to every unclipped accelerometer
// axis sample of the window [a − C, b + C] (C = rigid_context_samples; a, b the
// first and last sample of a cluster of clipped accelerometer samples, runs
// closer than C merged), including the unclipped axes inside the cluster. A ball
// impact inside the window is an outlier of the model: the fit is iteratively
// reweighted with Huber weights (Huber 1964), w_i = min(1, k σ / |e_i|), k = 2,
// σ = max(1.4826 · median|e|, 1 m/s²), `rigid_robust_iterations` passes. The
// clip is a constraint too (s·f_k >= |x_k|): a clipped sample the fit puts below
// its clip level is added as an observation at the level and the fit repeated
// once (an active-set step; it removes 11 % of the velocity change the fit
// misses on the `hard` tuning seeds). The
// model is exact for a rigid body with constant r and polynomial c when ω is
// quadratic in time (the central difference is then exact).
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
// `max_run_samples`, when a side has no context (a clip at the first or last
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
  /// Rigid-body model: samples on each side of a cluster of clipped samples
  /// (at 100 Hz, 0.12 s: the downswing's rise into the clip).
  int rigid_context_samples = 12;
  /// Rigid-body model: degree Q of the pivot's specific force c(τ).
  int rigid_pivot_degree = 1;
  /// Rigid-body model: reweighted least-squares passes (1 = plain least squares).
  int rigid_robust_iterations = 5;
  /// Longer runs (and rigid-body clusters) are not bridged by that model: at 100 Hz, 0.12 s.
  int max_run_samples = 12;
  /// Polynomial runs with fewer context samples (both sides together) are not bridged.
  int min_context_samples = 3;
  /// The bridged value never exceeds this many full scales of its axis.
  double max_full_scales = 8.0;

  /// Throws kt::InputError explaining the first invalid field.
  void validate() const;
};

/// One replaced value: sample index, axis (0-2 accel x,y,z; 3-5 gyro x,y,z), bridged value (SI).
struct BridgedValue {
  std::size_t sample = 0;
  int axis = 0;
  double value = 0.0;
};

struct SaturationBridgeResult {
  std::vector<BridgedValue> values;
  /// Per sample, the mask bits (saturation.hpp layout) that were bridged;
  /// empty when nothing was bridged.
  std::vector<std::uint8_t> bridged;
  std::size_t runs_bridged = 0;        ///< clipped runs (per axis) replaced by a fit
  std::size_t runs_rigid_body = 0;     ///< ... of which by the rigid-body model
  std::size_t runs_left = 0;           ///< clipped runs left as recorded (too long, or no context)
  std::size_t samples_left = 0;        ///< axis samples in those runs
};

/// Bridges every clipped run of `rec` marked in `saturated` (detect_saturation's
/// bit mask: bits 0-2 accel x,y,z; 3-5 gyro x,y,z). The full scales per axis
/// bound the bridged values (see above). Pure: `rec` is not changed.
/// Throws kt::InputError if the mask's size differs from the recording's.
SaturationBridgeResult bridge_saturation(const ImuRecording& rec, const std::vector<std::uint8_t>& saturated,
                                         const Vec3& accel_full_scale_mps2, const Vec3& gyro_full_scale_radps,
                                         const SaturationBridgeSettings& settings = {});

/// A copy of `rec` with the bridged values in place.
ImuRecording apply_bridge(const ImuRecording& rec, const SaturationBridgeResult& bridge);

}  // namespace kt
