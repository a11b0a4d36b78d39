#include "kicktrack/report/session_page.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <regex>

#include "kicktrack/kick/session_info.hpp"
#include "kicktrack/report/plain_words.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::escape;

double first_time(const io::AnalysisDir& a) { return a.trajectory.size() ? a.trajectory.t_s.front() : 0.0; }

std::string fixed(double v, int d) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, d) : std::string("–"); }

/// data-v for sorting: the number, or a very low one for a missing value.
std::string sort_key(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("-1e300"); }

/// "kick 12" in a text (already HTML-escaped) becomes a link to that kick.
std::string link_kicks(const std::string& escaped) {
  static const std::regex re(R"(\bkick (\d+)\b)");
  return std::regex_replace(escaped, re, R"(<a href="#kick$1" class="kt-open" data-kick="$1">kick $1</a>)");
}

const char* flag_text(const std::string& flag) {
  if (flag == "foot_speed_above_human_limit") return "speed beyond a human foot";
  if (flag == "sensor_moved") return "sensor moved on the foot";
  return nullptr;
}

/// The opening of a sortable table of kicks: its class and header cells.
std::string sortable_table_open(const char* css_class, const std::string& header_cells) {
  return fmt::format("<div class=\"kt-table-wrap\"><table class=\"{} kt-sortable\"><thead><tr>{}</tr></thead><tbody>\n",
                     css_class, header_cells);
}

/// A cell of a table of kicks: its sort value (data-v; none: the cell has no data-v) and its HTML.
struct Cell {
  std::optional<std::string> sort;
  std::string html;
};

/// A row of a table of kicks: the kick's number (a link that opens it), then the cells.
std::string kick_row(std::size_t number, bool flagged, const std::vector<Cell>& cells) {
  std::string h = fmt::format(
      "<tr data-kick=\"{0}\"{1}><td data-v=\"{0}\"><a href=\"#kick{0}\" class=\"kt-open\" data-kick=\"{0}\">{0}</a></td>",
      number, flagged ? " class=\"flagged\"" : "");
  for (const Cell& c : cells)
    h += c.sort ? "<td data-v=\"" + *c.sort + "\">" + c.html + "</td>" : "<td>" + c.html + "</td>";
  return h + "</tr>\n";
}

}  // namespace

std::string speed_html(double mps, int decimals_mps) {
  return fmt::format(R"(<span class="u-kmh">{}</span><span class="u-mps">{}</span>)",
                     fixed(mps * 3.6, decimals_mps - 1 > 0 ? decimals_mps - 1 : 0), fixed(mps, decimals_mps));
}

std::string time_html(const io::AnalysisDir& a, double t_s) {
  std::string h = fmt::format(R"(<span class="t-elapsed">{}</span>)", elapsed_text(t_s - first_time(a)));
  if (const auto c = a.session.start_clock_s())
    h += fmt::format(R"(<span class="t-clock">{}</span>)", clock_text(*c + t_s - first_time(a)));
  return h;
}

std::string session_header_html(const io::AnalysisDir& a, const ReportSettings& s, bool validated) {
  const double duration = a.trajectory.size() > 1 ? a.trajectory.t_s.back() - a.trajectory.t_s.front() : 0.0;
  std::vector<std::string> who;
  if (!a.session.player.empty()) who.push_back("<b>" + escape(a.session.player) + "</b>");
  if (!a.session.foot.empty()) who.push_back(escape(a.session.foot) + " foot");
  if (!a.session.session_date.empty()) who.push_back(escape(a.session.session_date));
  std::string line;
  for (const std::string& w : who) line += w + " · ";
  line += fmt::format("{} kick{} in {} · method {} · {:.0f} Hz · {}{}", a.kicks.size(), a.kicks.size() == 1 ? "" : "s",
                      elapsed_text(duration), escape(a.method), a.sample_rate_hz, escape(a.dir.filename().string()),
                      validated ? " · validated against video" : "");
  std::string h = fmt::format("<header><h1>{}</h1><p class=\"kt-meta\">{}</p>\n", escape(s.title), line);
  h += "<div class=\"kt-switches\" role=\"group\" aria-label=\"display\">"
       "<span>speed <button type=\"button\" data-units=\"kmh\" aria-pressed=\"true\">km/h</button>"
       "<button type=\"button\" data-units=\"mps\" aria-pressed=\"false\">m/s</button></span>";
  if (a.session.start_clock_s())
    h += "<span>time <button type=\"button\" data-time=\"clock\" aria-pressed=\"true\">clock</button>"
         "<button type=\"button\" data-time=\"elapsed\" aria-pressed=\"false\">m:ss</button></span>";
  h += "<button type=\"button\" class=\"kt-print\">print</button></div>\n</header>\n";
  return h;
}

