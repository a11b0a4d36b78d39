#include "scoring.hpp"

#include <algorithm>
#include <cmath>

#include "kicktrack/core/units.hpp"

namespace kt::bench {

double align_heading_rad(const std::vector<Vec3>& imu, const std::vector<Vec3>& truth) {
  double s = 0.0, c = 0.0;
  for (std::size_t i = 0; i < imu.size() && i < truth.size(); ++i) {
    s += imu[i].x() * truth[i].y() - imu[i].y() * truth[i].x();
    c += imu[i].x() * truth[i].x() + imu[i].y() * truth[i].y();
  }
  return (s == 0.0 && c == 0.0) ? 0.0 : std::atan2(s, c);
}

namespace {

KickScore truth_part(const sim::Simulation& sim, std::size_t index) {
  const sim::TrueKick& k = sim.kicks[index];
  KickScore out;
  out.seed = sim.seed;
  out.kick_number = index + 1;
  out.true_peak_speed_mps = k.metrics.peak_speed_mps;
  out.true_backswing_height_m = k.metrics.backswing_height_m;
  out.true_path_length_m = k.metrics.path_length_m;
  for (std::size_t i = k.start_index; i <= k.end_index && i < sim.truth.saturated.size(); ++i)
    out.saturated_samples += sim.truth.saturated[i] != 0;
  return out;
}

/// Trajectory errors over the true kick window [3].
void score_trajectory(const sim::Simulation& sim, const sim::TrueKick& k, const Trajectory& imu, KickScore& out) {
  const Trajectory& truth = sim.truth.trajectory;
  if (imu.size() != truth.size() || k.end_index >= imu.size() || k.end_index <= k.start_index) return;
  const std::size_t s = k.start_index, n = k.end_index - k.start_index + 1;
  std::vector<Vec3> p_imu(n), p_true(n);
  for (std::size_t j = 0; j < n; ++j) {
    p_imu[j] = imu.p_world_m[s + j] - imu.p_world_m[s];
    p_true[j] = truth.p_world_m[s + j] - truth.p_world_m[s];
  }
  const double psi = align_heading_rad(p_imu, p_true);
  const Mat3 Rz = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 dir = k.metrics.kick_direction_world;  // true kick direction, horizontal unit vector
  double sp = 0.0, sv = 0.0, sk = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    sp += (Rz * p_imu[j] - p_true[j]).squaredNorm();
    const Vec3 dv = Rz * imu.v_world_mps[s + j] - truth.v_world_mps[s + j];
    sv += dv.squaredNorm();
    sk += dv.dot(dir) * dv.dot(dir);
  }
  const double nn = static_cast<double>(n);
  out.position_rmse_m = std::sqrt(sp / nn);
  out.velocity_rmse_mps = std::sqrt(sv / nn);
  out.velocity_rmse_along_kick_mps = std::sqrt(sk / nn);
  out.heading_deg = psi * kRadToDeg;
}

}  // namespace

RecordingScore score_recording(const sim::Simulation& sim, const Analysis& analysis) {
  RecordingScore out;
  std::vector<std::vector<const KickMetrics*>> matched(sim.kicks.size());
  for (const KickMetrics& d : analysis.kicks) {
    bool hit = false;
    for (std::size_t k = 0; k < sim.kicks.size(); ++k) {
      const KickMetrics& t = sim.kicks[k].metrics;
      if (d.peak_speed_time_s >= t.start_s && d.peak_speed_time_s <= t.end_s) {
        matched[k].push_back(&d);
        hit = true;
        break;
      }
    }
    if (!hit) ++out.false_detections;
  }
  for (std::size_t k = 0; k < sim.kicks.size(); ++k) {
    KickScore s = truth_part(sim, k);
    s.detections = static_cast<int>(matched[k].size());
    if (!matched[k].empty()) {
      const KickMetrics* best = *std::max_element(
          matched[k].begin(), matched[k].end(),
          [](const KickMetrics* a, const KickMetrics* b) { return a->peak_speed_mps < b->peak_speed_mps; });
      s.peak_speed_mps = best->peak_speed_mps;
      s.backswing_height_m = best->backswing_height_m;
      s.path_length_m = best->path_length_m;
      s.peak_speed_sigma_mps = best->peak_speed_sigma_mps;
      s.backswing_height_sigma_m = best->backswing_height_sigma_m;
    }
    score_trajectory(sim, sim.kicks[k], analysis.reconstruction.trajectory, s);
    out.kicks.push_back(s);
  }
  return out;
}

RecordingScore score_failure(const sim::Simulation& sim) {
  RecordingScore out;
  for (std::size_t k = 0; k < sim.kicks.size(); ++k) {
    KickScore s = truth_part(sim, k);
    s.method_failed = true;
    out.kicks.push_back(s);
  }
  return out;
}

}  // namespace kt::bench
