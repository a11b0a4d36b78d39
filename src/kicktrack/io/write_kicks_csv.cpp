// kicks.csv: one row per kick for spreadsheets (README "Output files").
// Comma-separated, '.' decimals, UTF-8 without BOM, a header row whose names
// carry the unit; text fields quoted as RFC 4180 when they hold a comma,
// quote or line break. The kick number counts from 1 as everywhere else.
#include <fmt/format.h>

#include <cmath>

#include "kicktrack/io/write_results.hpp"

namespace kt::io {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number_or_empty(const std::optional<double>& v, int decimals) {
  return v && std::isfinite(*v) ? fmt::format("{:.{}f}", *v, decimals) : std::string();
}

std::string number(double v, int decimals) { return number_or_empty(v, decimals); }

}  // namespace

std::string kicks_csv(const AnalysisResult& r) {
  std::string out =
      "kick,start (s),start (mm:ss),clock time,peak speed (m/s),peak speed (km/h),peak speed sigma (m/s),"
      "peak speed at (s),backswing height (m),backswing height sigma (m),path length (m),duration (s),"
      "saturated samples,rest tilt change (deg),flags,player,foot,session date\n";
  const double t0 = r.recording && r.recording->size() ? r.recording->t_s.front() : 0.0;
  const std::optional<double> clock0 = r.session.start_clock_s();
  for (std::size_t i = 0; i < r.kicks.size(); ++i) {
    const KickMetrics& k = r.kicks[i];
    const KickPlausibility* p = i < r.plausibility.size() ? &r.plausibility[i] : nullptr;
    std::string flags;
    if (p)
      for (const std::string& f : p->flags) flags += (flags.empty() ? "" : ";") + f;
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", i + 1, number(k.start_s, 3),
                       elapsed_text(k.start_s - t0), clock0 ? clock_text(*clock0 + k.start_s - t0) : std::string(),
                       number(k.peak_speed_mps, 2), number(k.peak_speed_mps * 3.6, 1),
                       number_or_empty(k.peak_speed_sigma_mps, 2), number(k.peak_speed_time_s, 3),
                       number(k.backswing_height_m, 3), number_or_empty(k.backswing_height_sigma_m, 3),
                       number(k.path_length_m, 2), number(k.end_s - k.start_s, 2), k.saturated_samples,
                       p ? number_or_empty(p->rest_tilt_change_deg, 1) : std::string(), flags,
                       csv_field(r.session.player), r.session.foot, r.session.session_date);
  }
  return out;
}

}  // namespace kt::io
