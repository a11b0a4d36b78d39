// Calibration accuracy over many simulated recordings (targets, docs/calibration.md:
// bias within 3 mg, scale within 0.1 %, misalignment within 0.1 deg, residual
// after calibration at the noise floor).
//   bench_calibration [--seeds N] [--out FILE.json]
// For each model (full, paper) and pose count (12, 18, 24): simulate N
// recordings with errors drawn within ±50 mg, ±2 %, ±1 deg and ICM-20649
// noise/quantisation, calibrate, and tabulate the worst-axis errors. Then
// one pose of 18 disturbed by 5, 15, 50 mg: is it rejected as an outlier?
// "gyro M %": worst entry of the gyro matrix error (turns between poses,
// gyro_fit.hpp) in % (0.1 % = 1e-3 = 0.057 deg of misalignment).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/calib/simulate_calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace {

using namespace kt;
using namespace kt::calib;

struct Row {
  std::vector<double> bias_mg, scale_pct, mis_deg, resid_ratio, gyro_dps, sample_ratio, gyro_matrix_err;
  int failures = 0;
  int warned = 0;
  int outliers = 0;  ///< poses rejected as residual outliers, over all runs
};

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 50;
  std::string out = "bench_calibration.json";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::atoi(argv[i + 1]);
    else if (a == "--out") out = argv[i + 1];
  }
  const double mg = 1e3 / kStandardGravity_mps2;
  nlohmann::json results = nlohmann::json::array();
  std::printf("%-6s %5s %6s | %-22s | %-22s | %-22s | %-13s | %-13s | %-12s | %s\n", "model", "poses", "runs",
              "bias err mg p50/p95/max", "scale err % p50/p95/max", "misalign deg p50/p95/max", "resid/noise p50",
              "gyro dps p95", "gyro M % p95", "within targets");
  for (const char* model : {"full", "paper"}) {
    for (int poses : {12, 18, 24}) {
      Row row;
      int ok = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        CalibrationSimSettings ss;
        ss.seed = static_cast<std::uint64_t>(seed);
        ss.poses = poses;
        const SimulatedCalibration sim = simulate_calibration(ss);
        CalibrationSettings cs;
        cs.model = parse_accel_model(model);
        try {
          const Calibration c = calibrate(sim.recording, cs);
          const double b = (c.accel.bias_mps2 - sim.truth.bias_mps2).cwiseAbs().maxCoeff() * mg;
          const double s = (c.accel.scale - sim.truth.scale).cwiseAbs().maxCoeff() * 100.0;
          const double m = (c.accel.misalignment - sim.truth.misalignment).cwiseAbs().maxCoeff() * kRadToDeg;
          row.bias_mg.push_back(b);
          row.scale_pct.push_back(s);
          row.mis_deg.push_back(m);
          row.resid_ratio.push_back(c.residual_rms_after_mps2 / c.residual_noise_floor_mps2);
          row.sample_ratio.push_back(c.sample_residual_rms_after_mps2 / c.sample_noise_mps2);
          row.gyro_dps.push_back((c.gyro_bias_radps - sim.errors.gyro_bias_radps).cwiseAbs().maxCoeff() * kRadToDeg);
          // Gyro matrix against what the turns can give, Q^T D_w^-1 (D_a^-1 = Q T K).
          const Mat3 Q = sim.errors.accel_matrix().inverse() * sim.truth.matrix().inverse();
          const Mat3 Mg = Q.transpose() * sim.errors.gyro_matrix().inverse();
          // (Full model only: the paper model's corrected frame is not that of Q, so there is no truth to compare.)
          if (cs.model == AccelModelKind::Full)
            row.gyro_matrix_err.push_back(c.gyro_matrix_estimated ? (c.gyro_matrix - Mg).cwiseAbs().maxCoeff() * 100.0
                                                                  : 1e9);
          if (!c.warnings.empty()) ++row.warned;
          for (const PoseReport& p : c.poses) row.outliers += p.rejected == "outlier" ? 1 : 0;
          if (b <= 3.0 && s <= 0.1 && m <= 0.1) ++ok;
        } catch (const InputError& e) {
          ++row.failures;
        }
      }
      std::printf(
          "%-6s %5d %6d | %6.3f %6.3f %7.3f | %6.4f %6.4f %7.4f | %6.4f %6.4f %7.4f | %13.2f | %13.4f | %12s | %d/%d (%d warned, %d errors, %d outlier poses)\n",
          model, poses, seeds, pct(row.bias_mg, 0.5), pct(row.bias_mg, 0.95), pct(row.bias_mg, 1.0),
          pct(row.scale_pct, 0.5), pct(row.scale_pct, 0.95), pct(row.scale_pct, 1.0), pct(row.mis_deg, 0.5),
          pct(row.mis_deg, 0.95), pct(row.mis_deg, 1.0), pct(row.resid_ratio, 0.5), pct(row.gyro_dps, 0.95),
          row.gyro_matrix_err.empty() ? "n/a" : fmt::format("{:.4f}", pct(row.gyro_matrix_err, 0.95)).c_str(), ok,
          seeds, row.warned, row.failures, row.outliers);
      results.push_back(
          {{"model", model},
           {"poses", poses},
           {"runs", seeds},
           {"bias_err_mg",
            {{"p50", pct(row.bias_mg, 0.5)}, {"p95", pct(row.bias_mg, 0.95)}, {"max", pct(row.bias_mg, 1.0)}}},
           {"scale_err_pct",
            {{"p50", pct(row.scale_pct, 0.5)}, {"p95", pct(row.scale_pct, 0.95)}, {"max", pct(row.scale_pct, 1.0)}}},
           {"misalignment_err_deg",
            {{"p50", pct(row.mis_deg, 0.5)}, {"p95", pct(row.mis_deg, 0.95)}, {"max", pct(row.mis_deg, 1.0)}}},
           {"pose_residual_over_noise_floor_p50", pct(row.resid_ratio, 0.5)},
           {"sample_residual_over_sample_noise_p50", pct(row.sample_ratio, 0.5)},
           {"gyro_bias_err_dps_p95", pct(row.gyro_dps, 0.95)},
           {"gyro_matrix_err_pct",
            {{"p50", pct(row.gyro_matrix_err, 0.5)},
             {"p95", pct(row.gyro_matrix_err, 0.95)},
             {"max", pct(row.gyro_matrix_err, 1.0)}}},
           {"within_targets", ok},
           {"with_warnings", row.warned},
           {"errors", row.failures},
           {"outlier_poses_rejected", row.outliers}});
    }
  }
  // Robustness: one pose of an 18-pose recording disturbed by a steady extra
  // specific force along gravity (the support accelerating): is it the pose
  // rejected, and are the targets still met?
  std::printf("\n%-6s %9s %6s | %-16s | %-16s | %-22s | %s\n", "model", "disturb", "runs", "right pose out",
              "other poses out", "bias err mg p50/p95/max", "within targets");
  nlohmann::json robust = nlohmann::json::array();
  for (double disturb_mg : {5.0, 15.0, 50.0}) {
    int right = 0, wrong = 0, ok = 0, errors = 0;
    std::vector<double> bias_mg;
    for (int seed = 1; seed <= seeds; ++seed) {
      CalibrationSimSettings ss;
      ss.seed = static_cast<std::uint64_t>(1000 + seed);
      ss.poses = 18;
      SimulatedCalibration sim = simulate_calibration(ss);
      const std::size_t bad = static_cast<std::size_t>(seed) % 18;
      const double rate = sim.recording.nominal_rate_hz;
      const auto first = static_cast<std::size_t>(std::lround(sim.pose_start_s[bad] * rate));
      const auto end = static_cast<std::size_t>(std::lround(sim.pose_end_s[bad] * rate)) + 1;
      const Vec3 up = sim.recording.accel_mps2[first].normalized();
      for (std::size_t k = first; k < end; ++k) sim.recording.accel_mps2[k] += disturb_mg / mg * up;
      try {
        const Calibration c = calibrate(sim.recording);
        for (const PoseReport& p : c.poses) {
          if (p.rejected != "outlier") continue;
          const bool is_bad =
              p.pose.start_s >= sim.pose_start_s[bad] - 1e-9 && p.pose.end_s <= sim.pose_end_s[bad] + 1e-9;
          (is_bad ? right : wrong) += 1;
        }
        const double b = (c.accel.bias_mps2 - sim.truth.bias_mps2).cwiseAbs().maxCoeff() * mg;
        const double sc = (c.accel.scale - sim.truth.scale).cwiseAbs().maxCoeff() * 100.0;
        const double m = (c.accel.misalignment - sim.truth.misalignment).cwiseAbs().maxCoeff() * kRadToDeg;
        bias_mg.push_back(b);
        if (b <= 3.0 && sc <= 0.1 && m <= 0.1) ++ok;
      } catch (const InputError&) {
        ++errors;
      }
    }
    std::printf("%-6s %6.0f mg %6d | %16d | %16d | %6.3f %6.3f %7.3f | %d/%d (%d errors)\n", "full", disturb_mg, seeds,
                right, wrong, pct(bias_mg, 0.5), pct(bias_mg, 0.95), pct(bias_mg, 1.0), ok, seeds, errors);
    robust.push_back(
        {{"model", "full"},
         {"poses", 18},
         {"disturbance_mg", disturb_mg},
         {"runs", seeds},
         {"disturbed_pose_rejected", right},
         {"other_poses_rejected", wrong},
         {"bias_err_mg", {{"p50", pct(bias_mg, 0.5)}, {"p95", pct(bias_mg, 0.95)}, {"max", pct(bias_mg, 1.0)}}},
         {"within_targets", ok},
         {"errors", errors}});
  }
  results = {{"accuracy", results}, {"one_disturbed_pose", robust}};
  std::ofstream(out) << results.dump(2) << '\n';
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
