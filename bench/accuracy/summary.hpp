#pragma once
// Aggregating kick scores into one row of the accuracy table (paper Table 1
// layout) and writing rows as text and JSON. Definitions: docs/accuracy-metrics.md.
//
//  percentile p of n sorted values x_0..x_{n-1}: linear interpolation at
//  rank r = p (n - 1):  x_floor(r) + (r - floor(r)) (x_ceil(r) - x_floor(r))
//  (the "type 7" definition of Hyndman & Fan 1996, numpy's default).
//
//  How a kick the method misses is scored [5]: the trajectory errors need no
//  detection and are computed for every kick; the means of the kick metrics
//  ("IMU" and "truth" columns) are paired, over the detected kicks only; the
//  medians and 95th percentiles of the kick-metric errors are over ALL true
//  kicks, a missed kick counting as a relative error of 100 % (the method
//  reported nothing, as if it had reported 0) and as its true height as the
//  backswing error in metres.
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scoring.hpp"

namespace kt::bench {

struct Stats {
  std::size_t n = 0;
  double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};
Stats stats_of(std::vector<double> values);
double percentile(const std::vector<double>& sorted, double p);

struct Row {
  std::string method;       ///< "paper", "smoothed", ...
  bool calibrated = false;  ///< analyzed after kt::calib::calibrate / apply_calibration
  std::size_t true_kicks = 0, detected_once = 0, detected_more = 0, missed = 0, method_failures = 0;
  int false_detections = 0;
  double detected_once_share = 0.0;
  // paired means over detected kicks
  double path_imu_m = 0.0, path_true_m = 0.0;
  double peak_imu_mps = 0.0, peak_true_mps = 0.0;
  double backswing_imu_m = 0.0, backswing_true_m = 0.0;
  /// Error of the means, |mean IMU - mean truth| / mean truth: what the paper's
  /// Table 1 "Error" column would be if it were computed from its own means.
  double peak_error_of_means = 0.0, backswing_error_of_means = 0.0;
  Stats position_rmse_m, velocity_rmse_mps, velocity_rmse_along_kick_mps;
  Stats peak_rel_error, backswing_rel_error, backswing_abs_error_m;  ///< |error|, missed kicks included [5]
  Stats peak_signed_rel_error, backswing_signed_error_m;             ///< signed, detected kicks only
  /// The method's sigmas against its errors [6], over detected kicks with a sigma:
  /// z = error / sigma; rms z (1 for honest sigmas, < 1 conservative) and the share with |z| <= 2 (95 %).
  std::size_t sigma_kicks = 0;
  /// NaN when no detected kick had sigmas.
  double peak_z_rms = std::nan(""), backswing_z_rms = std::nan(""), peak_within_2sigma = std::nan(""),
         backswing_within_2sigma = std::nan("");
};

Row summarise(const std::string& method, bool calibrated, const std::vector<RecordingScore>& recordings);

/// The table of one scenario, paper Table 1 layout (text, with a header).
std::string format_table(const std::string& title, const std::vector<Row>& rows);

nlohmann::json to_json(const Row& row);
nlohmann::json to_json(const KickScore& k);

}  // namespace kt::bench
