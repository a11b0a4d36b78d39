// Whole-program speed of `kicktrack analyze`: wall time, CPU time and peak
// memory (the child's ru_maxrss from wait4) on synthetic x-io CSV recordings
// (synthetic.hpp: a simulated session tiled to length) of 10 s to 10 hours at
// 100 Hz and 1 kHz, for each method; then the same 1 h at 1 kHz in each input
// format (x-io CSV, ICM-20649 hex, generic CSV: each reader), both methods;
// then several inputs in parallel.
// Prints a table and writes JSON. docs/speed.md has the results.
//
//   bench_speed_program [--quick] [--kicktrack PATH] [--work DIR] [--json FILE]
//                       [--methods paper,smoothed] [--rates 100,1000] [--min-length-s S] [--max-length-s S]
//                       [--no-readers] [--no-folder]
// Lengths 10 s, 1 min, 10 min, 1 h and 10 h within [--min-length-s, --max-length-s] (default max 1 h:
// the 10 h recording at 1 kHz is a 2.5 GB file and needs about 6 GB of memory).
// --quick: lengths up to 60 s and a small parallel run (a smoke test, ~10 s).
// The folder of several inputs is analyzed with -j 1, with all cores, and as one
// `kicktrack analyze` per file (the CPU time a batch saves over separate runs).
// Recordings are generated once into --work (default: next to this program)
// and reused; outputs are deleted after each run.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "synthetic.hpp"

namespace fs = std::filesystem;

namespace {

struct Options {
  bool quick = false;
  std::string kicktrack = KICKTRACK_CLI;
  fs::path work;
  std::string json = "speed_program.json";
  std::vector<std::string> methods = {"paper", "smoothed"};
  std::vector<double> rates_hz = {100.0, 1000.0};
  double min_length_s = 0.0;
  double max_length_s = 3600.0;
  bool readers = true;  ///< the other input formats' rows
  bool folder = true;   ///< the several-inputs rows
};

struct RunResult {
  double wall_s = 0.0, cpu_s = 0.0, user_s = 0.0, sys_s = 0.0;
  long max_rss_kb = 0;
  int status = 0;
};

/// Runs argv as a child, waits for it, and returns its wall time, CPU time and peak RSS.
RunResult run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::perror("execv");
    ::_exit(127);
  }
  int status = 0;
  struct rusage ru {};
  ::wait4(pid, &status, 0, &ru);
  const auto t1 = std::chrono::steady_clock::now();
  RunResult r;
  r.wall_s = std::chrono::duration<double>(t1 - t0).count();
  r.user_s = static_cast<double>(ru.ru_utime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec);
  r.sys_s = static_cast<double>(ru.ru_stime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_stime.tv_usec);
  r.cpu_s = r.user_s + r.sys_s;
  r.max_rss_kb = ru.ru_maxrss;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// `kicktrack analyze IN --out OUT --method M -q EXTRA...` run `repeats` times; the
