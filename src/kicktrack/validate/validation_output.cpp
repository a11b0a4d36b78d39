#include "kicktrack/validate/validation_output.hpp"

#include <fmt/format.h>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace kt::validate {

namespace {

using json = nlohmann::ordered_json;

json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json vec(const Vec3& v) { return json::array({num(v.x()), num(v.y()), num(v.z())}); }

const char* alignment_name(TimeAlignment a) {
  switch (a) {
    case TimeAlignment::speed_correlation:
      return "speed_correlation";
    case TimeAlignment::motion_start:
      return "motion_start";
    default:
      return "fixed";
  }
}

json ba_json(const BlandAltman& b, const char* unit) {
  const std::string u = unit;
  json j;
  j["bias_" + u] = num(b.bias);
  j["loa_lower_" + u] = num(b.loa_lower);
  j["loa_upper_" + u] = num(b.loa_upper);
  j["outside_pct"] = num(b.outside_pct);
  j["sd_" + u] = num(b.sd);
  j["n"] = b.n;
  j["proportional_bias"] = {
      {"slope", num(b.slope)}, {"intercept_" + u, num(b.intercept)}, {"slope_se", num(b.slope_se)}};
  return j;
}

json kick_json(const KickValidation& k, const KickInputs& in) {
  json j;
  j["imu_dir"] = in.imu_dir;
  j["side"] = in.side_file;
  j["front"] = in.front_file;
  if (!in.label.empty()) j["label"] = in.label;
  j["kick"] = k.kick_index + 1;  // the kick's number in kicks.json (from 1)
  j["kick_start_s"] = num(k.kick_start_s);
  j["kick_end_s"] = num(k.kick_end_s);
  j["compared_until_s"] = num(k.compared_until_s);
  j["time_offset_s"] = num(k.time_offset_s);
  j["position_rmse_m"] = num(k.position_rmse_m);
  j["position_rmse_axis_m"] = {{"x", num(k.position_rmse_axis_m.x())},
                               {"y", num(k.position_rmse_axis_m.y())},
                               {"z", num(k.position_rmse_axis_m.z())}};
  j["velocity_rmse_mps"] = num(k.velocity_rmse_mps);
  j["velocity_rmse_kick_direction_mps"] = num(k.velocity_rmse_kick_direction_mps);
  j["speed_rmse_mps"] = num(k.speed_rmse_mps);
  j["peak_speed_imu_mps"] = num(k.imu.peak_speed_mps);
  j["peak_speed_video_mps"] = num(k.video.peak_speed_mps);
  j["peak_speed_error_pct"] = num(k.peak_speed_error_pct);
  j["peak_speed_time_imu_s"] = num(k.imu.peak_speed_time_s);
  j["peak_speed_time_video_s"] = num(k.video.peak_speed_time_s);
  j["backswing_height_imu_m"] = num(k.imu.backswing_height_m);
  j["backswing_height_video_m"] = num(k.video.backswing_height_m);
  j["backswing_height_error_pct"] = num(k.backswing_height_error_pct);
  j["path_length_imu_m"] = num(k.imu.path_length_m);
  j["path_length_video_m"] = num(k.video.path_length_m);
  j["path_length_error_pct"] = num(k.path_length_error_pct);
  j["bland_altman"] = {{"x", ba_json(k.bland_altman[0], "m")},
                       {"y", ba_json(k.bland_altman[1], "m")},
                       {"z", ba_json(k.bland_altman[2], "m")}};
  j["samples_in_kick"] = k.samples_in_kick;
  j["fast_part_imu_s"] = k.fast_part_imu_s ? json(num(*k.fast_part_imu_s)) : json(nullptr);
  j["fast_part_video_s"] = k.fast_part_video_s ? json(num(*k.fast_part_video_s)) : json(nullptr);
  j["frame"] = "video: x forward (side view), y kicker's left (front view), z up; origin at the rest position";
  j["alignment"] = {
      {"time", alignment_name(k.time_alignment)},
      {"speed_correlation", num(k.speed_correlation)},
      {"fit_end_s", num(k.fit_end_s)},
      {"heading_rad", num(k.space.heading_rad)},
      {"origin", k.space.origin == OriginAlignment::rest_before_kick ? "rest_before_kick" : "least_squares"},
      {"horizontal_rms_residual_m", num(k.space.horizontal_rms_residual_m)},
      {"mirrored_rms_residual_m", num(k.space.mirrored_rms_residual_m)},
      {"common_instants", "IMU sample times; video positions and velocities linearly interpolated"},
  };
  j["kick_direction_video"] = vec(k.kick_direction_video);
  j["video"] = {{"frame_rate_hz", num(k.video_rate_hz)},
                {"front_minus_side_s", num(k.front_minus_side_s)},
                {"front_minus_side_height_m", num(k.front_minus_side_common_m)},
                {"height_rms_difference_m", num(k.common_axis_rms_difference_m)},
                {"velocity_filter", fmt::format("Butterworth 2nd order forward-backward (4th order zero-phase), "
                                                "{:.1f} Hz, then central differences",
                                                k.video_cutoff_hz)},
                {"cutoff_hz", num(k.video_cutoff_hz)}};
  j["warnings"] = json::array();
  for (const Warning& w : k.warnings)
    j["warnings"].push_back({{"code", w.code}, {"message", w.message}, {"time_s", w.time_s ? num(*w.time_s) : json()}});
  return j;
}

}  // namespace

