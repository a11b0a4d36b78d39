// `kicktrack live` and `kicktrack replay` end to end: simulated kicks streamed
// over a pty, TCP and standard input give the kicks of `kicktrack analyze`;
// garbage lines, a time gap, a disconnection and SIGINT do what docs/live.md says.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>

#include <fcntl.h>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "stream_support.hpp"

extern char** environ;

namespace kt::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// A simulated session (several kicks, walking steps) written by `kicktrack simulate`.
fs::path simulated_session(const fs::path& dir, int seed) {
  const CliResult r = run_shell(cli() + " simulate --seed " + std::to_string(seed) + " --scenario session --out " +
                                (dir / "sim").string());
  EXPECT_EQ(r.status, 0) << r.out;
  return dir / "sim" / ("kick-" + std::to_string(seed));
}

std::vector<json> batch_kicks(const fs::path& recording, const fs::path& out) {
  const CliResult r = run_shell(cli() + " analyze -q " + recording.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.out;
  return json::parse(slurp(out / "kicks.json"))["kicks"].get<std::vector<json>>();
}

std::vector<json> session_lines(const fs::path& file, const std::string& event) {
  std::vector<json> lines;
  std::istringstream in(slurp(file));
  for (std::string l; std::getline(in, l);) {
    const json j = json::parse(l);
    if (j["event"] == event) lines.push_back(j);
  }
  return lines;
}

/// Relative tolerances of live vs batch (docs/live.md, bench_stream's table): 1 %, and 2 % for the
/// backswing height, whose reference (the rest height before the kick) the window sees from a shorter rest.
const std::vector<std::pair<const char*, double>> kMetricTolerances = {
    {"peak_speed_mps", 0.01}, {"backswing_height_m", 0.02}, {"path_length_m", 0.01}, {"duration_s", 0.01}};

/// Every batch kick has a live kick within kMetricTolerances (times: 1 % of the duration).
void expect_same_kicks(const std::vector<json>& live, const std::vector<json>& batch) {
  ASSERT_EQ(live.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const double d = batch[i]["duration_s"].get<double>();
    for (const auto& [m, tolerance] : kMetricTolerances)
      EXPECT_NEAR(live[i][m].get<double>(), batch[i][m].get<double>(), tolerance * batch[i][m].get<double>())
          << "kick " << i + 1 << " " << m;
    for (const char* m : {"start_s", "end_s", "peak_speed_time_s", "backswing_top_time_s"})
      EXPECT_NEAR(live[i][m].get<double>(), batch[i][m].get<double>(), 0.01 * d) << "kick " << i + 1 << " " << m;
  }
}

/// `kicktrack replay` in the background; its first line (the endpoint) is returned.
struct Replay {
  FILE* pipe = nullptr;
  std::string endpoint;
  explicit Replay(const std::string& args) {
    pipe = popen((cli() + " replay " + args).c_str(), "r");
    char line[512] = {};
    if (pipe && std::fgets(line, sizeof line, pipe)) endpoint = line;
    while (!endpoint.empty() && endpoint.back() == '\n') endpoint.pop_back();
  }
  int finish() {
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) {
    }
    return pclose(pipe);
  }
};

TEST(LiveCli, ReplayOverTcpAtTenTimesGivesTheKicksOfAnalyze) {
  const fs::path dir = fresh_dir("tcp");
  const fs::path rec = simulated_session(dir, 11) / "recording.xio.csv";
  const auto batch = batch_kicks(rec, dir / "batch");
  Replay replay(rec.string() + " --to tcp://127.0.0.1:0 --speed 10");
  ASSERT_TRUE(replay.endpoint.starts_with("listening on tcp://127.0.0.1:")) << replay.endpoint;
  const std::string url = replay.endpoint.substr(std::string("listening on ").size());
  const CliResult r =
      run_shell(cli() + " live " + url + " --session " + (dir / "s.jsonl").string() + " --reconnect-timeout-s 0.3");
  EXPECT_EQ(replay.finish(), 0);
  EXPECT_EQ(r.status, 1) << r.out;  // the replay ended: the connection is gone for good
  EXPECT_NE(r.out.find("could not be reopened within 0.3 s"), std::string::npos) << r.out;
  expect_same_kicks(session_lines(dir / "s.jsonl", "kick"), batch);
  const auto summary = session_lines(dir / "s.jsonl", "summary");
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["kicks"], batch.size());
  EXPECT_EQ(summary[0]["garbage_lines"], 0);
  EXPECT_EQ(summary[0]["reason"], "device_lost");
}

