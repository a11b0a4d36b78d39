#include "kicktrack/report/html_page.hpp"

#include <fmt/format.h>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>
#include "kicktrack/report/assets.hpp"
#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/session_page.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::escape;

std::string fixed(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

/// "velocity_rmse_kick_direction_mps" -> "velocity rmse kick direction (m/s)".
std::string readable_key(const std::string& key) {
  static const std::pair<const char*, const char*> units[] = {
      {"_mps2", " (m/s²)"}, {"_mps", " (m/s)"}, {"_radps", " (rad/s)"}, {"_pct", " (%)"},
      {"_m", " (m)"},       {"_s", " (s)"},     {"_deg", " (°)"},       {"_hz", " (Hz)"}};
  std::string name = key, unit;
  for (const auto& [suffix, text] : units) {
    const std::string sfx = suffix;
    if (name.size() > sfx.size() && name.compare(name.size() - sfx.size(), sfx.size(), sfx) == 0) {
      name.resize(name.size() - sfx.size());
      unit = text;
      break;
    }
  }
  for (char& ch : name)
    if (ch == '_') ch = ' ';
  for (const char* abbr : {"rmse", "imu"}) {
    const std::string a(abbr);
    for (auto at = name.find(a); at != std::string::npos; at = name.find(a, at + a.size())) {
      const bool word =
          (at == 0 || name[at - 1] == ' ') && (at + a.size() == name.size() || name[at + a.size()] == ' ');
      if (word)
        for (std::size_t i = 0; i < a.size(); ++i) name[at + i] = static_cast<char>(std::toupper(name[at + i]));
    }
  }
  return name + unit;
}

/// validation.json numbers as IMU | video | error rows, then the other numbers.
std::string validation_table(const ValidationMetrics& vm) {
  struct Row {
    const char* name;
    const char* imu;
    const char* video;
    const char* error;
    const char* unit;
  };
  const Row rows[] = {
      {"peak speed", "peak_speed_imu_mps", "peak_speed_video_mps", "peak_speed_error_pct", "m/s"},
      {"backswing height", "backswing_height_imu_m", "backswing_height_video_m", "backswing_height_error_pct", "m"},
      {"path length", "path_length_imu_m", "path_length_video_m", "path_length_error_pct", "m"},
  };
  auto cell = [&](const char* key, int d) {
    auto v = vm.number(key);
    return v ? fixed(*v, d) : std::string("–");
  };
  std::string h =
      "<table class=\"kt-validation\"><thead><tr><th>quantity</th><th>IMU</th><th>video</th>"
      "<th>error (%)</th></tr></thead><tbody>\n";
  for (const auto& r : rows)
    h += fmt::format("<tr><td>{} ({})</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", r.name, r.unit, cell(r.imu, 3),
                     cell(r.video, 3), cell(r.error, 1));
  h += "</tbody></table>\n<table class=\"kt-validation-extra\"><tbody>\n";
  for (const auto& [key, value] : vm.numbers) {
    bool shown = false;
    for (const auto& r : rows) shown = shown || key == r.imu || key == r.video || key == r.error;
    if (!shown)
      h += fmt::format("<tr><td title=\"{}\">{}</td><td>{}</td></tr>\n", escape(key), escape(readable_key(key)),
                       fmt::format("{:.4g}", value));
  }
  h += "</tbody></table>\n";
  bool any_ba = false;
  for (const auto& b : vm.bland_altman) any_ba = any_ba || b.has_value();
  if (any_ba) {
    h += "<table class=\"kt-bland-altman\"><thead><tr><th>axis</th><th>bias (m)</th><th>lower LoA (m)</th>"
         "<th>upper LoA (m)</th><th>outside (%)</th></tr></thead><tbody>\n";
    for (int a = 0; a < 3; ++a)
      if (const auto& b = vm.bland_altman[a])
        h += fmt::format("<tr><td>{}</td><td>{:+.4f}</td><td>{:+.4f}</td><td>{:+.4f}</td><td>{}</td></tr>\n",
                         static_cast<char>('x' + a), b->bias_m, b->loa_lower_m, b->loa_upper_m,
                         b->outside_pct ? fixed(*b->outside_pct, 1) : "–");
    h += "</tbody></table>\n";
  }
  return h;
}

/// The figure inline, its caption, and a link to its SVG file when one is written.
std::string figure_html(const Figure& f, bool linked) {
  const std::string link =
      linked ? fmt::format(" <a href=\"{0}.svg\">{0}.svg</a>", escape(f.file_stem)) : std::string();
  return fmt::format("<figure class=\"{}\" data-file=\"{}.svg\">\n{}<figcaption>{}{}</figcaption>\n</figure>\n",
                     f.wide ? "wide" : "", escape(f.file_stem), f.svg, escape(f.caption), link);
}

std::string figures_html(const std::vector<Figure>& figs, bool linked) {
  std::string h = "<div class=\"figures\">\n";
  for (const auto& f : figs) h += figure_html(f, linked);
  return h + "</div>\n";
}

std::string viewer_html(std::size_t k, bool with_video) {
  std::string legend = fmt::format("<span class=\"legend-key\" style=\"background:{}\"></span>IMU path", colour::imu);
  if (with_video)
    legend += fmt::format("<span class=\"legend-key dashed\" style=\"color:{}\"></span>video", colour::video);
  legend += fmt::format(
      "<span class=\"legend-key\" style=\"background:{}\"></span>x"
      "<span class=\"legend-key\" style=\"background:{}\"></span>y"
      "<span class=\"legend-key\" style=\"background:{}\"></span>z: the sensor's axes (grey box: the sensor)",
      colour::axis_x, colour::axis_y, colour::axis_z);
  return fmt::format(
      "<div class=\"kt-viewer\" data-kick=\"{0}\">\n<canvas aria-label=\"interactive 3D view of kick {1}\"></canvas>\n"
      "<div class=\"kt-controls\"><button class=\"kt-play\" type=\"button\">▶ play</button>"
      "<label>speed <select class=\"kt-rate\"><option value=\"0.1\">×0.1</option><option value=\"0.25\" selected>×0.25</option>"
      "<option value=\"1\">×1</option></select></label>"
      "<input type=\"range\" min=\"0\" max=\"1\" step=\"1\" value=\"0\" aria-label=\"time\">"
      "<span class=\"kt-views\">view <button type=\"button\" data-view=\"3d\">3D</button>"
      "<button type=\"button\" data-view=\"side\">side</button><button type=\"button\" data-view=\"top\">top</button>"
      "</span></div>\n"
      "<div class=\"kt-controls\"><span class=\"kt-readout\"></span></div>\n"
      "<div class=\"kt-controls note\">Drag to rotate; Ctrl + wheel (or click, then wheel) to zoom; slider or play to move "
      "the foot in time. {2}</div>\n</div>\n",
      k, k + 1, legend);
}

}  // namespace