/// run with the least CPU time (status != 0 if any run failed; the output folder removed).
RunResult best_of(const Options& o, int repeats, const fs::path& in, const std::string& method,
                  const std::vector<std::string>& extra) {
  const fs::path out = o.work / "out";
  RunResult best;
  for (int rep = 0; rep < repeats; ++rep) {
    fs::remove_all(out);
    std::vector<std::string> args = {o.kicktrack,  "analyze",  in.string(), "--out",
                                     out.string(), "--method", method,      "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_child(args);
    if (r.status != 0) {
      fmt::print(stderr, "kicktrack analyze {} --method {} failed (status {})\n", in.string(), method, r.status);
      fs::remove_all(out);
      return r;
    }
    if (rep == 0 || r.cpu_s < best.cpu_s) best = r;
  }
  fs::remove_all(out);
  return best;
}

/// The 1 kHz recording of `length_s` in another input format ("hex" or "csv"),
/// generated on first use from the same tiled session; `args` gets the
/// reader options analyze needs for it.
fs::path recording_in_format(const Options& o, const std::string& format, double length_s,
                             std::vector<std::string>& args) {
  const fs::path p =
      o.work / fmt::format("{}-session-1000hz-{:g}s.{}", format, length_s, format == "hex" ? "txt" : "csv");
  if (format == "hex") args = {"--format", "icm20649-hex", "--accel-range-g", "30", "--gyro-range-dps", "4000"};
  else
    args = {"--format", "csv",         "--columns", "t,ax,ay,az,gx,gy,gz", "--accel-unit",
            "mps2",     "--gyro-unit", "radps",     "--time-unit",         "s"};
  if (!fs::exists(p)) {
    const kt::ImuRecording rec = kt::bench::tiled_session(1000.0, length_s);
    const std::string text = format == "hex" ? kt::bench::as_icm20649_hex(rec) : kt::bench::as_generic_csv(rec);
    const fs::path tmp = p.string() + ".tmp";
    std::ofstream(tmp, std::ios::binary) << text;
    fs::rename(tmp, p);
  }
  return p;
}

/// The recording file for (rate, length), generated on first use.
fs::path recording(const Options& o, double rate_hz, double length_s, std::size_t& samples) {
  // "xio7": the x-io format of synthetic.hpp (7 significant digits, as x-io's software writes it)
  const fs::path p = o.work / fmt::format("xio7-session-{:g}hz-{:g}s.csv", rate_hz, length_s);
  samples = static_cast<std::size_t>(length_s * rate_hz + 0.5);
  if (!fs::exists(p)) {
    const kt::ImuRecording rec = kt::bench::tiled_session(rate_hz, length_s);
    samples = rec.size();
    const fs::path tmp = p.string() + ".tmp";
    kt::bench::write_xio_csv_file(rec, tmp.string());
    fs::rename(tmp, p);
  }
  return p;
}

std::string machine() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

namespace {

/// Several inputs: a folder of recordings with one job, with all cores, and as separate runs.
bool several_inputs(const Options& o, nlohmann::ordered_json& j) {
  const int copies = o.quick ? 2 : 4;
  const double par_length = o.quick ? 60.0 : 600.0;
  const fs::path dir = o.work / fmt::format("folder-{}x{:g}s", copies, par_length);
  fs::create_directories(dir);
  std::size_t n_one = 0;
  const fs::path src = recording(o, 1000.0, par_length, n_one);
  for (int c = 0; c < copies; ++c) {
    const fs::path dst = dir / fmt::format("player-{}.csv", c + 1);
    if (!fs::exists(dst)) fs::create_hard_link(src, dst);
  }
  fmt::print("\nseveral inputs: a folder of {} recordings of {:g} s at 1 kHz ({} samples in all), default method\n",
             copies, par_length, copies * n_one);
  fmt::print("{:>10} {:>8} {:>8} {:>11} {:>9}\n", "jobs", "wall", "cpu", "samples/s", "speed-up");
  double wall_1 = 0.0, cpu_1 = 0.0;
  j["parallel"] = nlohmann::json::array();
  for (const std::string jobs : {"1", "0"}) {
    const fs::path out = o.work / "out-folder";
    RunResult r;
    for (int rep = 0; rep < 2; ++rep) {  // the run with the least CPU time of 2, as above
      fs::remove_all(out);
      const RunResult one = run_child({o.kicktrack, "analyze", dir.string(), "--out", out.string(), "-j", jobs, "-q"});
      if (rep == 0 || one.status != 0 || (r.status == 0 && one.cpu_s < r.cpu_s)) r = one;
    }
    fs::remove_all(out);
    if (r.status != 0) {
      fmt::print(stderr, "kicktrack analyze {} -j {} failed (status {})\n", dir.string(), jobs, r.status);
      return false;
    }
    if (jobs == "1") {
      wall_1 = r.wall_s;
      cpu_1 = r.cpu_s;
    }
    const double sps = static_cast<double>(copies * n_one) / r.wall_s;
    fmt::print("{:>10} {:>7.3f}s {:>7.3f}s {:>11.0f} {:>8.2f}x\n", jobs == "1" ? "1" : "all cores", r.wall_s, r.cpu_s,
               sps, wall_1 / r.wall_s);
    j["parallel"].push_back({{"jobs", jobs == "1" ? 1u : std::thread::hardware_concurrency()},
                             {"inputs", copies},
                             {"samples", copies * n_one},
                             {"wall_s", r.wall_s},
                             {"cpu_s", r.cpu_s},
                             {"samples_per_s", sps},
                             {"speedup", wall_1 / r.wall_s},
                             {"peak_rss_bytes", 1024 * r.max_rss_kb}});
  }
  // The same recordings as separate runs, one `kicktrack analyze FILE` each: what the batch saves.
  RunResult separate;
  for (int rep = 0; rep < 2; ++rep) {  // the round with the least CPU time of 2
    RunResult round;
    for (int c = 0; c < copies; ++c) {
      const fs::path out = o.work / "out-folder";
      fs::remove_all(out);
      const RunResult r = run_child(
          {o.kicktrack, "analyze", (dir / fmt::format("player-{}.csv", c + 1)).string(), "--out", out.string(), "-q"});
      fs::remove_all(out);
      if (r.status != 0) return false;
      round.wall_s += r.wall_s;
      round.cpu_s += r.cpu_s;
      round.max_rss_kb = std::max(round.max_rss_kb, r.max_rss_kb);
    }
    if (rep == 0 || round.cpu_s < separate.cpu_s) separate = round;
  }
  const double sps = static_cast<double>(copies * n_one) / separate.wall_s;
  fmt::print("{:>10} {:>7.3f}s {:>7.3f}s {:>11.0f} {:>8.2f}x   (-j 1 takes {:.0f} % less CPU)\n",
             fmt::format("{} runs", copies), separate.wall_s, separate.cpu_s, sps, wall_1 / separate.wall_s,
             100.0 * (1.0 - cpu_1 / separate.cpu_s));
  j["separate_runs"] = {{"runs", copies},
                        {"samples", copies * n_one},
                        {"wall_s", separate.wall_s},
                        {"cpu_s", separate.cpu_s},
                        {"peak_rss_bytes", 1024 * separate.max_rss_kb},
                        {"batch_j1_cpu_saving", 1.0 - cpu_1 / separate.cpu_s}};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.work = fs::path(argv[0]).parent_path() / "speed-data";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        fmt::print(stderr, "{} needs a value\n", a);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") o.quick = true;
    else if (a == "--kicktrack") o.kicktrack = value();
    else if (a == "--work") o.work = value();
    else if (a == "--json") o.json = value();
    else if (a == "--methods") o.methods = split(value());
    else if (a == "--max-length-s") o.max_length_s = std::stod(value());
    else if (a == "--min-length-s") o.min_length_s = std::stod(value());
    else if (a == "--rates") {
      o.rates_hz.clear();
      for (const std::string& r : split(value())) o.rates_hz.push_back(std::stod(r));
    } else if (a == "--no-readers") o.readers = false;
    else if (a == "--no-folder") o.folder = false;
    else {
      fmt::print(stderr, "unknown option {}\n", a);
      return 2;
    }
  }
  fs::create_directories(o.work);
  const std::vector<double>& rates = o.rates_hz;
  std::vector<double> lengths =
      o.quick ? std::vector<double>{10.0, 60.0} : std::vector<double>{10.0, 60.0, 600.0, 3600.0, 36000.0};
  lengths.erase(std::remove_if(lengths.begin(), lengths.end(),
                               [&](double l) { return l > o.max_length_s || l < o.min_length_s; }),
                lengths.end());

  nlohmann::ordered_json j;
  j["machine"] = machine();
  j["cores"] = std::thread::hardware_concurrency();
  j["kicktrack"] = o.kicktrack;
  j["runs"] = nlohmann::json::array();
  fmt::print("kicktrack analyze, whole program, one input (one core); {}\n", machine());
  fmt::print(
      "samples/s and MB/s per CPU second (cpu = user + sys of the child: one core, robust to other load;\n"
      "sys = the kernel's part: page faults, writing into the page cache); wall = elapsed time;\n"
      "growth = (CPU-time ratio) / (length ratio) against the previous row, 1 = linear; least CPU of 3 runs\n"
      "(2 above 100 k samples)\n");
  fmt::print("{:>6} {:>7} {:>9} {:>8} {:>9} {:>8} {:>8} {:>7} {:>7} {:>11} {:>8} {:>9} {:>9} {:>7}\n", "rate", "length",
             "samples", "input", "method", "wall", "cpu", "user", "sys", "samples/s", "MB/s", "peak RSS", "B/sample",
             "growth");
  for (const std::string& method : o.methods) {
    for (const double rate : rates) {
      double prev_cpu = 0.0, prev_n = 0.0;
      for (const double length : lengths) {
        std::size_t n = 0;
        const fs::path in = recording(o, rate, length, n);
        const double mb = static_cast<double>(fs::file_size(in)) / 1e6;
        // Runs are repeated, the least CPU time kept: short ones 3 times (start-up noise), long ones
        // twice (on this virtual machine the first run after a while often pays for fresh memory pages
        // in the kernel: sys time moved by 2x between two runs of the same 1 h file).
        const RunResult best = best_of(o, n <= 100000 ? 3 : 2, in, method, {});
        if (best.status != 0) return 1;
        const double rate_sps = static_cast<double>(n) / best.cpu_s;
        const double bps = 1024.0 * static_cast<double>(best.max_rss_kb) / static_cast<double>(n);
        // growth: (time ratio) / (length ratio) against the previous length; 1 = linear.
        const double growth = prev_n > 0 ? (best.cpu_s / prev_cpu) / (static_cast<double>(n) / prev_n) : 0.0;
        fmt::print(
            "{:>4g}Hz {:>6g}s {:>9} {:>6.1f}MB {:>9} {:>7.3f}s {:>7.3f}s {:>6.3f}s {:>6.3f}s {:>11.0f} {:>8.1f} "
            "{:>7.1f}MB {:>9.0f} {:>7}\n",
            rate, length, n, mb, method, best.wall_s, best.cpu_s, best.user_s, best.sys_s, rate_sps, mb / best.cpu_s,
            best.max_rss_kb / 1024.0, bps, growth > 0 ? fmt::format("{:.2f}", growth) : "");
        std::fflush(stdout);
        j["runs"].push_back({{"method", method},
                             {"rate_hz", rate},
                             {"length_s", length},
                             {"samples", n},
                             {"input_bytes", fs::file_size(in)},
                             {"wall_s", best.wall_s},
                             {"cpu_s", best.cpu_s},
                             {"user_s", best.user_s},
                             {"sys_s", best.sys_s},
                             {"samples_per_user_s", static_cast<double>(n) / best.user_s},
                             {"samples_per_cpu_s", rate_sps},
                             {"samples_per_wall_s", static_cast<double>(n) / best.wall_s},
                             {"input_mb_per_cpu_s", mb / best.cpu_s},
                             {"peak_rss_bytes", 1024 * best.max_rss_kb},
                             {"peak_rss_bytes_per_sample", bps},
                             {"growth_vs_previous", growth}});
        prev_cpu = best.cpu_s;
        prev_n = static_cast<double>(n);
      }
    }
  }

  // Each reader: the longest 1 kHz recording in the other input formats (the x-io rows are above).
  const double reader_length = lengths.empty() ? 0.0 : lengths.back();
  if (o.readers && reader_length > 0.0) {
    fmt::print("\neach reader: {:g} s at 1 kHz in each input format (x-io CSV above), least CPU of 2 runs\n",
               reader_length);
    fmt::print("{:>6} {:>9} {:>8} {:>9} {:>8} {:>7} {:>7} {:>11} {:>8} {:>9} {:>9}\n", "format", "samples", "input",
               "method", "cpu", "user", "sys", "samples/s", "MB/s", "peak RSS", "B/sample");
    j["readers"] = nlohmann::json::array();
    for (const std::string format : {"hex", "csv"}) {
      std::vector<std::string> reader_args;
      const fs::path in = recording_in_format(o, format, reader_length, reader_args);
      const std::size_t n = static_cast<std::size_t>(reader_length * 1000.0 + 0.5);
      const double mb = static_cast<double>(fs::file_size(in)) / 1e6;
      for (const std::string& method : o.methods) {
        const RunResult best = best_of(o, 2, in, method, reader_args);
        if (best.status != 0) return 1;
        const double sps = static_cast<double>(n) / best.cpu_s;
        const double bps = 1024.0 * static_cast<double>(best.max_rss_kb) / static_cast<double>(n);
        fmt::print(
            "{:>6} {:>9} {:>6.1f}MB {:>9} {:>7.3f}s {:>6.3f}s {:>6.3f}s {:>11.0f} {:>8.1f} {:>7.1f}MB {:>9.0f}\n",
            format, n, mb, method, best.cpu_s, best.user_s, best.sys_s, sps, mb / best.cpu_s, best.max_rss_kb / 1024.0,
            bps);
        std::fflush(stdout);
        j["readers"].push_back({{"format", format},
                                {"method", method},
                                {"rate_hz", 1000.0},
                                {"length_s", reader_length},
                                {"samples", n},
                                {"input_bytes", fs::file_size(in)},
                                {"cpu_s", best.cpu_s},
                                {"user_s", best.user_s},
                                {"sys_s", best.sys_s},
                                {"samples_per_cpu_s", sps},
                                {"input_mb_per_cpu_s", mb / best.cpu_s},
                                {"peak_rss_bytes", 1024 * best.max_rss_kb},
                                {"peak_rss_bytes_per_sample", bps}});
      }
    }
  }

  if (o.folder && !several_inputs(o, j)) return 1;
  std::ofstream(o.json) << j.dump(2) << "\n";
  fmt::print("\nwrote {}\n", o.json);
  return 0;
}