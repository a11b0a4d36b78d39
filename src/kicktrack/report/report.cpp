#include "kicktrack/report/report.hpp"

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
#include "kicktrack/report/view_data.hpp"

namespace kt::report {
namespace fs = std::filesystem;
namespace {

void write_text(const fs::path& file, const std::string& text) {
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
}

}  // namespace

void ReportSettings::validate() const {
  constexpr std::string_view what = "report settings";
  require(figure_width_px >= 200.0 && figure_width_px <= 4000.0, what, "figure_width_px must be in [200, 4000]");
  require(figure_height_px >= 150.0 && figure_height_px <= 4000.0, what, "figure_height_px must be in [150, 4000]");
  require(triads_per_kick >= 0 && triads_per_kick <= 100, what, "triads_per_kick must be in [0, 100]");
  require(margin_s >= 0.0 && margin_s <= 10.0, what, "margin_s must be in [0, 10] s");
  require(view_max_points >= 10 && view_max_points <= 100000, what, "view_max_points must be in [10, 100000]");
}

RenderedReport render_report(const io::AnalysisDir& analysis, const ValidationData* validation_in,
                             const ReportSettings& settings) {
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
  for (std::size_t k = 0; k < analysis.kicks.size(); ++k)
    page.kick_figures.push_back(kick_figures(analysis, k, v, settings));
  if (analysis.kicks.size() >= 2) page.comparison = comparison_figures(analysis, settings);
  page.view_data_json = view_data_json(analysis, v, settings);

  RenderedReport r;
  if (settings.write_svg_files) {
    auto put = [&](const Figure& f) { r.files.push_back({f.file_stem + ".svg", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + f.svg}); };
    put(page.session);
    for (const auto& f : page.comparison) put(f);
    for (const auto& list : page.kick_figures)
      for (const auto& f : list) put(f);
  }
  r.files.push_back({"report.html", report_html(page, settings)});
  if (v) r.notes = v->notes;
  return r;
}

ReportFiles write_report(const io::AnalysisDir& analysis, const ValidationData* validation, const fs::path& out,
                         const ReportSettings& settings) {
  const RenderedReport r = render_report(analysis, validation, settings);  // nothing written yet
  io::AtomicOutputDir staging(out);
  ReportFiles files;
  files.notes = r.notes;
  for (const auto& [name, text] : r.files) write_text(staging.file(name), text);
  staging.commit();
  remove_stale_figures(out, r);
  for (const auto& [name, text] : r.files) {
    if (name == "report.html") {
      files.html = out / name;
      files.html_bytes = text.size();
    } else {
      files.svgs.push_back(out / name);
    }
  }
  return files;
}

}  // namespace kt::report