std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string kick_section_html(const io::AnalysisDir& a, std::size_t k, const std::vector<Figure>& figures,
                              const ValidationData* validation, bool linked) {
  const auto& m = a.kicks[k];
  std::string h = fmt::format(
      "<section id=\"kick{0}\" class=\"kt-kick\"><h2>Kick {0}: {1} <span class=\"u-kmh\">km/h</span><span "
      "class=\"u-mps\">m/s</span> peak, {2:.2f} m backswing</h2>\n",
      k + 1, speed_html(m.peak_speed_mps), m.backswing_height_m);
  h += fmt::format(
      "<p class=\"note\">at {} ({:.2f} s to {:.2f} s); path length {:.2f} m; peak speed at {:.3f} s at "
      "({:.2f}, {:.2f}, {:.2f}) m.</p>\n",
      time_html(a, m.start_s), m.start_s, m.end_s, m.path_length_m, m.peak_speed_time_s, m.peak_speed_position_m.x(),
      m.peak_speed_position_m.y(), m.peak_speed_position_m.z());
  if (k < a.plausibility.size() && !a.plausibility[k].flags.empty())
    h += "<p class=\"kt-flag-note\">This kick is flagged: see the warnings at the top of the page.</p>\n";
  h += viewer_html(k, validation && validation->samples.size() > 0);
  if (validation)
    if (const ValidationMetrics* vm = validation->for_kick(k))
      h += "<h3>Validation of this kick</h3>\n" + validation_table(*vm);
  h += figures_html(figures, linked);
  return h + "</section>\n";
}