std::string validation_json(const KickValidation& kick, const KickInputs& inputs) {
  return kick_json(kick, inputs).dump(2) + "\n";
}

std::string set_json(const std::vector<KickValidation>& kicks, const std::vector<KickInputs>& inputs,
                     const SetSummary& s, const std::vector<FailedKick>& failed) {
  json j;
  j["kicks"] = json::array();
  for (std::size_t i = 0; i < kicks.size(); ++i) j["kicks"].push_back(kick_json(kicks[i], inputs[i]));
  json m;
  m["kicks"] = s.kicks;
  m["path_length_imu_m"] = num(s.path_length_imu_m);
  m["path_length_video_m"] = num(s.path_length_video_m);
  m["position_rmse_m"] = num(s.position_rmse_m);
  m["velocity_rmse_mps"] = num(s.velocity_rmse_mps);
  m["velocity_rmse_kick_direction_mps"] = num(s.velocity_rmse_kick_direction_mps);
  m["peak_speed_imu_mps"] = num(s.peak_speed_imu_mps);
  m["peak_speed_video_mps"] = num(s.peak_speed_video_mps);
  m["peak_speed_abs_error_pct"] = num(s.peak_speed_abs_error_pct);
  m["backswing_height_imu_m"] = num(s.backswing_height_imu_m);
  m["backswing_height_video_m"] = num(s.backswing_height_video_m);
  m["backswing_height_abs_error_pct"] = num(s.backswing_height_abs_error_pct);
  if (s.position_loa) {
    json loa;
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const RepeatedMeasuresLoa& r = (*s.position_loa)[a];
      loa[names[a]] = {{"bias_m", num(r.bias)},
                       {"loa_lower_m", num(r.loa_lower)},
                       {"loa_upper_m", num(r.loa_upper)},
                       {"sd_within_m", num(r.sd_within)},
                       {"sd_between_m", num(r.sd_between)},
                       {"sd_total_m", num(r.sd_total)},
                       {"kicks", r.subjects},
                       {"samples", r.observations}};
    }
    m["repeated_measures_loa"] = loa;
  }
  if (s.peak_speed_ba) m["peak_speed_bland_altman"] = ba_json(*s.peak_speed_ba, "mps");
  if (s.backswing_height_ba) m["backswing_height_bland_altman"] = ba_json(*s.backswing_height_ba, "m");
  j["summary"] = m;
  j["failed"] = json::array();
  for (const FailedKick& f : failed)
    j["failed"].push_back({{"imu_dir", f.inputs.imu_dir},
                           {"side", f.inputs.side_file},
                           {"front", f.inputs.front_file},
                           {"label", f.inputs.label},
                           {"error", f.error}});
  return j.dump(2) + "\n";
}

