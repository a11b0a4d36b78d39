#include "kicktrack/report/sessions_page.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "kicktrack/report/assets.hpp"
#include "kicktrack/report/comparison_figures.hpp"
#include "kicktrack/report/html_page.hpp"
#include "kicktrack/report/plot2d.hpp"
#include "kicktrack/report/session_page.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::escape;

// Okabe-Ito, colour-blind safe; one per session
const char* session_colour(std::size_t i) {
  static const char* c[] = {"#d62728", "#0072b2", "#009e73", "#e69f00", "#cc79a7", "#56b4e9", "#7b3294", "#444444"};
  return c[i % 8];
}

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string label_of(const io::AnalysisDir& a, const std::string& name) {
  std::string l = a.session.player.empty() ? name : a.session.player;
  if (!a.session.foot.empty()) l += ", " + a.session.foot;
  if (!a.session.session_date.empty()) l += ", " + a.session.session_date.substr(0, 10);
  return l;
}

std::vector<double> values(const io::AnalysisDir& a, bool speed) {
  std::vector<double> v;
  for (std::size_t k = 0; k < a.kicks.size(); ++k) {
    if (k < a.plausibility.size() && !a.plausibility[k].flags.empty()) continue;  // flagged kicks are left out
    v.push_back(speed ? a.kicks[k].peak_speed_mps : a.kicks[k].backswing_height_m);
  }
  return v;
}

Figure over_time(const std::vector<io::AnalysisDir>& ss, const std::vector<std::string>& names, const ReportSettings& s,
                 bool speed) {
  Plot2DSettings ps;
  ps.id = speed ? "sessions-peak-speed" : "sessions-backswing";
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.title = speed ? "Peak foot speed over each session" : "Backswing height over each session";
  ps.x_units = {{"t-elapsed", "time since the start of the session (m:ss)", 1.0, 0.0, AxisUnits::Format::elapsed}};
  if (speed) ps.y_units = speed_units("peak speed");
  else ps.y_label = "backswing height (m)";
  ps.y_include_zero = true;
  Plot2D p(ps);
  for (std::size_t i = 0; i < ss.size(); ++i) {
    Series m;
    m.label = label_of(ss[i], names[i]);
    m.colour = session_colour(i);
    m.draw_line = false;
    m.marker_px = 3.0;
    m.marker = static_cast<Marker>(i % 4);
    m.css_class = fmt::format("session-{}", i + 1);
    const double t0 = ss[i].trajectory.size() ? ss[i].trajectory.t_s.front() : 0.0;
    for (std::size_t k = 0; k < ss[i].kicks.size(); ++k) {
      if (k < ss[i].plausibility.size() && !ss[i].plausibility[k].flags.empty()) continue;
      m.x.push_back(ss[i].kicks[k].start_s - t0);
      m.y.push_back(speed ? ss[i].kicks[k].peak_speed_mps : ss[i].kicks[k].backswing_height_m);
    }
    p.add(m);
  }
  return {speed ? "sessions_peak_speed" : "sessions_backswing",
          speed ? "Each session's kicks: peak foot speed against the time in the session (flagged kicks left out)."
                : "Each session's kicks: backswing height against the time in the session.",
          p.svg()};
}

/// Per session: median (marker) and 10-90 % range (bar) of one value, sessions along x (1, 2, ...).
Figure spread(const std::vector<io::AnalysisDir>& ss, const ReportSettings& s, bool speed) {
  Plot2DSettings ps;
  ps.id = speed ? "sessions-peak-speed-spread" : "sessions-backswing-spread";
  ps.width_px = s.figure_width_px;
  ps.height_px = s.figure_height_px;
  ps.title =
      speed ? "Peak foot speed per session: median and 10–90 %" : "Backswing height per session: median and 10–90 %";
  ps.x_label = "session (numbered as in the table)";
  if (speed) ps.y_units = speed_units("peak speed");
  else ps.y_label = "backswing height (m)";
  ps.y_include_zero = true;
  ps.x_ticks = static_cast<int>(ss.size());
  Plot2D p(ps);
  p.set_x_range({0.5, static_cast<double>(ss.size()) + 0.5});
  for (std::size_t i = 0; i < ss.size(); ++i) {
    const std::vector<double> v = values(ss[i], speed);
    const double x = static_cast<double>(i + 1);
    Series bar;
    bar.colour = session_colour(i);
    bar.width_px = 6.0;
    bar.opacity = 0.5;
    bar.x = {x, x};
    bar.y = {quantile(v, 0.1), quantile(v, 0.9)};
    bar.css_class = fmt::format("session-{}", i + 1);
    p.add(bar);
    Series med = bar;
    med.draw_line = false;
    med.marker_px = 6.0;
    med.opacity = 1.0;
    med.x = {x};
    med.y = {quantile(v, 0.5)};
    p.add(med);
  }
  return {speed ? "sessions_peak_speed_spread" : "sessions_backswing_spread",
          speed ? "Median peak foot speed of each session's kicks (marker) and the range of 80 % of them (bar)."
                : "Median backswing height of each session's kicks and the range of 80 % of them.",
          p.svg()};
}