TEST(LiveCli, ReplayOverAPtyAtTenTimesGivesTheKicksOfAnalyze) {
  const fs::path dir = fresh_dir("pty");
  const fs::path rec = simulated_session(dir, 12) / "recording.hex.txt";
  const auto batch = batch_kicks(rec, dir / "batch");
  Replay replay(rec.string() + " --pty --speed 10");
  ASSERT_TRUE(replay.endpoint.starts_with("pty /dev/")) << replay.endpoint;
  const CliResult r = run_shell(cli() + " live " + replay.endpoint.substr(4) + " --baud 921600 --session " +
                                (dir / "s.jsonl").string() + " --reconnect-timeout-s 0.3");
  EXPECT_EQ(replay.finish(), 0);
  EXPECT_EQ(r.status, 1) << r.out;
  expect_same_kicks(session_lines(dir / "s.jsonl", "kick"), batch);
}

/// The recording's lines, with `insert` put before the lines of the given numbers (1-based).
std::string with_lines(const std::string& text, const std::map<std::size_t, std::string>& insert) {
  std::istringstream in(text);
  std::string out;
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) {
    if (auto it = insert.find(++n); it != insert.end()) out += it->second + "\n";
    out += l + "\n";
  }
  return out;
}

TEST(LiveCli, GarbageLinesAreSkippedCountedAndWarned) {
  const fs::path dir = fresh_dir("garbage");
  const fs::path rec = simulated_session(dir, 13) / "recording.xio.csv";
  const auto batch = batch_kicks(rec, dir / "batch");
  // in the first rest, and where the foot moves: the line lost mid-kick is one sample of many
  std::ofstream(dir / "bad.csv") << with_lines(
      slurp(rec), {{150, "garbage"}, {400, "0.5,1,2"}, {900, "\x01\x02\xff binary"}, {1200, "4.5,1,2,3,4,5,6,7,8,9"}});
  const CliResult r =
      run_shell(cli() + " live - --session " + (dir / "s.jsonl").string() + " < " + (dir / "bad.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4 malformed lines skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-:150: "), std::string::npos) << r.out;  // each warning names its line
  EXPECT_NE(r.out.find("-:401: "), std::string::npos) << r.out;
  EXPECT_EQ(session_lines(dir / "s.jsonl", "summary")[0]["garbage_lines"], 4);
  expect_same_kicks(session_lines(dir / "s.jsonl", "kick"), batch);
}

