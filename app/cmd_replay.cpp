// `kicktrack replay FILE --to tcp://HOST:PORT | --pty [--speed X]`: plays a
// recording as a live sensor would send it, at its own time stamps divided by
// --speed, for `kicktrack live`, tests and demos (docs/live.md). The lines go
// out as they are in the file (headers first, at once); each data line leaves
// when its time stamp (read by the same line parser as `live`) comes due.
//  --to tcp://HOST:PORT  listens there (PORT 0: any free port) and plays to
//                        the first client that connects.
//  --pty                 opens a pseudo-terminal and plays into it when a
//                        reader opens its slave side.
// The endpoint is printed on standard output first ("listening on
// tcp://127.0.0.1:PORT", "pty /dev/pts/N").
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <fmt/format.h>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <thread>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/line_parser.hpp"
#include "reader_options.hpp"

namespace kt::app {
namespace {

using Clock = std::chrono::steady_clock;

struct ReplayOptions {
  std::string input;
  std::string to;
  bool pty = false;
  double speed = 1.0;
  io::ReadSettings read;
};

constexpr std::size_t kHeadLines = 64;  ///< lines the line parser learns the format from

[[noreturn]] void fail_os(const std::string& what) { throw OutputError(what, std::strerror(errno)); }

/// Listens on tcp://HOST:PORT, prints where, waits for the first client; returns its socket.
int accept_tcp_client(const std::string& to) {
  const std::string hostport = to.substr(6);
  const std::size_t colon = hostport.rfind(':');
  if (!to.starts_with("tcp://") || colon == std::string::npos)
    throw UsageError("--to must be tcp://HOST:PORT, e.g. tcp://127.0.0.1:5555");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* res = nullptr;
  if (getaddrinfo(hostport.substr(0, colon).c_str(), hostport.substr(colon + 1).c_str(), &hints, &res) != 0 || !res)
    throw UsageError("--to: cannot resolve " + to);
  const int srv = socket(res->ai_family, res->ai_socktype | SOCK_CLOEXEC, res->ai_protocol);
  const int one = 1;
  setsockopt(srv, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (srv < 0 || bind(srv, res->ai_addr, res->ai_addrlen) != 0 || listen(srv, 1) != 0) {
    freeaddrinfo(res);
    fail_os(to);
  }
  freeaddrinfo(res);
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  getsockname(srv, reinterpret_cast<sockaddr*>(&addr), &len);
  char host[NI_MAXHOST], port[NI_MAXSERV];
  getnameinfo(reinterpret_cast<sockaddr*>(&addr), len, host, sizeof host, port, sizeof port,
              NI_NUMERICHOST | NI_NUMERICSERV);
  std::printf("listening on tcp://%s:%s\n", host, port);
  std::fflush(stdout);
  const int fd = accept4(srv, nullptr, nullptr, SOCK_CLOEXEC);
  ::close(srv);
  if (fd < 0) fail_os(to);
  return fd;
}

/// Opens a pseudo-terminal in raw mode, prints its slave path, waits until a reader opens it; returns the master.
int open_pty_reader() {
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) fail_os("pty");
  const std::string slave = ptsname(master);
  const int s = ::open(slave.c_str(), O_RDWR | O_NOCTTY);  // raw mode now, so a reader gets the bytes unchanged
  if (s < 0) fail_os(slave);
  termios tio{};
  tcgetattr(s, &tio);
  cfmakeraw(&tio);
  tcsetattr(s, TCSANOW, &tio);
  ::close(s);  // from now until a reader opens it, the master polls POLLHUP
  std::printf("pty %s\n", slave.c_str());
  std::fflush(stdout);
  for (;;) {
    pollfd p{master, POLLOUT, 0};
    poll(&p, 1, 50);
    if (!(p.revents & POLLHUP)) return master;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw OutputError("the replay's reader", std::string("it went away: ") + std::strerror(errno));
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

struct Line {
  std::string_view text;  ///< with its '\n'
  std::optional<double> t_s;
};

/// The file's lines with the time stamps of its data lines (the head is parsed as `live` parses it).
std::vector<Line> timed_lines(std::string_view text, const ReplayOptions& o) {
  std::vector<Line> lines;
  for (std::size_t p = 0; p < text.size();) {
    std::size_t e = text.find('\n', p);
    e = e == std::string_view::npos ? text.size() : e + 1;
    lines.push_back({text.substr(p, e - p), std::nullopt});
    p = e;
  }
  const std::size_t head_end = std::min(lines.size(), kHeadLines);
  const std::string_view head =
      lines.empty() ? text
                    : text.substr(0, lines[head_end - 1].text.data() + lines[head_end - 1].text.size() - text.data());
  io::LineParser parser(head, o.input, o.read);
  io::LineSample s;
  for (std::size_t i = parser.first_data_line() - 1; i < lines.size(); ++i) {
    std::string_view l = lines[i].text;
    while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.remove_suffix(1);
    try {
      if (parser.parse(l, i + 1, s)) lines[i].t_s = s.t_s;
    } catch (const InputError&) {
      // a malformed line is played as it is, with the line before it
    }
  }
  return lines;
}

/// A pty's master closed hangs up its reader and discards what the reader has not
/// read yet: waits until the terminal's input queue is empty, or has not
/// shrunk for kStalled (the reader stopped reading).
void wait_until_read(int master) {
  constexpr auto kStalled = std::chrono::seconds(5);
  const int s = ::open(ptsname(master), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (s >= 0) {
    int queued = 0, least = std::numeric_limits<int>::max();
    auto progress = Clock::now();
    while (ioctl(s, FIONREAD, &queued) == 0 && queued > 0 && Clock::now() - progress < kStalled) {
      if (queued < least) least = queued, progress = Clock::now();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::close(s);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the reader takes its last read
}

void play(int fd, const std::vector<Line>& lines, double speed, bool pty) {
  const Clock::time_point start = Clock::now();
  std::optional<double> t0;
  std::string batch;
  std::size_t sent = 0;
  for (std::size_t i = 0; i < lines.size();) {
    const Line& l = lines[i];
    if (l.t_s) {
      if (!t0) t0 = *l.t_s;
      const auto due =
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((*l.t_s - *t0) / speed));
      if (due > Clock::now()) {
        if (!batch.empty()) write_all(fd, batch.data(), batch.size());
        batch.clear();
        std::this_thread::sleep_until(due);
      }
    }
    batch.append(l.text);
    ++i;
    ++sent;
  }
  write_all(fd, batch.data(), batch.size());
  if (pty) wait_until_read(fd);
  std::printf("replayed %zu lines in %.2f s\n", sent, std::chrono::duration<double>(Clock::now() - start).count());
}

void run(const ReplayOptions& o) {
  if (o.pty == !o.to.empty()) throw UsageError("replay needs exactly one of --to tcp://HOST:PORT and --pty");
  const std::string text = io::read_input_file(o.input);
  const std::vector<Line> lines = timed_lines(text, o);
  const int fd = o.pty ? open_pty_reader() : accept_tcp_client(o.to);
  try {
    play(fd, lines, o.speed, o.pty);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (!o.pty) shutdown(fd, SHUT_WR);
  ::close(fd);
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand("replay", "play a recording as a live stream (TCP or a pty), for `kicktrack live`");
  cmd->add_option("input", o->input, "recording file (any format `analyze` reads)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--to", o->to, "listen on tcp://HOST:PORT (PORT 0: a free port) and play to the first client");
  cmd->add_flag("--pty", o->pty, "play into a new pseudo-terminal (its path is printed)");
  cmd->add_option("--speed", o->speed, "playback speed: 1 is real time, 10 ten times faster")
      ->check(positive_finite())
      ->capture_default_str();
  add_reader_options(cmd, o->read);
  cmd->callback([o] { run(*o); });
}

}  // namespace kt::app