std::string kick_detail_script(std::size_t number, const std::string& section_html, const std::string& view_json) {
  return fmt::format("window.ktKickDetail({}, {}, {});\n", number, script_safe(nlohmann::json(section_html).dump()),
                     script_safe(view_json));
}

std::string report_html(const PageContent& c, const ReportSettings& s) {
  const io::AnalysisDir& a = *c.analysis;
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += fmt::format("<title>{}</title>\n<style>\n{}</style>\n</head>\n", escape(s.title), assets::report_css());
  h += fmt::format("<body class=\"kmh{}\">\n", a.session.start_clock_s() ? " clock" : "");
  h += session_header_html(a, s, c.validation != nullptr);
  h += "<main>\n<section id=\"summary\"><h2>Session</h2>\n";
  h += warnings_html(a);
  if (a.kicks.empty()) {
    h += "<p>No kick was detected in this recording.</p>\n";
  } else {
    h += top_kicks_html(a);
    h += "<p class=\"note\">Click a kick to see its detail and to highlight it in the figures; click a column "
         "heading to sort. Heights are relative to the sensor's rest height just before each kick.</p>\n";
    h += kick_table_html(a);
  }
  std::vector<Figure> over_time, around_peak;
  for (const Figure& f : c.comparison)
    (f.file_stem == "kicks_speed" || f.file_stem == "kicks_height" ? around_peak : over_time).push_back(f);
  h += figures_html(over_time, s.write_svg_files);
  h += figure_html(c.session, s.write_svg_files);
  h += "</section>\n";
  if (!around_peak.empty()) {
    h +=
        "<section id=\"comparison\"><h2>Comparison of the kicks</h2>\n<p class=\"note\">The curves of all kicks "
        "on common axes, aligned at each kick's peak speed: median and 10–90 % band; the selected kick in black.</p>\n";
    h += figures_html(around_peak, s.write_svg_files) + "</section>\n";
  }
  if (c.validation) {
    h += "<section id=\"validation\"><h2>Validation against video</h2>\n";
    h += fmt::format("<p class=\"note\">From {}{}.</p>\n", escape((c.validation->dir / "validation.json").string()),
                     c.validation->samples.size() ? ", aligned samples: " + escape(c.validation->samples.source) : "");
    h += validation_table(c.validation->overall);
    h += validation_kicks_html(a, *c.validation);
    for (const auto& n : c.validation->notes) h += fmt::format("<p class=\"note\">{}</p>\n", escape(n));
    h += "</section>\n";
  }
  h += "<div id=\"kt-details\">\n";
  if (c.lazy_kicks && !a.kicks.empty())
    h += "<section id=\"kt-detail-hint\" class=\"note\"><h2>Kick detail</h2><p>Choose a kick in the table to see "
         "its 3D view and figures here (each is read from kicks/kick&lt;N&gt;.js beside this page).</p></section>\n";
  for (std::size_t k = 0; k < c.kick_figures.size(); ++k)
    h += kick_section_html(a, k, c.kick_figures[k], c.validation, s.write_svg_files);
  h += "</div>\n</main>\n";
  h += "<script type=\"application/json\" id=\"kt-data\">" + script_safe(c.view_data_json) + "</script>\n";
  h += "<script type=\"application/json\" id=\"kt-session\">" + script_safe(c.curves_json) + "</script>\n";
  h += fmt::format("<script>window.ktLazyKicks = {};</script>\n", c.lazy_kicks ? "true" : "false");
  h += "<script>\n" + script_safe(std::string(assets::viewer_js())) + "</script>\n";
  h += "<script>\n" + script_safe(std::string(assets::session_js())) + "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace kt::report