std::string kick_table_html(const io::AnalysisDir& a) {
  std::string h = sortable_table_open(
      "kt-summary",
      "<th data-sort=\"num\" aria-sort=\"ascending\">kick</th><th data-sort=\"num\">time</th>"
      "<th data-sort=\"num\">peak speed (<span class=\"u-kmh\">km/h</span><span class=\"u-mps\">m/s</span>)</th>"
      "<th data-sort=\"num\">± (1σ)</th><th data-sort=\"num\">backswing height (m)</th>"
      "<th data-sort=\"num\">path (m)</th><th data-sort=\"num\">saturated samples</th><th data-sort=\"text\">check</th>");
  for (std::size_t k = 0; k < a.kicks.size(); ++k) {
    const KickMetrics& m = a.kicks[k];
    std::string flags;
    if (k < a.plausibility.size())
      for (const std::string& f : a.plausibility[k].flags) {
        const char* t = flag_text(f);
        flags += fmt::format("<span class=\"kt-flag\" title=\"{}\">{}</span>", escape(f), escape(t ? t : f.c_str()));
      }
    const double sigma = m.peak_speed_sigma_mps ? *m.peak_speed_sigma_mps : std::nan("");
    const std::string saturated = std::to_string(m.saturated_samples);
    h += kick_row(k + 1, !flags.empty(),
                  {{sort_key(m.start_s), time_html(a, m.start_s)},
                   {sort_key(m.peak_speed_mps), speed_html(m.peak_speed_mps)},
                   {sort_key(sigma), std::isfinite(sigma) ? speed_html(sigma) : std::string("–")},
                   {sort_key(m.backswing_height_m), fixed(m.backswing_height_m, 3)},
                   {sort_key(m.path_length_m), fixed(m.path_length_m, 2)},
                   {saturated, saturated},
                   {flags, flags}});
  }
  h += "</tbody>";
  if (a.kicks.size() >= 2) {
    auto mean_sd = [&](auto get, int d, bool speed) {
      std::vector<double> v;
      for (const auto& m : a.kicks) v.push_back(get(m));
      const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
      return speed ? speed_html(mean) + " ± " + speed_html(sd) : fixed(mean, d) + " ± " + fixed(sd, d);
    };
    h += fmt::format(
        "<tfoot><tr class=\"kt-mean\"><th>mean ± SD</th><th></th><th>{}</th><th></th><th>{}</th><th>{}</th>"
        "<th></th><th></th></tr></tfoot>",
        mean_sd([](const KickMetrics& m) { return m.peak_speed_mps; }, 2, true),
        mean_sd([](const KickMetrics& m) { return m.backswing_height_m; }, 3, false),
        mean_sd([](const KickMetrics& m) { return m.path_length_m; }, 2, false));
  }
  h += "</table></div>\n";
  return h;
}

