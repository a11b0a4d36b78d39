// `kicktrack simulate --seed S [--count N] [--rate-hz R] [--ideal] [--scenario NAME] --out DIR`
// writes DIR/kick-<seed>/ for seeds S, S+1, ... (recording.xio.csv,
// recording.hex.txt, truth.csv, truth.json; sim/write_simulation.hpp).
// --high-g-range-g G adds an ADXL375-class high-g accelerometer and its
// recording.highg.csv; --lowpass-group-delay-s the output filter's group delay.
// The same seed and options give the same bytes.
// --video also writes Tracker-format exports of the truth, side.txt, front.txt
// and video-truth.json (validate/tracker_export.hpp), for `kicktrack validate`.
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/sim/write_simulation.hpp"
#include "kicktrack/validate/tracker_export.hpp"
#include "simulate_calibration_scenario.hpp"

namespace kt::app {

namespace {

struct SimulateOptions {
  std::uint64_t seed = 1;
  int count = 1;
  std::optional<double> rate_hz;
  bool ideal = false;
  std::string scenario = "paper";
  std::string out_dir;
  std::optional<int> accel_range_g;
  std::optional<int> gyro_range_dps;
  std::optional<double> impact_probability;
  std::optional<double> high_g_range_g;
  std::optional<double> lowpass_group_delay_s;
  bool quiet = false;
  bool video = false;
  double video_margin_s = 0.0;
  validate::VideoExportSettings video_settings;
};

/// Scenario settings with the command-line overrides applied.
sim::SimulationSettings settings_from(const SimulateOptions& o) {
  sim::SimulationSettings s = sim::scenario_settings(o.scenario);
  if (o.rate_hz) s.sensor.rate_hz = *o.rate_hz;
  if (o.accel_range_g) s.sensor.accel_range_g = *o.accel_range_g;
  if (o.gyro_range_dps) s.sensor.gyro_range_dps = *o.gyro_range_dps;
  if (o.impact_probability) s.motion.kick.impact_probability = *o.impact_probability;
  if (o.lowpass_group_delay_s) s.sensor.lowpass_group_delay_s = *o.lowpass_group_delay_s;
  if (o.high_g_range_g) {
    s.high_g.enabled = true;
    s.high_g.lsb_g *= *o.high_g_range_g / s.high_g.range_g;  // the ADXL375's resolution relative to its range
    s.high_g.range_g = *o.high_g_range_g;
  }
  s.sensor.ideal = o.ideal;
  s.validate();
  return s;
}

void run(const SimulateOptions& o) {
  if (o.scenario == kCalibrationScenario) {  // calib/simulate_calibration.hpp
    if (o.impact_probability) throw InputError({}, "--impact does not apply to the calibration scenario");
    if (o.high_g_range_g || o.lowpass_group_delay_s)
      throw InputError({}, "--high-g-range-g and --lowpass-group-delay-s do not apply to the calibration scenario");
    return simulate_calibration_scenario(
        {o.seed, o.count, o.rate_hz, o.ideal, o.accel_range_g, o.gyro_range_dps, o.out_dir, o.quiet});
  }
  const sim::SimulationSettings settings = check_options([&] {
    if (o.count < 1) throw InputError({}, "--count must be >= 1");
    if (o.video) o.video_settings.validate();
    if (!(o.video_margin_s >= 0.0 && o.video_margin_s <= validate::kMaxVideoClockOffset_s))
      throw InputError({}, "--video-margin-s must be in [0, 3600] s");
    return settings_from(o);
  });
  for (int i = 0; i < o.count; ++i) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i);
    const sim::Simulation s = sim::simulate(seed, settings);
    const std::filesystem::path dir = std::filesystem::path(o.out_dir) / fmt::format("kick-{}", seed);
    std::function<void(const std::filesystem::path&)> video;
    if (o.video)
      video = [&](const std::filesystem::path& staging) {
        Trajectory truth;  // at the true instants, on which the video clock offset is defined
        truth.t_s = s.truth_t_s;
        truth.p_world_m = s.truth.trajectory.p_world_m;
        truth.v_world_mps = s.truth.trajectory.v_world_mps;
        validate::VideoExportSettings vs = o.video_settings;
        vs.seed = seed;
        if (o.video_margin_s > 0.0 && !s.kicks.empty())
          vs.filmed_truth_s = {{s.kicks.front().start_s - o.video_margin_s, s.kicks.back().end_s + o.video_margin_s}};
        validate::write_video_exports(truth, vs, staging);
      };
    sim::write_simulation(s, dir, video);
    if (!o.quiet) {
      std::string line =
          fmt::format("{}: {} ({} samples at {:g} Hz, {:.1f} s)", dir.string(), settings.scenario, s.recording.size(),
                      settings.sensor.rate_hz, s.recording.t_s.back() - s.recording.t_s.front());
      for (const sim::TrueKick& k : s.kicks)
        line += fmt::format("; kick {:.2f}-{:.2f} s peak {:.2f} m/s backswing {:.3f} m", k.metrics.start_s,
                            k.metrics.end_s, k.metrics.peak_speed_mps, k.metrics.backswing_height_m);
      std::printf("%s\n", line.c_str());
    }
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  std::string names;
  for (const sim::Scenario& s : sim::scenarios()) names += fmt::format("\n  {}: {}", s.name, s.description);
  names += fmt::format("\n  {}: {}", kCalibrationScenario, kCalibrationScenarioDescription);
  auto* cmd = app.add_subcommand("simulate", "Simulate instep kicks with ground truth (recording + truth files)");
  cmd->add_option("--seed", opts->seed, "Seed of the first kick (folders kick-<seed>, seeds S, S+1, ...)")->required();
  cmd->add_option("--count", opts->count, "Number of kicks (or sessions) to simulate")->capture_default_str();
  cmd->add_option("--rate-hz", opts->rate_hz, "Output sample rate in Hz (default: the scenario's)");
  cmd->add_flag("--ideal", opts->ideal,
                "Ideal sensor: instantaneous exact specific force and rate, no errors, noise, quantisation or "
                "saturation");
  cmd->add_option("--scenario", opts->scenario, "Scenario:" + names)->capture_default_str();
  cmd->add_option("--out", opts->out_dir, "Output folder (kick-<seed>/ folders are created in it)")->required();
  cmd->add_option("--accel-range-g", opts->accel_range_g, "Accelerometer full scale: 4, 8, 16 or 30 g");
  cmd->add_option("--gyro-range-dps", opts->gyro_range_dps, "Gyroscope full scale: 500, 1000, 2000 or 4000 deg/s");
  cmd->add_option("--impact", opts->impact_probability,
                  "Share of kicks that hit a ball (about 10 ms of sharp deceleration), 0..1");
  cmd->add_option("--high-g-range-g", opts->high_g_range_g,
                  "Add a high-g accelerometer of this range (g; ADXL375-class, 200 g at 49 mg/LSB) and write "
                  "recording.highg.csv (t,ax,ay,az,gx,gy,gz,hax,hay,haz in s, g, deg/s)");
  cmd->add_option("--lowpass-group-delay-s", opts->lowpass_group_delay_s,
                  "Group delay of the sensor's first-order output low-pass (s; default 0: the interval-end mean only)");
  cmd->add_flag("--quiet", opts->quiet, "Print nothing");
  cmd->add_flag("--video", opts->video, "Also write Tracker exports of the truth seen by a side and a front camera");
  cmd->add_option("--video-fps", opts->video_settings.fps, "Frame rate of the simulated cameras")
      ->capture_default_str();
  cmd->add_option("--video-noise-m", opts->video_settings.noise_m, "Tracking noise per image axis (1 sigma, m)")
      ->capture_default_str();
  cmd->add_option("--video-offset-s", opts->video_settings.clock_offset_s, "Side camera clock minus IMU clock (s)")
      ->capture_default_str();
  cmd->add_option("--video-margin-s", opts->video_margin_s,
                  "Film only this long before the first kick and after the last (default 0: the whole recording)");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace kt::app
