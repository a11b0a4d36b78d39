// `kicktrack live SOURCE [--session FILE]`: kicks of a live sample stream, each
// reported as soon as the still phase closing it is confirmed: a line on
// standard output and a JSON line appended to the session file (docs/live.md).
// SOURCE: "-" (standard input), tcp://HOST:PORT, or a serial device path.
#include <fmt/format.h>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <thread>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/line_parser.hpp"
#include "kicktrack/stream/byte_source.hpp"
#include "kicktrack/stream/live_analyzer.hpp"
#include "kicktrack/stream/session_file.hpp"
#include "reader_options.hpp"

namespace kt::app {
namespace {

using Clock = std::chrono::steady_clock;
using stream::Interruption;
using stream::LiveEvent;

constexpr std::size_t kHeadLines = 64;        ///< content lines the format is learnt from
constexpr std::size_t kGarbageWarnings = 10;  ///< malformed lines warned about one by one
constexpr double kPoll_s = 0.02;              ///< longest wait for bytes before the clocks are checked

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

struct LiveOptions {
  std::string source;
  std::string session_file;
  std::string method = "smoothed";
  stream::SerialSettings serial;
  double no_data_timeout_s = 1.0;
  double reconnect_timeout_s = 10.0;
  bool quiet = false;
  io::ReadSettings read;
  stream::LiveSettings live;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// One live session: the stream's lines through the line parser into the analyzer, events out.
class Session {
 public:
  explicit Session(const LiveOptions& o) : o_(o), src_(o.source, o.serial) {
    if (!o.session_file.empty()) file_ = std::make_unique<stream::SessionFile>(o.session_file);
  }

  /// Runs until the stream ends, a signal, or the device is lost for good; returns why.
  std::string run() {
    last_data_ = Clock::now();
    for (;;) {
      if (g_stop_signal) {
        take_received();
        return finish(Interruption::Stopped, "signal");
      }
      const auto st = src_.read(buffer_, kPoll_s);
      if (st == stream::ByteSource::Status::Data) {
        last_data_ = Clock::now();
        silent_ = false;
        take_lines();
      } else if (st == stream::ByteSource::Status::Timeout) {
        if (!silent_ && analyzer_ && seconds_since(last_data_) > o_.no_data_timeout_s) {
          silent_ = true;
          emit(analyzer_->restart(Interruption::NoData));
        }
      } else {
        drop_partial_line();
        if (!src_.reopenable()) return finish(Interruption::EndOfStream, "end_of_stream");
        if (analyzer_) emit(analyzer_->restart(Interruption::Disconnected));
        if (!reconnect()) return finish(Interruption::Disconnected, "device_lost");
      }
    }
  }

