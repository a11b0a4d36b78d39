#include "kicktrack/report/report.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <fstream>
#include <regex>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/io/atomic_dir.hpp"
#include "kicktrack/report/comparison_figures.hpp"
#include "kicktrack/report/html_page.hpp"
#include "kicktrack/report/kick_figures.hpp"
#include "kicktrack/report/overlay_frame.hpp"
#include "kicktrack/report/sessions_page.hpp"
#include "kicktrack/report/view_data.hpp"

namespace kt::report {
namespace fs = std::filesystem;
namespace {

void write_text(const fs::path& file, const std::string& text) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError({file.string(), {}, {}}, "cannot write the file");
  out << text;
  out.close();
  if (!out) throw InputError({file.string(), {}, {}}, "writing failed (disk full?)");
}

/// Figure files of an earlier report in `out` that this one did not write
/// (e.g. kick3_*.svg when the analysis now has two kicks): only names the
/// report itself gives (session_speed.svg, kicks_*.svg, kick<N>_*.svg).
void remove_stale_figures(const fs::path& out, const RenderedReport& r) {
  static const std::regex ours(R"(^(session_speed|kicks_[a-z0-9_]+|kick[0-9]+_[a-z0-9_]+)\.svg$)");
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(name, ours)) continue;
    const bool current = std::any_of(r.files.begin(), r.files.end(), [&](const auto& f) { return f.first == name; });
    if (!current) stale.push_back(e.path());
  }
  for (const auto& p : stale) fs::remove(p, ec);
  const bool lazy =
      std::any_of(r.files.begin(), r.files.end(), [](const auto& f) { return f.first.rfind("kicks/", 0) == 0; });
  if (!lazy && fs::is_directory(out / "kicks", ec)) fs::remove_all(out / "kicks", ec);  // an earlier, larger session's
}

}  // namespace

void ReportSettings::validate() const {
  constexpr std::string_view what = "report settings";
  require(figure_width_px >= 200.0 && figure_width_px <= 4000.0, what, "figure_width_px must be in [200, 4000]");
  require(figure_height_px >= 150.0 && figure_height_px <= 4000.0, what, "figure_height_px must be in [150, 4000]");
  require(triads_per_kick >= 0 && triads_per_kick <= 100, what, "triads_per_kick must be in [0, 100]");
  require(margin_s >= 0.0 && margin_s <= 10.0, what, "margin_s must be in [0, 10] s");
  require(view_max_points >= 10 && view_max_points <= 100000, what, "view_max_points must be in [10, 100000]");
  require(inline_kicks_max >= 0 && inline_kicks_max <= 100000, what, "inline_kicks_max must be in [0, 100000]");
}

RenderedReport render_report(const io::AnalysisDir& analysis, const ValidationData* validation_in,
                             const ReportSettings& settings, const ProgressFn& progress) {
  settings.validate();
  const auto& tr = analysis.trajectory;
  if (tr.size() < 2 || tr.p_world_m.size() != tr.size() || tr.v_world_mps.size() != tr.size())
    throw InputError({(analysis.dir / "trajectory.csv").string(), {}, {}},
                     "expected a trajectory of at least two samples to draw");
  // the overlays draw the video in the analysis frame (overlay_frame.hpp)
  std::optional<ValidationData> validation;
  if (validation_in) {
    validation = *validation_in;
    prepare_overlay(*validation, tr);
  }
  const ValidationData* v = validation ? &*validation : nullptr;

  PageContent page;
  page.analysis = &analysis;
  page.validation = v;
  page.session = session_figure(analysis, settings);
  page.session.wide = true;
  const std::size_t n = analysis.kicks.size();
  page.lazy_kicks = n > static_cast<std::size_t>(settings.inline_kicks_max);
  std::vector<KickCurves> curves;
  for (std::size_t k = 0; k < n; ++k) curves.push_back(kick_curves(analysis, k));
  page.comparison = comparison_figures(analysis, settings, curves);
  page.curves_json = session_curves_json(analysis, curves);
  page.view_data_json = view_data_json(analysis, v, settings, page.lazy_kicks ? 0 : n);

  RenderedReport r;
  auto put = [&](const Figure& f) {
    if (settings.write_svg_files)
      r.files.push_back({f.file_stem + ".svg", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + f.svg});
  };
  put(page.session);
  for (const auto& f : page.comparison) put(f);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<Figure> figs = kick_figures(analysis, k, v, settings);
    if (page.lazy_kicks) {
      r.files.push_back({fmt::format("kicks/kick{}.js", k + 1),
                         kick_detail_script(k + 1, kick_section_html(analysis, k, figs, v, false),
                                            kick_view_json(analysis, v, settings, k))});
    } else {
      for (const auto& f : figs) put(f);
      page.kick_figures.push_back(std::move(figs));
    }
    if (progress) progress(k + 1, n);
  }
  r.files.push_back({"report.html", report_html(page, settings)});
  if (v) r.notes = v->notes;
  return r;
}

ReportFiles write_report(const io::AnalysisDir& analysis, const ValidationData* validation, const fs::path& out,
                         const ReportSettings& settings, const ProgressFn& progress) {
  const RenderedReport r = render_report(analysis, validation, settings, progress);  // nothing written yet
  io::AtomicOutputDir staging(out);
  ReportFiles files;
  files.notes = r.notes;
  for (const auto& [name, text] : r.files) write_text(staging.file(name), text);
  staging.commit();
  remove_stale_figures(out, r);
  for (const auto& [name, text] : r.files) {
    files.total_bytes += text.size();
    if (name.rfind("kicks/", 0) == 0) {
      ++files.kick_scripts;
    } else if (name == "report.html") {
      files.html = out / name;
      files.html_bytes = text.size();
    } else {
      files.svgs.push_back(out / name);
    }
  }
  return files;
}

SessionsFiles write_sessions_report(const std::vector<io::AnalysisDir>& sessions, const fs::path& out,
                                    const ReportSettings& settings, const ProgressFn& progress) {
  if (sessions.size() < 2)
    throw InputError({out.string(), {}, {}}, "comparing sessions needs two or more analysis folders");
  const std::vector<std::string> names = session_names(sessions);
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    RenderedReport r = render_report(sessions[i], nullptr, settings);
    for (auto& [name, text] : r.files) files.push_back({names[i] + "/" + name, std::move(text)});
    if (progress) progress(i + 1, sessions.size());
  }
  const std::vector<Figure> figures = sessions_figures(sessions, names, settings);
  for (const Figure& f : figures)
    files.push_back({f.file_stem + ".svg", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + f.svg});
  files.push_back({"report.html", sessions_html(sessions, names, figures, settings)});
  io::AtomicOutputDir staging(out);
  for (const auto& [name, text] : files) write_text(staging.file(name), text);
  staging.commit();
  SessionsFiles result;
  result.html = out / "report.html";
  result.html_bytes = files.back().second.size();
  for (const auto& n : names) result.session_pages.push_back(out / n / "report.html");
  return result;
}

}  // namespace kt::report