std::string top_kicks_html(const io::AnalysisDir& a, std::size_t count) {
  if (a.kicks.size() < 2) return {};
  std::vector<std::size_t> by_speed(a.kicks.size()), by_height(a.kicks.size());
  std::iota(by_speed.begin(), by_speed.end(), 0);
  by_height = by_speed;
  auto plausible = [&](std::size_t k) { return k >= a.plausibility.size() || a.plausibility[k].flags.empty(); };
  std::stable_sort(by_speed.begin(), by_speed.end(),
                   [&](std::size_t i, std::size_t j) { return a.kicks[i].peak_speed_mps > a.kicks[j].peak_speed_mps; });
  std::stable_sort(by_height.begin(), by_height.end(), [&](std::size_t i, std::size_t j) {
    return a.kicks[i].backswing_height_m > a.kicks[j].backswing_height_m;
  });
  auto list = [&](const std::vector<std::size_t>& order, bool speed) {
    std::string h = "<ol>";
    std::size_t shown = 0;
    for (std::size_t k : order) {
      if (shown == count) break;
      if (!plausible(k)) continue;  // a flagged kick is no record
      ++shown;
      h += fmt::format("<li><a href=\"#kick{0}\" class=\"kt-open\" data-kick=\"{0}\">kick {0}</a> at {1}: {2}</li>",
                       k + 1, time_html(a, a.kicks[k].start_s),
                       speed ? speed_html(a.kicks[k].peak_speed_mps) +
                                   " <span class=\"u-kmh\">km/h</span><span "
                                   "class=\"u-mps\">m/s</span>"
                             : fixed(a.kicks[k].backswing_height_m, 3) + " m");
    }
    return h + "</ol>";
  };
  return "<div class=\"kt-top\"><div><h3>Fastest kicks</h3>" + list(by_speed, true) +
         "</div><div><h3>Highest backswings</h3>" + list(by_height, false) + "</div></div>\n";
}

std::string warnings_html(const io::AnalysisDir& a) {
  const std::vector<std::string> words = plain_warnings(a.warnings, a.kicks, first_time(a));
  if (words.empty()) return {};
  std::string h =
      fmt::format("<details class=\"kt-warnings\"{}><summary>{} warning{}</summary><ul class=\"warnings\">\n",
                  words.size() <= 8 ? " open" : "", words.size(), words.size() == 1 ? "" : "s");
  for (const std::string& w : words) h += "<li>" + link_kicks(escape(w)) + "</li>\n";
  return h + "</ul></details>\n";
}

std::string validation_kicks_html(const io::AnalysisDir& a, const ValidationData& v) {
  if (v.per_kick.empty()) return {};
  std::string h = sortable_table_open(
      "kt-validation-kicks",
      "<th data-sort=\"num\">kick</th><th data-sort=\"num\">peak speed IMU</th><th data-sort=\"num\">video</th>"
      "<th data-sort=\"num\">error (%)</th><th data-sort=\"num\">backswing IMU (m)</th><th data-sort=\"num\">video (m)</th>"
      "<th data-sort=\"num\">error (%)</th><th data-sort=\"num\">clock offset (s)</th><th data-sort=\"text\">check</th>");
  for (std::size_t i = 0; i < v.per_kick.size(); ++i) {
    const ValidationMetrics& m = v.per_kick[i];
    const std::size_t k = i < v.per_kick_index.size() ? v.per_kick_index[i] : i;
    auto num = [&](const char* key) { return m.number(key).value_or(std::nan("")); };
    const double ps_err = num("peak_speed_error_pct"), bh_err = num("backswing_height_error_pct");
    std::vector<std::string> checks = m.warnings;
    if (std::abs(ps_err) > 15.0 || std::abs(bh_err) > 25.0)
      checks.push_back("large difference from the video: check that the video shows this kick");
    if (k >= a.kicks.size()) checks.push_back("the analysis has no such kick");
    std::string check;
    for (const auto& c : checks) check += "<span class=\"kt-flag\">" + escape(c) + "</span> ";
    h += kick_row(k + 1, !checks.empty(),
                  {{sort_key(num("peak_speed_imu_mps")), speed_html(num("peak_speed_imu_mps"))},
                   {sort_key(num("peak_speed_video_mps")), speed_html(num("peak_speed_video_mps"))},
                   {sort_key(ps_err), fixed(ps_err, 1)},
                   {sort_key(num("backswing_height_imu_m")), fixed(num("backswing_height_imu_m"), 3)},
                   {sort_key(num("backswing_height_video_m")), fixed(num("backswing_height_video_m"), 3)},
                   {sort_key(bh_err), fixed(bh_err, 1)},
                   {sort_key(num("time_offset_s")), fixed(num("time_offset_s"), 3)},
                   {std::nullopt, check}});
  }
  return h + "</tbody></table></div>\n";
}

}  // namespace kt::report
