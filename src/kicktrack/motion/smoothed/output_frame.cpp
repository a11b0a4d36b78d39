#include "kicktrack/motion/smoothed/output_frame.hpp"

#include <cmath>

namespace kt {

void anchor_output_frame(Trajectory& tr) {
  if (tr.size() == 0) return;
  double yaw = 0.0;
  if (!tr.q_world_sensor.empty()) {
    const Vec3 x = tr.q_world_sensor[0] * Vec3::UnitX();
    if (std::hypot(x.x(), x.y()) > 1e-6) yaw = std::atan2(x.y(), x.x());
  }
  const Mat3 Rz = rot_z(-yaw);
  const Quat qz(Rz);
  const Vec3 p0 = tr.p_world_m[0];
  for (std::size_t i = 0; i < tr.size(); ++i) {
    tr.p_world_m[i] = Rz * (tr.p_world_m[i] - p0);
    tr.v_world_mps[i] = Rz * tr.v_world_mps[i];
    if (i < tr.q_world_sensor.size()) tr.q_world_sensor[i] = (qz * tr.q_world_sensor[i]).normalized();
  }
}

void to_sample_instants(Trajectory& tr) {
  const std::size_t n = tr.size();
  if (n < 2) return;
  // Backwards in place: v[k-1], v[k-2] still hold interval-end values; the
  // interval-end v[k+1] is kept from the previous step before it is replaced.
  Vec3 v_next_end = Vec3::Zero();
  for (std::size_t k = n; k-- > 1;) {
    const double dt = tr.t_s[k] - tr.t_s[k - 1];
    const Vec3 v_end = tr.v_world_mps[k];
    Vec3 v_mid = 0.5 * (tr.v_world_mps[k - 1] + v_end);
    if (k >= 2 && k + 1 < n && dt > 0.0) {
      const double dt_prev = tr.t_s[k - 1] - tr.t_s[k - 2], dt_next = tr.t_s[k + 1] - tr.t_s[k];
      if (dt_prev > 0.0 && dt_next > 0.0) {
        const Vec3 a_prev = (tr.v_world_mps[k - 1] - tr.v_world_mps[k - 2]) / dt_prev;
        const Vec3 a_next = (v_next_end - v_end) / dt_next;
        const Vec3 jerk = (a_next - a_prev) / (dt + dt_next);  // their centres: t_{k-1} and t_{k+1}
        v_mid -= jerk * (dt * dt / 8.0);
      }
    }
    tr.p_world_m[k] = 0.5 * (tr.p_world_m[k - 1] + tr.p_world_m[k]) - (v_end - tr.v_world_mps[k - 1]) * (dt / 8.0);
    tr.v_world_mps[k] = v_mid;
    if (k < tr.q_world_sensor.size()) {
      // slerp(q_{k-1}, q_k, 1/2) is the normalised sum of the two (on the same
      // hemisphere): the midpoint of the arc bisects the chord.
      const Quat& a = tr.q_world_sensor[k - 1];
      Quat& b = tr.q_world_sensor[k];
      const double sign = a.coeffs().dot(b.coeffs()) < 0.0 ? -1.0 : 1.0;
      b.coeffs() = (a.coeffs() + sign * b.coeffs()).normalized();
    }
    v_next_end = v_end;
  }
}

}  // namespace kt
