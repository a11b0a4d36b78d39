#include "kicktrack/report/kick_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/kick_figure_parts.hpp"
#include "kicktrack/report/plot2d.hpp"
#include "kicktrack/report/validation_figures.hpp"

namespace kt::report {
namespace detail {

std::size_t index_at(const std::vector<double>& t, double time_s) {
  if (t.empty()) return 0;
  auto it = std::lower_bound(t.begin(), t.end(), time_s);
  if (it == t.end()) return t.size() - 1;
  return static_cast<std::size_t>(it - t.begin());
}

std::vector<Span> phase_spans(const KickMetrics& m, bool labelled) {
  const double op = labelled ? 0.55 : 0.3;
  return {{m.start_s, m.backswing_top_time_s, colour::phase_backswing, labelled ? "backswing" : "", op},
          {m.backswing_top_time_s, m.peak_speed_time_s, colour::phase_forward, labelled ? "forward swing" : "", op},
          {m.peak_speed_time_s, m.end_s, colour::phase_follow, labelled ? "follow-through" : "", op}};
}

namespace {

/// The fields a marker-only series of either kind shares.
template <class S>
S marker_only(const std::string& label, Marker mk, const char* col, bool filled, const std::string& cls,
              double marker_px) {
  S s;
  s.label = label;
  s.colour = col;
  s.draw_line = false;
  s.marker_px = marker_px;
  s.marker = mk;
  s.marker_filled = filled;
  s.css_class = cls;
  return s;
}

}  // namespace

Series marker_series(const std::string& label, double x, double y, Marker mk, const char* col, bool filled,
                     const std::string& cls) {
  Series s = marker_only<Series>(label, mk, col, filled, cls, 6.5);
  s.x = {x};
  s.y = {y};
  return s;
}

Series3 marker3(const std::string& label, const Vec3& p, Marker mk, const char* col, bool filled,
                const std::string& cls) {
  Series3 s = marker_only<Series3>(label, mk, col, filled, cls, 7.0);
  s.p_world_m = {p};
  return s;
}

}  // namespace detail

namespace {

using detail::index_at;
using detail::KickView;
using detail::VideoKick;

/// Horizontal unit kick direction (falls back to world x).
Vec3 kick_dir(const KickMetrics& m) {
  Vec3 d(m.kick_direction_world.x(), m.kick_direction_world.y(), 0.0);
  return d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3(Vec3::UnitX());
}

VideoKick video_kick(const AlignedSamples& v, const std::vector<std::size_t>& rows, const KickMetrics& m) {
  VideoKick out;
  for (std::size_t r : rows) {
    out.p.push_back(v.video_overlay()[r]);
    out.t.push_back(v.t_s[r]);
    if (!v.v_video_mps.empty()) out.speed.push_back(v.v_video_mps[r].norm());
  }
  out.has_speed = !out.speed.empty();
  double best_speed = -1, best_z = -1e300;
  for (std::size_t i = 0; i < out.p.size(); ++i) {
    if (out.has_speed && out.t[i] >= m.start_s && out.t[i] <= m.end_s && out.speed[i] > best_speed)
      best_speed = out.speed[i], out.peak = i;
  }
  const double t_peak = out.has_speed ? out.t[out.peak] : m.peak_speed_time_s;
  for (std::size_t i = 0; i < out.p.size(); ++i)
    if (out.t[i] >= m.start_s && out.t[i] <= t_peak && out.p[i].z() > best_z) best_z = out.p[i].z(), out.top = i;
  return out;
}

}  // namespace

KickWindow kick_window(const io::AnalysisDir& a, std::size_t k, const ReportSettings& s) {
  const auto& t = a.trajectory.t_s;
  const auto& m = a.kicks.at(k);
  return {index_at(t, m.start_s - s.margin_s), index_at(t, m.end_s + s.margin_s)};
}

std::vector<std::size_t> validation_rows(const io::AnalysisDir& a, std::size_t k, const AlignedSamples& v,
                                         const ReportSettings& s) {
  std::vector<std::size_t> rows;
  const auto& m = a.kicks.at(k);
  for (std::size_t r = 0; r < v.size(); ++r) {
    const bool in = !v.kick.empty() ? v.kick[r] == static_cast<int>(k)
                                    : (v.t_s[r] >= m.start_s - s.margin_s && v.t_s[r] <= m.end_s + s.margin_s);
    if (in && v.p_video_m[r].allFinite()) rows.push_back(r);
  }
  return rows;
}

std::vector<Figure> kick_figures(const io::AnalysisDir& a, std::size_t k, const ValidationData* v,
                                 const ReportSettings& s) {
  const auto& tr = a.trajectory;
  const KickMetrics& m = a.kicks.at(k);
  const bool with_video = v != nullptr && v->samples.size() > 0;
  std::vector<std::size_t> rows = with_video ? validation_rows(a, k, v->samples, s) : std::vector<std::size_t>{};
  KickView kv{a, s, m, kick_window(a, k, s)};
  kv.i0 = index_at(tr.t_s, m.start_s);
  kv.i1 = index_at(tr.t_s, m.end_s);
  kv.tag = fmt::format("kick{}", k + 1);
  kv.name = fmt::format("Kick {}", k + 1);
  kv.dir = kick_dir(m);
  kv.origin = tr.p_world_m[kv.i0];
  kv.vk = rows.empty() ? VideoKick{} : video_kick(v->samples, rows, m);
  kv.overlay = !kv.vk.p.empty();
  kv.imu_label = kv.overlay ? "IMU" : "IMU trajectory";
  kv.peak_label = fmt::format("peak speed {:.1f} km/h ({:.2f} m/s)", 3.6 * m.peak_speed_mps, m.peak_speed_mps);
  kv.top_label = fmt::format("backswing top {:.2f} m", m.backswing_height_m);
  const std::string& tag = kv.tag;

  std::vector<Figure> figs;
  figs.push_back(detail::trajectory_3d_figure(kv));
  figs.push_back({tag + "_side_view",
                  "Side view: distance along the kick direction (from the sensor's position at the start of the kick) "
                  "against height, equal scales; the peak speed is where the foot is fastest.",
                  detail::trajectory_view_svg(kv, true)});
  figs.push_back({tag + "_top_view", "Top view of the kick (world x and y, equal scales).",
                  detail::trajectory_view_svg(kv, false)});
  figs.push_back(detail::speed_figure(kv));
  if (a.signals.size() == tr.size() && a.signals.size() > 0) {  // acceleration and angular rate with saturated samples
    figs.push_back({tag + "_acceleration",
                    "Measured specific force on each sensor axis; crosses: samples at the sensor's full scale "
                    "(saturated); shading as in the speed figure.",
                    detail::signal_svg(kv, true)});
    figs.push_back({tag + "_angular_rate", "Measured angular rate on each sensor axis; crosses: saturated samples.",
                    detail::signal_svg(kv, false)});
  }
  if (kv.overlay) {  // Bland-Altman per axis (Fig. 6)
    const ValidationMetrics* vm = v->for_kick(k) ? v->for_kick(k) : (a.kicks.size() == 1 ? &v->overall : nullptr);
    figs.push_back(overlay_time_figure(m, k, v->samples, rows, s));
    figs.push_back(bland_altman_figure(m, k, v->samples, rows, vm, s));
  }
  return figs;
}

Figure session_figure(const io::AnalysisDir& a, const ReportSettings& s) {
  Plot2DSettings ps;
  ps.id = "session-speed";
  ps.width_px = s.figure_width_px * 1.5;
  ps.height_px = s.figure_height_px * 0.75;
  ps.title = "Session: foot speed over the recording";
  ps.x_label = "time (s)";
  ps.y_label = "speed (m/s)";
  ps.y_include_zero = true;
  ps.x_ticks = 12;
  Plot2D p(ps);
  for (std::size_t k = 0; k < a.kicks.size(); ++k) {
    Span sp{a.kicks[k].start_s, a.kicks[k].end_s, colour::phase_forward, fmt::format("kick {}", k + 1), 0.35};
    sp.in_legend = false;
    p.add(sp);
  }
  Series sp;
  sp.label = "IMU speed";
  sp.colour = colour::imu;
  sp.width_px = 1.6;
  sp.css_class = "imu";
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    sp.x.push_back(a.trajectory.t_s[i]);
    sp.y.push_back(a.trajectory.v_world_mps[i].norm());
  }
  p.add(sp);
  return {"session_speed", "Foot speed over the whole recording; shaded: the detected kicks.", p.svg()};
}

}  // namespace kt::report
