// bench_accuracy: every method against the simulator's truth, scenario by
// scenario, in the layout of the paper's Table 1 (Yu, Huang & Ma 2022).
//
//   bench_accuracy [--kicks N] [--scenario NAME]... [--method M]... [--json FILE]
//                  [--quick] [--threads T] [--no-calibration] [--no-files]
//
// For each scenario, recordings are simulated in memory from fixed seeds
// (scenario base seed + 0, 1, 2, ...) until at least N true kicks exist; every
// method analyzes each recording (kt::analyze), uncalibrated and after a
// calibration of the same simulated sensor (shared_calibration.hpp); detected
// kicks are matched to true kicks and scored (scoring.hpp, summary.hpp). Each
// recording is also written to files and read back with the project's readers,
// as a user would get it (through_files.hpp: x-io CSV without the range,
// ICM-20649 hex, and for `hard` the CSV with the high-g channel), analyzed
// uncalibrated and scored in a second table ("through files"). The metrics are
// defined in docs/accuracy-metrics.md. A benchmark, not a test: it prints
// tables and writes JSON, and asserts nothing.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "../common/smoothed_overrides.hpp"
#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "parallel_for.hpp"
#include "scoring.hpp"
#include "shared_calibration.hpp"
#include "summary.hpp"
#include "through_files.hpp"

