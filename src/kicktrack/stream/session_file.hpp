#pragma once
// The session file of `kicktrack live --session FILE` (docs/live.md): one JSON
// object per line, appended and flushed to the disk (fdatasync) as each is
// written, so that everything reported survives a crash or a signal.
//   {"event":"start", "source", "format", "method"}
//   {"event":"kick", <the fields of a kicks.json kick>, "confirmed_at_s", "latency_s"}
//   {"event":"incomplete", "start_s", "last_s", "reason"}
//   {"event":"summary", "samples", "sample_rate_hz", "kicks", "incomplete", "garbage_lines", "restarts",
//    "peak_window_samples", "analysis_cpu_s", "reason"}
// Times are the stream's time stamps (s); latency_s is the wall time from the
// arrival of the sample that confirmed the kick to its report.
#include <string>

#include "kicktrack/stream/live_analyzer.hpp"

namespace kt::stream {

struct SessionSummary {
  std::size_t garbage_lines = 0;
  std::string reason;  ///< why the session ended: "end_of_stream", "signal", "device_lost"
};

class SessionFile {
 public:
  /// Opens `path` for appending (created when missing); throws kt::OutputError.
  explicit SessionFile(const std::string& path);
  ~SessionFile();
  SessionFile(const SessionFile&) = delete;
  SessionFile& operator=(const SessionFile&) = delete;

  void write_start(const std::string& source, const std::string& format, const std::string& method);
  void write_event(const LiveEvent& e, double latency_s);
  void write_summary(const LiveStats& stats, double rate_hz, const SessionSummary& summary);

 private:
  void write_line(const std::string& json);
  std::string path_;
  int fd_ = -1;
};

/// The one-line human form of an event (what `live` prints on standard output).
std::string describe(const LiveEvent& e);

}  // namespace kt::stream
