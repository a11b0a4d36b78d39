#include "kicktrack/stream/session_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/write_results.hpp"

namespace kt::stream {

using json = nlohmann::ordered_json;

SessionFile::SessionFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError(path, std::string("cannot open the session file: ") + std::strerror(errno));
}

SessionFile::~SessionFile() {
  if (fd_ >= 0) ::close(fd_);
}

void SessionFile::write_line(const std::string& text) {
  const std::string line = text + "\n";
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError(path_, std::string("cannot write the session file: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (fdatasync(fd_) != 0 && errno != EINVAL)  // EINVAL: a pipe or terminal, nothing to sync
    throw OutputError(path_, std::string("cannot flush the session file: ") + std::strerror(errno));
}

void SessionFile::write_start(const std::string& source, const std::string& format, const std::string& method) {
  json j;
  j["event"] = "start";
  j["source"] = source;
  j["format"] = format;
  j["method"] = method;
  write_line(j.dump());
}

void SessionFile::write_event(const LiveEvent& e, double latency_s) {
  json j;
  if (e.complete) {
    j["event"] = "kick";
    const json kick = json::parse(io::kick_json_text(e.kick, e.number, &e.plausibility));
    for (const auto& [key, value] : kick.items()) j[key] = value;
    j["confirmed_at_s"] = e.confirmed_at_s;
    j["latency_s"] = latency_s;
  } else {
    j["event"] = "incomplete";
    j["start_s"] = e.start_s;
    j["last_s"] = e.last_s;
    j["reason"] = to_string(e.why);
  }
  write_line(j.dump());
}

void SessionFile::write_summary(const LiveStats& s, double rate_hz, const SessionSummary& summary) {
  json j;
  j["event"] = "summary";
  j["samples"] = s.samples;
  j["sample_rate_hz"] = rate_hz;
  j["kicks"] = s.kicks;
  j["incomplete"] = s.incomplete;
  j["garbage_lines"] = summary.garbage_lines;
  j["restarts"] = s.restarts;
  j["peak_window_samples"] = s.peak_window_samples;
  j["analysis_cpu_s"] = s.analysis_cpu_s;
  j["reason"] = summary.reason;
  write_line(j.dump());
}

std::string describe(const LiveEvent& e) {
  if (!e.complete) return fmt::format("motion {:.2f}-{:.2f} s incomplete ({})", e.start_s, e.last_s, to_string(e.why));
  const KickMetrics& k = e.kick;
  std::string flags;
  for (const std::string& f : e.plausibility.flags) flags += "  [" + f + "]";
  return fmt::format(
      "kick {}: {:.2f}-{:.2f} s  peak speed {:.2f} m/s at {:.2f} s  backswing height {:.3f} m  path {:.2f} m{}",
      e.number, k.start_s, k.end_s, k.peak_speed_mps, k.peak_speed_time_s, k.backswing_height_m, k.path_length_m,
      flags);
}

}  // namespace kt::stream
