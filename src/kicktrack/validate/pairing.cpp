#include "kicktrack/validate/pairing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "kicktrack/core/error.hpp"

namespace kt::validate {

std::string num(double v, int digits) {
  char buf[64];
  if (std::abs(v) < 1e9) std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  else std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::optional<double> fast_part_s(const std::vector<double>& t_s, const std::vector<Vec3>& v_mps,
                                  const std::vector<std::uint8_t>& in_kick) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < t_s.size(); ++i)
    if (in_kick[i]) idx.push_back(i);
  if (idx.size() < 3) return std::nullopt;
  std::size_t peak = 0;
  for (std::size_t k = 1; k < idx.size(); ++k)
    if (v_mps[idx[k]].norm() > v_mps[idx[peak]].norm()) peak = k;
  const double half = 0.5 * v_mps[idx[peak]].norm();
  std::size_t first = peak, last = peak;
  while (first > 0 && v_mps[idx[first - 1]].norm() >= half) --first;
  while (last + 1 < idx.size() && v_mps[idx[last + 1]].norm() >= half) ++last;
  if (first == 0 || last + 1 == idx.size()) return std::nullopt;
  // the half-peak crossing between the instants a (below) and b (at or above), linearly
  const auto crossing = [&](std::size_t a, std::size_t b) {
    const double sa = v_mps[a].norm(), sb = v_mps[b].norm();
    return t_s[a] + (half - sa) / (sb - sa) * (t_s[b] - t_s[a]);
  };
  return crossing(idx[last + 1], idx[last]) - crossing(idx[first - 1], idx[first]);
}

void check_view_roles(const KickValidation& r, const ValidationSettings& s, const std::string& video_src,
                      const std::string& kick) {
  const Vec3& d = r.kick_direction_video;
  const double horizontal = std::hypot(d.x(), d.y());
  if (!(horizontal > 0.0)) return;
  const double angle_deg = std::acos(std::min(1.0, std::abs(d.x()) / horizontal)) * 180.0 / std::numbers::pi;
  if (angle_deg > s.max_kick_axis_angle_deg)
    throw InputError({video_src, {}, {}},
                     "in the video, " + kick + " runs " + num(angle_deg, 0) +
                         " degrees across the side view's forward axis: the side and front views look swapped "
                         "(--side is the camera looking across the kick), or --side-axes / --front-axes map them "
                         "wrongly");
}

namespace {

/// 100 |a - b| / b.
double pct_apart(double a, double b) { return 100.0 * std::abs(a - b) / b; }

void check_fast_part(KickValidation& r, const ValidationSettings& s, const std::string& video_src,
                     const std::string& kick) {
  r.fast_part_imu_s = fast_part_s(r.t_s, r.v_imu_mps, r.in_kick);
  r.fast_part_video_s = fast_part_s(r.t_s, r.v_video_mps, r.in_kick);
  if (!r.fast_part_imu_s || !r.fast_part_video_s) return;  // cut by the video's ends: not comparable
  const double err = pct_apart(*r.fast_part_imu_s, *r.fast_part_video_s);
  const std::string what = "the fast part of the kick (speed above half its peak) lasts " + num(*r.fast_part_imu_s) +
                           " s in the IMU and " + num(*r.fast_part_video_s) + " s in the video (" + num(err, 0) +
                           " % apart)";
  if (!(err <= s.max_fast_part_pct)) throw InputError({video_src, {}, {}}, what + ": the video is not of " + kick);
  if (err > s.warn_fast_part_pct)
    r.warnings.push_back({"pairing_fast_part", what + ": check that the video shows " + kick, r.kick_start_s});
}

}  // namespace

void check_pairing(KickValidation& r, const ValidationSettings& s, const std::string& video_src,
                   const std::string& kick) {
  if (!(std::abs(r.time_offset_s) <= s.max_clock_offset_s))
    throw InputError({video_src, {}, {}}, "the video clock is " + num(r.time_offset_s) +
                                              " s off the IMU's (more than " + num(s.max_clock_offset_s) +
                                              " s): not a video of " + kick);
  const double err = std::abs(r.peak_speed_error_pct);
  if (!(err <= s.max_peak_speed_pct))
    throw InputError({video_src, {}, {}}, "the video's peak speed " + num(r.video.peak_speed_mps) +
                                              " m/s and the IMU's " + num(r.imu.peak_speed_mps) + " m/s differ by " +
                                              num(err) + " %: the video is not of " + kick);
  if (err > s.warn_peak_speed_pct)
    r.warnings.push_back(
        {"pairing_peak_speed",
         "the IMU and video peak speeds differ by " + num(err) + " %: check that the video shows " + kick,
         r.kick_start_s});
  check_fast_part(r, s, video_src, kick);
}

}  // namespace kt::validate
