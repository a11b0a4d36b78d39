#pragma once
// Kicks of a sample stream, reported as soon as the still phase closing each
// one is confirmed (docs/live.md).
//
// The analyzer keeps a window of samples: the rest before the current motion
// (at most context_still_s of it), the motion, and the rest after it. Every
// analysis_interval_s of stream time it runs the batch analysis
// (pipeline/analyze.hpp: the same method, kick detection and metrics as
// `kicktrack analyze`) on the window. A kick whose closing still phase has
// lasted still_confirm_s is reported, once; the window then restarts at that
// still phase, which becomes the rest before the next motion. While the foot
// rests the window is cut to its last context_still_s. Memory is bounded by
// the longest motion: a window beyond max_window_s is dropped (the motion in
// it reported incomplete).
//
// A time step longer than the batch analysis's gap (AnalyzeSettings::max_gap_s
// and 5 sample periods, pipeline/segments.hpp) or going backwards, and the
// caller's restart() (no data for a while, a lost device), restart the window:
// a motion in progress is reported incomplete, and analysis starts again at
// the next still phase.
#include <cstddef>
#include <string>
#include <vector>

#include "kicktrack/io/line_parser.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/kick/plausibility.hpp"
#include "kicktrack/pipeline/analyze.hpp"

namespace kt::stream {

struct LiveSettings {
  AnalyzeSettings analyze;  ///< method, kick detection, plausibility: as `analyze`
  /// A kick is reported once the still phase after it has lasted this long (s).
  double still_confirm_s = 0.5;
  /// Stream time (s) between two analyses of the window.
  double analysis_interval_s = 0.05;
  /// Rest kept before a motion (s): the context the method aligns and levels on.
  double context_still_s = 1.0;
  /// A window longer than this (s) without a confirmed still phase is dropped.
  double max_window_s = 60.0;
  void validate() const;  ///< throws kt::InputError naming the field
};

/// Why a motion in progress ended without its closing still phase.
enum class Interruption { TimeGap, NoData, Disconnected, TooLong, Stopped, EndOfStream };
std::string to_string(
    Interruption why);  ///< "time_gap", "no_data", "disconnected", "too_long", "stopped", "end_of_stream"

struct LiveEvent {
  bool complete = true;    ///< a kick (true) or an interrupted motion (false)
  std::size_t number = 0;  ///< the kick's number from 1 (complete events)
  KickMetrics kick;        ///< complete events: the metrics, positions in the window's world frame
  KickPlausibility plausibility;
  Interruption why = Interruption::Stopped;  ///< incomplete events
  double start_s = 0.0, last_s = 0.0;        ///< incomplete events: the motion's first and last sample times
  double confirmed_at_s = 0.0;               ///< stream time of the sample that confirmed (or ended) it
};

struct LiveStats {
  std::size_t samples = 0, kicks = 0, incomplete = 0, analyses = 0, failed_analyses = 0, restarts = 0;
  std::size_t peak_window_samples = 0;
  double analysis_cpu_s = 0.0;  ///< thread CPU time spent in the window analyses
};

class LiveAnalyzer {
 public:
  LiveAnalyzer(const io::StreamFormat& format, const LiveSettings& settings, std::string source);

  /// Adds one sample; returns the events it confirms (usually none).
  std::vector<LiveEvent> push(const io::LineSample& sample);
  /// The stream stopped (no data, a lost device, the end, a signal): the
  /// window is analysed one last time and a motion in progress is reported
  /// incomplete; the next sample starts a new window.
  std::vector<LiveEvent> restart(Interruption why);

  const LiveStats& stats() const { return stats_; }
  double nominal_rate_hz() const { return rate_hz_; }

 private:
  /// Runs the batch analysis on the window; reports the kicks confirmed (all
  /// unreported ones when `final`); then trim().
  void analyse_window(std::vector<LiveEvent>& events, bool final);
  /// Drops the samples before `cut` (the closing still phase of the last kick
  /// reported), before the first still phase after a restart in motion, and
  /// all but context_still_s of a rest at the end (unless a kick is `pending`
  /// confirmation); sets in_motion_.
  void trim(const Analysis& a, std::size_t cut, bool pending);
  void drop_front(std::size_t n);
  double still_run_s(const std::vector<std::uint8_t>& still, std::size_t first) const;
  void clear();
  double gap_s() const;

  io::StreamFormat format_;
  LiveSettings settings_;
  ImuRecording window_;  ///< the samples kept (t_s, accel, gyro, high-g)
  double last_analysis_t_s_ = -1e300;
  double reported_end_s_ = -1e300;  ///< end_s of the last kick reported
  double rate_hz_ = 0.0;            ///< measured from the first samples
  double motion_start_s_ = 0.0;     ///< first moving sample after the last still one, from the last analysis
  bool in_motion_ = false;          ///< the last analysis ended in a motion of at least min_motion_s
  LiveStats stats_;
};

}  // namespace kt::stream
