#pragma once
// Warnings in the words a player or coach uses (the terminal and the report):
// what happened, which kick (numbered from 1), and what to do.
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"

namespace kt::report {

/// The kick (0-based) whose [start_s, end_s] holds time_s.
std::optional<std::size_t> kick_at(const std::vector<KickMetrics>& kicks, double time_s);

/// The warning in plain language. When its time falls inside a kick and its text
/// does not already name one, it starts with "kick N (at m:ss): " (m:ss from t0_s).
std::string plain_warning(const Warning& w, const std::vector<KickMetrics>& kicks = {}, double t0_s = 0.0);

/// Each distinct warning once, in plain language, in order.
std::vector<std::string> plain_warnings(const std::vector<Warning>& warnings,
                                        const std::vector<KickMetrics>& kicks = {}, double t0_s = 0.0);

}  // namespace kt::report
