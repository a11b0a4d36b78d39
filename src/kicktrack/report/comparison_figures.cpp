#include "kicktrack/report/comparison_figures.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "kicktrack/report/colours.hpp"

namespace kt::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double first_time(const io::AnalysisDir& a) { return a.trajectory.size() ? a.trajectory.t_s.front() : 0.0; }

/// Linear interpolation of y(t) at time_s; NaN outside [t.front(), t.back()].
double at_time(const std::vector<double>& t, const std::vector<double>& y, double time_s) {
  if (t.size() < 2 || time_s < t.front() || time_s > t.back()) return kNaN;
  const auto it = std::upper_bound(t.begin(), t.end(), time_s);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - t.begin()), t.size() - 1);
  const std::size_t j = i == 0 ? 0 : i - 1;
  const double dt = t[i] - t[j];
  const double u = dt > 0.0 ? (time_s - t[j]) / dt : 0.0;
  return y[j] + u * (y[i] - y[j]);
}

/// The q-quantile (0..1) of the finite values (linear between order statistics).
double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Plot2DSettings base(const std::string& id, const std::string& title, const ReportSettings& s) {
  Plot2DSettings ps;
  ps.id = id;
  ps.title = title;
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.highlight_layer = true;
  return ps;
}

/// Markers of one value per kick against the kick's time; flagged kicks as crosses.
Figure against_time(const io::AnalysisDir& a, const ReportSettings& s, bool speed) {
  Plot2DSettings ps = base(
      speed ? "kicks-peak-speed-time" : "kicks-backswing-time",
      speed ? "Peak foot speed of each kick over the session" : "Backswing height of each kick over the session", s);
  ps.x_units = session_time_units(a);
  if (speed) ps.y_units = speed_units("peak speed");
  else ps.y_label = "backswing height (m)";
  ps.y_include_zero = true;
  Plot2D p(ps);
  Series ok, flagged;
  ok.colour = colour::imu;
  ok.draw_line = false;
  ok.marker_px = a.kicks.size() > 200 ? 2.5 : 3.5;
  ok.css_class = "imu kicks";
  flagged = ok;
  flagged.marker = Marker::cross;
  flagged.colour = "#000000";
  flagged.css_class = "flagged";
  flagged.label = "flagged (see the warnings)";
  const double t0 = first_time(a);
  for (std::size_t k = 0; k < a.kicks.size(); ++k) {
    const KickMetrics& m = a.kicks[k];
    const bool bad = k < a.plausibility.size() && !a.plausibility[k].flags.empty();
    Series& to = bad ? flagged : ok;
    to.x.push_back(m.start_s - t0);
    to.y.push_back(speed ? m.peak_speed_mps : m.backswing_height_m);
  }
  p.add(ok);
  if (!flagged.x.empty()) p.add(flagged);
  const std::string file = speed ? "kicks_peak_speed_time" : "kicks_backswing_time";
  Figure f{file,
           speed ? "Each kick's peak foot speed at its time in the session (a falling trend can be fatigue); "
                   "crosses: flagged kicks."
                 : "Each kick's backswing height (above the rest before the kick) at its time in the session.",
           p.svg()};
  return f;
}