namespace kt::bench {
namespace {

/// One benchmark scenario: a simulator scenario, possibly at another rate, and its seeds.
struct BenchScenario {
  std::string name;      ///< as printed ("fast-rate@1000Hz")
  std::string sim_name;  ///< kt::sim scenario
  double rate_hz = 0.0;  ///< 0: the scenario's own
  std::uint64_t base_seed = 0;
  bool high_g = false;  ///< simulate the high-g channel too (its file row; the main recording is the same)
};

const std::vector<BenchScenario>& bench_scenarios() {
  static const std::vector<BenchScenario> table = {
      {"paper", "paper", 0.0, 1000},
      {"hard", "hard", 0.0, 2000, true},
      {"fast-rate@400Hz", "fast-rate", 400.0, 3000},
      {"fast-rate@1000Hz", "fast-rate", 1000.0, 3000},
      {"any-mount", "any-mount", 0.0, 4000},
      {"session", "session", 0.0, 5000},
      {"runup", "runup", 0.0, 6000},
      {"training", "training", 0.0, 7000},
      {"hard@1000Hz", "hard", 1000.0, 2000, true},
  };
  return table;
}

struct Options {
  int kicks = 100;
  bool quick = false;
  std::vector<std::string> scenarios;  ///< empty: all
  std::vector<std::string> methods;    ///< empty: all
  std::string json_path = "bench-accuracy.json";
  unsigned threads = 0;  ///< 0: hardware concurrency
  bool calibration = true;
  bool files = true;                                ///< the through-files rows
  std::uint64_t seed_offset = 0;                    ///< added to every base seed: a disjoint set for tuning
  std::vector<std::string> smoothed_overrides;      ///< NAME=VALUE of SmoothedNoise fields (tuning)
  std::vector<std::string> sensor_error_overrides;  ///< NAME=VALUE of sim::SensorErrorRanges (ablation by error source)
};

/// --sensor-error NAME=VALUE: the simulated sensor's error bounds
/// (sim::SensorErrorRanges), e.g. cross_axis=0 to see what the cross-axis
/// sensitivity costs each method.
void apply_sensor_error_overrides(sim::SensorErrorRanges& r, const std::vector<std::string>& overrides) {
  struct Field {
    const char* name;
    double sim::SensorErrorRanges::*member;
  };
  static const Field fields[] = {{"accel_bias_mps2", &sim::SensorErrorRanges::accel_bias_mps2},
                                 {"gyro_bias_radps", &sim::SensorErrorRanges::gyro_bias_radps},
                                 {"accel_scale", &sim::SensorErrorRanges::accel_scale},
                                 {"gyro_scale", &sim::SensorErrorRanges::gyro_scale},
                                 {"cross_axis", &sim::SensorErrorRanges::cross_axis}};
  for (const std::string& o : overrides) {
    std::string name;
    double v = 0.0;
    const bool parsed = split_name_number(o, name, v);
    const Field* f = nullptr;
    for (const Field& c : fields)
      if (name == c.name) f = &c;
    if (!parsed || f == nullptr)
      throw InputError({}, "--sensor-error '" + o +
                               "': expected NAME=NUMBER with NAME one of: accel_bias_mps2, gyro_bias_radps, "
                               "accel_scale, gyro_scale, cross_axis");
    r.*(f->member) = v;
  }
  r.validate();
}

/// The smoothed method's settings for this run: the defaults, with --smoothed
/// NAME=VALUE overrides (set once before the worker threads start, read-only after).
SmoothedSettings g_smoothed;

/// The results of one recording: one RecordingScore per row (method x calibrated).
struct JobResult {
  std::vector<RecordingScore> rows;
  std::vector<double> seconds;  ///< analysis time per row
  bool calibration_failed = false;
  std::string calibration_failure;
  // through files: one row per (input, method), input-major
  std::vector<RecordingScore> file_rows;
  std::vector<double> file_seconds;
  std::vector<std::string> file_refused;  ///< per input: the reader's message when it refused the file
};

RecordingScore run_method(const sim::Simulation& sim, const ImuRecording& rec, Method m, double& seconds,
                          const std::optional<calib::Calibration>& calibration = std::nullopt) {
  AnalyzeSettings as;
  as.calibration = calibration;  // the first stage of analyze, as `analyze --calibration` runs it
  as.method.method = m;
  as.method.smoothed = g_smoothed;
  const auto t0 = std::chrono::steady_clock::now();
  RecordingScore out;
  try {
    out = score_recording(sim, analyze(rec, as));
  } catch (const InputError&) {
    out = score_failure(sim);
  }
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

/// The file rows of one recording (through_files.hpp), written and read in `dir`.
void run_file_rows(const sim::Simulation& sim, const std::vector<Method>& methods,
                   const std::vector<std::string>& inputs, const std::filesystem::path& dir, JobResult& r) {
  r.file_rows.resize(inputs.size() * methods.size());
  r.file_seconds.assign(r.file_rows.size(), 0.0);
  r.file_refused.assign(inputs.size(), std::string());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    ImuRecording rec;
    try {
      rec = through_file(sim, inputs[i], dir);
    } catch (const InputError& e) {
      r.file_refused[i] = e.what();
      continue;
    }
    for (std::size_t m = 0; m < methods.size(); ++m)
      r.file_rows[i * methods.size() + m] = run_method(sim, rec, methods[m], r.file_seconds[i * methods.size() + m]);
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

JobResult run_job(const sim::Simulation& sim, const std::vector<Method>& methods, bool calibration) {
  JobResult r;
  const std::size_t rows = methods.size() * (calibration ? 2 : 1);
  r.rows.resize(rows);
  r.seconds.assign(rows, 0.0);
  for (std::size_t i = 0; i < methods.size(); ++i) r.rows[i] = run_method(sim, sim.recording, methods[i], r.seconds[i]);
  if (!calibration) return r;
  const SharedCalibration cal = calibrate_like(sim);
  if (!cal.calibration) {
    r.calibration_failed = true;
    r.calibration_failure = cal.failure;
    for (std::size_t i = 0; i < methods.size(); ++i) r.rows[methods.size() + i] = score_failure(sim);
    return r;
  }
  for (std::size_t i = 0; i < methods.size(); ++i)
    r.rows[methods.size() + i] =
        run_method(sim, sim.recording, methods[i], r.seconds[methods.size() + i], cal.calibration);
  return r;
}

/// The through-files rows of a scenario: printed as a second table and returned
/// as JSON rows with "input" and "available" (false with the reader's "reason"
/// when it refused the file).
nlohmann::json file_rows_json(const std::vector<JobResult>& results, const std::vector<Method>& methods,
                              const std::vector<std::string>& inputs, std::size_t recordings) {
  nlohmann::json out = nlohmann::json::array();
  if (inputs.empty()) return out;
  std::vector<Row> rows;
  std::string refused;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    std::string reason;
    for (const JobResult& r : results)
      if (reason.empty() && !r.file_refused[i].empty()) reason = r.file_refused[i];
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!reason.empty()) {
        out.push_back(
            {{"input", inputs[i]}, {"method", to_string(methods[m])}, {"available", false}, {"reason", reason}});
        continue;
      }
      std::vector<RecordingScore> scores;
      double seconds = 0.0;
      for (const JobResult& r : results) {
        scores.push_back(r.file_rows[i * methods.size() + m]);
        seconds += r.file_seconds[i * methods.size() + m];
      }
      Row row = summarise(to_string(methods[m]), false, scores);
      nlohmann::json j = to_json(row);
      j["input"] = inputs[i];
      j["available"] = true;
      j["analysis_ms_per_recording"] = 1e3 * seconds / static_cast<double>(recordings);
      nlohmann::json kicks = nlohmann::json::array();
      for (const RecordingScore& rs : scores)
        for (const KickScore& k : rs.kicks) kicks.push_back(to_json(k));
      j["kicks"] = kicks;
      out.push_back(j);
      row.method += "@" + short_name(inputs[i]);
      rows.push_back(row);
    }
    if (!reason.empty())
      refused += fmt::format("                {}: unavailable, the reader refused the file: {}\n", inputs[i], reason);
  }
  std::fputs(format_table("   through files (written and read back, uncalibrated; xio: no range given)", rows).c_str(),
             stdout);
  std::fputs(refused.c_str(), stdout);
  return out;
}

nlohmann::json run_scenario(const BenchScenario& bs, const Options& o, const std::vector<Method>& methods) {
  sim::SimulationSettings settings = sim::scenario_settings(bs.sim_name);
  if (bs.rate_hz > 0.0) settings.sensor.rate_hz = bs.rate_hz;
  settings.high_g.enabled = bs.high_g;
  apply_sensor_error_overrides(settings.sensor.errors, o.sensor_error_overrides);
  settings.validate();
  // Enough recordings for N kicks whatever the draw (a session holds >= kicks_min kicks).
  const int per_recording = settings.motion.kicks_min;
  const auto recordings = static_cast<std::size_t>((o.kicks + per_recording - 1) / per_recording);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<JobResult> results(recordings);
  std::vector<std::uint64_t> seeds(recordings);
  const std::vector<std::string> inputs = o.files ? file_inputs(settings) : std::vector<std::string>();
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / fmt::format("kicktrack-bench-accuracy-{}", ::getpid());
  parallel_for(recordings, o.threads, [&](std::size_t i) {
    seeds[i] = bs.base_seed + i;
    const sim::Simulation sim = sim::simulate(seeds[i], settings);
    results[i] = run_job(sim, methods, o.calibration);
    if (!inputs.empty()) run_file_rows(sim, methods, inputs, tmp / fmt::format("{}-{}", bs.name, seeds[i]), results[i]);
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<Row> rows;
  nlohmann::json jrows = nlohmann::json::array();
  const std::size_t nrows = methods.size() * (o.calibration ? 2 : 1);
  std::size_t calibration_failures = 0;
  for (const JobResult& r : results) calibration_failures += r.calibration_failed;
  for (std::size_t row = 0; row < nrows; ++row) {
    std::vector<RecordingScore> per_recording_scores;
    double seconds = 0.0;
    for (const JobResult& r : results) {
      per_recording_scores.push_back(r.rows[row]);
      seconds += r.seconds[row];
    }
    const bool calibrated = row >= methods.size();
    rows.push_back(summarise(to_string(methods[row % methods.size()]), calibrated, per_recording_scores));
    nlohmann::json j = to_json(rows.back());
    j["analysis_ms_per_recording"] = 1e3 * seconds / static_cast<double>(recordings);
    nlohmann::json kicks = nlohmann::json::array();
    for (const RecordingScore& rs : per_recording_scores)
      for (const KickScore& k : rs.kicks) kicks.push_back(to_json(k));
    j["kicks"] = kicks;
    jrows.push_back(j);
  }
  const std::string title = fmt::format(
      "== {} ({:g} Hz, {}: {} recordings, seeds {}..{}, {} true kicks, {:.1f} s wall{})", bs.name,
      settings.sensor.rate_hz, bs.sim_name, recordings, bs.base_seed, bs.base_seed + recordings - 1,
      rows.empty() ? 0 : rows.front().true_kicks, wall_s,
      calibration_failures ? fmt::format(", {} calibrations refused", calibration_failures) : std::string());
  std::fputs(format_table(title, rows).c_str(), stdout);
  if (bs.sim_name == "paper")
    std::fputs(
        "                (for reference, Yu et al. 2022 Table 1, 10 real kicks against video: path 3.63 m, pos RMSE "
        "0.07 m, vel RMSE 0.034 m/s along the kick, peak 7.468 vs 7.409 m/s 'error 4.0%' (of the means: 0.8%), "
        "backswing 0.741 vs 0.756 m 'error 2.8%' (of the means: 2.0%); docs/accuracy-metrics.md section 7)\n",
        stdout);
  const nlohmann::json file_rows = file_rows_json(results, methods, inputs, recordings);
  std::fputs("\n", stdout);
  std::fflush(stdout);
  return {{"name", bs.name},
          {"simulator_scenario", bs.sim_name},
          {"rate_hz", settings.sensor.rate_hz},
          {"recordings", recordings},
          {"seeds", {{"first", bs.base_seed}, {"last", bs.base_seed + recordings - 1}}},
          {"calibration_failures", calibration_failures},
          {"wall_s", wall_s},
          {"rows", jrows},
          {"file_rows", file_rows}};
}

int run(const Options& o_in) {
  Options o = o_in;
  if (o.quick) o.kicks = std::min(o.kicks, 20);
  if (o.kicks < 1) throw InputError({}, "--kicks must be >= 1");
  if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<Method> methods;
  if (o.methods.empty()) methods = all_methods();
  for (const std::string& m : o.methods) methods.push_back(parse_method(m));
  std::vector<BenchScenario> chosen;
  for (const BenchScenario& s : bench_scenarios()) {
    bool want = o.scenarios.empty();
    for (const std::string& n : o.scenarios) want |= (n == s.name || n == s.sim_name);
    if (want) {
      chosen.push_back(s);
      chosen.back().base_seed += o.seed_offset;
    }
  }
  for (const std::string& n : o.scenarios) {
    bool known = false;
    for (const BenchScenario& s : bench_scenarios()) known |= (n == s.name || n == s.sim_name);
    if (!known) sim::scenario_settings(n);  // throws, listing the names
  }
  std::printf(
      "bench_accuracy: %d kicks per scenario, %u threads, columns: docs/accuracy-metrics.md\n"
      "  det=1 share: kicks detected exactly once; path, peak, backswing IMU/true: paired means over\n"
      "  detected kicks; RMSE over each true kick (heading aligned); err50/err95: median / 95th percentile\n"
      "  of |relative error| over all true kicks, a missed kick counting 100%%.\n\n",
      o.kicks, o.threads);
  nlohmann::json out = {{"benchmark", "accuracy"},
                        {"kicks_per_scenario", o.kicks},
                        {"calibration_rows", o.calibration},
                        {"definitions", "docs/accuracy-metrics.md"},
                        {"seed_offset", o.seed_offset},
                        {"smoothed_overrides", o.smoothed_overrides},
                        {"sensor_error_overrides", o.sensor_error_overrides}};
  if (!o.smoothed_overrides.empty() || !o.sensor_error_overrides.empty() || o.seed_offset != 0)
    std::printf(
        "  NOT the reported configuration: seed offset %llu, %zu --smoothed and %zu --sensor-error overrides\n\n",
        static_cast<unsigned long long>(o.seed_offset), o.smoothed_overrides.size(), o.sensor_error_overrides.size());
  nlohmann::json scen = nlohmann::json::array();
  for (const BenchScenario& s : chosen) scen.push_back(run_scenario(s, o, methods));
  out["scenarios"] = scen;
  if (!o.json_path.empty()) {
    const std::string tmp = o.json_path + ".tmp";
    {
      std::ofstream f(tmp);
      f << out.dump(1) << "\n";
      if (!f) throw InputError({o.json_path, {}, {}}, "cannot write the JSON results");
    }
    std::rename(tmp.c_str(), o.json_path.c_str());
    std::printf("wrote %s\n", o.json_path.c_str());
  }
  return 0;
}

}  // namespace
}  // namespace kt::bench

int main(int argc, char** argv) {
  kt::bench::Options o;
  CLI::App app{"Accuracy benchmark: every method against simulated truth (docs/accuracy-metrics.md)"};
  app.add_option("--kicks", o.kicks, "True kicks per scenario (at least)")->capture_default_str();
  app.add_option("--scenario", o.scenarios,
                 "Scenario (repeatable): paper, hard, fast-rate (both rates), fast-rate@400Hz, fast-rate@1000Hz, "
                 "any-mount, session, runup, training; default all");
  app.add_option("--method", o.methods, "Method (repeatable); default all");
  app.add_option("--json", o.json_path, "JSON results file ('' for none)")->capture_default_str();
  app.add_flag("--quick", o.quick, "Quick mode: at most 20 kicks per scenario");
  app.add_option("--threads", o.threads, "Worker threads (default: all cores)");
  app.add_flag("!--no-calibration", o.calibration, "Skip the rows with calibration");
  app.add_flag("!--no-files", o.files, "Skip the rows through files (x-io CSV, hex, high-g CSV)");
  app.add_option("--seed-offset", o.seed_offset,
                 "Add this to every scenario's base seed (tune on one set of seeds, report on the default one)")
      ->capture_default_str();
  app.add_option("--smoothed", o.smoothed_overrides,
                 "NAME=VALUE: override a field of the smoothed method's noise settings (SmoothedNoise), for tuning on "
                 "--seed-offset seeds (repeatable)");
  app.add_option(
      "--sensor-error", o.sensor_error_overrides,
      "NAME=VALUE: override a bound of the simulated sensor's errors (sim::SensorErrorRanges: accel_bias_mps2, "
      "gyro_bias_radps, accel_scale, gyro_scale, cross_axis), to see what each error source costs (repeatable)");
  try {
    app.parse(argc, argv);
    kt::bench::apply_smoothed_overrides(kt::bench::g_smoothed, o.smoothed_overrides);
    kt::sim::SensorErrorRanges check;  // refuse a bad --sensor-error before any output
    kt::bench::apply_sensor_error_overrides(check, o.sensor_error_overrides);
    return kt::bench::run(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const kt::InputError& e) {
    std::fprintf(stderr, "bench_accuracy: error: %s\n", e.what());
    return 1;
  }
}
