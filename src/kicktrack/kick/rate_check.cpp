#include "kicktrack/kick/rate_check.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/core/runs.hpp"

namespace kt {
namespace {

constexpr double kRadToDeg = 57.29577951308232;
/// A time step longer than this many nominal periods is a gap: no motion is compared across it.
constexpr double kGapPeriods = 5.0;

struct Slip {
  double time_factor;  ///< true time step over the one used (the rate slips)
  double gyro_factor;  ///< true angular rate over the one read (the unit slips)
  const char* what;    ///< the likely cause
};
constexpr std::array<Slip, 10> kSlips{{{2.0, 1.0, "a sample rate of half the one used"},
                                       {0.5, 1.0, "a sample rate of twice the one used"},
                                       {4.0, 1.0, "a sample rate of a quarter of the one used"},
                                       {0.25, 1.0, "a sample rate of 4 times the one used"},
                                       {10.0, 1.0, "a sample rate of a tenth of the one used"},
                                       {0.1, 1.0, "a sample rate of 10 times the one used"},
                                       {1000.0, 1.0, "time stamps in s read as ms"},
                                       {0.001, 1.0, "time stamps in ms read as s"},
                                       {1.0, kRadToDeg, "the gyroscope in rad/s read as deg/s"},
                                       {1.0, 1.0 / kRadToDeg, "the gyroscope in deg/s read as rad/s"}}};

struct Motion {
  std::size_t rest_a_end, rest_b_begin;  ///< the motion is [rest_a_end, rest_b_begin)
  Vec3 f_a, bias_radps;                  ///< mean specific force and angular rate of the rest before it
};

Vec3 mean_of(const std::vector<Vec3>& v, std::size_t begin, std::size_t end) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = begin; i < end; ++i) sum += v[i];
  return sum / static_cast<double>(std::max<std::size_t>(1, end - begin));
}

/// Appends |v| at the end of each stride over the stride's peak |v| for one
/// motion: the specific force integrated in the world frame of the rest before
/// it, with the time steps scaled by `time_factor` and the angular rate by
/// `gyro_factor`. The velocity restarts from zero at every still sample (the
/// stances inside the motion) and the attitude is levelled on each stance's mean
/// specific force; a stride shorter than min_stride_s as read is left out, so
/// every factor judges the same strides.
void stride_closures(const ImuRecording& rec, const std::vector<std::uint8_t>& still, const Motion& m,
                     double time_factor, double gyro_factor, double min_stride_s, std::vector<double>& out) {
  const double g = m.f_a.norm();  // the rest's own gravity: an accelerometer scale error cancels
  Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(m.f_a, Vec3::UnitZ());  // level at the first rest
  Vec3 v = Vec3::Zero();
  double peak_mps = 0.0, stride_s = 0.0;
  Vec3 stance_sum = Vec3::Zero();
  std::size_t stance_n = 0;
  const auto close_stride = [&] {
    if (peak_mps > 0.0 && stride_s >= min_stride_s) out.push_back(v.norm() / peak_mps);
    v.setZero();
    peak_mps = stride_s = 0.0;
  };
  Vec3 f_world = q * rec.accel_mps2[m.rest_a_end];  // the specific force at sample i in the world frame
  for (std::size_t i = m.rest_a_end; i < m.rest_b_begin; ++i) {
    const double dt_read = rec.t_s[i + 1] - rec.t_s[i];
    const double dt = time_factor * dt_read;
    const Vec3 phi = gyro_factor * (rec.gyro_radps[i] - m.bias_radps) * dt;
    const double angle = phi.norm();
    const Eigen::Quaterniond step =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle)) : Eigen::Quaterniond::Identity();
    if (still[i] == 1) {
      close_stride();
      stance_sum += rec.accel_mps2[i];
      ++stance_n;
    } else if (stance_n > 0) {  // re-level on the stance just left: each stride starts level
      q = Eigen::Quaterniond::FromTwoVectors(stance_sum / static_cast<double>(stance_n), Vec3::UnitZ());
      f_world = q * rec.accel_mps2[i];
      stance_sum.setZero();
      stance_n = 0;
    }
    q = (q * step).normalized();
    const Vec3 f_world_next = q * rec.accel_mps2[i + 1];
    if (still[i] != 1) {
      v += (0.5 * (f_world + f_world_next) - g * Vec3::UnitZ()) * dt;
      peak_mps = std::max(peak_mps, v.norm());
      stride_s += std::max(dt_read, 0.0);
    }
    f_world = f_world_next;
  }
  close_stride();
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<Motion> motions_between_rests(const ImuRecording& rec, const std::vector<std::uint8_t>& still,
                                          const RateCheckSettings& s) {
  const std::size_t n = std::min(rec.size(), still.size());
  const double rate_hz = rec.nominal_rate_hz > 0.0 ? rec.nominal_rate_hz : 100.0;
  const auto min_rest = static_cast<std::size_t>(std::max(2.0, s.min_rest_s * rate_hz));
  const auto window = static_cast<std::size_t>(std::max(2.0, s.rest_window_s * rate_hz));
  std::vector<std::pair<std::size_t, std::size_t>> rests;
  for_each_run(
      0, n, [&](std::size_t i) { return still[i] == 1; },
      [&](std::size_t b, std::size_t e) {
        if (e - b >= min_rest) rests.emplace_back(b, e);
      });
  std::vector<Motion> out;
  for (std::size_t r = 0; r + 1 < rests.size(); ++r) {
    const auto [a_begin, a_end] = rests[r];
    const std::size_t b_begin = rests[r + 1].first;
    if (!(rec.t_s[b_begin] - rec.t_s[a_end - 1] <= s.max_motion_s)) continue;
    const std::size_t from = a_end - std::min(window, a_end - a_begin);
    const Vec3 bias = mean_of(rec.gyro_radps, from, a_end);
    const Vec3 f_a = mean_of(rec.accel_mps2, from, a_end);
    bool gap = false;
    for (std::size_t i = a_end; i < b_begin && !gap; ++i) gap = !(rec.t_s[i + 1] - rec.t_s[i] <= kGapPeriods / rate_hz);
    if (gap || !(f_a.norm() > 0.0) || !std::isfinite(f_a.norm())) continue;
    out.push_back({a_end, b_begin, f_a, bias});
  }
  return out;
}

