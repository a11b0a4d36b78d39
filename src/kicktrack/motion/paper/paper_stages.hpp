#pragma once
// The stages of the reference paper's pipeline (Yu, Huang & Ma 2022, section 2),
// each a pure function from values to values. reconstruct_paper() calls them in
// the paper's order; docs/method-paper.md maps each to its equation.
#include <cstdint>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/paper/paper_settings.hpp"

namespace kt::paper {

/// Eqs. (4)-(6): first-order quaternion integration of the gyro,
///     Q_k = normalise( Q_{k-1} + 1/2 Q_{k-1} ⊗ [0, ω_k] Δt_k ),   Δt_k = t_k - t_{k-1},
/// starting from the identity, so the result is q_init_sensor (sensor frame ->
/// initial sensor frame). ω_k is the sample at the end of the step, as in eq. (4).
std::vector<Quat> integrate_attitude(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps);

/// Eq. (7): acc_transformed = Q ⊗ acc ⊗ Q*, i.e. each sample rotated into the initial frame.
std::vector<Vec3> rotate_to_initial(const std::vector<Quat>& q_init_sensor, const std::vector<Vec3>& accel_mps2);

/// Eqs. (4)-(7) in one pass: integrate_attitude's recursion, each acceleration sample
/// rotated by the attitude of its sample as in rotate_to_initial (the same arithmetic,
/// so the same values, bit for bit). The rotation runs in the shadow of the recursion's
/// latency (a square root and a division per sample on its chain), and the attitudes
/// are kept only when asked for (32 B/sample).
struct InitialFrameAccel {
  std::vector<Vec3> accel_init_mps2;
  std::vector<Quat> q_init_sensor;  ///< empty unless keep_attitude
};
InitialFrameAccel integrate_and_rotate_to_initial(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps,
                                                  const std::vector<Vec3>& accel_mps2, bool keep_attitude);

/// Section 2.3: offset_accl = mean of the first samples covering `window_s`
/// (the paper: 500 samples at 100 Hz). Returns the mean and the sample count used.
struct GravityOffset {
  Vec3 offset_init_mps2 = Vec3::Zero();
  std::size_t samples = 0;
};
GravityOffset gravity_offset(const std::vector<double>& t_s, const std::vector<Vec3>& accel_init_mps2, double window_s);

/// Eqs. (8)-(9): roll = atan(offset_y/offset_z), pitch = -atan(offset_x/offset_z), yaw = 0,
/// T_rotate = Rz(yaw) Ry(pitch) Rx(roll). With LevellingFormula::Exact the four-quadrant
/// forms roll = atan2(oy, oz), pitch = -atan2(ox, sqrt(oy^2+oz^2)) are used, which equal
/// the paper's when the sensor starts z-up with no pitch and make T * offset point exactly
/// along +z for any mounting (see docs/method-paper.md).
Mat3 levelling_rotation(const Vec3& offset_init_mps2, LevellingFormula formula);

// The stages below take their array by value and return it transformed: a caller
// that moves its array in (as reconstruct_paper does) lends its memory to the
// result instead of allocating (and page-faulting) a new array; one that passes
// an lvalue keeps it unchanged and gets a copy transformed.

/// Section 2.3 + eq. (10): a_world = T_rotate * (a_init - offset).
std::vector<Vec3> remove_gravity_and_level(std::vector<Vec3> accel_init_mps2, const Vec3& offset_init_mps2,
                                           const Mat3& T_world_init);

/// Section 2.4: the acceleration dead-band (|a| < threshold -> 0), per axis or on the norm.
std::vector<Vec3> apply_deadband(std::vector<Vec3> accel_world_mps2, double threshold_mps2, ThresholdMode mode);

/// Eq. (11) with the stationary rule of section 2.4: trapezoidal integration of
/// acceleration to velocity and of velocity to position; after `reset_samples`
/// consecutive zero-acceleration samples the velocity is reset to zero; the
/// velocity threshold acts as selected by `PaperSettings::velocity_threshold_use`.
struct IntegrationResult {
  std::vector<Vec3> v_world_mps;
  std::vector<Vec3> p_world_m;
  std::vector<std::uint8_t> stationary;  ///< 1 where the reset rule holds
};
/// (accel_world_mps2 by value: its memory becomes v_world_mps.)
IntegrationResult integrate_with_resets(const std::vector<double>& t_s, std::vector<Vec3> accel_world_mps2,
                                        int reset_samples, const PaperSettings& settings);

/// The reset count at a given rate: the paper's 15 samples at 100 Hz (0.15 s),
/// scaled with the rate when settings.reset_count_scales_with_rate.
int reset_sample_count(const PaperSettings& settings, double rate_hz);

}  // namespace kt::paper
