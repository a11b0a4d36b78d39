#pragma once
// The blocks of kick_figures() (kick_figures.hpp), one function per figure,
// over what the figures of one kick share. Internal to report/.
#include <string>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/figure.hpp"
#include "kicktrack/report/kick_figures.hpp"
#include "kicktrack/report/plot2d.hpp"
#include "kicktrack/report/plot3d.hpp"
#include "kicktrack/report/report.hpp"

namespace kt::report::detail {

/// The first sample at or after time_s (the last sample when none is).
std::size_t index_at(const std::vector<double>& t, double time_s);

/// The backswing, forward swing and follow-through of a kick as shaded spans.
std::vector<Span> phase_spans(const KickMetrics& m, bool labelled);

/// One marker as a 2D / 3D series.
Series marker_series(const std::string& label, double x, double y, Marker mk, const char* col, bool filled,
                     const std::string& cls);
Series3 marker3(const std::string& label, const Vec3& p, Marker mk, const char* col, bool filled,
                const std::string& cls);

/// Peak-speed and backswing-top samples of a video trajectory (over its rows in the kick).
struct VideoKick {
  std::vector<Vec3> p;
  std::vector<double> t, speed;
  std::size_t peak = 0, top = 0;
  bool has_speed = false;
};

/// What the figures of kick k share.
struct KickView {
  const io::AnalysisDir& a;
  const ReportSettings& s;
  const KickMetrics& m;
  KickWindow w;
  std::size_t i0 = 0, i1 = 0;                       ///< samples of the kick's start and end
  std::string tag{}, name{};                        ///< "kick1", "Kick 1"
  Vec3 dir = Vec3::UnitX(), origin = Vec3::Zero();  ///< horizontal kick direction; sensor position at the kick's start
  VideoKick vk{};                                   ///< empty without validation samples
  bool overlay = false;                             ///< the video trajectory is drawn too
  std::string imu_label{}, peak_label{}, top_label{};
  double along(const Vec3& p) const { return (p - origin).dot(dir); }
};

/// The 3D trajectory (Figs. 1, 3, 5).
Figure trajectory_3d_figure(const KickView& kv);
/// The side view in the kick plane (Fig. 4) or the top view, as SVG.
std::string trajectory_view_svg(const KickView& kv, bool side);
/// The speed with the phases shaded.
Figure speed_figure(const KickView& kv);
/// The specific force or angular rate with the saturated samples, as SVG.
std::string signal_svg(const KickView& kv, bool accel);

}  // namespace kt::report::detail
