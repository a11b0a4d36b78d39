// bench_saturation: the saturation bridge (src/kicktrack/motion/saturation_bridge.hpp)
// on the simulator's `hard` scenario (or another), against the unclipped truth.
//
//   bench_saturation [--scenario NAME --base-seed S] [--recordings N] [--seed-offset K]
//                    [--model rigid-body|polynomial] [--rigid-context C] [--pivot-degree Q] [--lever-degree L]
//                    [--bridged-sigma-scale S] ...
//                    [--bridged-excess F] [--bridged-relative K] [--dump FILE] [--dump-windows FILE] [--json FILE]
//
// Recordings are simulated from the accuracy benchmark's seeds (hard: 2000 + K + i).
// For every clipped sample the unclipped truth is the simulator's causal sample
// of the ideal signal without its analogue clip (sim::sampled_signals, the mean
// over the interval ending at the stamp) with the recording's deterministic sensor errors applied
// (no noise: 0.03 m/s² against a missing part of 100-1000 m/s²). Printed:
//
//   declip: over the clipped accel (gyro) samples, |x̂ − x| / |x − clip|, the part
//           of the missing signal the bridge leaves wrong (1 = no better than the
//           clipped value), median and 95th percentile; and the velocity change
//           missing per run, Σ (x − clip) Δt, before and after.
//   kicks:  the smoothed method without the bridge and with it, scored like
//           bench_accuracy (bench/accuracy/scoring.hpp, docs/accuracy-metrics.md);
//           with --calibrated on the recording after calib::apply_calibration of
//           the same simulated sensor (bench_accuracy's +calib rows), and how many
//           clipped samples detect_saturation still flags there.
//
// A benchmark, not a test: it prints tables, writes JSON and asserts nothing.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/sensor/saturation.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "scoring.hpp"
#include "shared_calibration.hpp"
#include "summary.hpp"

