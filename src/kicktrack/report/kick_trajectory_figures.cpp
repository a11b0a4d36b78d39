// The trajectory figures of one kick: 3D, side view and top view (kick_figure_parts.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/kick_figure_parts.hpp"

namespace kt::report::detail {

Figure trajectory_3d_figure(const KickView& kv) {
  const auto& tr = kv.a.trajectory;
  const KickMetrics& m = kv.m;
  const ReportSettings& s = kv.s;
  const std::string &tag = kv.tag, &name = kv.name;
  const Vec3& dir = kv.dir;
  const VideoKick& vk = kv.vk;
  const bool overlay = kv.overlay;
  const std::size_t i0 = kv.i0, i1 = kv.i1;
  const std::string &imu_label = kv.imu_label, &peak_label = kv.peak_label, &top_label = kv.top_label;
  Plot3DSettings ps;
  ps.id = tag + "-3d";
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px * 1.2;
  ps.title = name + ": 3D trajectory";
  ps.azimuth_deg = std::atan2(dir.y(), dir.x()) * 180.0 / std::numbers::pi - 60.0;
  Plot3D p(ps);
  Series3 path;
  path.label = imu_label;
  path.p_world_m.assign(tr.p_world_m.begin() + static_cast<long>(i0), tr.p_world_m.begin() + static_cast<long>(i1) + 1);
  path.colour = colour::imu;
  path.width_px = 2.4;
  path.css_class = "imu";
  p.add(path);
  if (overlay) {
    Series3 vp;
    vp.label = "video";
    vp.p_world_m = vk.p;
    vp.colour = colour::video;
    vp.dash = "6 3";
    vp.css_class = "video";
    p.add(vp);
  }
  if (!tr.q_world_sensor.empty() && s.triads_per_kick > 0) {
    // evenly spaced along the path (arc length), so fast parts are not empty
    std::vector<double> arc{0.0};
    for (std::size_t i = i0 + 1; i <= i1; ++i)
      arc.push_back(arc.back() + (tr.p_world_m[i] - tr.p_world_m[i - 1]).norm());
    std::vector<Triad> triads;
    for (int n = 0; n < s.triads_per_kick; ++n) {
      const double target = arc.back() * n / std::max(s.triads_per_kick - 1, 1);
      const std::size_t j = i0 + index_at(arc, target);
      triads.push_back({tr.p_world_m[j], tr.q_world_sensor[j]});
    }
    p.add_triads(triads);
  }
  p.add(marker3(peak_label, m.peak_speed_position_m, Marker::diamond, colour::imu, true, "peak-marker"));
  p.add(marker3(top_label, m.backswing_top_position_m, Marker::triangle, colour::imu, true, "backswing-marker"));
  if (overlay) {
    p.add(marker3("video peak speed", vk.p[vk.peak], Marker::diamond, colour::video, false, "video-peak-marker"));
    p.add(
        marker3("video backswing top", vk.p[vk.top], Marker::triangle, colour::video, false, "video-backswing-marker"));
  }
  return {tag + "_trajectory_3d",
          "3D trajectory of the sensor from the start to the end of the kick (world frame, z up), with the "
          "sensor's axes drawn along the path, the peak-speed point and the top of the backswing; grey: "
          "its shadow on the floor.",
          p.svg()};
}

std::string trajectory_view_svg(const KickView& kv, bool side) {
  const auto& tr = kv.a.trajectory;
  const KickMetrics& m = kv.m;
  const ReportSettings& s = kv.s;
  const std::string &tag = kv.tag, &name = kv.name;
  const VideoKick& vk = kv.vk;
  const bool overlay = kv.overlay;
  const std::size_t i0 = kv.i0, i1 = kv.i1;
  const std::string &imu_label = kv.imu_label, &peak_label = kv.peak_label, &top_label = kv.top_label;
  auto along = [&](const Vec3& p) { return kv.along(p); };
  Plot2DSettings ps;
  ps.id = tag + (side ? "-side" : "-top");
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.title = name + (side ? ": side view in the kick plane" : ": top view");
  ps.x_label = side ? "along the kick direction (m)" : "x (m)";
  ps.y_label = side ? "height z (m)" : "y (m)";
  ps.equal_aspect = true;
  Plot2D p(ps);
  auto project = [&](const Vec3& q, double& x, double& y) {
    x = side ? along(q) : q.x();
    y = side ? q.z() : q.y();
  };
  Series path;
  path.label = imu_label;
  path.colour = colour::imu;
  path.width_px = 2.4;
  path.css_class = "imu";
  for (std::size_t i = i0; i <= i1; ++i) {
    double x, y;
    project(tr.p_world_m[i], x, y);
    path.x.push_back(x);
    path.y.push_back(y);
  }
  p.add(path);
  if (overlay) {
    Series vp;
    vp.label = "video";
    vp.colour = colour::video;
    vp.dash = "6 3";
    vp.css_class = "video";
    for (const auto& q : vk.p) {
      double x, y;
      project(q, x, y);
      vp.x.push_back(x);
      vp.y.push_back(y);
    }
    p.add(vp);
  }
  double x, y;
  project(m.peak_speed_position_m, x, y);
  p.add(marker_series(peak_label, x, y, Marker::diamond, colour::imu, true, "peak-marker"));
  project(m.backswing_top_position_m, x, y);
  p.add(marker_series(top_label, x, y, Marker::triangle, colour::imu, true, "backswing-marker"));
  if (overlay) {
    project(vk.p[vk.peak], x, y);
    p.add(marker_series("video peak speed", x, y, Marker::diamond, colour::video, false, "video-peak-marker"));
    project(vk.p[vk.top], x, y);
    p.add(marker_series("video backswing top", x, y, Marker::triangle, colour::video, false, "video-backswing-marker"));
  }
  return p.svg();
}

}  // namespace kt::report::detail