/// Histogram of one value per kick: counts in nice bins, drawn as a filled step curve.
Figure histogram(const io::AnalysisDir& a, const ReportSettings& s, bool speed) {
  std::vector<double> v;
  for (const KickMetrics& m : a.kicks) v.push_back(speed ? m.peak_speed_mps : m.backswing_height_m);
  Plot2DSettings ps = base(speed ? "kicks-peak-speed-hist" : "kicks-backswing-hist",
                           speed ? "Distribution of the peak foot speeds" : "Distribution of the backswing heights", s);
  ps.highlight_layer = false;
  if (speed) ps.x_units = speed_units("peak speed");
  else ps.x_label = "backswing height (m)";
  ps.y_label = "kicks";
  ps.y_include_zero = true;
  Plot2D p(ps);
  const Range r = usable_range({quantile(v, 0.0), quantile(v, 1.0)});
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(v.size())))), 4, 30);
  const Ticks t = nice_ticks(r, bins);
  const double w = t.step;
  const double b0 = std::floor(r.min / w) * w;
  const auto nb = static_cast<std::size_t>(std::max(1.0, std::ceil((r.max - b0) / w + 1e-9)));
  std::vector<double> count(nb, 0.0);
  for (double x : v)
    if (std::isfinite(x)) count[std::min(nb - 1, static_cast<std::size_t>((x - b0) / w))] += 1.0;
  Band bars;
  bars.colour = colour::imu;
  bars.opacity = 0.45;
  bars.css_class = "imu";
  for (std::size_t i = 0; i < nb; ++i) {
    const double x0 = b0 + w * static_cast<double>(i), x1 = x0 + w;
    bars.x.insert(bars.x.end(), {x0, x0, x1, x1});
    bars.lo.insert(bars.lo.end(), {0.0, 0.0, 0.0, 0.0});
    bars.hi.insert(bars.hi.end(), {0.0, count[i], count[i], 0.0});
  }
  p.add(bars);
  return {speed ? "kicks_peak_speed_hist" : "kicks_backswing_hist",
          speed ? "How many kicks reached each peak foot speed." : "How many kicks had each backswing height.",
          p.svg()};
}

/// Median and 10-90 % band of one curve over the kicks against time from the peak.
Figure around_peak(const std::vector<KickCurves>& curves, const ReportSettings& s, bool speed) {
  const std::vector<double> grid = comparison_grid_s();
  Plot2DSettings ps =
      base(speed ? "kicks-speed" : "kicks-height",
           speed ? "All kicks: foot speed around the peak" : "All kicks: foot height around the peak", s);
  ps.x_label = "time from peak speed (s)";
  if (speed) ps.y_units = speed_units("speed");
  else ps.y_label = "height above the rest (m)";
  ps.y_include_zero = true;
  Plot2D p(ps);
  Band band;
  band.label = "10–90 % of the kicks";
  band.colour = colour::imu;
  band.opacity = 0.22;
  band.css_class = "imu";
  Series median;
  median.label = fmt::format("median of {} kicks", curves.size());
  median.colour = colour::imu;
  median.width_px = 2.4;
  median.css_class = "imu median";
  for (std::size_t i = 0; i < grid.size(); ++i) {
    std::vector<double> at;
    for (const KickCurves& c : curves) at.push_back(speed ? c.speed_mps[i] : c.height_m[i]);
    band.x.push_back(grid[i]);
    band.lo.push_back(quantile(at, 0.1));
    band.hi.push_back(quantile(at, 0.9));
    median.x.push_back(grid[i]);
    median.y.push_back(quantile(at, 0.5));
  }
  p.add(band);
  p.add(median);
  Series sel;  // the legend entry of the highlighted kick the page's script draws
  sel.label = "selected kick";
  sel.colour = "#111111";
  sel.width_px = 2.0;
  sel.css_class = "kt-selected-key";
  p.add(sel);
  return {speed ? "kicks_speed" : "kicks_height",
          speed ? "Every kick's foot speed against the time from its own peak: the median over the kicks and the band "
                  "that holds 80 % of them; the kick selected in the table is drawn in black."
                : "Every kick's height above its rest position against the time from its peak: median, 10–90 % band "
                  "and the selected kick in black.",
          p.svg()};
}

void put(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  std::string t = fmt::format("{:.{}f}", v, decimals);
  while (t.find('.') != std::string::npos && (t.back() == '0' || t.back() == '.')) {
    const bool dot = t.back() == '.';
    t.pop_back();
    if (dot) break;
  }
  out += t == "-0" ? "0" : t;
}

}  // namespace

std::vector<double> comparison_grid_s() {
  std::vector<double> g;
  for (int i = -50; i <= 30; ++i) g.push_back(0.01 * i);
  return g;
}

