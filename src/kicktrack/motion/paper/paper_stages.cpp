#include "kicktrack/motion/paper/paper_stages.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "kicktrack/core/error.hpp"

namespace kt::paper {

namespace {
/// A hint to fetch the array some 64 samples (1.5 KB) ahead in the streaming passes below:
/// on the benchmark machine the hardware prefetcher alone left such passes waiting on their
/// loads (docs/speed.md). No effect on the values.
template <typename T>
inline void prefetch_ahead(T* at) {
  __builtin_prefetch(at + 64);
}
}  // namespace

namespace {
/// One step of eqs. (4)-(6).
inline Quat attitude_step(const Quat& p, const Vec3& w, double dt) {
  // dQ/dt = 1/2 Q ⊗ [0, ω]  (eq. 4);  Q_k = Q_{k-1} + dQ/dt Δt  (eqs. 5, 6)
  const Quat omega(0.0, w.x(), w.y(), w.z());
  const Quat dq = p * omega;
  Quat next(p.w() + 0.5 * dt * dq.w(), p.x() + 0.5 * dt * dq.x(), p.y() + 0.5 * dt * dq.y(), p.z() + 0.5 * dt * dq.z());
  next.normalize();  // "after each update of the quaternion, the quaternion must be normalized"
  return next;
}
}  // namespace

std::vector<Quat> integrate_attitude(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps) {
  assert(t_s.size() == gyro_radps.size());
  std::vector<Quat> q(t_s.size());
  if (q.empty()) return q;
  q[0] = Quat::Identity();
  for (std::size_t k = 1; k < q.size(); ++k) q[k] = attitude_step(q[k - 1], gyro_radps[k], t_s[k] - t_s[k - 1]);
  return q;
}

std::vector<Vec3> rotate_to_initial(const std::vector<Quat>& q_init_sensor, const std::vector<Vec3>& accel_mps2) {
  assert(q_init_sensor.size() == accel_mps2.size());
  std::vector<Vec3> out(accel_mps2.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = q_init_sensor[k] * accel_mps2[k];  // Q acc Q*
  return out;
}

InitialFrameAccel integrate_and_rotate_to_initial(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps,
                                                  const std::vector<Vec3>& accel_mps2, bool keep_attitude) {
  assert(t_s.size() == gyro_radps.size() && t_s.size() == accel_mps2.size());
  const std::size_t n = t_s.size();
  InitialFrameAccel r;
  if (n == 0) return r;
  r.accel_init_mps2.resize(n);
  if (keep_attitude) r.q_init_sensor.resize(n);
  Quat q = Quat::Identity();
  for (std::size_t k = 0; k < n; ++k) {
    prefetch_ahead(gyro_radps.data() + k);
    prefetch_ahead(accel_mps2.data() + k);
    prefetch_ahead(t_s.data() + k);
    if (k > 0) q = attitude_step(q, gyro_radps[k], t_s[k] - t_s[k - 1]);
    r.accel_init_mps2[k] = q * accel_mps2[k];  // Q acc Q*
    if (keep_attitude) r.q_init_sensor[k] = q;
  }
  return r;
}

GravityOffset gravity_offset(const std::vector<double>& t_s, const std::vector<Vec3>& accel_init_mps2,
                             double window_s) {
  GravityOffset g;
  if (t_s.empty()) return g;
  const double t_end = t_s.front() + window_s;
  Vec3 sum = Vec3::Zero();
  std::size_t n = 0;
  // Samples whose time lies in [t0, t0 + window): 500 samples at 100 Hz for 5 s.
  while (n < t_s.size() && t_s[n] < t_end - 1e-9) sum += accel_init_mps2[n++];
  if (n == 0) return g;
  g.offset_init_mps2 = sum / static_cast<double>(n);
  g.samples = n;
  return g;
}

Mat3 levelling_rotation(const Vec3& o, LevellingFormula formula) {
  double roll = 0.0, pitch = 0.0;
  const double yaw = 0.0;  // eq. (8): heading is unobservable without a magnetometer
  switch (formula) {
    case LevellingFormula::PaperEq8:
      roll = std::atan(o.y() / o.z());
      pitch = -std::atan(o.x() / o.z());
      break;
    case LevellingFormula::Exact:
      roll = std::atan2(o.y(), o.z());
      pitch = -std::atan2(o.x(), std::hypot(o.y(), o.z()));
      break;
  }
  // Eq. (9): R_x(roll), R_y(pitch), R_z(yaw) as printed in the paper, T = Rz Ry Rx.
  Mat3 Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll);
  Ry << std::cos(pitch), 0, std::sin(pitch), 0, 1, 0, -std::sin(pitch), 0, std::cos(pitch);
  Rz << std::cos(yaw), -std::sin(yaw), 0, std::sin(yaw), std::cos(yaw), 0, 0, 0, 1;
  return Rz * Ry * Rx;
}

std::vector<Vec3> remove_gravity_and_level(std::vector<Vec3> a, const Vec3& offset_init_mps2,
                                           const Mat3& T_world_init) {
  Vec3* const x = a.data();
  for (std::size_t k = 0; k < a.size(); ++k) {
    prefetch_ahead(x + k);
    x[k] = T_world_init * (x[k] - offset_init_mps2);  // in place: x[k] is read before it is written
  }
  return a;
}

std::vector<Vec3> apply_deadband(std::vector<Vec3> a, double threshold_mps2, ThresholdMode mode) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    prefetch_ahead(a.data() + k);
    Vec3& v = a[k];
    if (mode == ThresholdMode::PerAxis) {
      for (int i = 0; i < 3; ++i)
        if (std::abs(v[i]) < threshold_mps2) v[i] = 0.0;
    } else if (v.norm() < threshold_mps2) {
      v.setZero();
    }
  }
  return a;
}

