#pragma once
// The session parts of the report page (docs/report.md "Session"): the header
// with who/which foot/when and the unit and time switches, the sortable kick
// table, the top kicks, the warnings in plain language and the validation of
// every kick. Speeds are written in both km/h and m/s and times as m:ss and
// clock time, each in a span of class u-kmh / u-mps / t-elapsed / t-clock; the
// page's style sheet shows one of each pair (web/report.css, web/session.js).
#include <string>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::report {

/// <span class="u-kmh">…</span><span class="u-mps">…</span> of a speed (m/s in).
std::string speed_html(double mps, int decimals_mps = 2);
/// <span class="t-elapsed">m:ss</span> (and <span class="t-clock">HH:MM:SS</span> when the start time is known).
std::string time_html(const io::AnalysisDir& a, double t_s);

std::string session_header_html(const io::AnalysisDir& a, const ReportSettings& s, bool validated);
/// table.kt-summary: one row per kick (tr data-kick="N", N from 1), cells with data-v for sorting.
std::string kick_table_html(const io::AnalysisDir& a);
/// The fastest kicks and the highest backswings.
std::string top_kicks_html(const io::AnalysisDir& a, std::size_t count = 5);
/// The analysis's warnings in plain language, each kick number a link to it.
std::string warnings_html(const io::AnalysisDir& a);
/// One row per validated kick (IMU, video, error), with validate's warnings and
/// a mark where the error or the clock offset is large.
std::string validation_kicks_html(const io::AnalysisDir& a, const ValidationData& v);

}  // namespace kt::report
