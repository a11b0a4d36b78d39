#include "kicktrack/report/overlay_frame.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace kt::report {
namespace {

/// Trajectory position at time t by linear interpolation; nullopt outside.
std::optional<Vec3> position_at(const Trajectory& tr, double t) {
  const auto& ts = tr.t_s;
  if (ts.size() < 2 || !(t >= ts.front()) || !(t <= ts.back())) return std::nullopt;
  auto it = std::lower_bound(ts.begin(), ts.end(), t);
  const auto j = static_cast<std::size_t>(it - ts.begin());
  if (j == 0) return tr.p_world_m.front();
  const double span = ts[j] - ts[j - 1];
  const double w = span > 0.0 ? (t - ts[j - 1]) / span : 1.0;
  return Vec3((1.0 - w) * tr.p_world_m[j - 1] + w * tr.p_world_m[j]);
}

}  // namespace

Vec3 FrameMap::rotate(const Vec3& v) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

Vec3 FrameMap::apply(const Vec3& p) const { return rotate(p) + t_m; }

std::optional<FrameMap> fit_frame_map(const Trajectory& analysis, const AlignedSamples& v) {
  std::vector<Vec3> a, b;  // video-frame IMU position, analysis-frame IMU position
  for (std::size_t i = 0; i < v.size() && i < v.p_imu_m.size(); ++i) {
    if (!v.p_imu_m[i].allFinite()) continue;
    const auto p = position_at(analysis, v.t_s[i]);
    if (!p || !p->allFinite()) continue;
    a.push_back(v.p_imu_m[i]);
    b.push_back(*p);
  }
  if (a.size() < 3) return std::nullopt;
  Vec3 ma = Vec3::Zero(), mb = Vec3::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  double dot = 0.0, cross = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double ax = a[i].x() - ma.x(), ay = a[i].y() - ma.y();
    const double bx = b[i].x() - mb.x(), by = b[i].y() - mb.y();
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
    spread += ax * ax + ay * ay;
  }
  if (std::sqrt(spread / static_cast<double>(a.size())) < 1e-3) return std::nullopt;
  FrameMap m;
  m.yaw_rad = std::atan2(cross, dot);
  m.t_m = mb - m.rotate(ma);
  double ss = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) ss += (m.apply(a[i]) - b[i]).squaredNorm();
  m.rms_residual_m = std::sqrt(ss / static_cast<double>(a.size()));
  m.pairs = a.size();
  return m;
}

std::vector<Vec3> video_in_analysis_frame(const AlignedSamples& v, const FrameMap& map) {
  std::vector<Vec3> out;
  out.reserve(v.p_video_m.size());
  for (const auto& p : v.p_video_m) out.push_back(p.allFinite() ? map.apply(p) : p);
  return out;
}

std::optional<FrameMap> prepare_overlay(ValidationData& v, const Trajectory& analysis) {
  if (v.samples.size() == 0) return std::nullopt;
  const auto map = fit_frame_map(analysis, v.samples);
  if (!map) {
    v.notes.push_back("the aligned samples do not overlap the analysis in time: the video is drawn in its own frame");
    return map;
  }
  v.samples.p_video_overlay_m = video_in_analysis_frame(v.samples, *map);
  v.notes.push_back(fmt::format(
      "video drawn in the analysis frame: turned {:.1f}° about z and shifted ({:.3f}, {:.3f}, {:.3f}) m, fitted to "
      "the IMU positions of the aligned samples ({} pairs, residual {:.1f} mm)",
      map->yaw_rad * 180.0 / std::numbers::pi, map->t_m.x(), map->t_m.y(), map->t_m.z(), map->pairs,
      1000.0 * map->rms_residual_m));
  if (map->rms_residual_m > 0.02)
    v.notes.push_back(
        "warning: the aligned IMU positions differ from this analysis by more than 2 cm: was the validation made "
        "from another analysis?");
  return map;
}

}  // namespace kt::report
