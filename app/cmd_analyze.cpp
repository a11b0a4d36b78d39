// `kicktrack analyze INPUT... --out DIR`: reconstruct every kick of a recording
// and write the contract files (kicks.json, kicks.csv, trajectory.csv; attitude.csv with
// --attitude or --report, signals.csv with --signals or --report) atomically.
#include <fmt/format.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>

#include "analyze_inputs.hpp"
#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/io/write_results.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/report/report.hpp"
#include "reader_options.hpp"
#include "terminal.hpp"

namespace kt::app {

namespace {

namespace fs = std::filesystem;

struct AnalyzeOptions {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string method =
      to_string(MethodSettings{}.method);  // the library's default; --method paper is the reference paper
  std::string frame = "world";
  std::string calibration_file;
  bool report = false;
  bool attitude = false;  // attitude.csv (opt-in: 52 B/sample, not a contract file; --report implies it)
  bool signals = false;   // signals.csv (opt-in: it repeats the input; --report implies it)
  bool quiet = false;
  unsigned jobs = 0;
  SessionInfo session;  // --player, --foot, --session-date
  io::ReadSettings read;
  AnalyzeSettings analyze;
};

/// What one input gave: the lines for stdout, the warnings for stderr.
struct OneResult {
  std::string summary;  ///< one line per kick, then the files written
  std::vector<Warning> warnings;
  std::vector<KickMetrics> kicks;  ///< warnings name the kick their time falls in
  double t0_s = 0.0;               ///< the recording's first time stamp
};

/// One line per kick (number from 1, flags named).
std::string summary(const std::string& input, const Analysis& a) {
  std::string s = fmt::format("{}: {} kick{} ({})\n", input, a.kicks.size(), a.kicks.size() == 1 ? "" : "s",
                              to_string(*a.reconstruction.method));
  for (std::size_t i = 0; i < a.kicks.size(); ++i) {
    const KickMetrics& k = a.kicks[i];
    std::string sigma_v = k.peak_speed_sigma_mps ? fmt::format(" ± {:.2f}", *k.peak_speed_sigma_mps) : "";
    std::string sigma_h = k.backswing_height_sigma_m ? fmt::format(" ± {:.3f}", *k.backswing_height_sigma_m) : "";
    std::string flags;
    if (i < a.plausibility.size())
      for (const std::string& f : a.plausibility[i].flags) flags += "  [" + f + "]";
    s += fmt::format(
        "  kick {}: {:.2f}-{:.2f} s  peak speed {:.2f}{} m/s at {:.2f} s  backswing height {:.3f}{} m at {:.2f} s  "
        "path {:.2f} m{}{}\n",
        i + 1, k.start_s, k.end_s, k.peak_speed_mps, sigma_v, k.peak_speed_time_s, k.backswing_height_m, sigma_h,
        k.backswing_top_time_s, k.path_length_m,
        k.saturated_samples ? fmt::format("  ({} saturated samples)", k.saturated_samples) : "", flags);
  }
  return s;
}

/// The files an analysis folder holds after write_analysis (and the report).
std::string written(const fs::path& out, const io::AnalysisResult& r, bool report) {
  std::string s = fmt::format("  wrote {}, {}, {}", (out / "kicks.json").string(), (out / "kicks.csv").string(),
                              (out / "trajectory.csv").string());
  if (r.write_attitude && !r.reconstruction->trajectory.q_world_sensor.empty())
    s += ", " + (out / "attitude.csv").string();
  if (r.write_signals) s += ", " + (out / "signals.csv").string();
  if (report) s += ", " + (out / "report" / "report.html").string();
  return s + "\n";
}

/// Analyzes one file into one folder. `progress` (may be null) moves by 1 per
/// stage when `stages`, else by 1 at the end.
OneResult run_one(const std::string& input, const fs::path& out, const AnalyzeOptions& o, Progress* progress,
                  bool stages) {
  const std::string name = fs::path(input).filename().string();
  if (progress && stages) progress->update(0.0, "reading " + name);
  ImuRecording rec = io::read_recording(input, o.read);
  AnalyzeSettings settings = o.analyze;
  if (!o.calibration_file.empty())
    settings.calibration = calib::load_compatible_calibration(o.calibration_file, rec, o.read);
  if (progress && stages) progress->update(1.0, fmt::format("reconstructing {} ({} samples)", name, rec.size()));
  const Analysis a = analyze(std::move(rec), settings);
  if (progress && stages) progress->update(2.0, o.report ? "writing the files and the report" : "writing the files");
  io::AnalysisResult r;
  r.method = to_string(*a.reconstruction.method);
  r.sample_rate_hz = a.recording.nominal_rate_hz;
  r.frame = o.frame;
  r.recording = &a.recording;
  r.reconstruction = &a.reconstruction;
  r.kicks = a.kicks;
  r.plausibility = a.plausibility;
  r.session = o.session;
  r.warnings = a.warnings;
  r.write_attitude = o.attitude || o.report;  // the report's sensor axes along the path read attitude.csv
  r.write_signals = o.signals || o.report;    // the report's acceleration and angular-rate figures read signals.csv
  // the report is rendered from the staged analysis (read back as `kicktrack report` would) into
  // staging/report before anything is moved into place: the analysis and its report are all or nothing
  std::function<void(const fs::path&)> render;
  if (o.report)
    render = [&](const fs::path& staging) {
      io::AnalysisDir staged = io::read_analysis_dir(staging);
      staged.dir = out;  // messages name the folder the user asked for
      report::ProgressFn on_kick;
      if (progress && stages)
        on_kick = [&](std::size_t done, std::size_t total) {
          progress->update(2.0 + static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(total, 1)),
                           fmt::format("report: kick {} of {}", done, total));
        };
      report::write_report(staged, nullptr, staging / "report", {}, on_kick);
    };
  io::write_analysis(r, out, render);
  if (progress) progress->update(stages ? 3.0 : 0.0, "");
  if (progress && !stages) progress->advance(1.0, name);
  return {summary(input, a) + written(out, r, o.report), a.warnings, a.kicks,
          a.recording.size() ? a.recording.t_s.front() : 0.0};
}

/// The output folder of each input of a batch: DIR/<file name without extension>
/// ("stdin" for standard input). Two inputs with the same name are a usage error.
std::vector<fs::path> batch_outputs(const std::vector<std::string>& inputs, const std::string& out_dir) {
  std::map<std::string, std::string> first_of;
  std::vector<fs::path> outs;
  for (const std::string& in : inputs) {
    const std::string stem = in == io::kStdinName ? "stdin" : fs::path(in).stem().string();
    const auto [it, fresh] = first_of.emplace(stem, in);
    if (!fresh)
      throw UsageError(
          fmt::format("'{}' and '{}' would both be written to {}; rename one (each input's folder is "
                      "named after its file)",
                      it->second, in, (fs::path(out_dir) / stem).string()));
    outs.push_back(fs::path(out_dir) / stem);
  }
  return outs;
}

/// One input's outcome in a batch: the exit status it would have alone and the message.
struct Outcome {
  int status = 0;    ///< 0 ok, 1 bad input, 3 internal error, 4 output not written
  std::string text;  ///< the error message (status != 0)
  OneResult result;  ///< status 0
};

Outcome run_caught(const std::string& input, const fs::path& out, const AnalyzeOptions& o, Progress* progress) {
  Outcome r;
  try {
    r.result = run_one(input, out, o, progress, false);
    return r;
  } catch (const InputError& e) {
    r = {1, e.what(), {}};
  } catch (const OutputError& e) {
    r = {4, std::string("cannot write the output: ") + e.what(), {}};
  } catch (const std::bad_alloc&) {
    r = {3, input + ": out of memory", {}};
  } catch (const std::exception& e) {
    r = {3, input + ": internal error: " + e.what(), {}};
  }
  if (progress) progress->advance(1.0, fs::path(input).filename().string());
  return r;
}

void run(const AnalyzeOptions& o_in) {
  AnalyzeOptions o = o_in;
  const bool from_folder = expand_folders(o.inputs);
  check_options([&] {
    o.read.validate();
    o.session.validate();
    o.analyze.method.method = parse_method(o.method);
    // the paper method's attitude per sample is only needed for attitude.csv (and the report's sensor axes)
    o.analyze.method.paper.attitude_per_sample = o.attitude || o.report;
    o.analyze.method.smoothed.attitude_per_sample = o.attitude || o.report;
    o.analyze.method.smoothed.still_test_per_sample = o.signals || o.report;  // signals.csv's still_test, stance_test
    o.analyze.frame = o.frame == "kick" ? OutputFrame::Kick : OutputFrame::World;
    o.analyze.validate();
  });
  for (const std::string& in : o.inputs) check_not_inside(in, o.out_dir, "input");
  if (!o.calibration_file.empty()) check_not_inside(o.calibration_file, o.out_dir, "--calibration");
  if (o.inputs.size() == 1 && !from_folder) {
    OneResult one;
    {
      Progress progress(!o.quiet, 3.0);
      one = run_one(o.inputs[0], o.out_dir, o, &progress, true);
    }
    if (!o.quiet) fmt::print("{}", one.summary);
    std::fflush(stdout);
    print_warnings(one.warnings, one.kicks, one.t0_s);
    return;
  }
  if (std::count(o.inputs.begin(), o.inputs.end(), std::string(io::kStdinName)) > 1)
    throw UsageError("standard input ('-') can be given once");
  // Several inputs: one output folder each (named after the input file), in parallel.
  const std::vector<fs::path> outs = batch_outputs(o.inputs, o.out_dir);
  // Each worker's blocks stay in the process when freed and serve the next input (glibc: no
  // mmap'd blocks, no trimming): its arrays reuse pages already faulted in and zeroed instead of
  // fresh ones per file. (One input keeps the default: returning its input text to the system
  // before the method allocates keeps its peak lower.)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<Outcome> outcomes(o.inputs.size());
  std::atomic<std::size_t> next{0};
  {
    Progress progress(!o.quiet, static_cast<double>(o.inputs.size()));
    progress.update(0.0, fmt::format("{} recordings", o.inputs.size()));
    auto worker = [&]() noexcept {
      for (std::size_t i; (i = next++) < o.inputs.size();) outcomes[i] = run_caught(o.inputs[i], outs[i], o, &progress);
    };
    std::vector<std::thread> pool;
    for (unsigned j = 0; j < std::min<std::size_t>(jobs, o.inputs.size()); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  for (const Outcome& r : outcomes)
    if (!o.quiet && r.status == 0) fmt::print("{}", r.result.summary);
  std::fflush(stdout);
  std::size_t failed = 0;
  int worst = 0;  // internal error (3) over output (4) over bad input (1)
  for (std::size_t i = 0; i < o.inputs.size(); ++i) {
    const Outcome& r = outcomes[i];
    if (r.status == 0) {
      print_warnings(r.result.warnings, r.result.kicks, r.result.t0_s,
                     fs::path(o.inputs[i]).filename().string() + ": ");
      continue;
    }
    fmt::print(stderr, "kicktrack: error: {}\n", clip_for_message(r.text, 600));
    ++failed;
    if (worst != 3 && (r.status == 3 || worst == 0 || (r.status == 4 && worst == 1))) worst = r.status;
  }
  if (!failed) return;
  const std::string msg = fmt::format("{} of {} inputs failed (their folders were not written; the other {} were)",
                                      failed, o.inputs.size(), o.inputs.size() - failed);
  if (worst == 3) throw std::runtime_error(msg);
  if (worst == 4) throw OutputError({}, msg);
  throw InputError({}, msg);
}

/// The paper method's settings (--paper-*), in their help group.
void add_paper_options(CLI::App* cmd, PaperSettings& p) {
  const std::map<std::string, ThresholdMode> modes{{"per-axis", ThresholdMode::PerAxis}, {"norm", ThresholdMode::Norm}};
  const std::map<std::string, VelocityThresholdUse> uses{{"position", VelocityThresholdUse::PositionInput},
                                                         {"velocity", VelocityThresholdUse::VelocityState},
                                                         {"off", VelocityThresholdUse::Off}};
  const std::map<std::string, LevellingFormula> lev{{"exact", LevellingFormula::Exact},
                                                    {"paper", LevellingFormula::PaperEq8}};
  const char* g = "Paper method (--method paper)";
  cmd->add_option("--paper-gravity-window-s", p.gravity_window_s,
                  "gravity = mean of the first seconds (500 samples at 100 Hz)")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--paper-accel-deadband-mps2", p.accel_deadband_mps2, "acceleration dead-band")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--paper-deadband-mode", p.deadband_mode, "dead-band and velocity threshold per axis or on the norm")
      ->transform(CLI::CheckedTransformer(modes))
      ->group(g);
  cmd->add_option("--paper-reset-samples", p.reset_after_zero_samples,
                  "zero-acceleration samples (at 100 Hz) before the velocity reset")
      ->capture_default_str()
      ->group(g);
  cmd->add_option("--paper-velocity-threshold-mps", p.velocity_threshold_mps, "velocity threshold")
      ->capture_default_str()
      ->group(g);
  cmd->add_option(
         "--paper-velocity-threshold-use", p.velocity_threshold_use,
         "what the velocity threshold acts on: position (input of the position integral), velocity (state), off")
      ->transform(CLI::CheckedTransformer(uses))
      ->group(g);
  cmd->add_option("--paper-levelling", p.levelling, "eq. (8) as printed (paper) or four-quadrant (exact)")
      ->transform(CLI::CheckedTransformer(lev))
      ->group(g);
}

/// The default method's settings (--smoothed-*), in their help group.
void add_smoothed_options(CLI::App* cmd, SmoothedSettings& sm) {
  const char* sg = "Default method (--method smoothed, docs/method-smoothed.md)";
  cmd->add_option("--smoothed-level-ground-sigma-m", sm.noise.level_ground_sigma_m,
                  "1-sigma of the level-ground prior (the sensor is back at the first rest's height in every still "
                  "phase); 0 turns it off: stairs, slopes, a raised surface")
      ->capture_default_str()
      ->group(sg);
  cmd->add_option("--smoothed-contact-height-m", sm.noise.zupt_contact_height_m,
                  "height of the sensor above the foot's ground contact: a planted foot rolling at rate w moves the "
                  "sensor at w x (0, 0, h), which the zero-velocity update measures (instep 0.1; a heel or in-sole "
                  "sensor less; 0: zero velocity)")
      ->check(non_negative_finite())
      ->capture_default_str()
      ->group(sg);
}

/// The kick detection rules (--kick-*), in their help group.
void add_kick_options(CLI::App* cmd, KickSettings& k) {
  const char* kg = "Kick detection";
  cmd->add_option("--kick-min-peak-speed-mps", k.min_peak_speed_mps,
                  "a motion is a kick when its peak speed reaches this")
      ->capture_default_str()
      ->group(kg);
  cmd->add_option("--kick-min-backswing-height-m", k.min_backswing_height_m,
                  "... and its backswing lifts the foot this high above the rest height")
      ->capture_default_str()
      ->group(kg);
  cmd->add_option("--kick-min-peak-to-mean-speed", k.min_peak_to_mean_speed,
                  "... and its peak speed is this many times the foot's mean horizontal speed over it (a running "
                  "stride: 2-3.4)")
      ->capture_default_str()
      ->group(kg);
  cmd->add_option("--kick-min-peak-over-next-motion", k.min_peak_over_next_motion,
                  "... and, when it runs on through a running stance, its peak speed is this many times the next "
                  "motion's (0: not required)")
      ->capture_default_str()
      ->group(kg);
  cmd->add_option("--kick-lift-over-next-motion", k.kick_lift_over_next_motion,
                  "... unless its backswing lifts the foot this many times as high as the next motion's (a shot "
                  "that runs straight off into a sprint; 0: no exemption)")
      ->capture_default_str()
      ->group(kg);
  cmd->add_option("--kick-min-backswing-m", k.min_backswing_retreat_m,
                  "... and the foot first moves back by this (0: not required)")
      ->capture_default_str()
      ->group(kg);
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd =
      app.add_subcommand("analyze", "reconstruct the kicks of a recording and write kicks.json, trajectory.csv");
  cmd->add_option(
         "input", o->inputs,
         "recording file(s) ('-': standard input) or folder(s) of recordings; several are analyzed in parallel into DIR/<name>/")
      ->required()
      ->check(CLI::Validator(
          [](std::string& p) -> std::string {
            std::error_code ec;
            if (p == io::kStdinName || fs::exists(p, ec)) return {};
            return "no such file or folder: " + clip_for_message(p, 200);
          },
          "PATH|-"));
  cmd->add_option("--out", o->out_dir, "output folder")->required();
  cmd->add_option("--method", o->method, "reconstruction method")
      ->check(CLI::IsMember({"paper", "smoothed"}))
      ->capture_default_str();
  cmd->add_option("--frame", o->frame, "output frame: world (x = initial heading) or kick (x along the kick)")
      ->check(CLI::IsMember({"world", "kick"}))
      ->capture_default_str();
  cmd->add_option("--calibration", o->calibration_file, "calibration JSON from `kicktrack calibrate`")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--attitude", o->attitude,
                "also write attitude.csv: the sensor-to-world rotation per sample (t_s,qw,qx,qy,qz)");
  cmd->add_flag("--signals", o->signals,
                "also write signals.csv: the input in SI units with the stationary and saturated flags per sample");
  cmd->add_flag("--report", o->report,
                "also write the HTML report and SVG figures into DIR/report/ (implies --attitude and --signals)");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar and no kick lines (warnings still go to stderr)");
  cmd->add_option("--player", o->session.player,
                  "player's name, stored in kicks.json and kicks.csv, shown in the report");
  cmd->add_option("--foot", o->session.foot, "kicking foot the sensor is on")->check(CLI::IsMember({"left", "right"}));
  cmd->add_option("--session-date", o->session.session_date,
                  "date (and start time) of the recording's first sample: YYYY-MM-DD or YYYY-MM-DDTHH:MM[:SS]; "
                  "with a time, kicks are shown at their clock time");
  cmd->add_option("-j,--jobs", o->jobs, "parallel jobs for several inputs (default: all cores)")
      ->check(CLI::Range(0u, 1024u));
  add_reader_options(cmd, o->read);

  add_paper_options(cmd, o->analyze.method.paper);
  add_smoothed_options(cmd, o->analyze.method.smoothed);
  add_kick_options(cmd, o->analyze.kicks);
  cmd->callback([o] { run(*o); });
}

}  // namespace kt::app
