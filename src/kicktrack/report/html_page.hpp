#pragma once
// The report page: one self-contained HTML5 document (inline CSS, inline SVG
// figures, the 3D view's script and its data inline; no external reference),
// so it opens offline from the file system.
#include <string>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/figure.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::report {

struct PageContent {
  const io::AnalysisDir* analysis = nullptr;
  const ValidationData* validation = nullptr;  ///< may be null
  Figure session;
  std::vector<Figure> comparison;  ///< comparison_figures()
  /// Inline kicks: one list per kick. Empty when lazy_kicks (the details are in kicks/kick<N>.js).
  std::vector<std::vector<Figure>> kick_figures;
  std::string view_data_json;  ///< the inline kicks' 3D view data (view_data.hpp)
  std::string curves_json;     ///< session_curves_json()
  bool lazy_kicks = false;
};

std::string report_html(const PageContent& content, const ReportSettings& settings);

/// The detail of kick k (0-based): heading, 3D view, its validation, its figures.
std::string kick_section_html(const io::AnalysisDir& a, std::size_t k, const std::vector<Figure>& figures,
                              const ValidationData* validation, bool linked);

/// kicks/kick<N>.js: `ktKickDetail(N, "<section html>", {3D view data})`, loaded on demand by the page.
std::string kick_detail_script(std::size_t number, const std::string& section_html, const std::string& view_json);

/// Makes text safe inside a <script> element ("</" becomes "<\/").
std::string script_safe(const std::string& text);

}  // namespace kt::report