namespace {
/// The velocity threshold applied to a velocity vector (per axis or on the norm).
Vec3 threshold_velocity(const Vec3& v, double threshold_mps, ThresholdMode mode) {
  Vec3 out = v;
  if (mode == ThresholdMode::PerAxis) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(out[i]) < threshold_mps) out[i] = 0.0;
  } else if (out.norm() < threshold_mps) {
    out.setZero();
  }
  return out;
}
}  // namespace

IntegrationResult integrate_with_resets(const std::vector<double>& t_s, std::vector<Vec3> a, int reset_samples,
                                        const PaperSettings& s) {
  const std::size_t n = t_s.size();
  assert(a.size() == n);
  IntegrationResult r;
  r.p_world_m.resize(n);
  r.stationary.assign(n, 0);
  if (n == 0) return r;
  r.p_world_m[0] = Vec3::Zero();
  // The velocity is written over the acceleration (a[k] is read, with the a[k-1] kept in a_prev, before v[k] is
  // written).
  std::vector<Vec3>& v_out = a;
  Vec3 a_prev = a[0];
  v_out[0] = Vec3::Zero();
  int zero_run = a_prev.isZero(0.0) ? 1 : 0;
  Vec3 v_prev = Vec3::Zero();
  Vec3 v_pos_prev = Vec3::Zero();  // velocity as fed to the position integral
  std::size_t next_unmarked = 0;   // stationary[j] is final for j < next_unmarked
  for (std::size_t k = 1; k < n; ++k) {
    prefetch_ahead(a.data() + k);
    prefetch_ahead(t_s.data() + k);
    const double dt = t_s[k] - t_s[k - 1];
    const Vec3 a_k = a[k];
    // Eq. (11): v_i = v_{i-1} + (a_i + a_{i-1})/2 Δt
    Vec3 v = v_prev + 0.5 * (a_k + a_prev) * dt;
    a_prev = a_k;
    zero_run = a_k.isZero(0.0) ? zero_run + 1 : 0;
    if (zero_run >= reset_samples) {  // "fifteen consecutive sampling points" of zero acceleration
      v.setZero();
      // The still phase began where the zero run began: mark all of it (for kick segmentation).
      // Samples marked by an earlier step of the same run are not marked again (this keeps
      // the loop linear in a long still phase).
      const std::size_t run_start = k + 1 - static_cast<std::size_t>(zero_run);
      for (std::size_t j = std::max(run_start, next_unmarked); j <= k; ++j) r.stationary[j] = 1;
      next_unmarked = k + 1;
    }
    if (s.velocity_threshold_use == VelocityThresholdUse::VelocityState)
      v = threshold_velocity(v, s.velocity_threshold_mps, s.deadband_mode);
    const Vec3 v_pos = s.velocity_threshold_use == VelocityThresholdUse::PositionInput
                           ? threshold_velocity(v, s.velocity_threshold_mps, s.deadband_mode)
                           : v;
    // The same trapezoid for the displacement ("a similar integration technique").
    r.p_world_m[k] = r.p_world_m[k - 1] + 0.5 * (v_pos + v_pos_prev) * dt;
    v_out[k] = v;
    v_prev = v;
    v_pos_prev = v_pos;
  }
  r.v_world_mps = std::move(v_out);
  return r;
}

int reset_sample_count(const PaperSettings& s, double rate_hz) {
  if (!s.reset_count_scales_with_rate) return s.reset_after_zero_samples;
  const double n = std::round(s.reset_after_zero_samples * rate_hz / 100.0);
  return std::max(1, static_cast<int>(n));
}

}  // namespace kt::paper
