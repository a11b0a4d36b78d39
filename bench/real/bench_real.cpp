// Runs every reconstruction method on the shared real recordings and prints
// closure errors (closed-loop walks) and gaitmap stride errors against motion
// capture. Usage: bench_real [DATA_DIR] [--json FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../common/smoothed_overrides.hpp"
#include "kicktrack/motion/method.hpp"
#include "support/pyshoe_vicon.hpp"
#include "support/real_data.hpp"

using namespace kt;

namespace {
int run(const std::string& root, const std::string& json_path, const std::string& heading_csv,
        const SmoothedSettings& smoothed);
}

int main(int argc, char** argv) {
  std::string root = KICKTRACK_SHARED_DATA, json_path = "bench_real.json", heading_csv;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else if (a == "--heading-csv" && i + 1 < argc) {
      heading_csv = argv[++i];
    } else if (a == "--smoothed" && i + 1 < argc) {
      overrides.push_back(argv[++i]);
    } else if (a == "-h" || a == "--help" || (!a.empty() && a[0] == '-')) {
      std::printf(
          "usage: bench_real [DATA_DIR] [--json FILE] [--heading-csv FILE] [--smoothed NAME=VALUE]...\n"
          "  every method on the shared real recordings (DATA_DIR, default %s): closed-loop closure\n"
          "  errors and gaitmap stride length / clearance against motion capture; writes FILE\n"
          "  (default bench_real.json). --smoothed overrides a field of the smoothed method's\n"
          "  noise settings (SmoothedNoise) by name, for experiments. --heading-csv writes gaitmap's\n"
          "  heading error against mocap per mocap row (method, foot, t_s, heading_error_deg).\n",
          KICKTRACK_SHARED_DATA);
      return a == "-h" || a == "--help" ? 0 : 2;
    } else {
      root = a;
    }
  }
  try {
    SmoothedSettings smoothed;
    bench::apply_smoothed_overrides(smoothed, overrides);
    return run(root, json_path, heading_csv, smoothed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_real: error: %s\n", e.what());
    return 1;
  }
}