std::string aligned_csv(const KickValidation& k) {
  std::string out =
      "t_imu_s,t_video_s,in_kick,x_imu_m,y_imu_m,z_imu_m,x_video_m,y_video_m,z_video_m,"
      "vx_imu_mps,vy_imu_mps,vz_imu_mps,vx_video_mps,vy_video_mps,vz_video_mps\n";
  for (std::size_t i = 0; i < k.t_s.size(); ++i) {
    const Vec3 &pi = k.p_imu_m[i], &pv = k.p_video_m[i], &vi = k.v_imu_mps[i], &vv = k.v_video_mps[i];
    if (!(std::isfinite(k.t_s[i]) && std::isfinite(k.time_offset_s) && pi.allFinite() && pv.allFinite() &&
          vi.allFinite() && vv.allFinite()))  // no output holds NaN or inf
      throw std::logic_error(fmt::format("aligned.csv: row {} is not finite", i + 1));
    out += fmt::format(
        "{:.6f},{:.6f},{:d},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f}\n",
        k.t_s[i], k.t_s[i] + k.time_offset_s, k.in_kick[i], pi.x(), pi.y(), pi.z(), pv.x(), pv.y(), pv.z(), vi.x(),
        vi.y(), vi.z(), vv.x(), vv.y(), vv.z());
  }
  return out;
}

std::string table1_text(const std::vector<KickValidation>& kicks, const std::vector<KickInputs>& inputs,
                        const SetSummary& s, const std::vector<FailedKick>& failed) {
  std::string out = fmt::format("Table 1 (Yu et al. 2022) for {} kick(s): IMU against video\n", s.kicks);
  out += fmt::format("{:<16} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7} {:>7}\n", "kick", "len_imu",
                     "len_vid", "pos_rmse", "vel_rmse", "vel_kdir", "vpk_imu", "vpk_vid", "err%", "bs_imu", "bs_vid",
                     "err%");
  out += fmt::format("{:<16} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7} {:>7}\n", "", "m", "m", "m",
                     "m/s", "m/s", "m/s", "m/s", "", "m", "m", "");
  for (std::size_t i = 0; i < kicks.size(); ++i) {
    const KickValidation& k = kicks[i];
    const std::string name = inputs[i].label.empty() ? std::to_string(i + 1) : inputs[i].label;
    out += fmt::format(
        "{:<16} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>7.1f} {:>7.3f} {:>7.3f} {:>7.1f}\n",
        name.substr(0, 16), k.imu.path_length_m, k.video.path_length_m, k.position_rmse_m, k.velocity_rmse_mps,
        k.velocity_rmse_kick_direction_mps, k.imu.peak_speed_mps, k.video.peak_speed_mps, k.peak_speed_error_pct,
        k.imu.backswing_height_m, k.video.backswing_height_m, k.backswing_height_error_pct);
  }
  out += fmt::format(
      "{:<16} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>8.3f} {:>7.1f} {:>7.3f} {:>7.3f} {:>7.1f}\n",
      "mean (|err|)", s.path_length_imu_m, s.path_length_video_m, s.position_rmse_m, s.velocity_rmse_mps,
      s.velocity_rmse_kick_direction_mps, s.peak_speed_imu_mps, s.peak_speed_video_mps, s.peak_speed_abs_error_pct,
      s.backswing_height_imu_m, s.backswing_height_video_m, s.backswing_height_abs_error_pct);
  // Yu et al. 2022, Table 1 (10 instep kicks); its velocity RMSE is "in the direction of the kick" (sec. 3.2).
  out += fmt::format(
      "{:<16} {:>8.3f} {:>8} {:>8.3f} {:>8} {:>8.3f} {:>8.3f} {:>8.3f} {:>7.1f} {:>7.3f} {:>7.3f} {:>7.1f}\n",
      "paper (n = 10)", 3.63, "-", 0.07, "-", 0.034, 7.468, 7.409, 4.0, 0.741, 0.756, 2.8);
  if (s.position_loa) {
    out += "Repeated-measures 95% limits of agreement of position (Bland & Altman 2007), IMU minus video:\n";
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      const RepeatedMeasuresLoa& r = (*s.position_loa)[a];
      out += fmt::format("  {}: bias {:+.4f} m, limits [{:+.4f}, {:+.4f}] m (sd within {:.4f}, between {:.4f})\n",
                         names[a], r.bias, r.loa_lower, r.loa_upper, r.sd_within, r.sd_between);
    }
  }
  for (const FailedKick& f : failed) out += fmt::format("not validated: {}: {}\n", f.inputs.label, f.error);
  return out;
}

}  // namespace kt::validate
