#pragma once
// `kicktrack report --in DIR1 DIR2 ...`: sessions side by side (docs/report.md
// "Several sessions"). OUT/report.html compares them (a table of each session's
// who/foot/date and the median, best and spread of its kicks; peak speed and
// backswing height against time and their distributions, one colour per
// session); OUT/<name>/ holds each session's own report (report.hpp), <name>
// the analysis folder's name (made unique with -2, -3, ...).
#include <filesystem>
#include <string>
#include <vector>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/figure.hpp"
#include "kicktrack/report/report.hpp"

namespace kt::report {

struct SessionsFiles {
  std::filesystem::path html;
  std::size_t html_bytes = 0;
  std::vector<std::filesystem::path> session_pages;  ///< OUT/<name>/report.html
};

/// Folder names for the sessions: each analysis folder's name, unique.
std::vector<std::string> session_names(const std::vector<io::AnalysisDir>& sessions);

/// The comparison page's figures (peak speed and backswing height: their spread per session, and over time).
std::vector<Figure> sessions_figures(const std::vector<io::AnalysisDir>& sessions,
                                     const std::vector<std::string>& names, const ReportSettings& s);

/// The comparison page (self-contained, with `figures` inline; links to <name>/report.html).
std::string sessions_html(const std::vector<io::AnalysisDir>& sessions, const std::vector<std::string>& names,
                          const std::vector<Figure>& figures, const ReportSettings& s);

/// Renders every session's report and the comparison page, then writes them
/// into `out` atomically. `progress` is called after each session. Throws
/// kt::InputError as render_report, or when there are fewer than two sessions.
SessionsFiles write_sessions_report(const std::vector<io::AnalysisDir>& sessions, const std::filesystem::path& out,
                                    const ReportSettings& s = {}, const ProgressFn& progress = {});

}  // namespace kt::report