/// The stride closures of every motion (see stride_closures).
std::vector<double> closure_shares(const ImuRecording& rec, const std::vector<std::uint8_t>& still,
                                   const std::vector<Motion>& motions, double time_factor, double gyro_factor,
                                   const RateCheckSettings& s) {
  std::vector<double> shares;
  for (const Motion& m : motions) stride_closures(rec, still, m, time_factor, gyro_factor, s.min_stride_s, shares);
  return shares;
}

}  // namespace

void RateCheckSettings::validate() const {
  constexpr std::string_view what = "rate check";
  require_positive(min_rest_s, what, "min_rest_s");
  require_positive(rest_window_s, what, "rest_window_s");
  require_positive(max_motion_s, what, "max_motion_s");
  require(min_stride_s >= 0.0 && std::isfinite(min_stride_s), what, "min_stride_s must be >= 0 s");
  require(min_strides >= 1, what, "min_strides must be at least 1");
  require(max_closure_share > 0.0 && max_closure_share < 1.0, what, "max_closure_share must be in (0, 1)");
  require(fit_ratio > 0.0 && fit_ratio < 1.0, what, "fit_ratio must be in (0, 1)");
  require(max_fit_share > 0.0 && max_fit_share < max_closure_share, what,
          "max_fit_share must be in (0, max_closure_share)");
}

RateCheckResult check_rate_against_rests(const ImuRecording& rec, const std::vector<std::uint8_t>& still,
                                         const RateCheckSettings& s) {
  s.validate();
  RateCheckResult out;
  const std::vector<Motion> motions = motions_between_rests(rec, still, s);
  std::vector<double> as_read = closure_shares(rec, still, motions, 1.0, 1.0, s);
  out.strides = as_read.size();
  if (as_read.empty()) return out;
  out.median_closure_share = median(std::move(as_read));
  if (out.strides < s.min_strides || *out.median_closure_share <= s.max_closure_share) return out;
  double best = *out.median_closure_share;
  const Slip* best_slip = nullptr;
  for (const Slip& slip : kSlips) {
    std::vector<double> shares = closure_shares(rec, still, motions, slip.time_factor, slip.gyro_factor, s);
    const double med = shares.empty() ? 1.0 : median(std::move(shares));
    if (med < best) {
      best = med;
      best_slip = &slip;
    }
  }
  if (best_slip == nullptr || !(best < s.max_fit_share && best < s.fit_ratio * *out.median_closure_share)) return out;
  const std::string rate_text = best_slip->time_factor != 1.0
                                    ? fmt::format(" ({:.4g} Hz)", rec.nominal_rate_hz / best_slip->time_factor)
                                    : std::string();
  throw InputError({rec.source, {}, {}},
                   fmt::format("the foot does not come to rest at its still phases: it keeps {:.0f}% of its peak "
                               "speed at the end of a motion (median over {} motions) with the time steps and angular "
                               "rates as read at {:.4g} Hz, but {:.0f}% with {}{}; give the right --rate-hz, "
                               "--time-unit or --gyro-unit",
                               100.0 * *out.median_closure_share, out.strides, rec.nominal_rate_hz, 100.0 * best,
                               best_slip->what, rate_text));
}

}  // namespace kt
