// bench_stream [--seeds N] [--long-min M] [--latency-s S] [--json FILE]: the live pipeline measured.
//  1. agreement: simulated sessions (`session` scenario at 100 Hz, `fast-rate` at 400 Hz and
//     1 kHz) written as x-io CSV (no range) and, for `session`, as ICM-20649 hex (range from the
//     format), read back by the batch reader (analyze) and line by line
//     (live, io/line_parser.hpp); per metric the largest relative difference of live vs batch.
//  2. a long stream: sessions back to back for M minutes at 100 Hz and at 1 kHz through the
//     live analyzer: samples per CPU second, the largest window, the process's peak RSS.
//  3. latency: `kicktrack replay --speed 1` over TCP into `kicktrack live`; the wall time
//     from the arrival of the sample that confirms a kick to its report (session file).
#include <sys/resource.h>

#include <fmt/format.h>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "kicktrack/io/line_parser.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/stream/live_analyzer.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace kt;

double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

sim::SimulationSettings settings_for(const std::string& scenario, double rate_hz) {
  sim::SimulationSettings s = sim::scenario_settings(scenario);
  s.sensor.rate_hz = rate_hz;
  return s;
}

/// The live events of a text stream parsed line by line (head: the first 64 lines).
std::vector<stream::LiveEvent> live_events(const std::string& text, const std::string& source) {
  std::vector<std::string_view> lines;
  for (std::size_t p = 0; p < text.size();) {
    const std::size_t e = std::min(text.find('\n', p), text.size());
    lines.emplace_back(text.data() + p, e - p);
    p = e + 1;
  }
  std::string head;
  for (std::size_t i = 0; i < std::min<std::size_t>(64, lines.size()); ++i) head += std::string(lines[i]) + "\n";
  io::LineParser parser(head, source, {});
  stream::LiveAnalyzer live(parser.format(), stream::LiveSettings{}, source);
  std::vector<stream::LiveEvent> events;
  io::LineSample s;
  for (std::size_t i = parser.first_data_line() - 1; i < lines.size(); ++i)
    if (parser.parse(lines[i], i + 1, s))
      for (const auto& e : live.push(s)) events.push_back(e);
  for (const auto& e : live.restart(stream::Interruption::EndOfStream)) events.push_back(e);
  return events;
}

struct Agreement {
  std::string scenario, input;  ///< input: "x-io" (CSV, no range given) or "hex" (ICM-20649, range from the format)
  double rate_hz = 0;
  std::size_t recordings = 0, batch_kicks = 0, live_kicks = 0, matched = 0;
  double worst_speed = 0, worst_height = 0, worst_path = 0, worst_time_s = 0;
};

Agreement agreement(const std::string& scenario, const std::string& input, double rate_hz, int seeds,
                    const fs::path& dir) {
  Agreement a{scenario, input, rate_hz};
  for (int seed = 1; seed <= seeds; ++seed) {
    const ImuRecording sim_rec =
        sim::simulate(static_cast<std::uint64_t>(seed), settings_for(scenario, rate_hz)).recording;
    const bool hex = input == "hex";
    const fs::path file = dir / fmt::format("{}-{}-{}.{}", scenario, rate_hz, seed, hex ? "hex.txt" : "xio.csv");
    if (hex) io::write_icm20649_hex(sim_rec, file.string());
    else io::write_xio_csv(sim_rec, file.string());
    const Analysis batch = analyze(io::read_recording(file.string(), {}), AnalyzeSettings{});
    std::vector<KickMetrics> live;
    for (const auto& e : live_events(slurp(file), file.string()))
      if (e.complete) live.push_back(e.kick);
    ++a.recordings;
    a.batch_kicks += batch.kicks.size();
    a.live_kicks += live.size();
    for (const KickMetrics& b : batch.kicks)
      for (const KickMetrics& l : live) {
        if (std::abs(l.peak_speed_time_s - b.peak_speed_time_s) > 0.05) continue;
        ++a.matched;
        auto rel = [](double x, double y) { return std::abs(x - y) / std::abs(y); };
        a.worst_speed = std::max(a.worst_speed, rel(l.peak_speed_mps, b.peak_speed_mps));
        a.worst_height = std::max(a.worst_height, rel(l.backswing_height_m, b.backswing_height_m));
        a.worst_path = std::max(a.worst_path, rel(l.path_length_m, b.path_length_m));
        for (const double d :
             {l.start_s - b.start_s, l.end_s - b.end_s, l.backswing_top_time_s - b.backswing_top_time_s})
          a.worst_time_s = std::max(a.worst_time_s, std::abs(d));
      }
  }
  return a;
}

