#pragma once
// Attitude integration of a strapdown gyro that stays accurate at 100 Hz under
// fast rotation (5-20 degrees per sample in a kick).
//
// Convention (core/rotation.hpp): q_world_sensor, Hamilton, and
//   dq/dt = 1/2 q (x) [0, w].
// A gyro sample w_k is the mean rate over its interval (t_{k-1}, t_k], so the
// rotation-vector increment of that interval is alpha_k = (w_k - b_g) dt_k.
//
//  * RotationVector: q_k = q_{k-1} (x) Exp(alpha_k) -- exact for a constant rate
//    axis (Bortz 1971; Savage, "Strapdown inertial navigation integration
//    algorithm design part 1", JGCD 21(1) 1998, eq. (8)).
//  * ConingCorrected (default): phi_k = alpha_k + 1/12 alpha_{k-1} x alpha_k, the
//    two-sample coning correction for a rate that varies linearly over the two
//    intervals (Savage 1998, eq. (22) with the previous-interval form; Ignagni
//    1990). Then q_k = q_{k-1} (x) Exp(phi_k).
//  * FirstOrder: q_k = normalize(q_{k-1} + dt/2 q_{k-1} (x) [0, w_k]), the update
//    of Yu et al. 2022, eq. (6); kept only to show what it costs.
//
// The mid-interval attitude q_{k-1/2} = q_{k-1} (x) Exp(phi_k / 2) rotates the
// accelerometer sample of the same interval, whose mean specific force is best
// represented by the attitude at the middle of the interval (the first-order
// sculling error of using q_k instead is 1/2 [alpha_k]x f dt in velocity).
//
// How Exp(phi) and Exp(phi/2) are computed (exp_full_and_half), with a = |phi|:
//   Exp(phi/2) = [cos(a/4), S(a) phi],  S(a) = sin(a/4)/a,
// and, both rotations having the same axis, Exp(phi) = Exp(phi/2)^2:
//   Exp(phi)   = [c^2 - |v|^2, 2 c v]   with c = cos(a/4), v = S(a) phi,
// (the quaternion square [c, v] (x) [c, v] = [c^2 - v.v, 2 c v] since v x v = 0).
// For a <= kExpSeriesMaxAngleRad = 2 rad (115 deg in one sample: 11 500 deg/s
// at 100 Hz, nearly three times the largest MEMS gyro range of 4000 deg/s),
// c and S are Taylor series in y = (a/4)^2 <= 1/4, up to y^7:
//   cos(a/4) = sum_k (-1)^k y^k / (2k)!,   S(a) = 1/4 sum_k (-1)^k y^k / (2k+1)!.
// The series alternate with decreasing terms, so the truncation error is below
// the first omitted term: y^8/16! < 7.3e-19 and y^8/(4 17!) < 1.1e-20, far
// below a double's rounding (1.1e-16). No square root, division or sine: the
// angle never appears, only a^2 = phi.phi (and no special case near a = 0).
// Above 2 rad, quat_exp (sine and cosine) is used. Same values as quat_exp to a
// few units in the last place (tests/unit/motion/attitude/test_rotation_vector.cpp).
//
// integrate_attitude (batch) works in blocks of 128 samples, in two passes:
// first the increments Exp(phi_k), Exp(phi_k/2) of the whole block, which do
// not depend on the attitude (structure of arrays, vectorised); then the chain
//   p_k = p_{k-1} (x) Exp(phi_k),
// the only loop-carried dependency, whose latency (one quaternion product, no
// square root or division) limits the speed. Off the chain, each output is
// renormalised by one Newton step for 1/sqrt(|p|^2) from 1: with |p|^2 = 1 + e,
//   q_k = p_k (3 - |p_k|^2) / 2   has   |q_k|^2 = (1 + e)(1 - e/2)^2 = 1 - 3/4 e^2 + O(e^3),
// and q_mid_k = q_{k-1} (x) Exp(phi_k / 2). The chain is not normalised inside
// a block: the product is bilinear, so the norm of p never changes its
// direction, and p restarts from the renormalised q at each block's end, so
// e stays below 128 steps' rounding (< 1e-13) and 3/4 e^2 is far below a
// double's. attitude_step (one step from any caller's q_prev) keeps the exact
// normalisation, which holds for any |q_prev|. The two agree to rounding.
#include <vector>

#include "kicktrack/core/rotation.hpp"

namespace kt {

enum class AttitudeUpdate { FirstOrder, RotationVector, ConingCorrected };

/// Largest |phi| (rad) for which exp_full_and_half uses its series (see above).
inline constexpr double kExpSeriesMaxAngleRad = 2.0;

struct ExpFullHalf {
  Quat full;  ///< Exp(phi)
  Quat half;  ///< Exp(phi / 2)
};

/// Exp(phi) and Exp(phi/2) of a rotation vector phi (rad), as quat_exp gives them.
ExpFullHalf exp_full_and_half(const Vec3& phi_rad);

struct AttitudeStep {
  Quat q_end;  ///< q_world_sensor at t_k
  Quat q_mid;  ///< q_world_sensor at (t_{k-1} + t_k) / 2
  Vec3 alpha;  ///< this interval's increment (w_k - b_g) dt_k, for the next step's coning term
};

/// One step over the interval of sample k. `alpha_prev` is the previous step's increment.
AttitudeStep attitude_step(const Quat& q_prev, const Vec3& gyro_unbiased_radps, double dt_s, const Vec3& alpha_prev,
                           AttitudeUpdate update);

struct AttitudeTrack {
  std::vector<Quat> q_world_sensor;  ///< at each sample time
  std::vector<Quat> q_mid;           ///< at the middle of each sample's interval (q_mid[0] = q[0])
};

/// Integrates a whole recording from q0 with a constant gyro bias. Time steps
/// are the measured ones; a repeated time stamp (dt = 0) leaves the attitude.
/// q_world_sensor[0] = q_mid[0] = q0; the later ones start from q0 / |q0|.
/// Equal to chaining attitude_step to rounding (~1e-15 rad per 1000 steps).
AttitudeTrack integrate_attitude(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps,
                                 const Vec3& gyro_bias_radps, const Quat& q0,
                                 AttitudeUpdate update = AttitudeUpdate::ConingCorrected);

/// The same batch update (RotationVector or ConingCorrected) over a stretch of
/// m samples, for a caller that integrates in stretches with a changing
/// correction (the smoothed filter between its nodes): t_s[0] is the time of
/// the sample before the stretch and t_s[1..m] the stretch's, gyro_unbiased[0..m-1]
/// its corrected rates, q0 the attitude at t_s[0], alpha_prev the increment of
/// the interval before the stretch (updated to the stretch's last). Writes
/// q_end[0..m-1] and q_mid[0..m-1] and returns q_end[m-1] (q0 when m = 0).
/// Chained stretches give integrate_attitude's values to rounding.
Quat integrate_attitude_span(const double* t_s, const Vec3* gyro_unbiased_radps, std::size_t m, const Quat& q0,
                             Vec3& alpha_prev, Quat* q_end, Quat* q_mid,
                             AttitudeUpdate update = AttitudeUpdate::ConingCorrected);

}  // namespace kt