namespace kt::bench {
namespace {

struct Options {
  std::string scenario = "hard";
  std::uint64_t base_seed = 2000;  ///< bench_accuracy's hard seeds (session: 5000)
  std::size_t recordings = 100;
  std::uint64_t seed_offset = 0;
  unsigned threads = 1;
  SaturationBridgeSettings bridge;
  double bridged_excess = SmoothedNoise{}.saturation_bridged_excess_fraction;
  double excess = SmoothedNoise{}.saturation_excess_fraction;
  double bridged_relative = SmoothedNoise{}.saturation_bridged_relative;
  double bridged_sigma_scale = SmoothedNoise{}.saturation_bridged_sigma_scale;
  bool calibrated = false;  ///< analyse after calib::apply_calibration (bench_accuracy's +calib rows)
  std::string windows_path;
  std::string dump_path, json_path = "bench_saturation.json";
};

/// One clipped axis sample.
struct ClippedSample {
  std::uint64_t seed;
  std::size_t sample;
  int axis;
  double t_s, recorded, truth, bridged;
};

struct RecordingResult {
  std::vector<ClippedSample> samples;
  std::vector<ClippedSample> context;                                     ///< unclipped samples near a run (for --dump)
  std::string windows;                                                    ///< CSV rows for --dump-windows
  bool impact = false;                                                    ///< the kick hits a ball
  std::size_t flagged_raw = 0, flagged_calibrated = 0, flagged_both = 0;  ///< saturated axis samples (--calibrated)
  RecordingScore without_bridge, with_bridge, oracle;
  std::size_t runs_bridged = 0, runs_left = 0, runs_rigid = 0;
  std::vector<double> run_missing_before, run_missing_after;  ///< |Σ (x − x̃) Δt| per accel run, m/s
};

RecordingScore run(const sim::Simulation& sim, const SmoothedSettings& s, const ImuRecording* rec = nullptr) {
  AnalyzeSettings as;
  as.method.method = Method::Smoothed;
  as.method.smoothed = s;
  try {
    return score_recording(sim, analyze(rec ? *rec : sim.recording, as));
  } catch (const InputError&) {
    return score_failure(sim);
  }
}

RecordingResult run_recording(std::uint64_t seed, const sim::SimulationSettings& settings, const Options& o) {
  const sim::Simulation sim = sim::simulate(seed, settings);
  const ImuRecording& rec = sim.recording;
  RecordingResult r;
  for (const sim::Segment& seg : sim.plan.segments) r.impact = r.impact || seg.motion.impact.enabled;
  const std::vector<SaturationMask> sat = detect_saturation(rec);
  const Vec3 fa = Vec3::Constant(settings.sensor.accel_full_scale_mps2());
  const Vec3 fg = Vec3::Constant(settings.sensor.gyro_full_scale_radps());
  const SaturationBridgeResult bridge = bridge_saturation(rec, sat, fa, fg, o.bridge);
  r.runs_bridged = bridge.runs_bridged;
  r.runs_left = bridge.runs_left;
  r.runs_rigid = bridge.runs_rigid_body;
  const ImuRecording bridged = apply_bridge(rec, bridge);
  ImuRecording oracle = rec;  // clipped samples replaced by the unclipped truth
  const double dt = 1.0 / settings.sensor.rate_hz;
  const Vec3 no_clip = Vec3::Constant(1e30);
  if (!o.windows_path.empty())
    for (std::size_t k = 0; k < rec.size(); ++k) {
      bool near = false;  // within 15 samples of a saturated one
      for (std::size_t j = k >= 15 ? k - 15 : 0; j < std::min(rec.size(), k + 16); ++j) near = near || sat[j];
      if (!near) continue;
      const sim::SampledSignals sampled =
          sim::sampled_signals(sim.plan, sim.truth_t_s[k], settings.sensor.sampling(), no_clip);
      const Vec3 &f = sampled.accel_unclipped_mps2, &w = sampled.gyro_radps;
      const Vec3 fa_true = sim::apply_accel_errors(sim.errors, f), wg_true = sim::apply_gyro_errors(sim.errors, w);
      const Vec3 &a = rec.accel_mps2[k], &g = rec.gyro_radps[k];
      r.windows += fmt::format(
          "{},{},{:.6f},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", seed,
          k, rec.t_s[k], static_cast<int>(sat[k]), a.x(), a.y(), a.z(), g.x(), g.y(), g.z(), fa_true.x(), fa_true.y(),
          fa_true.z(), wg_true.x(), wg_true.y(), wg_true.z());
    }
  for (int axis = 0; axis < 6; ++axis) {
    double before = 0.0, after = 0.0;
    bool in_run = false;
    for (std::size_t k = 0; k < rec.size(); ++k) {
      const bool clipped = sat[k] & (1u << axis);
      bool near = false;  // within 6 samples of a clipped one: dumped as context
      for (std::size_t j = k >= 6 ? k - 6 : 0; j < std::min(rec.size(), k + 7); ++j)
        near = near || (sat[j] & (1u << axis));
      if (near && !clipped) {
        const int c = axis % 3;
        const double y = axis < 3 ? rec.accel_mps2[k][c] : rec.gyro_radps[k][c];
        r.context.push_back({seed, k, axis, rec.t_s[k], y, y, y});
      }
      if (clipped) {
        const sim::SampledSignals sampled =
            sim::sampled_signals(sim.plan, sim.truth_t_s[k], settings.sensor.sampling(), no_clip);
        const Vec3 &f = sampled.accel_unclipped_mps2, &w = sampled.gyro_radps;
        const Vec3 truth = axis < 3 ? sim::apply_accel_errors(sim.errors, f) : sim::apply_gyro_errors(sim.errors, w);
        const int c = axis % 3;
        const double x = truth[c];
        const double y = axis < 3 ? rec.accel_mps2[k][c] : rec.gyro_radps[k][c];
        const double z = axis < 3 ? bridged.accel_mps2[k][c] : bridged.gyro_radps[k][c];
        r.samples.push_back({seed, k, axis, rec.t_s[k], y, x, z});
        (axis < 3 ? oracle.accel_mps2[k][c] : oracle.gyro_radps[k][c]) = x;
        before += (x - y) * dt;
        after += (x - z) * dt;
        in_run = true;
      }
      if ((!clipped || k + 1 == rec.size()) && in_run) {
        if (axis < 3) {
          r.run_missing_before.push_back(std::abs(before));
          r.run_missing_after.push_back(std::abs(after));
        }
        before = after = 0.0;
        in_run = false;
      }
    }
  }
  SmoothedSettings off;
  off.saturation_bridge.max_run_s = 0.0;
  off.noise.saturation_excess_fraction = o.excess;
  SmoothedSettings on;
  on.saturation_bridge = o.bridge;
  on.noise.saturation_excess_fraction = o.excess;
  on.noise.saturation_bridged_excess_fraction = o.bridged_excess;
  on.noise.saturation_bridged_relative = o.bridged_relative;
  on.noise.saturation_bridged_sigma_scale = o.bridged_sigma_scale;
  if (o.calibrated) {
    const SharedCalibration cal = calibrate_like(sim);
    if (!cal.calibration) throw InputError({}, "seed " + std::to_string(seed) + ": calibration failed: " + cal.failure);
    const ImuRecording corrected = calib::apply_calibration(rec, *cal.calibration);
    const std::vector<SaturationMask> sat_c = detect_saturation(corrected);
    for (std::size_t k = 0; k < rec.size(); ++k)
      for (int axis = 0; axis < 6; ++axis) {
        const bool a = sat[k] & (1u << axis), b = sat_c[k] & (1u << axis);
        r.flagged_raw += a;
        r.flagged_calibrated += b;
        r.flagged_both += a && b;
      }
    r.without_bridge = run(sim, off, &corrected);
    r.with_bridge = run(sim, on, &corrected);
  } else {
    r.without_bridge = run(sim, off);
    r.with_bridge = run(sim, on);
  }
  SmoothedSettings truth = off;  // a perfect bridge: the truth in the clipped samples, no extra noise
  truth.noise.saturation_excess_fraction = 0.0;
  r.oracle = run(sim, truth, &oracle);
  return r;
}

}  // namespace
}  // namespace kt::bench

