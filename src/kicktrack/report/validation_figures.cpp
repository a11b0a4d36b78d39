#include "kicktrack/report/validation_figures.hpp"

#include <fmt/format.h>
#include <cmath>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/plot2d.hpp"

namespace kt::report {
namespace {

std::string nest(const std::string& svg, double x_px) {
  // an <svg> inside an <svg> is placed by its x attribute
  return fmt::format(R"(<svg x="{}" y="0" )", static_cast<int>(x_px)) + svg.substr(5);
}

/// "+0.010" / "−0.020" (a true minus sign, as in the figure's other text).
std::string signed_m(double v) {
  const std::string s = fmt::format("{:.3f}", std::abs(v));
  return (v < 0.0 && s != "0.000" ? "\u2212" : "+") + s;
}

std::string panels_svg(const std::string& id, const std::string& title, const std::string& panels, double w_px,
                       double h_px) {
  const int w = static_cast<int>(w_px), h = static_cast<int>(h_px);
  std::string svg =
      fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" id="{}" class="kt-figure" width="{}" height="{}" )"
                  R"(viewBox="0 0 {} {}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)",
                  id, w, h, w, h);
  svg += "\n<title>" + title + "</title>\n";
  return svg + panels + "</svg>\n";
}

}  // namespace

Figure overlay_time_figure(const KickMetrics& m, std::size_t kick_index, const AlignedSamples& v,
                           const std::vector<std::size_t>& rows, const ReportSettings& s) {
  const std::string tag = fmt::format("kick{}", kick_index + 1);
  const double pw = s.figure_width_px * 0.62, ph = s.figure_height_px * 0.9;
  std::string panels;
  for (int ax = 0; ax < 3; ++ax) {
    const std::string axn(1, static_cast<char>('x' + ax));
    Plot2DSettings ps;
    ps.id = fmt::format("{}-overlay-{}", tag, axn);
    ps.width_px = pw;
    ps.height_px = ph;
    ps.title = axn + " against time";
    ps.x_label = "time (s)";
    ps.y_label = "position " + axn + " (m)";
    ps.x_ticks = 5;
    Plot2D p(ps);
    p.add(Span{m.start_s, m.end_s, "#eeeeee", "", 0.8});
    Series imu, vid;
    imu.label = "IMU";
    imu.colour = colour::imu;
    imu.width_px = 2.2;
    imu.css_class = "imu";
    vid.label = "video";
    vid.colour = colour::video;
    vid.dash = "6 3";
    vid.width_px = 2.0;
    vid.css_class = "video";
    for (std::size_t r : rows) {
      imu.x.push_back(v.t_s[r]);
      imu.y.push_back(v.p_imu_m[r][ax]);
      vid.x.push_back(v.t_s[r]);
      vid.y.push_back(v.p_video_m[r][ax]);
    }
    p.add(imu);
    p.add(vid);
    panels += nest(p.svg(), pw * ax);
  }
  return {tag + "_video_overlay",
          "IMU and video positions against time, per axis, in the video's frame (x the kick direction, y the "
          "kicker's left, z up; as aligned by kicktrack validate); grey: the kick.",
          panels_svg(tag + "-video-overlay", fmt::format("Kick {}: IMU and video positions", kick_index + 1), panels,
                     3 * pw, ph),
          true};
}

Figure bland_altman_figure(const KickMetrics& m, std::size_t kick_index, const AlignedSamples& v,
                           const std::vector<std::size_t>& rows, const ValidationMetrics* metrics,
                           const ReportSettings& s) {
  const std::string tag = fmt::format("kick{}", kick_index + 1);
  std::string panels;
  const double pw = s.figure_width_px * 0.62, ph = s.figure_height_px * 0.9;
  for (int ax = 0; ax < 3; ++ax) {
    std::vector<double> imu, vid;
    Series pts;
    pts.colour = "#555555";
    pts.draw_line = false;
    pts.marker_px = 2.6;
    pts.css_class = "ba-points";
    for (std::size_t r : rows) {
      if (v.t_s[r] < m.start_s || v.t_s[r] > m.end_s) continue;
      const double pi = v.p_imu_m[r][ax], pv = v.p_video_m[r][ax];
      if (!std::isfinite(pi) || !std::isfinite(pv)) continue;
      imu.push_back(pi);
      vid.push_back(pv);
      pts.x.push_back(0.5 * (pi + pv));
      pts.y.push_back(pi - pv);
    }
    const BlandAltmanAxis ba =
        metrics && metrics->bland_altman[ax] ? *metrics->bland_altman[ax] : bland_altman(imu, vid);
    const std::string axn(1, static_cast<char>('x' + ax));
    Plot2DSettings ps;
    ps.id = fmt::format("{}-ba-{}", tag, axn);
    ps.width_px = pw;
    ps.height_px = ph;
    std::string outside;
    if (ba.outside_pct) outside = fmt::format(", {:.1f}% outside", *ba.outside_pct);
    ps.title = fmt::format("{} axis: {} points{}", axn, pts.x.size(), outside);
    ps.x_label = "mean of IMU and video " + axn + " (m)";
    ps.y_label = "IMU − video " + axn + " (m)";
    ps.x_ticks = 5;
    Plot2D p(ps);
    p.add(pts);
    p.add(RefLine{ba.bias_m, colour::text, "bias " + signed_m(ba.bias_m) + " m", ""});
    p.add(RefLine{ba.loa_upper_m, "#666666", "+1.96 SD " + signed_m(ba.loa_upper_m) + " m"});
    p.add(RefLine{ba.loa_lower_m, "#666666", "\u22121.96 SD " + signed_m(ba.loa_lower_m) + " m"});
    panels += nest(p.svg(), pw * ax);
  }
  const std::string svg = panels_svg(
      tag + "-bland-altman", fmt::format("Kick {}: Bland–Altman plots of position, IMU vs video", kick_index + 1),
      panels, 3 * pw, ph);
  return {tag + "_bland_altman",
          "Bland–Altman plots of position per axis during the kick: difference (IMU − video) against the mean of "
          "both, with the bias and the 95% limits of agreement (bias ± 1.96 SD).",
          svg, true};
}

}  // namespace kt::report
