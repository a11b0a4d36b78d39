#pragma once
// What the commands print on the terminal: a progress bar on stderr (only when
// stderr is a terminal), warnings on stderr in plain language, results on stdout.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"

namespace kt::app {

/// A one-line progress bar redrawn in place on stderr. Draws nothing when
/// disabled or when stderr is not a terminal (isatty), so pipes and logs stay clean.
class Progress {
 public:
  Progress(bool enabled, double total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Sets the work done so far (of `total`) and what is happening now.
  void update(double done, const std::string& what);
  /// Adds `amount` to the work done.
  void advance(double amount, const std::string& what);
  /// Clears the bar (before printing other lines).
  void clear();

 private:
  void draw_locked();
  bool enabled_;
  double total_, done_ = 0.0;
  std::string what_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

/// Prints each distinct warning once to stderr as "warning: <prefix><plain text>"
/// (report/plain_words.hpp: naming the kick, from 1, whose time it falls in).
void print_warnings(const std::vector<Warning>& warnings, const std::vector<KickMetrics>& kicks, double t0_s,
                    const std::string& prefix = "");

}  // namespace kt::app