struct LongRun {
  double rate_hz = 0, minutes = 0, samples_per_cpu_s = 0, peak_rss_mb = 0;
  std::size_t samples = 0, kicks = 0, peak_window = 0;
};

LongRun long_stream(double rate_hz, double minutes) {
  LongRun r{rate_hz, minutes};
  std::vector<ImuRecording> pieces;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    pieces.push_back(sim::simulate(seed, settings_for("session", rate_hz)).recording);
  stream::LiveAnalyzer live(io::StreamFormat{}, stream::LiveSettings{}, "bench");
  double offset_s = 0.0;
  const double t0 = cpu_s();
  for (std::size_t k = 0; offset_s < minutes * 60.0; ++k) {
    const ImuRecording& rec = pieces[k % pieces.size()];
    io::LineSample s;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      s.t_s = rec.t_s[i] + offset_s;
      s.accel_mps2 = rec.accel_mps2[i];
      s.gyro_radps = rec.gyro_radps[i];
      r.kicks += live.push(s).size();
    }
    offset_s += rec.t_s.back() + 1.0 / rate_hz;
  }
  r.samples = live.stats().samples;
  r.samples_per_cpu_s = static_cast<double>(r.samples) / (cpu_s() - t0);
  r.peak_window = live.stats().peak_window_samples;
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

struct Latency {
  double rate_hz = 0;
  std::size_t kicks = 0;
  double median_s = 0, max_s = 0;
};