 private:
  bool reconnect() {
    const Clock::time_point lost = Clock::now();
    double wait_s = 0.05;
    warn(fmt::format("{}: the stream was lost; reopening it (for up to {:g} s)", src_.spec(), o_.reconnect_timeout_s));
    while (seconds_since(lost) < o_.reconnect_timeout_s) {
      if (g_stop_signal) return true;  // the loop ends the session
      if (src_.reopen()) {
        warn(fmt::format("{}: reopened after {:.2f} s", src_.spec(), seconds_since(lost)));
        last_data_ = Clock::now();
        return true;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
      wait_s = std::min(1.0, 2.0 * wait_s);
    }
    return false;
  }

  /// On a stop signal: the bytes already received (in the socket, pipe or
  /// terminal, not yet read) are analysed before the session ends.
  void take_received() {
    for (std::size_t left = src_.pending(); left > 0;) {
      const std::size_t before = buffer_.size();
      if (src_.read(buffer_, 0.0) != stream::ByteSource::Status::Data) break;
      const std::size_t got = buffer_.size() - before;
      left = got >= left ? 0 : left - got;
      take_lines();
    }
  }

  void take_lines() {
    std::size_t start = 0;
    for (;;) {
      const std::size_t nl = buffer_.find('\n', start);
      if (nl == std::string::npos) break;
      std::string_view line(buffer_.data() + start, nl - start);
      while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      take_line(line);
      start = nl + 1;
    }
    buffer_.erase(0, start);
  }

  void take_line(std::string_view line) {
    ++line_no_;
    if (!parser_) {
      head_ += line;
      head_ += '\n';
      if (!line.empty() && ++head_lines_ >= kHeadLines) start_parser();
      return;
    }
    parse_line(line, line_no_);
  }

  /// The format from the head, then the head's data lines.
  void start_parser() {
    parser_.emplace(head_, src_.spec(), o_.read);
    analyzer_.emplace(parser_->format(), o_.live, src_.spec());
    for (const Warning& w : parser_->format().warnings) warn(w.message);
    std::size_t n = 0, p = 0;
    while (p < head_.size()) {
      const std::size_t e = head_.find('\n', p);
      if (++n >= parser_->first_data_line()) parse_line(std::string_view(head_).substr(p, e - p), n);
      p = e + 1;
    }
    head_.clear();
  }

  void parse_line(std::string_view line, std::size_t line_no) {
    io::LineSample s;
    try {
      if (!parser_->parse(line, line_no, s)) return;
    } catch (const InputError& e) {
      if (++garbage_ <= kGarbageWarnings)
        warn(fmt::format("{}; line skipped{}", e.what(), garbage_ == kGarbageWarnings ? " (no more warnings)" : ""));
      return;
    }
    arrivals_.push_back({s.t_s, last_data_});
    while (arrivals_.size() > 1 && arrivals_.front().first < s.t_s - 10.0) arrivals_.pop_front();
    if (!started_ && file_) {
      file_->write_start(src_.spec(), io::to_string(parser_->format().format), o_.method);
      started_ = true;
    }
    emit(analyzer_->push(s));
  }

  void drop_partial_line() {
    if (!buffer_.empty()) {
      ++garbage_;
      warn(fmt::format("{}: a partial line at the end of the stream; skipped", src_.spec()));
    }
    buffer_.clear();
  }

  /// Wall time since the sample at stream time t_s arrived.
  double latency_s(double t_s) const {
    for (const auto& [t, at] : arrivals_)
      if (t >= t_s - 1e-9) return seconds_since(at);
    return 0.0;
  }

  void emit(const std::vector<LiveEvent>& events) {
    for (const LiveEvent& e : events) {
      if (!o_.quiet) {
        std::printf("%s\n", stream::describe(e).c_str());
        std::fflush(stdout);
      }
      if (file_) file_->write_event(e, e.complete ? latency_s(e.confirmed_at_s) : 0.0);
    }
  }

  std::string finish(Interruption why, const std::string& reason) {
    if (!parser_ && !head_.empty()) {
      try {
        start_parser();
      } catch (const InputError& e) {
        warn(e.what());
      }
    }
    if (analyzer_) emit(analyzer_->restart(why));
    const stream::LiveStats stats = analyzer_ ? analyzer_->stats() : stream::LiveStats{};
    std::printf("session: %zu kick%s, %zu incomplete, %zu samples, %zu malformed line%s skipped (%s)\n", stats.kicks,
                stats.kicks == 1 ? "" : "s", stats.incomplete, stats.samples, garbage_, garbage_ == 1 ? "" : "s",
                reason.c_str());
    std::fflush(stdout);
    if (file_) file_->write_summary(stats, analyzer_ ? analyzer_->nominal_rate_hz() : 0.0, {garbage_, reason});
    return reason;
  }

  static void warn(const std::string& message) { std::fprintf(stderr, "kicktrack: warning: %s\n", message.c_str()); }

  const LiveOptions& o_;
  stream::ByteSource src_;
  std::unique_ptr<stream::SessionFile> file_;
  std::optional<io::LineParser> parser_;
  std::optional<stream::LiveAnalyzer> analyzer_;
  std::string buffer_, head_;
  std::size_t line_no_ = 0, head_lines_ = 0, garbage_ = 0;
  std::deque<std::pair<double, Clock::time_point>> arrivals_;
  Clock::time_point last_data_;
  bool silent_ = false, started_ = false;
};

void run(LiveOptions o) {
  o.live.analyze.method.method = parse_method(o.method);
  try {
    o.live.validate();
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  Session session(o);
  if (session.run() == "device_lost")
    throw InputError({o.source, {}, {}}, fmt::format("the stream was lost and could not be reopened within {:g} s; "
                                                     "the session ended (everything reported is in the session file)",
                                                     o.reconnect_timeout_s));
}

}  // namespace

void add_live_command(CLI::App& app) {
  auto o = std::make_shared<LiveOptions>();
  auto* cmd = app.add_subcommand("live", "report the kicks of a live sensor stream as they happen");
  cmd->add_option("source", o->source, "'-' (standard input), tcp://HOST:PORT, or a serial device (/dev/ttyUSB0)")
      ->required();
  cmd->add_option("--session", o->session_file, "append one JSON line per kick (and the summary) to this file");
  cmd->add_option("--baud", o->serial.baud, "serial device: baud rate")->capture_default_str();
  cmd->add_option("--framing", o->serial.framing, "serial device: data bits, parity (N/E/O), stop bits")
      ->capture_default_str();
  cmd->add_option("--no-data-timeout-s", o->no_data_timeout_s,
                  "no data for this long restarts the analysis (a motion in progress is reported incomplete)")
      ->check(positive_finite())
      ->capture_default_str();
  cmd->add_option("--reconnect-timeout-s", o->reconnect_timeout_s,
                  "a lost device or connection is reopened for this long, then live exits (status 1)")
      ->check(non_negative_finite())
      ->capture_default_str();
  cmd->add_option("--still-confirm-s", o->live.still_confirm_s,
                  "a kick is reported when the still phase after it has lasted this long")
      ->check(positive_finite())
      ->capture_default_str();
  cmd->add_option("--context-still-s", o->live.context_still_s,
                  "rest kept before a motion, the context the method aligns on")
      ->check(positive_finite())
      ->capture_default_str();
  cmd->add_option("--method", o->method, "reconstruction method")
      ->check(CLI::IsMember({"paper", "smoothed"}))
      ->capture_default_str();
  KickSettings& k = o->live.analyze.kicks;
  cmd->add_option("--kick-min-peak-speed-mps", k.min_peak_speed_mps, "as `analyze`")->capture_default_str();
  cmd->add_option("--kick-min-backswing-height-m", k.min_backswing_height_m, "as `analyze`")->capture_default_str();
  cmd->add_option("--kick-min-peak-to-mean-speed", k.min_peak_to_mean_speed, "as `analyze`")->capture_default_str();
  cmd->add_option("--kick-min-peak-over-next-motion", k.min_peak_over_next_motion, "as `analyze`")
      ->capture_default_str();
  cmd->add_option("--kick-lift-over-next-motion", k.kick_lift_over_next_motion, "as `analyze`")->capture_default_str();
  cmd->add_option("--smoothed-level-ground-sigma-m", o->live.analyze.method.smoothed.noise.level_ground_sigma_m,
                  "as `analyze`")
      ->capture_default_str();
  cmd->add_option("--smoothed-contact-height-m", o->live.analyze.method.smoothed.noise.zupt_contact_height_m,
                  "as `analyze`")
      ->check(non_negative_finite())
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", o->quiet, "no kick lines on standard output (the session file is still written)");
  add_reader_options(cmd, o->read);
  cmd->callback([o] { run(*o); });
}

}  // namespace kt::app