int main(int argc, char** argv) {
  using namespace kt;
  using namespace kt::bench;
  Options o;
  CLI::App app{
      "Saturation bridge on the hard scenario, against the unclipped truth (bench/saturation/bench_saturation.cpp)"};
  app.add_option("--scenario", o.scenario, "Simulator scenario")->capture_default_str();
  app.add_option("--base-seed", o.base_seed, "First seed (bench_accuracy: hard 2000, session 5000)")
      ->capture_default_str();
  app.add_option("--recordings", o.recordings, "Recordings (hard: one kick each)")->capture_default_str();
  app.add_option("--seed-offset", o.seed_offset, "Added to the base seed (tune on an offset, report on 0)");
  app.add_option("--threads", o.threads, "Worker threads");
  std::string model = "rigid-body";
  app.add_option("--model", model, "Accelerometer model: rigid-body or polynomial")->capture_default_str();
  app.add_option("--rigid-context", o.bridge.rigid_context_s, "SaturationBridgeSettings::rigid_context_s")
      ->capture_default_str();
  app.add_option("--pivot-degree", o.bridge.rigid_pivot_degree, "SaturationBridgeSettings::rigid_pivot_degree")
      ->capture_default_str();
  app.add_option(
         "--lever-degree", o.bridge.rigid_lever_degree,
         "SaturationBridgeSettings::rigid_lever_degree (1: lever r0 + r1 tau with the Coriolis term; 0: rigid body)")
      ->capture_default_str();
  app.add_option("--bridged-sigma-scale", o.bridged_sigma_scale,
                 "SmoothedNoise::saturation_bridged_sigma_scale (lever-arm fit's sigma)")
      ->capture_default_str();
  app.add_option("--robust", o.bridge.rigid_robust_iterations, "SaturationBridgeSettings::rigid_robust_iterations")
      ->capture_default_str();
  app.add_option("--context", o.bridge.context_samples, "SaturationBridgeSettings::context_samples")
      ->capture_default_str();
  app.add_option("--degree", o.bridge.polynomial_degree, "SaturationBridgeSettings::polynomial_degree")
      ->capture_default_str();
  app.add_option("--max-run", o.bridge.max_run_s, "SaturationBridgeSettings::max_run_s")->capture_default_str();
  app.add_option("--min-context", o.bridge.min_context_samples, "SaturationBridgeSettings::min_context_samples")
      ->capture_default_str();
  app.add_option("--max-full-scales", o.bridge.max_full_scales, "SaturationBridgeSettings::max_full_scales")
      ->capture_default_str();
  app.add_option("--bridged-excess", o.bridged_excess, "SmoothedNoise::saturation_bridged_excess_fraction")
      ->capture_default_str();
  app.add_option("--bridged-relative", o.bridged_relative, "SmoothedNoise::saturation_bridged_relative")
      ->capture_default_str();
  app.add_option("--excess", o.excess, "SmoothedNoise::saturation_excess_fraction (both rows)")->capture_default_str();
  app.add_flag("--calibrated", o.calibrated,
               "Analyse after calib::apply_calibration of the same simulated sensor (the +calib rows)");
  app.add_option(
      "--dump", o.dump_path,
      "CSV of every clipped axis sample and its unclipped neighbours within 6 samples (seed, sample, axis, t, recorded, truth, bridged, clipped)");
  app.add_option("--dump-windows", o.windows_path,
                 "CSV of all six channels and the unclipped truth within 15 samples of a saturated sample");
  app.add_option("--json", o.json_path, "JSON results file ('' for none)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (model == "polynomial") o.bridge.accel_model = AccelBridgeModel::Polynomial;
    else if (model != "rigid-body") throw InputError({}, "--model: expected rigid-body or polynomial, got " + model);
    o.bridge.validate();
    const sim::SimulationSettings settings = sim::scenario_settings(o.scenario);
    std::vector<RecordingResult> results(o.recordings);
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < std::max(1u, o.threads); ++t)
      pool.emplace_back([&] {
        for (std::size_t i = next++; i < o.recordings; i = next++)
          results[i] = run_recording(o.base_seed + o.seed_offset + i, settings, o);
      });
    for (std::thread& t : pool) t.join();

    std::vector<double> rel_accel, rel_gyro, miss_before, miss_after;
    std::vector<RecordingScore> without, with, oracle;
    std::size_t bridged_runs = 0, left_runs = 0, rigid_runs = 0, f_raw = 0, f_cal = 0, f_both = 0;
    for (const RecordingResult& r : results) {
      for (const ClippedSample& s : r.samples) {
        const double missing = std::abs(s.truth - s.recorded);
        if (missing <= 0.0) continue;
        (s.axis < 3 ? rel_accel : rel_gyro).push_back(std::abs(s.bridged - s.truth) / missing);
      }
      miss_before.insert(miss_before.end(), r.run_missing_before.begin(), r.run_missing_before.end());
      miss_after.insert(miss_after.end(), r.run_missing_after.begin(), r.run_missing_after.end());
      without.push_back(r.without_bridge);
      with.push_back(r.with_bridge);
      oracle.push_back(r.oracle);
      bridged_runs += r.runs_bridged;
      left_runs += r.runs_left;
      rigid_runs += r.runs_rigid;
      f_raw += r.flagged_raw;
      f_cal += r.flagged_calibrated;
      f_both += r.flagged_both;
    }
    const Stats ra = stats_of(rel_accel), rg = stats_of(rel_gyro), mb = stats_of(miss_before),
                ma = stats_of(miss_after);
    fmt::print(
        "bench_saturation: {} scenario, {} recordings, seeds {}..{}; bridge: accel {} (context {}, pivot degree {}, {} passes), "
        "polynomial context {}, degree {}, max run {}, min context {}, cap {:g} full scales; noise: excess {:g}, bridged {:g} (+ {:g} x added)\n",
        o.scenario, o.recordings, o.base_seed + o.seed_offset, o.base_seed + o.seed_offset + o.recordings - 1, model,
        o.bridge.rigid_context_s, o.bridge.rigid_pivot_degree, o.bridge.rigid_robust_iterations,
        o.bridge.context_samples, o.bridge.polynomial_degree, o.bridge.max_run_s, o.bridge.min_context_samples,
        o.bridge.max_full_scales, o.excess, o.bridged_excess, o.bridged_relative);
    fmt::print(
        "declip: runs bridged {} (rigid body {}), left {}; |x̂ − x| / |x − clip| over clipped samples: accel n={} med {:.3f} p95 {:.3f}; "
        "gyro n={} med {:.3f} p95 {:.3f}\n",
        bridged_runs, rigid_runs, left_runs, ra.n, ra.median, ra.p95, rg.n, rg.median, rg.p95);
    fmt::print(
        "        missing velocity change per accel run (m/s): before med {:.3f} p95 {:.3f}; after med {:.3f} p95 {:.3f}\n",
        mb.median, mb.p95, ma.median, ma.p95);
    if (o.calibrated)
      fmt::print(
          "calibrated: saturated axis samples flagged on the raw recording {}, on the calibrated one {}, on both {}; "
          "the kick rows below analyse the calibrated recording (declip figures: the raw one)\n",
          f_raw, f_cal, f_both);
    const Row r0 = summarise("no bridge", o.calibrated, without), r1 = summarise("bridge", o.calibrated, with);
    const Row r2 = summarise("truth", false, oracle);
    fmt::print(
        "{}",
        format_table(
            "kicks (smoothed method; truth = the unclipped values in the clipped samples, the best a bridge can do)",
            {r0, r1, r2}));
    for (bool impact : {false, true}) {
      std::vector<RecordingScore> a, b, c;
      for (const RecordingResult& r : results)
        if (r.impact == impact) {
          a.push_back(r.without_bridge);
          b.push_back(r.with_bridge);
          c.push_back(r.oracle);
        }
      const Row ra0 = summarise("no bridge", false, a), ra1 = summarise("bridge", false, b),
                ra2 = summarise("truth", false, c);
      fmt::print(
          "  {} ({} recordings): peak speed err50 {:.1f} % -> {:.1f} % (truth {:.1f} %), signed mean {:+.1f} % -> {:+.1f} % (truth {:+.1f} %)\n",
          impact ? "with ball impact" : "no impact      ", a.size(), 100.0 * ra0.peak_rel_error.median,
          100.0 * ra1.peak_rel_error.median, 100.0 * ra2.peak_rel_error.median, 100.0 * ra0.peak_signed_rel_error.mean,
          100.0 * ra1.peak_signed_rel_error.mean, 100.0 * ra2.peak_signed_rel_error.mean);
    }
    for (const Row& r : {r0, r1, r2})
      fmt::print("  {:<10} pos RMSE med {:.1f} % of path; peak speed signed mean {:+.1f} %\n", r.method,
                 100.0 * r.position_rmse_m.median / r.path_true_m, 100.0 * r.peak_signed_rel_error.mean);

    if (!o.dump_path.empty()) {
      std::ofstream f(o.dump_path);
      f << "seed,sample,axis,t_s,recorded,truth,bridged,clipped\n";
      for (const RecordingResult& r : results) {
        for (const ClippedSample& s : r.samples)
          f << fmt::format("{},{},{},{:.6f},{:.6g},{:.6g},{:.6g},1\n", s.seed, s.sample, s.axis, s.t_s, s.recorded,
                           s.truth, s.bridged);
        for (const ClippedSample& s : r.context)
          f << fmt::format("{},{},{},{:.6f},{:.6g},{:.6g},{:.6g},0\n", s.seed, s.sample, s.axis, s.t_s, s.recorded,
                           s.truth, s.bridged);
      }
    }
    if (!o.windows_path.empty()) {
      std::ofstream f(o.windows_path);
      f << "seed,sample,t_s,mask,ax,ay,az,gx,gy,gz,tax,tay,taz,tgx,tgy,tgz\n";
      for (const RecordingResult& r : results) f << r.windows;
    }
    if (!o.json_path.empty()) {
      nlohmann::json j = {{"benchmark", "bench_saturation"},
                          {"scenario", o.scenario},
                          {"seeds", {o.base_seed + o.seed_offset, o.base_seed + o.seed_offset + o.recordings - 1}},
                          {"bridge",
                           {{"accel_model", model},
                            {"rigid_context_s", o.bridge.rigid_context_s},
                            {"rigid_pivot_degree", o.bridge.rigid_pivot_degree},
                            {"rigid_lever_degree", o.bridge.rigid_lever_degree},
                            {"rigid_robust_iterations", o.bridge.rigid_robust_iterations},
                            {"context_samples", o.bridge.context_samples},
                            {"polynomial_degree", o.bridge.polynomial_degree},
                            {"max_run_s", o.bridge.max_run_s},
                            {"min_context_samples", o.bridge.min_context_samples},
                            {"max_full_scales", o.bridge.max_full_scales}}},
                          {"saturation_excess_fraction", o.excess},
                          {"saturation_bridged_excess_fraction", o.bridged_excess},
                          {"saturation_bridged_relative", o.bridged_relative},
                          {"saturation_bridged_sigma_scale", o.bridged_sigma_scale},
                          {"runs_bridged", bridged_runs},
                          {"runs_left", left_runs},
                          {"runs_rigid_body", rigid_runs},
                          {"declip_rel_error_accel", {{"median", ra.median}, {"p95", ra.p95}, {"n", ra.n}}},
                          {"declip_rel_error_gyro", {{"median", rg.median}, {"p95", rg.p95}, {"n", rg.n}}},
                          {"missing_dv_per_run_mps", {{"before_median", mb.median}, {"after_median", ma.median}}},
                          {"rows", {to_json(r0), to_json(r1), to_json(r2)}}};
      std::ofstream(o.json_path) << j.dump(2) << "\n";
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_saturation: %s\n", e.what());
    return 2;
  }
  return 0;
}