std::string table(const std::vector<io::AnalysisDir>& ss, const std::vector<std::string>& names) {
  std::string h = "<div class=\"kt-table-wrap\"><table class=\"kt-sessions\"><thead><tr><th></th>";
  for (std::size_t i = 0; i < ss.size(); ++i)
    h += fmt::format(
        "<th><span class=\"legend-key\" style=\"background:{}\"></span>{}. <a href=\"{}/report.html\">{}</a></th>",
        session_colour(i), i + 1, escape(names[i]), escape(names[i]));
  h += "</tr></thead><tbody>\n";
  auto row = [&](const std::string& what, auto cell) {
    h += "<tr><td>" + what + "</td>";
    for (const auto& a : ss) h += "<td>" + cell(a) + "</td>";
    h += "</tr>\n";
  };
  auto text = [](const std::string& t) { return t.empty() ? std::string("–") : escape(t); };
  row("player", [&](const io::AnalysisDir& a) { return text(a.session.player); });
  row("foot", [&](const io::AnalysisDir& a) { return text(a.session.foot); });
  row("date", [&](const io::AnalysisDir& a) { return text(a.session.session_date); });
  row("kicks (flagged)", [](const io::AnalysisDir& a) {
    std::size_t flagged = 0;
    for (const auto& p : a.plausibility) flagged += !p.flags.empty();
    return fmt::format("{} ({})", a.kicks.size(), flagged);
  });
  const std::string sp = " (<span class=\"u-kmh\">km/h</span><span class=\"u-mps\">m/s</span>)";
  row("median peak speed" + sp, [](const io::AnalysisDir& a) { return speed_html(quantile(values(a, true), 0.5)); });
  row("best peak speed" + sp, [](const io::AnalysisDir& a) { return speed_html(quantile(values(a, true), 1.0)); });
  row("10–90 % of peak speeds" + sp, [](const io::AnalysisDir& a) {
    return speed_html(quantile(values(a, true), 0.1)) + " – " + speed_html(quantile(values(a, true), 0.9));
  });
  row("median backswing height (m)",
      [](const io::AnalysisDir& a) { return fmt::format("{:.3f}", quantile(values(a, false), 0.5)); });
  row("method", [&](const io::AnalysisDir& a) { return escape(a.method); });
  return h + "</tbody></table></div>\n";
}

}  // namespace

std::vector<std::string> session_names(const std::vector<io::AnalysisDir>& sessions) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const auto& a : sessions) {
    std::string n = std::filesystem::path(a.dir).lexically_normal().filename().string();
    if (n.empty() || n == "." || n == "..") n = "session";
    if (seen[n]++) n += "-" + std::to_string(seen[n]);
    names.push_back(n);
  }
  return names;
}

std::vector<Figure> sessions_figures(const std::vector<io::AnalysisDir>& ss, const std::vector<std::string>& names,
                                     const ReportSettings& s) {
  std::vector<Figure> figures;
  for (bool speed : {true, false}) {
    figures.push_back(spread(ss, s, speed));
    figures.push_back(over_time(ss, names, s, speed));
  }
  return figures;
}

std::string sessions_html(const std::vector<io::AnalysisDir>& ss, const std::vector<std::string>& names,
                          const std::vector<Figure>& figures, const ReportSettings& s) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += fmt::format("<title>{}</title>\n<style>\n{}</style>\n</head>\n<body class=\"kmh\">\n", escape(s.title),
                   assets::report_css());
  h += fmt::format(
      "<header><h1>{}</h1><p class=\"kt-meta\">{} sessions side by side</p>"
      "<div class=\"kt-switches\"><span>speed <button type=\"button\" data-units=\"kmh\" "
      "aria-pressed=\"true\">km/h</button><button type=\"button\" data-units=\"mps\" "
      "aria-pressed=\"false\">m/s</button></span></div></header>\n<main>\n",
      escape(s.title), ss.size());
  h += "<section id=\"sessions\"><h2>Sessions</h2>\n" + table(ss, names);
  h += "<p class=\"note\">Flagged kicks (implausible speed, sensor moved) are counted but left out of the medians "
       "and figures. Each session's name opens its own report.</p>\n<div class=\"figures\">\n";
  for (const Figure& f : figures)
    h += fmt::format("<figure data-file=\"{}.svg\">\n{}<figcaption>{}</figcaption>\n</figure>\n", escape(f.file_stem),
                     f.svg, escape(f.caption));
  h += "</div>\n</section>\n</main>\n";
  h +=
      "<script>\n(function () {\n  document.querySelectorAll('[data-units]').forEach(function (b) {\n"
      "    b.addEventListener('click', function () {\n      var v = b.getAttribute('data-units');\n"
      "      document.body.classList.toggle('kmh', v === 'kmh');\n      document.body.classList.toggle('mps', v === 'mps');\n"
      "      document.querySelectorAll('[data-units]').forEach(function (c) {\n"
      "        c.setAttribute('aria-pressed', String(c.getAttribute('data-units') === v)); });\n    });\n  });\n"
      "  window.ktReady = true;\n})();\n</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace kt::report
