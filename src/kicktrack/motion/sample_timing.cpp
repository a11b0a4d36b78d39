#include "kicktrack/motion/sample_timing.hpp"

#include <cassert>

namespace kt {

void advance_trajectory(Trajectory& tr, double advance_s, std::vector<double>* speed_sigma,
                        std::vector<Vec3>* p_sigma) {
  assert(advance_s >= 0.0 && "the true instant is never after the time stamp");
  const std::size_t n = tr.size();
  if (!(advance_s > 0.0) || n < 2) return;
  const std::size_t n_q = tr.q_world_sensor.size();  // all samples, or the first few (their rows k < n_q)
  const bool has_s = speed_sigma && speed_sigma->size() == n;
  const bool has_p = p_sigma && p_sigma->size() == n;
  // Forward in place: row k's target t_k + advance_s lies in [t_j, t_{j+1}) with j >= k,
  // and rows j >= k are not yet replaced.
  std::size_t j = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double tau = tr.t_s[k] + advance_s;
    if (j < k) j = k;
    while (j + 1 < n && tr.t_s[j + 1] <= tau) ++j;
    if (j + 1 >= n) {  // past the end: carried on at the last velocity
      const double dt = tau - tr.t_s[n - 1];
      tr.p_world_m[k] = tr.p_world_m[n - 1] + tr.v_world_mps[n - 1] * dt;
      tr.v_world_mps[k] = tr.v_world_mps[n - 1];
      if (n_q == n) tr.q_world_sensor[k] = tr.q_world_sensor[n - 1];
      if (has_s) (*speed_sigma)[k] = (*speed_sigma)[n - 1];
      if (has_p) (*p_sigma)[k] = (*p_sigma)[n - 1];
      continue;
    }
    const double h = tr.t_s[j + 1] - tr.t_s[j];
    const double a = h > 0.0 ? (tau - tr.t_s[j]) / h : 0.0;
    const Vec3 p0 = tr.p_world_m[j], p1 = tr.p_world_m[j + 1], v0 = tr.v_world_mps[j], v1 = tr.v_world_mps[j + 1];
    const double a2 = a * a, a3 = a2 * a;
    tr.p_world_m[k] =
        (2 * a3 - 3 * a2 + 1) * p0 + (a3 - 2 * a2 + a) * h * v0 + (-2 * a3 + 3 * a2) * p1 + (a3 - a2) * h * v1;
    tr.v_world_mps[k] = (1.0 - a) * v0 + a * v1;
    if (j + 1 < n_q) tr.q_world_sensor[k] = tr.q_world_sensor[j].slerp(a, tr.q_world_sensor[j + 1]);
    if (has_s) (*speed_sigma)[k] = (1.0 - a) * (*speed_sigma)[j] + a * (*speed_sigma)[j + 1];
    if (has_p) (*p_sigma)[k] = (1.0 - a) * (*p_sigma)[j] + a * (*p_sigma)[j + 1];
  }
}

}  // namespace kt
