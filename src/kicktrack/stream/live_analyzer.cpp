#include "kicktrack/stream/live_analyzer.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "kicktrack/core/error.hpp"
#include "kicktrack/pipeline/segments.hpp"

namespace kt::stream {
namespace {

constexpr std::size_t kRateSteps = 64;  ///< time steps whose median gives the stream's rate

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void require_positive(double v, const char* name) {
  if (!(v > 0.0 && std::isfinite(v))) throw InputError({}, std::string(name) + " must be a positive time in s");
}

/// Samples at the end of `still` that are still (any StillKind but moving).
std::size_t tail_still_samples(const std::vector<std::uint8_t>& still) {
  std::size_t n = 0;
  while (n < still.size() && still[still.size() - 1 - n] != 0) ++n;
  return n;
}

}  // namespace

/// Duration (s) of the run of still samples that starts at `first` (a kick's end).
double LiveAnalyzer::still_run_s(const std::vector<std::uint8_t>& still, std::size_t first) const {
  std::size_t i = first;
  while (i < still.size() && still[i] != 0) ++i;
  return i > first ? window_.t_s[i - 1] - window_.t_s[first] + 1.0 / rate_hz_ : 0.0;
}

void LiveSettings::validate() const {
  analyze.validate();
  require_positive(still_confirm_s, "still_confirm_s");
  require_positive(analysis_interval_s, "analysis_interval_s");
  require_positive(context_still_s, "context_still_s");
  require_positive(max_window_s, "max_window_s");
  if (max_window_s <= context_still_s + still_confirm_s)
    throw InputError({}, "max_window_s must exceed context_still_s + still_confirm_s");
}

std::string to_string(Interruption why) {
  switch (why) {
    case Interruption::TimeGap:
      return "time_gap";
    case Interruption::NoData:
      return "no_data";
    case Interruption::Disconnected:
      return "disconnected";
    case Interruption::TooLong:
      return "too_long";
    case Interruption::Stopped:
      return "stopped";
    case Interruption::EndOfStream:
      return "end_of_stream";
  }
  return "stopped";
}

LiveAnalyzer::LiveAnalyzer(const io::StreamFormat& format, const LiveSettings& settings, std::string source)
    : format_(format), settings_(settings) {
  settings_.validate();
  // a kick report reads no per-sample attitude and no detector statistics: not built
  settings_.analyze.method.paper.attitude_per_sample = false;
  settings_.analyze.method.smoothed.attitude_per_sample = false;
  settings_.analyze.method.smoothed.still_test_per_sample = false;
  window_.source = std::move(source);
  window_.format = io::to_string(format.format);
  window_.accel_full_scale_mps2 = format.accel_full_scale_mps2;
  window_.gyro_full_scale_radps = format.gyro_full_scale_radps;
  window_.high_g_full_scale_mps2 = format.high_g_full_scale_mps2;
  window_.sample_timing = format.sample_timing;
  window_.sensor_delay_s = format.sensor_delay_s;
}

double LiveAnalyzer::gap_s() const {
  return std::max(settings_.analyze.max_gap_s, rate_hz_ > 0.0 ? kMinGapPeriods / rate_hz_ : 0.0);
}

void LiveAnalyzer::clear() {
  window_.t_s.clear();
  window_.accel_mps2.clear();
  window_.gyro_radps.clear();
  window_.high_g_accel_mps2.clear();
  in_motion_ = false;
  last_analysis_t_s_ = -1e300;
}

void LiveAnalyzer::drop_front(std::size_t n) {
  n = std::min(n, window_.size());
  auto cut = [n](auto& v) {
    if (!v.empty()) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
  };
  cut(window_.t_s);
  cut(window_.accel_mps2);
  cut(window_.gyro_radps);
  cut(window_.high_g_accel_mps2);
}

std::vector<LiveEvent> LiveAnalyzer::push(const io::LineSample& s) {
  std::vector<LiveEvent> events;
  ++stats_.samples;
  if (!window_.t_s.empty()) {
    const double step = s.t_s - window_.t_s.back();
    if (rate_hz_ > 0.0 && (step < 0.0 || step > gap_s())) events = restart(Interruption::TimeGap);
  }
  window_.t_s.push_back(s.t_s);
  window_.accel_mps2.push_back(s.accel_mps2);
  window_.gyro_radps.push_back(s.gyro_radps);
  if (s.has_high_g) window_.high_g_accel_mps2.push_back(s.high_g_accel_mps2);
  stats_.peak_window_samples = std::max(stats_.peak_window_samples, window_.size());
  if (rate_hz_ <= 0.0) {
    if (window_.size() <= kRateSteps) return events;
    std::vector<double> steps;
    for (std::size_t i = 1; i < window_.size(); ++i) steps.push_back(window_.t_s[i] - window_.t_s[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    const double median = steps[steps.size() / 2];
    if (!(median > 0.0)) return events;
    rate_hz_ = 1.0 / median;
  }
  const double span_s = window_.t_s.back() - window_.t_s.front();
  if (span_s > settings_.max_window_s) {
    for (LiveEvent& e : restart(Interruption::TooLong)) events.push_back(e);
    return events;
  }
  if (span_s >= settings_.still_confirm_s && s.t_s - last_analysis_t_s_ >= settings_.analysis_interval_s) {
    last_analysis_t_s_ = s.t_s;
    analyse_window(events, false);
  }
  return events;
}

std::vector<LiveEvent> LiveAnalyzer::restart(Interruption why) {
  std::vector<LiveEvent> events;
  if (window_.size() > 1 && rate_hz_ > 0.0) analyse_window(events, why != Interruption::TooLong);
  if (in_motion_) {
    LiveEvent e;
    e.complete = false;
    e.why = why;
    e.start_s = motion_start_s_;
    e.last_s = window_.t_s.back();
    e.confirmed_at_s = window_.t_s.back();
    events.push_back(e);
    ++stats_.incomplete;
  }
  if (!window_.t_s.empty()) ++stats_.restarts;
  clear();
  return events;
}

void LiveAnalyzer::analyse_window(std::vector<LiveEvent>& events, bool final) {
  ++stats_.analyses;
  const double cpu0 = thread_cpu_s();
  ImuRecording rec = window_;
  rec.nominal_rate_hz = rate_hz_;
  Analysis a;
  try {
    a = analyze(std::move(rec), settings_.analyze);
  } catch (const InputError&) {
    ++stats_.failed_analyses;  // too short or not yet plausible: wait for more samples
    stats_.analysis_cpu_s += thread_cpu_s() - cpu0;
    return;
  }
  stats_.analysis_cpu_s += thread_cpu_s() - cpu0;
  const double t_last = window_.t_s.back();
  std::size_t cut = 0;
  bool pending = false;  // a kick whose closing still phase is not confirmed yet
  for (std::size_t i = 0; i < a.kicks.size(); ++i) {
    const KickMetrics& k = a.kicks[i];
    if (k.end_s <= reported_end_s_) continue;
    if (!final && still_run_s(a.reconstruction.stationary, k.end_index) < settings_.still_confirm_s) {
      pending = true;
      continue;
    }
    LiveEvent e;
    e.number = ++stats_.kicks;
    e.kick = k;
    if (i < a.plausibility.size()) e.plausibility = a.plausibility[i];
    e.confirmed_at_s = std::min(t_last, k.end_s + settings_.still_confirm_s - 1.0 / rate_hz_);
    events.push_back(e);
    reported_end_s_ = k.end_s;
    cut = k.end_index;
  }
  trim(a, cut, pending);
}

void LiveAnalyzer::trim(const Analysis& a, std::size_t cut, bool pending) {
  const std::vector<std::uint8_t>& still = a.reconstruction.stationary;
  if (still.size() != window_.size()) return;  // segments left out: keep everything until the next restart
  const double dt = 1.0 / rate_hz_;
  const std::size_t rest = tail_still_samples(still);
  in_motion_ = false;
  if (rest == 0) {
    std::size_t j = still.size();
    while (j > 0 && still[j - 1] == 0) --j;  // first moving sample of the tail motion
    motion_start_s_ = window_.t_s[j];
    in_motion_ = window_.t_s.back() - motion_start_s_ >= settings_.analyze.kicks.min_motion_s;
  }
  if (still[0] == 0 && cut == 0) {
    // after a restart in motion: analysis starts at the first still phase long enough to align on
    // (the default method's initial still period)
    std::size_t run = 0;
    for (std::size_t i = 0; i < still.size(); ++i) {
      run = still[i] != 0 ? run + 1 : 0;
      if (static_cast<double>(run) * dt >= settings_.analyze.method.smoothed.min_initial_still_s) {
        cut = i + 1 - run;
        break;
      }
    }
  }
  if (!pending && static_cast<double>(rest) * dt >= settings_.still_confirm_s) {
    const auto keep = static_cast<std::size_t>(std::ceil(settings_.context_still_s / dt));
    cut = std::max(cut, window_.size() - std::min(rest, keep));
  }
  if (cut > 0) {
    drop_front(cut);
    last_analysis_t_s_ = -1e300;
  }
}

}  // namespace kt::stream
