#include "summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace kt::bench {

double percentile(const std::vector<double>& x, double p) {
  if (x.empty()) return std::nan("");
  const double r = p * static_cast<double>(x.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(r));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (r - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

Stats stats_of(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) {
    s.mean = s.median = s.p95 = s.max = std::nan("");
    return s;
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  s.median = percentile(v, 0.5);
  s.p95 = percentile(v, 0.95);
  s.max = v.back();
  return s;
}

Row summarise(const std::string& method, bool calibrated, const std::vector<RecordingScore>& recordings) {
  Row r;
  r.method = method;
  r.calibrated = calibrated;
  std::vector<double> pos, vel, vel_k, peak_rel, bs_rel, bs_abs, peak_signed, bs_signed;
  double path_i = 0, path_t = 0, peak_i = 0, peak_t = 0, bs_i = 0, bs_t = 0;
  std::size_t detected = 0;
  double zp2 = 0, zb2 = 0, zp_in = 0, zb_in = 0;  // sigma check sums
  for (const RecordingScore& rec : recordings) {
    r.false_detections += rec.false_detections;
    for (const KickScore& k : rec.kicks) {
      ++r.true_kicks;
      r.method_failures += k.method_failed;
      if (k.detections == 1) ++r.detected_once;
      if (k.detections > 1) ++r.detected_more;
      if (k.detections == 0) ++r.missed;
      if (k.position_rmse_m) pos.push_back(*k.position_rmse_m);
      if (k.velocity_rmse_mps) vel.push_back(*k.velocity_rmse_mps);
      if (k.velocity_rmse_along_kick_mps) vel_k.push_back(*k.velocity_rmse_along_kick_mps);
      if (k.peak_speed_mps) {
        ++detected;
        path_i += *k.path_length_m;
        path_t += k.true_path_length_m;
        peak_i += *k.peak_speed_mps;
        peak_t += k.true_peak_speed_mps;
        bs_i += *k.backswing_height_m;
        bs_t += k.true_backswing_height_m;
        const double pe = (*k.peak_speed_mps - k.true_peak_speed_mps) / k.true_peak_speed_mps;
        const double be = *k.backswing_height_m - k.true_backswing_height_m;
        peak_signed.push_back(pe);
        bs_signed.push_back(be);
        peak_rel.push_back(std::abs(pe));
        bs_abs.push_back(std::abs(be));
        bs_rel.push_back(std::abs(be) / k.true_backswing_height_m);
        if (k.peak_speed_sigma_mps && k.backswing_height_sigma_m && *k.peak_speed_sigma_mps > 0.0 &&
            *k.backswing_height_sigma_m > 0.0) {
          const double zp = (*k.peak_speed_mps - k.true_peak_speed_mps) / *k.peak_speed_sigma_mps;
          const double zb = be / *k.backswing_height_sigma_m;
          ++r.sigma_kicks;
          zp2 += zp * zp;
          zb2 += zb * zb;
          zp_in += std::abs(zp) <= 2.0;
          zb_in += std::abs(zb) <= 2.0;
        }
      } else {  // missed [5]
        peak_rel.push_back(1.0);
        bs_abs.push_back(std::abs(k.true_backswing_height_m));
        bs_rel.push_back(1.0);
      }
    }
  }
  if (r.sigma_kicks) {
    const double ns = static_cast<double>(r.sigma_kicks);
    r.peak_z_rms = std::sqrt(zp2 / ns);
    r.backswing_z_rms = std::sqrt(zb2 / ns);
    r.peak_within_2sigma = zp_in / ns;
    r.backswing_within_2sigma = zb_in / ns;
  }
  r.detected_once_share = r.true_kicks ? static_cast<double>(r.detected_once) / static_cast<double>(r.true_kicks) : 0.0;
  const double nd = detected ? static_cast<double>(detected) : std::nan("");
  r.path_imu_m = path_i / nd;
  r.path_true_m = path_t / nd;
  r.peak_imu_mps = peak_i / nd;
  r.peak_true_mps = peak_t / nd;
  r.backswing_imu_m = bs_i / nd;
  r.backswing_true_m = bs_t / nd;
  r.peak_error_of_means = std::abs(r.peak_imu_mps - r.peak_true_mps) / r.peak_true_mps;
  r.backswing_error_of_means = std::abs(r.backswing_imu_m - r.backswing_true_m) / r.backswing_true_m;
  r.position_rmse_m = stats_of(pos);
  r.velocity_rmse_mps = stats_of(vel);
  r.velocity_rmse_along_kick_mps = stats_of(vel_k);
  r.peak_rel_error = stats_of(peak_rel);
  r.backswing_rel_error = stats_of(bs_rel);
  r.backswing_abs_error_m = stats_of(bs_abs);
  r.peak_signed_rel_error = stats_of(peak_signed);
  r.backswing_signed_error_m = stats_of(bs_signed);
  return r;
}

std::string format_table(const std::string& title, const std::vector<Row>& rows) {
  std::string out = title + "\n";
  out += fmt::format("{:<15} {:>6} {:>11} {:>13} {:>13} {:>27} {:>27}\n", "", "det=1", "path (m)", "pos RMSE (m)",
                     "vel RMSE m/s", "peak speed (m/s)", "backswing height (m)");
  out +=
      fmt::format("{:<15} {:>6} {:>5} {:>5} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n",
                  "method", "share", "IMU", "true", "med", "p95", "med", "p95", "IMU", "true", "err50", "err95", "IMU",
                  "true", "err50", "err95");
  // A value that does not exist (no kick detected at all) prints as "-".
  auto f = [](double x, int width, int decimals) {
    return std::isfinite(x) ? fmt::format("{:>{}.{}f}", x, width, decimals) : fmt::format("{:>{}}", "-", width);
  };
  auto pct = [&](double x) { return std::isfinite(x) ? f(100.0 * x, 5, 1) + "%" : f(x, 6, 1); };
  for (const Row& r : rows) {
    const std::string name = r.method + (r.calibrated ? "+calib" : "");
    out +=
        fmt::format("{:<15} {:>5.0f}% {} {} {} {} {} {} {} {} {} {} {} {} {} {}\n", name, 100.0 * r.detected_once_share,
                    f(r.path_imu_m, 5, 2), f(r.path_true_m, 5, 2), f(r.position_rmse_m.median, 6, 3),
                    f(r.position_rmse_m.p95, 6, 3), f(r.velocity_rmse_mps.median, 6, 3),
                    f(r.velocity_rmse_mps.p95, 6, 3), f(r.peak_imu_mps, 6, 2), f(r.peak_true_mps, 6, 2),
                    pct(r.peak_rel_error.median), pct(r.peak_rel_error.p95), f(r.backswing_imu_m, 6, 3),
                    f(r.backswing_true_m, 6, 3), pct(r.backswing_rel_error.median), pct(r.backswing_rel_error.p95));
  }
  out += fmt::format("{:<15} (kicks per row: {}; missed / split / false detections:", "",
                     rows.empty() ? 0 : rows.front().true_kicks);
  for (const Row& r : rows)
    out += fmt::format(" {}{} {}/{}/{}", r.method, r.calibrated ? "+calib" : "", r.missed, r.detected_more,
                       r.false_detections);
  out += ")\n";
  std::string sig;
  for (const Row& r : rows)
    if (r.sigma_kicks)
      sig += fmt::format(" {}{}: rms z {:.2f} / {:.2f}, within 2 sigma {:.0f}% / {:.0f}%;", r.method,
                         r.calibrated ? "+calib" : "", r.peak_z_rms, r.backswing_z_rms, 100.0 * r.peak_within_2sigma,
                         100.0 * r.backswing_within_2sigma);
  if (!sig.empty())
    out += fmt::format("{:<15} (sigmas, peak / backswing, z = error/sigma:{})\n", "", sig.substr(0, sig.size() - 1));
  return out;
}

namespace {
nlohmann::json stats_json(const Stats& s) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"n", s.n}, {"mean", num(s.mean)}, {"median", num(s.median)}, {"p95", num(s.p95)}, {"max", num(s.max)}};
}
nlohmann::json opt(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const Row& r) {
  return {{"method", r.method},
          {"calibrated", r.calibrated},
          {"true_kicks", r.true_kicks},
          {"detected_once", r.detected_once},
          {"detected_more_than_once", r.detected_more},
          {"sigma_check",
           {{"kicks", r.sigma_kicks},
            {"peak_speed_z_rms", num(r.peak_z_rms)},
            {"backswing_height_z_rms", num(r.backswing_z_rms)},
            {"peak_speed_within_2_sigma", num(r.peak_within_2sigma)},
            {"backswing_height_within_2_sigma", num(r.backswing_within_2sigma)}}},
          {"missed", r.missed},
          {"method_failures", r.method_failures},
          {"false_detections", r.false_detections},
          {"detected_once_share", r.detected_once_share},
          {"path_length_m", {{"imu_mean", num(r.path_imu_m)}, {"truth_mean", num(r.path_true_m)}}},
          {"position_rmse_m", stats_json(r.position_rmse_m)},
          {"velocity_rmse_mps", stats_json(r.velocity_rmse_mps)},
          {"velocity_rmse_along_kick_mps", stats_json(r.velocity_rmse_along_kick_mps)},
          {"peak_speed",
           {{"imu_mean_mps", num(r.peak_imu_mps)},
            {"truth_mean_mps", num(r.peak_true_mps)},
            {"error_of_means", num(r.peak_error_of_means)},
            {"abs_rel_error", stats_json(r.peak_rel_error)},
            {"signed_rel_error_detected", stats_json(r.peak_signed_rel_error)}}},
          {"backswing_height",
           {{"imu_mean_m", num(r.backswing_imu_m)},
            {"truth_mean_m", num(r.backswing_true_m)},
            {"error_of_means", num(r.backswing_error_of_means)},
            {"abs_rel_error", stats_json(r.backswing_rel_error)},
            {"abs_error_m", stats_json(r.backswing_abs_error_m)},
            {"signed_error_m_detected", stats_json(r.backswing_signed_error_m)}}}};
}

nlohmann::json to_json(const KickScore& k) {
  return {{"seed", k.seed},
          {"kick", k.kick_number},
          {"detections", k.detections},
          {"method_failed", k.method_failed},
          {"saturated_samples", k.saturated_samples},
          {"truth",
           {{"peak_speed_mps", k.true_peak_speed_mps},
            {"backswing_height_m", k.true_backswing_height_m},
            {"path_length_m", k.true_path_length_m}}},
          {"imu",
           {{"peak_speed_mps", opt(k.peak_speed_mps)},
            {"peak_speed_sigma_mps", opt(k.peak_speed_sigma_mps)},
            {"backswing_height_m", opt(k.backswing_height_m)},
            {"backswing_height_sigma_m", opt(k.backswing_height_sigma_m)},
            {"path_length_m", opt(k.path_length_m)}}},
          {"position_rmse_m", opt(k.position_rmse_m)},
          {"velocity_rmse_mps", opt(k.velocity_rmse_mps)},
          {"velocity_rmse_along_kick_mps", opt(k.velocity_rmse_along_kick_mps)},
          {"heading_alignment_deg", opt(k.heading_deg)}};
}

}  // namespace kt::bench