KickCurves kick_curves(const io::AnalysisDir& a, std::size_t k) {
  const auto& tr = a.trajectory;
  const KickMetrics& m = a.kicks.at(k);
  // only the samples near the kick are needed: interpolate on that slice
  const double t_lo = m.peak_speed_time_s - 0.6, t_hi = m.peak_speed_time_s + 0.4;
  const auto i0 = static_cast<std::size_t>(std::lower_bound(tr.t_s.begin(), tr.t_s.end(), t_lo) - tr.t_s.begin());
  const auto i1 = static_cast<std::size_t>(std::upper_bound(tr.t_s.begin(), tr.t_s.end(), t_hi) - tr.t_s.begin());
  const std::size_t a0 = i0 > 0 ? i0 - 1 : 0, a1 = std::min(i1 + 1, tr.size());
  std::vector<double> t(tr.t_s.begin() + static_cast<long>(a0), tr.t_s.begin() + static_cast<long>(a1));
  std::vector<double> sp, h;
  const auto start =
      static_cast<std::size_t>(std::lower_bound(tr.t_s.begin(), tr.t_s.end(), m.start_s) - tr.t_s.begin());
  const double rest_z = tr.size() ? tr.p_world_m[std::min(start, tr.size() - 1)].z() : 0.0;
  for (std::size_t i = a0; i < a1; ++i) {
    sp.push_back(tr.v_world_mps[i].norm());
    h.push_back(tr.p_world_m[i].z() - rest_z);
  }
  KickCurves c;
  for (double g : comparison_grid_s()) {
    c.speed_mps.push_back(at_time(t, sp, m.peak_speed_time_s + g));
    c.height_m.push_back(at_time(t, h, m.peak_speed_time_s + g));
  }
  return c;
}

std::vector<AxisUnits> speed_units(const std::string& what) {
  AxisUnits kmh{"u-kmh", what + " (km/h)", 3.6, 0.0};
  AxisUnits mps{"u-mps", what + " (m/s)", 1.0, 0.0};
  return {kmh, mps};
}

std::vector<AxisUnits> session_time_units(const io::AnalysisDir& a) {
  std::vector<AxisUnits> u;
  u.push_back({"t-elapsed", "time since the start of the recording (m:ss)", 1.0, 0.0, AxisUnits::Format::elapsed});
  if (const auto c = a.session.start_clock_s())
    u.push_back({"t-clock", "clock time (hh:mm)", 1.0, *c, AxisUnits::Format::clock});
  return u;
}

std::vector<Figure> comparison_figures(const io::AnalysisDir& a, const ReportSettings& s,
                                       const std::vector<KickCurves>& curves) {
  std::vector<Figure> figs;
  if (a.kicks.size() < 2) return figs;  // one kick: its own figures say it all
  figs.push_back(against_time(a, s, true));
  figs.push_back(against_time(a, s, false));
  figs.push_back(histogram(a, s, true));
  figs.push_back(histogram(a, s, false));
  if (curves.size() == a.kicks.size()) {
    figs.push_back(around_peak(curves, s, true));
    figs.push_back(around_peak(curves, s, false));
  }
  return figs;
}

std::string session_curves_json(const io::AnalysisDir& a, const std::vector<KickCurves>& curves) {
  std::string out = "{\"grid\":[";
  const std::vector<double> grid = comparison_grid_s();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (i) out += ',';
    put(out, grid[i], 2);
  }
  out += "],\"kicks\":[";
  const double t0 = first_time(a);
  for (std::size_t k = 0; k < a.kicks.size(); ++k) {
    const KickMetrics& m = a.kicks[k];
    out += fmt::format("{}{{\"n\":{},\"t\":", k ? "," : "", k + 1);
    put(out, m.start_s - t0, 2);
    out += ",\"v\":";
    put(out, m.peak_speed_mps, 3);
    out += ",\"h\":";
    put(out, m.backswing_height_m, 3);
    for (int which = 0; which < 2; ++which) {
      out += which == 0 ? ",\"speed\":[" : "],\"height\":[";
      if (k < curves.size()) {
        const auto& c = which == 0 ? curves[k].speed_mps : curves[k].height_m;
        for (std::size_t i = 0; i < c.size(); ++i) {
          if (i) out += ',';
          put(out, c[i], 3);
        }
      }
    }
    out += "]}";
  }
  out += "]}";
  return out;
}

}  // namespace kt::report