namespace {
/// pyshoe-vicon: each trial's mean horizontal error after the best 2D rigid
/// fit (pyshoe_vicon.hpp), beside PyShoe's per-trial tuned estimate.
void run_pyshoe(const std::string& root, const MethodSettings& ms, nlohmann::json& out) {
  const std::string m = to_string(ms.method);
  std::printf("%-10s %-22s %-10s %8s %10s %12s %12s %8s\n", "method", "pyshoe-vicon trial", "motion", "samples",
              "stances", "error_m", "pyshoe_m", "time_s");
  double sum = 0.0, worst = 0.0, sum_pyshoe = 0.0;
  for (const real::PyshoeTrial& t : real::pyshoe_trials()) {
    const ImuRecording rec = real::read_pyshoe(root, t.name);
    const real::PyshoeTruth truth = real::read_pyshoe_truth(root, t.name);
    const auto t0 = std::chrono::steady_clock::now();
    const Reconstruction r = reconstruct(rec, ms);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t stances = 0;
    for (std::size_t i = 1; i < r.stationary.size(); ++i) stances += r.stationary[i] && !r.stationary[i - 1];
    const double err = real::aligned_mean_horizontal_error_m(r.trajectory.p_world_m, truth.vicon_m);
    const double err_pyshoe = real::aligned_mean_horizontal_error_m(truth.pyshoe_m, truth.vicon_m);
    std::printf("%-10s %-22s %-10s %8zu %10zu %12.3f %12.3f %8.3f\n", m.c_str(), t.name, t.motion, rec.size(), stances,
                err, err_pyshoe, secs);
    out[m]["pyshoe_vicon"][t.name] = {{"motion", t.motion},
                                      {"samples", rec.size()},
                                      {"stances", stances},
                                      {"mean_horizontal_error_m", err},
                                      {"pyshoe_mean_horizontal_error_m", err_pyshoe},
                                      {"time_s", secs}};
    sum += err;
    sum_pyshoe += err_pyshoe;
    worst = std::max(worst, err);
  }
  const double n = static_cast<double>(real::pyshoe_trials().size());
  std::printf("%-10s pyshoe-vicon mean over the trials %.3f m (worst %.3f m); PyShoe tuned per trial %.3f m\n",
              m.c_str(), sum / n, worst, sum_pyshoe / n);
  out[m]["pyshoe_vicon_mean_m"] = sum / n;
  out[m]["pyshoe_vicon_worst_m"] = worst;
  out[m]["pyshoe_vicon_pyshoe_mean_m"] = sum_pyshoe / n;
}

int run(const std::string& root, const std::string& json_path, const std::string& heading_csv,
        const SmoothedSettings& smoothed) {
  nlohmann::json out;
  std::ofstream heading_out;
  if (!heading_csv.empty()) {
    heading_out.open(heading_csv);
    heading_out << "method,foot,t_s,heading_error_deg\n";
  }
  std::printf("%-10s %-22s %10s %10s %12s %9s %9s\n", "method", "recording", "samples", "path_m", "closure_m", "time_s",
              "turn_deg");
  struct Loop {
    std::string name;
    ImuRecording rec;
  };
  std::vector<Loop> loops;
  loops.push_back({"xio short_walk", real::read_xio(root, "short_walk")});
  loops.push_back({"xio long_walk", real::read_xio(root, "long_walk")});
  loops.push_back({"openshoe figure-8", real::read_openshoe(root)});
  const auto mocap = real::read_gaitmap_mocap(root);
  const auto strides = real::read_gaitmap_strides(root);
  const ImuRecording gait[2] = {real::read_gaitmap(root, true), real::read_gaitmap(root, false)};
  for (Method m : all_methods()) {
    MethodSettings ms;
    ms.method = m;
    ms.smoothed = smoothed;
    for (const auto& l : loops) {
      const auto t0 = std::chrono::steady_clock::now();
      const Reconstruction r = reconstruct(l.rec, ms);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double closure = real::closure_error_m(r.trajectory), path = real::path_length_m(r.trajectory);
      const double turn = real::total_turn_rad(r.trajectory) * 57.29577951308232;
      std::printf("%-10s %-22s %10zu %10.2f %12.4f %9.3f %9.1f\n", to_string(m).c_str(), l.name.c_str(), l.rec.size(),
                  path, closure, secs, turn);
      out[to_string(m)][l.name] = {
          {"closure_m", closure}, {"path_m", path}, {"samples", l.rec.size()}, {"time_s", secs}, {"turn_deg", turn}};
    }
    real::StrideErrors e;
    real::TrackErrors track[2];
    for (int foot = 0; foot < 2; ++foot) {
      const Reconstruction r = reconstruct(gait[foot], ms);
      real::compare_strides(r.trajectory, mocap, strides, foot == 0, e);
      track[foot] = real::compare_track(r.trajectory, mocap, foot == 0);
      if (heading_out.is_open())
        for (std::size_t k = 0; k < track[foot].heading_t_s.size(); ++k)
          heading_out << to_string(m) << ',' << (foot == 0 ? "left" : "right") << ',' << track[foot].heading_t_s[k]
                      << ',' << track[foot].heading_error_rad[k] * 57.29577951308232 << '\n';
    }
    std::printf(
        "%-10s gaitmap whole walk vs mocap (best horizontal rigid fit; left / right foot): horizontal RMSE %.3f / %.3f m "
        "(max %.3f / %.3f), vertical RMSE %.3f / %.3f m; heading error rms %.1f / %.1f deg (max %.1f / %.1f)\n",
        to_string(m).c_str(), track[0].horizontal_rmse_m, track[1].horizontal_rmse_m, track[0].horizontal_max_m,
        track[1].horizontal_max_m, track[0].vertical_rmse_m, track[1].vertical_rmse_m,
        track[0].heading_rms_rad * 57.29577951308232, track[1].heading_rms_rad * 57.29577951308232,
        track[0].heading_max_rad * 57.29577951308232, track[1].heading_max_rad * 57.29577951308232);
    for (int foot = 0; foot < 2; ++foot)
      out[to_string(m)][foot == 0 ? "gaitmap_track_left" : "gaitmap_track_right"] = {
          {"rows", track[foot].rows},
          {"horizontal_rmse_m", track[foot].horizontal_rmse_m},
          {"horizontal_max_m", track[foot].horizontal_max_m},
          {"vertical_rmse_m", track[foot].vertical_rmse_m},
          {"heading_fit_rad", track[foot].heading_fit_rad},
          {"heading_rms_rad", track[foot].heading_rms_rad},
          {"heading_max_rad", track[foot].heading_max_rad}};
    std::printf(
        "%-10s gaitmap %zu strides (truth %.3f m): length error %+.3f +- %.3f m, clearance error (sensor point) %+.3f +- %.3f m, "
        "(toe) %+.3f +- %.3f m\n",
        to_string(m).c_str(), e.length_error_m.size(), real::mean(e.length_truth_m), real::mean(e.length_error_m),
        real::stddev(e.length_error_m), real::mean(e.clearance_error_m), real::stddev(e.clearance_error_m),
        real::mean(e.toe_clearance_error_m), real::stddev(e.toe_clearance_error_m));
    out[to_string(m)]["gaitmap"] = {{"strides", e.length_error_m.size()},
                                    {"stride_length_truth_mean_m", real::mean(e.length_truth_m)},
                                    {"stride_length_error_mean_m", real::mean(e.length_error_m)},
                                    {"stride_length_error_sd_m", real::stddev(e.length_error_m)},
                                    {"clearance_error_mean_m", real::mean(e.clearance_error_m)},
                                    {"clearance_error_sd_m", real::stddev(e.clearance_error_m)},
                                    {"toe_clearance_error_mean_m", real::mean(e.toe_clearance_error_m)},
                                    {"toe_clearance_error_sd_m", real::stddev(e.toe_clearance_error_m)}};
    run_pyshoe(root, ms, out);
  }
  std::ofstream(json_path) << out.dump(2) << "\n";
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
}  // namespace
