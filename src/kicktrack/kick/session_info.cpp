#include "kicktrack/kick/session_info.hpp"

#include <cmath>
#include <cstdio>
#include <regex>

#include "kicktrack/core/require.hpp"

namespace kt {
namespace {

const std::regex& date_pattern() {
  // YYYY-MM-DD, optionally T or space HH:MM and :SS
  static const std::regex re(R"(^(\d{4})-(\d{2})-(\d{2})(?:[T ](\d{2}):(\d{2})(?::(\d{2}))?)?$)");
  return re;
}

}  // namespace

void SessionInfo::validate() const {
  constexpr std::string_view what = "session";
  require(foot.empty() || foot == "left" || foot == "right", what, "foot must be left or right");
  require(player.find_first_of("\n\r") == std::string::npos, what, "player must be one line");
  if (session_date.empty()) return;
  std::smatch m;
  require(std::regex_match(session_date, m, date_pattern()), what,
          "session_date must be YYYY-MM-DD or YYYY-MM-DDTHH:MM[:SS], got '" + session_date + "'");
  const int month = std::stoi(m[2]), day = std::stoi(m[3]);
  require(month >= 1 && month <= 12 && day >= 1 && day <= 31, what, "session_date has no such month or day");
  if (m[4].matched) {
    const int h = std::stoi(m[4]), min = std::stoi(m[5]), s = m[6].matched ? std::stoi(m[6]) : 0;
    require(h <= 23 && min <= 59 && s <= 59, what, "session_date has no such time of day");
  }
}

std::optional<double> SessionInfo::start_clock_s() const {
  std::smatch m;
  if (!std::regex_match(session_date, m, date_pattern()) || !m[4].matched) return std::nullopt;
  return 3600.0 * std::stoi(m[4]) + 60.0 * std::stoi(m[5]) + (m[6].matched ? std::stoi(m[6]) : 0);
}

std::string clock_text(double clock_s) {
  long s = std::lround(std::floor(clock_s));
  s = ((s % 86400) + 86400) % 86400;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

std::string elapsed_text(double t_s) {
  const long s = std::max(0L, std::lround(std::floor(t_s)));
  char buf[24];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace kt