/// replay at real speed over TCP into live; the kicks' latency_s from the session file.
Latency latency(double rate_hz, const fs::path& dir) {
  Latency l{rate_hz};
  const ImuRecording rec = sim::simulate(3, settings_for("session", rate_hz)).recording;
  const fs::path file = dir / fmt::format("latency-{}.xio.csv", rate_hz), session = dir / "latency.jsonl";
  io::write_xio_csv(rec, file.string());
  fs::remove(session);
  FILE* replay =
      popen((std::string(KICKTRACK_CLI) + " replay " + file.string() + " --to tcp://127.0.0.1:0").c_str(), "r");
  char line[256] = {};
  if (!replay || !std::fgets(line, sizeof line, replay)) return l;
  std::string url(line);
  url = url.substr(url.find("tcp://"));
  url.erase(url.find_last_not_of("\n") + 1);
  const std::string cmd = std::string(KICKTRACK_CLI) + " live " + url + " -q --reconnect-timeout-s 0 --session " +
                          session.string() + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) < 0) return l;
  while (std::fgets(line, sizeof line, replay)) {
  }
  pclose(replay);
  std::vector<double> lat;
  std::istringstream in(slurp(session));
  for (std::string s; std::getline(in, s);) {
    const json j = json::parse(s);
    if (j["event"] == "kick") lat.push_back(j["latency_s"].get<double>());
  }
  std::sort(lat.begin(), lat.end());
  l.kicks = lat.size();
  if (!lat.empty()) {
    l.median_s = lat[lat.size() / 2];
    l.max_s = lat.back();
  }
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  double long_min = 30.0;
  bool with_latency = true;
  std::string json_path = "bench_stream.json";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::stoi(argv[i + 1]);
    if (a == "--long-min") long_min = std::stod(argv[i + 1]);
    if (a == "--latency") with_latency = std::string(argv[i + 1]) != "off";
    if (a == "--json") json_path = argv[i + 1];
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("kicktrack-bench-stream-{}", ::getpid());
  fs::create_directories(dir);
  json out;
  // long runs first: the process's peak RSS is then theirs
  std::printf("long stream through the live analyzer\n%8s %8s %10s %7s %14s %12s %10s\n", "rate_Hz", "minutes",
              "samples", "kicks", "samples/CPU_s", "max_window", "peak_MB");
  for (const double rate : {100.0, 1000.0}) {
    const LongRun r = long_stream(rate, rate > 500.0 ? long_min / 5.0 : long_min);
    std::printf("%8.0f %8.1f %10zu %7zu %14.0f %12zu %10.1f\n", r.rate_hz, r.minutes, r.samples, r.kicks,
                r.samples_per_cpu_s, r.peak_window, r.peak_rss_mb);
    out["long_stream"].push_back({{"rate_hz", r.rate_hz},
                                  {"minutes", r.minutes},
                                  {"samples", r.samples},
                                  {"kicks", r.kicks},
                                  {"samples_per_cpu_s", r.samples_per_cpu_s},
                                  {"peak_window_samples", r.peak_window},
                                  {"peak_rss_mb", r.peak_rss_mb}});
  }
  std::printf("\nlive vs batch (files through the readers)\n%10s %6s %7s %5s %6s %6s %7s %9s %9s %9s %9s\n", "scenario",
              "input", "rate_Hz", "recs", "batch", "live", "matched", "speed_%", "height_%", "path_%", "times_s");
  struct Row {
    const char* scenario;
    const char* input;
    double rate_hz;
  };
  for (const Row& row : {Row{"session", "x-io", 100.0}, Row{"session", "hex", 100.0}, Row{"fast-rate", "x-io", 400.0},
                         Row{"fast-rate", "x-io", 1000.0}}) {
    const Agreement a =
        agreement(row.scenario, row.input, row.rate_hz, row.rate_hz > 500.0 ? std::max(1, seeds / 3) : seeds, dir);
    std::printf("%10s %6s %7.0f %5zu %6zu %6zu %7zu %9.3f %9.3f %9.3f %9.3f\n", a.scenario.c_str(), a.input.c_str(),
                a.rate_hz, a.recordings, a.batch_kicks, a.live_kicks, a.matched, 100 * a.worst_speed,
                100 * a.worst_height, 100 * a.worst_path, a.worst_time_s);
    out["agreement"].push_back({{"scenario", a.scenario},
                                {"input", a.input},
                                {"rate_hz", a.rate_hz},
                                {"recordings", a.recordings},
                                {"batch_kicks", a.batch_kicks},
                                {"live_kicks", a.live_kicks},
                                {"matched", a.matched},
                                {"worst_peak_speed_rel", a.worst_speed},
                                {"worst_backswing_height_rel", a.worst_height},
                                {"worst_path_length_rel", a.worst_path},
                                {"worst_time_s", a.worst_time_s}});
  }
  if (with_latency) {
    std::printf("\nlatency: replay --speed 1 over TCP into live\n%8s %6s %10s %10s\n", "rate_Hz", "kicks", "median_s",
                "max_s");
    for (const double rate : {100.0, 1000.0}) {
      const Latency l = latency(rate, dir);
      std::printf("%8.0f %6zu %10.3f %10.3f\n", l.rate_hz, l.kicks, l.median_s, l.max_s);
      out["latency"].push_back(
          {{"rate_hz", l.rate_hz}, {"kicks", l.kicks}, {"median_s", l.median_s}, {"max_s", l.max_s}});
    }
  }
  std::ofstream(json_path) << out.dump(2) << "\n";
  std::printf("\nwrote %s\n", json_path.c_str());
  fs::remove_all(dir);
  return 0;
}
