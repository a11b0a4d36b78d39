#pragma once
// Rotation conventions, stated once for the whole project.
//
//  * Quaternions are Eigen::Quaterniond, Hamilton convention (i*j = k),
//    stored (w, x, y, z) as Eigen does.
//  * q_a_b (or R_a_b) maps a vector expressed in frame b into frame a:
//        v_a = q_a_b * v_b.
//    So q_world_sensor takes sensor-frame specific force into the world frame.
//  * Angular rate gyro_radps is the sensor's rate relative to the (inertial)
//    world, expressed in the sensor frame. The attitude propagates as
//        dq_world_sensor/dt = 1/2 * q_world_sensor ⊗ [0, ω_sensor]
//    (Yu et al. 2022, eq. (4)); over a step with constant ω the exact update is
//        q_k = q_{k-1} ⊗ Exp(ω Δt)                                  (rotation-vector update)
//  * The world frame of every output file: z up (against gravity), origin at
//    the sensor position at the first sample, x the horizontal direction of
//    the sensor's x axis at the first sample (heading is unobservable).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kt {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Skew-symmetric matrix [v]x such that [v]x * w = v.cross(w).
inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Quaternion exponential of a rotation vector (axis * angle, rad): the
/// rotation by |phi| about phi/|phi|. Uses a Taylor series near zero.
inline Quat quat_exp(const Vec3& phi_rad) {
  const double angle = phi_rad.norm();
  if (angle < 1e-8) {
    // cos(a/2) ~ 1 - a^2/8, sin(a/2)/a ~ 1/2 - a^2/48
    const double w = 1.0 - angle * angle / 8.0;
    const double k = 0.5 - angle * angle / 48.0;
    return Quat(w, k * phi_rad.x(), k * phi_rad.y(), k * phi_rad.z()).normalized();
  }
  const double k = std::sin(0.5 * angle) / angle;
  return Quat(std::cos(0.5 * angle), k * phi_rad.x(), k * phi_rad.y(), k * phi_rad.z());
}

/// Rotation vector (axis * angle, rad, angle in [0, pi]) of a unit quaternion.
inline Vec3 quat_log(const Quat& q_in) {
  Quat q = q_in;
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small angle: phi ~ 2 v
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

/// The rotation about world z (yaw only) that is closest to R, i.e. the
/// heading part of an attitude. Used to align heading between trajectories.
inline Mat3 rot_z(double yaw_rad) { return Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix(); }

}  // namespace kt
