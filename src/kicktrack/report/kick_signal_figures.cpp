// The time-series figures of one kick: speed, specific force, angular rate (kick_figure_parts.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/kick_figure_parts.hpp"

namespace kt::report::detail {

Figure speed_figure(const KickView& kv) {
  const auto& tr = kv.a.trajectory;
  const KickMetrics& m = kv.m;
  const ReportSettings& s = kv.s;
  const std::string &tag = kv.tag, &name = kv.name;
  const KickWindow& w = kv.w;
  const VideoKick& vk = kv.vk;
  const bool overlay = kv.overlay;
  Plot2DSettings ps;
  ps.id = tag + "-speed";
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.title = name + ": foot speed";
  ps.x_label = "time (s)";
  ps.y_label = "speed (m/s)";
  ps.y_include_zero = true;
  Plot2D p(ps);
  for (auto& sp : phase_spans(m, true)) p.add(sp);
  Series sp;
  sp.label = overlay && vk.has_speed ? "IMU" : "IMU speed";
  sp.colour = colour::imu;
  sp.width_px = 2.2;
  sp.css_class = "imu";
  for (std::size_t i = w.first; i <= w.last; ++i) {
    sp.x.push_back(tr.t_s[i]);
    sp.y.push_back(tr.v_world_mps[i].norm());
  }
  p.add(sp);
  if (overlay && vk.has_speed) {
    Series vs;
    vs.label = "video";
    vs.colour = colour::video;
    vs.dash = "6 3";
    vs.css_class = "video";
    vs.x = vk.t;
    vs.y = vk.speed;
    p.add(vs);
  }
  p.add(marker_series("", m.peak_speed_time_s, m.peak_speed_mps, Marker::diamond, colour::imu, true, "peak-marker"));
  p.add(Annotation{m.peak_speed_time_s, m.peak_speed_mps,
                   fmt::format("{:.2f} m/s at {:.2f} s", m.peak_speed_mps, m.peak_speed_time_s)});
  return {tag + "_speed",
          "Foot speed |v| against time; shaded: backswing (start to backswing top), forward swing (to peak "
          "speed) and follow-through (to the end of the kick).",
          p.svg()};
}

std::string signal_svg(const KickView& kv, bool accel) {
  const io::AnalysisDir& a = kv.a;
  const auto& sig = a.signals;
  const KickMetrics& m = kv.m;
  const ReportSettings& s = kv.s;
  const std::string &tag = kv.tag, &name = kv.name;
  const KickWindow& w = kv.w;
  Plot2DSettings ps;
  ps.id = tag + (accel ? "-accel" : "-gyro");
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.title = name + (accel ? ": specific force (sensor frame)" : ": angular rate (sensor frame)");
  ps.x_label = "time (s)";
  ps.y_label = accel ? "acceleration (m/s²)" : "angular rate (rad/s)";
  Plot2D p(ps);
  for (auto& spn : phase_spans(m, false)) p.add(spn);
  Series sat;
  sat.label = "saturated";
  sat.colour = colour::saturated;
  sat.draw_line = false;
  sat.marker_px = 3.5;
  sat.marker = Marker::cross;
  sat.css_class = "saturated";
  for (int ax = 0; ax < 3; ++ax) {
    Series line;
    line.label = std::string(1, static_cast<char>('x' + ax));
    line.colour = colour::axis(ax);
    line.width_px = 1.5;
    line.css_class = std::string("axis-") + static_cast<char>('x' + ax);
    for (std::size_t i = w.first; i <= w.last; ++i) {
      const double val = accel ? sig.accel_mps2[i][ax] : sig.gyro_radps[i][ax];
      line.x.push_back(sig.t_s[i]);
      line.y.push_back(val);
      const int bit = accel ? ax : ax + 3;
      if (i < a.saturated.size() && (a.saturated[i] >> bit) & 1u) {
        sat.x.push_back(sig.t_s[i]);
        sat.y.push_back(val);
      }
    }
    p.add(line);
  }
  // the full scale: from the recording when known (signals.csv does not carry it), else the
  // largest |value| among the saturated samples (they sit at the clip level), said so in the label
  std::optional<double> limit = accel ? sig.accel_full_scale_mps2 : sig.gyro_full_scale_radps;
  std::string limit_label = "full scale";
  if (!limit && !sat.y.empty()) {
    double m = 0.0;
    for (double val : sat.y) m = std::max(m, std::abs(val));
    limit = m;
    limit_label = "full scale (saturated samples)";
  }
  if (limit) {
    p.add(RefLine{*limit, "#777777", limit_label});
    p.add(RefLine{-*limit, "#777777", ""});
  }
  if (!sat.x.empty()) {
    sat.label = fmt::format("saturated ({} samples)", sat.x.size());
    p.add(sat);
  }
  return p.svg();
}

}  // namespace kt::report::detail
