#pragma once
// Who recorded a session and when (analyze --player, --foot, --session-date;
// stored in kicks.json and shown in kicks.csv and the report).
#include <optional>
#include <string>

namespace kt {

struct SessionInfo {
  std::string player;  ///< free text; empty = not given
  std::string foot;    ///< "left", "right" or empty
  /// "YYYY-MM-DD" or "YYYY-MM-DDTHH:MM[:SS]" (local time of the recording's
  /// first sample); empty = not given.
  std::string session_date;

  void validate() const;  ///< throws kt::InputError naming the field

  /// Seconds after midnight of the first sample when session_date has a time of day.
  std::optional<double> start_clock_s() const;
};

/// "HH:MM:SS" of `clock_s` seconds after midnight (wraps at 24 h).
std::string clock_text(double clock_s);

/// "M:SS" (or "H:MM:SS" from one hour) of a time in seconds from the start.
std::string elapsed_text(double t_s);

}  // namespace kt