TEST(LiveCli, ATwoSecondGapMidKickReportsItIncomplete) {
  const fs::path dir = fresh_dir("gap");
  const fs::path rec = simulated_session(dir, 14) / "recording.xio.csv";
  const auto batch = batch_kicks(rec, dir / "batch");
  ASSERT_GE(batch.size(), 2u);
  const double cut_s = batch[1]["peak_speed_time_s"].get<double>();
  std::istringstream in(slurp(rec));
  std::string shifted, l;
  std::getline(in, l);
  shifted = l + "\n";
  while (std::getline(in, l)) {
    const double t = std::stod(l.substr(0, l.find(',')));
    shifted += (t >= cut_s ? fmt::format("{:.6f}", t + 2.0) + l.substr(l.find(',')) : l) + "\n";
  }
  std::ofstream(dir / "gap.csv") << shifted;
  // the kicks the batch analysis finds without the gap, less the cut one, later ones 2 s later
  std::vector<json> expected;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (i == 1) continue;
    json k = batch[i];
    if (i > 1)
      for (const char* m : {"start_s", "end_s", "peak_speed_time_s", "backswing_top_time_s"})
        k[m] = k[m].get<double>() + 2.0;
    expected.push_back(k);
  }
  const CliResult r =
      run_shell(cli() + " live - --session " + (dir / "s.jsonl").string() + " < " + (dir / "gap.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto incomplete = session_lines(dir / "s.jsonl", "incomplete");
  ASSERT_EQ(incomplete.size(), 1u) << r.out;
  EXPECT_EQ(incomplete[0]["reason"], "time_gap");
  EXPECT_LT(incomplete[0]["start_s"].get<double>(), cut_s);
  expect_same_kicks(session_lines(dir / "s.jsonl", "kick"), expected);
}

/// A one-client-at-a-time TCP server on a free loopback port, playing what the test tells it.
struct TestServer {
  int listener = -1;
  int port = 0;
  TestServer() {
    listener = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);  // not inherited by the live process
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a);
    listen(listener, 4);
    socklen_t len = sizeof a;
    getsockname(listener, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~TestServer() {
    if (listener >= 0) ::close(listener);
  }
  int accept_one() const { return ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC); }
  static void send_all(int fd, const std::string& s) {
    for (std::size_t done = 0; done < s.size();) {
      const ssize_t n = ::send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }
  std::string url() const { return "tcp://127.0.0.1:" + std::to_string(port); }
};

/// The text up to (not including) the first data line whose time is at or after t_s, and the rest.
std::pair<std::string, std::string> split_at_time(const std::string& xio, double t_s) {
  std::size_t p = xio.find('\n') + 1;
  while (p < xio.size() && std::stod(xio.substr(p, xio.find(',', p) - p)) < t_s) p = xio.find('\n', p) + 1;
  return {xio.substr(0, p), xio.substr(p)};
}

TEST(LiveCli, ADisconnectionMidKickIsReconnectedAndTheKickReportedIncomplete) {
  const fs::path dir = fresh_dir("reconnect");
  const fs::path rec = simulated_session(dir, 15) / "recording.xio.csv";
  const auto batch = batch_kicks(rec, dir / "batch");
  ASSERT_GE(batch.size(), 3u);
  const auto [first, rest] = split_at_time(slurp(rec), batch[1]["peak_speed_time_s"].get<double>());
  TestServer server;
  std::thread feeder([&, first = first, rest = rest] {
    int c = server.accept_one();
    TestServer::send_all(c, first);
    ::close(c);               // the sensor vanishes mid-kick ...
    c = server.accept_one();  // ... and comes back: the stream goes on where it was
    TestServer::send_all(c, rest);
    ::close(c);
    ::close(server.listener);  // gone for good
    server.listener = -1;
  });
  const CliResult r = run_shell(cli() + " live " + server.url() + " --session " + (dir / "s.jsonl").string() +
                                " --reconnect-timeout-s 0.5");
  feeder.join();
  EXPECT_EQ(r.status, 1) << r.out;  // after the second close nobody accepts: lost for good
  EXPECT_NE(r.out.find("reopened after"), std::string::npos) << r.out;
  const auto incomplete = session_lines(dir / "s.jsonl", "incomplete");
  ASSERT_EQ(incomplete.size(), 1u) << r.out;
  EXPECT_EQ(incomplete[0]["reason"], "disconnected");
  auto expected = batch;
  expected.erase(expected.begin() + 1);  // the kick cut by the disconnection
  auto live = session_lines(dir / "s.jsonl", "kick");
  expect_same_kicks(live, expected);
}

pid_t spawn_live(const std::vector<std::string>& args, const fs::path& output) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<std::string> all{cli(), "live"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

TEST(LiveCli, SigintMidKickPrintsTheSummaryAndKeepsEverythingReported) {
  const fs::path dir = fresh_dir("sigint");
  const fs::path rec = simulated_session(dir, 16) / "recording.xio.csv";
  const auto batch = batch_kicks(rec, dir / "batch");
  ASSERT_GE(batch.size(), 2u);
  const auto [first, rest] = split_at_time(slurp(rec), batch[1]["peak_speed_time_s"].get<double>());
  TestServer server;
  std::atomic<bool> signalled = false;
  std::thread feeder([&, first = first] {
    const int c = server.accept_one();
    TestServer::send_all(c, first);  // then silence, the connection open until the signal: the foot in the air
    const auto cap = std::chrono::steady_clock::now() + std::chrono::seconds(90);
    while (!signalled && std::chrono::steady_clock::now() < cap)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::close(c);
  });
  const fs::path session = dir / "s.jsonl";
  const pid_t pid = spawn_live({server.url(), "--session", session.string(), "--no-data-timeout-s", "30"}, dir / "out");
  // the first kick reported (a bound for a slow build, not a timing test), then the signal
  // with the rest of the burst received and not all read: live takes it before it stops
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(session) || session_lines(session, "kick").empty()))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  signalled = true;
  feeder.join();
  const std::string out = slurp(dir / "out");
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_NE(out.find("session: 1 kick, 1 incomplete"), std::string::npos) << out;
  EXPECT_NE(out.find("incomplete (stopped)"), std::string::npos) << out;
  expect_same_kicks(session_lines(session, "kick"), {batch[0]});
  EXPECT_EQ(session_lines(session, "incomplete").size(), 1u);
  ASSERT_EQ(session_lines(session, "summary").size(), 1u);
  EXPECT_EQ(session_lines(session, "summary")[0]["reason"], "signal");
}

}  // namespace
}  // namespace kt::test
