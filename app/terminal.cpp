#include "terminal.hpp"

#include "kicktrack/report/plain_words.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace kt::app {

Progress::Progress(bool enabled, double total)
    : enabled_(enabled && isatty(fileno(stderr)) == 1),
      total_(total > 0.0 ? total : 1.0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { clear(); }

void Progress::update(double done, const std::string& what) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::clamp(done, 0.0, total_);
  what_ = what;
  draw_locked();
}

void Progress::advance(double amount, const std::string& what) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::clamp(done_ + amount, 0.0, total_);
  what_ = what;
  draw_locked();
}

void Progress::draw_locked() {
  constexpr int kWidth = 24;
  const double fraction = done_ / total_;
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string what = what_;
  if (what.size() > 44) what = "…" + what.substr(what.size() - 43);
  fmt::print(stderr, "\r\033[K[{}{}] {:3.0f}% {:.0f} s  {}", std::string(static_cast<std::size_t>(filled), '#'),
             std::string(static_cast<std::size_t>(kWidth - filled), '.'), 100.0 * fraction, elapsed_s, what);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::clear() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) {
    fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  drawn_ = false;
}

void print_warnings(const std::vector<Warning>& warnings, const std::vector<KickMetrics>& kicks, double t0_s,
                    const std::string& prefix) {
  for (const std::string& text : report::plain_warnings(warnings, kicks, t0_s))
    fmt::print(stderr, "warning: {}{}\n", prefix, text);
}

}  // namespace kt::app
