#include "kicktrack/kick/plausibility.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "kicktrack/core/require.hpp"
#include "kicktrack/kick/session_info.hpp"

namespace kt {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

/// Gravity direction in the sensor frame over the still samples next to `from`
/// (walking back when `backwards`, forward otherwise; up to a few moving samples
/// are skipped first). Empty when fewer than `min_n` still samples are there.
std::optional<Vec3> rest_tilt(const ImuRecording& rec, const std::vector<std::uint8_t>& still, std::size_t from,
                              bool backwards, std::size_t max_n, std::size_t min_n) {
  const std::size_t n = std::min(rec.size(), still.size());
  if (n == 0 || from >= n) return std::nullopt;
  long i = static_cast<long>(from);
  const long step = backwards ? -1 : 1;
  for (int skip = 0; skip < 5 && i >= 0 && i < static_cast<long>(n) && still[i] != 1; ++skip) i += step;
  Vec3 sum = Vec3::Zero();
  std::size_t count = 0;
  for (; i >= 0 && i < static_cast<long>(n) && still[i] == 1 && count < max_n; i += step, ++count)
    sum += rec.accel_mps2[static_cast<std::size_t>(i)];
  if (count < min_n || !(sum.norm() > 0.0) || !std::isfinite(sum.norm())) return std::nullopt;
  return sum.normalized();
}

double angle_deg(const Vec3& a, const Vec3& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * kRadToDeg; }

/// The first still phase of the recording (a kick's reference when no kick precedes it).
std::optional<Vec3> first_rest(const ImuRecording& rec, const std::vector<std::uint8_t>& still, std::size_t max_n,
                               std::size_t min_n) {
  for (std::size_t i = 0; i < std::min(rec.size(), still.size()); ++i)
    if (still[i] == 1) return rest_tilt(rec, still, i, false, max_n, min_n);
  return std::nullopt;
}

}  // namespace

void PlausibilitySettings::validate() const {
  constexpr std::string_view what = "plausibility";
  require_positive(max_foot_speed_mps, what, "max_foot_speed_mps");
  require(max_rest_tilt_change_deg > 0.0 && max_rest_tilt_change_deg <= 180.0, what,
          "max_rest_tilt_change_deg must be in (0, 180]");
  require_positive(rest_window_s, what, "rest_window_s");
  require_positive(min_rest_s, what, "min_rest_s");
  require(min_rest_s <= rest_window_s, what, "min_rest_s must not exceed rest_window_s");
  rate.validate();
}

PlausibilityResult check_plausibility(const ImuRecording& rec, const Reconstruction& recon,
                                      const std::vector<KickMetrics>& kicks, const PlausibilitySettings& s) {
  s.validate();
  PlausibilityResult out;
  check_rate_against_rests(rec, recon.stationary, s.rate);
  const double rate_hz = rec.nominal_rate_hz > 0.0 ? rec.nominal_rate_hz : 100.0;
  const auto max_n = static_cast<std::size_t>(std::max(1.0, s.rest_window_s * rate_hz));
  const auto min_n = static_cast<std::size_t>(std::max(1.0, s.min_rest_s * rate_hz));
  const double t0 = rec.size() ? rec.t_s.front() : 0.0;
  std::optional<Vec3> previous = first_rest(rec, recon.stationary, max_n, min_n);
  for (std::size_t k = 0; k < kicks.size(); ++k) {
    const KickMetrics& m = kicks[k];
    KickPlausibility p;
    const std::string name = fmt::format("kick {} (at {})", k + 1, elapsed_text(m.start_s - t0));
    if (!(m.peak_speed_mps <= s.max_foot_speed_mps)) {
      p.flags.push_back("foot_speed_above_human_limit");
      out.warnings.push_back(
          {"foot_speed_above_human_limit",
           fmt::format("{}: peak foot speed {:.1f} m/s ({:.0f} km/h) is beyond what a human foot reaches ({:.0f} m/s): "
                       "the sensor was probably knocked or came loose; check the strap and leave this kick out",
                       name, m.peak_speed_mps, m.peak_speed_mps * 3.6, s.max_foot_speed_mps),
           m.peak_speed_time_s});
    }
    const auto before = rest_tilt(rec, recon.stationary, m.start_index, true, max_n, min_n);
    const auto after = rest_tilt(rec, recon.stationary, m.end_index, false, max_n, min_n);
    double change = -1.0;
    std::string between;
    if (before && previous && angle_deg(*before, *previous) > change) {
      change = angle_deg(*before, *previous);
      between = k == 0 ? "the start of the recording and this kick" : fmt::format("kick {} and this kick", k);
    }
    if (before && after && angle_deg(*before, *after) > change) {
      change = angle_deg(*before, *after);
      between = "the still phases before and after this kick";
    }
    if (change >= 0.0) p.rest_tilt_change_deg = change;
    if (change > s.max_rest_tilt_change_deg) {
      p.flags.push_back("sensor_moved");
      out.warnings.push_back(
          {"sensor_moved",
           fmt::format("{}: the sensor's resting tilt changed by {:.0f}° between {}: it probably moved on the foot; "
                       "strap it firmly, and treat this kick's numbers with care",
                       name, change, between),
           m.start_s});
    }
    if (after) previous = after;
    else if (before) previous = before;
    out.kicks.push_back(std::move(p));
  }
  return out;
}

}  // namespace kt
