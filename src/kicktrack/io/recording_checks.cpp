#include "kicktrack/io/recording_checks.hpp"

#include "kicktrack/io/sensor_checks.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::io::detail {
namespace {

constexpr std::size_t kMaxStatSamples = 200000;
/// The share of samples with the smallest |gyro| over which the |accel| at rest is judged.
constexpr double kStillestShare = 0.2;
constexpr std::size_t kGapsListed = 5;

std::vector<double> sampled_norms(const std::vector<Vec3>& v) {
  const std::size_t stride = std::max<std::size_t>(1, v.size() / kMaxStatSamples);
  std::vector<double> out;
  out.reserve(v.size() / stride + 1);
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i].norm());
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

bool looks_like_g(double median) { return median >= 0.5 && median <= 2.0; }
bool looks_like_mps2(double median) { return median >= 4.9 && median <= 19.6; }

}  // namespace

double kth_smallest_positive_step(const std::vector<double>& t, std::size_t k) {
  constexpr std::size_t kBuckets = 1u << 16, kOther = kBuckets;  // kOther counts the steps not taking part
  std::vector<std::uint32_t> histogram(kBuckets + 1);
  std::uint64_t prefix = 0;  // the bits of the answer found so far (the top 16 * level bits)
  for (int level = 0; level < 4; ++level) {
    const int shift = 48 - 16 * level;
    std::fill(histogram.begin(), histogram.end(), 0u);
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double dt = t[i] - t[i - 1];
      std::uint64_t bits;
      std::memcpy(&bits, &dt, sizeof bits);
      // a positive step whose higher bits equal the answer's (at level 0: every positive step);
      // branch-free, as about a third of the steps may share a bucket with the median
      const bool takes_part = dt > 0.0 && (level == 0 || (bits >> (shift + 16)) == prefix);
      ++histogram[takes_part ? (bits >> shift) & 0xFFFFu : kOther];
    }
    std::size_t bucket = 0;
    for (; bucket + 1 < kBuckets && k >= histogram[bucket]; ++bucket) k -= histogram[bucket];
    prefix = (prefix << 16) | bucket;
  }
  double value;
  std::memcpy(&value, &prefix, sizeof value);
  return value;
}

void set_full_scales(ImuRecording& rec, const ReadSettings& settings) {
  if (settings.accel_range_g) rec.accel_full_scale_mps2 = *settings.accel_range_g * kStandardGravity_mps2;
  if (settings.gyro_range_dps) rec.gyro_full_scale_radps = *settings.gyro_range_dps * kDegToRad;
}

void synthesize_times(ImuRecording& rec, double rate_hz) {
  const std::size_t n = rec.accel_mps2.size();
  rec.t_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) rec.t_s[i] = static_cast<double>(i) / rate_hz;
}

void finish_times(ImuRecording& rec, std::optional<double> rate_hz, double gap_warning_periods) {
  const std::vector<double>& t = rec.t_s;
  std::size_t positive = 0, repeated = 0;
  std::optional<double> first_repeat_s;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    if (dt > 0.0) {
      ++positive;
    } else {
      ++repeated;
      if (!first_repeat_s) first_repeat_s = t[i];
    }
  }
  if (!rate_hz && positive == 0)
    throw InputError({rec.source, {}, {}},
                     fmt::format("{} sample(s) with fewer than two distinct time stamps: the sample rate cannot "
                                 "be measured; at least two samples (or --rate-hz) expected",
                                 t.size()));
  if (positive > 0) {
    // the median step, the one quantile(steps, 0.5) would pick (the element of rank round((n - 1) / 2))
    const auto k = static_cast<std::size_t>(0.5 * static_cast<double>(positive - 1) + 0.5);
    const double measured_hz = 1.0 / kth_smallest_positive_step(t, k);
    if (rate_hz && !(std::abs(measured_hz / *rate_hz - 1.0) <= 0.05))
      throw InputError({rec.source, {}, {}},
                       fmt::format("the time stamps give {:.4g} Hz but --rate-hz is {:g}; leave --rate-hz out for a "
                                   "file with a time column, or fix the time unit",
                                   measured_hz, *rate_hz));
    if (!(measured_hz >= kMinPlausibleRate_hz && measured_hz <= kMaxPlausibleRate_hz))
      throw InputError({rec.source, {}, {}},
                       fmt::format("the time stamps give {:.4g} Hz (median step {:.4g} s), outside the {:g}-{:g} Hz of "
                                   "a foot IMU: {}",
                                   measured_hz, 1.0 / measured_hz, kMinPlausibleRate_hz, kMaxPlausibleRate_hz,
                                   measured_hz < kMinPlausibleRate_hz
                                       ? "are they in ms or sample numbers rather than seconds (see --time-unit)?"
                                       : "are they in s rather than ms or us (see --time-unit)?"));
    rec.nominal_rate_hz = rate_hz ? *rate_hz : measured_hz;
  } else {
    rec.nominal_rate_hz = *rate_hz;
  }
  if (repeated > 0) {
    rec.warnings.push_back(
        {"repeated_timestamps",
         fmt::format("{} repeated time stamps ({:.2f}% of steps), the first at {:.6g} s; kept, the time steps are "
                     "used as measured",
                     repeated, 100.0 * static_cast<double>(repeated) / static_cast<double>(t.size() - 1),
                     *first_repeat_s),
         first_repeat_s});
  }
  const double period_s = 1.0 / rec.nominal_rate_hz;
  const double gap_limit_s = gap_warning_periods * period_s;
  std::size_t gaps = 0;
  double longest_s = 0.0, longest_at_s = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dt = t[i] - t[i - 1];
    if (dt <= gap_limit_s) continue;
    ++gaps;
    if (dt > longest_s) {
      longest_s = dt;
      longest_at_s = t[i - 1];
    }
    if (gaps <= kGapsListed)
      rec.warnings.push_back(
          {"time_gap",
           fmt::format("time gap of {:.6g} s ({:.1f} sample periods) after {:.6g} s", dt, dt / period_s, t[i - 1]),
           t[i - 1]});
  }
  if (gaps > kGapsListed)
    rec.warnings.push_back(
        {"time_gap",
         fmt::format("{} time gaps in all (steps above {} periods of {:.6g} s); {} more not listed; "
                     "the longest is {:.6g} s after {:.6g} s",
                     gaps, gap_warning_periods, period_s, gaps - kGapsListed, longest_s, longest_at_s),
         longest_at_s});
}

double median_accel_norm(const ImuRecording& rec) {
  std::vector<double> a = sampled_norms(rec.accel_mps2);
  if (rec.gyro_radps.size() != rec.accel_mps2.size()) return quantile(std::move(a), 0.5);
  const std::vector<double> w = sampled_norms(rec.gyro_radps);
  const double stillest = quantile(w, kStillestShare);
  std::vector<double> at_rest;
  at_rest.reserve(a.size() / 4 + 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (w[i] <= stillest) at_rest.push_back(a[i]);
  return quantile(std::move(at_rest), 0.5);
}
double p99_gyro_norm(const ImuRecording& rec) { return quantile(sampled_norms(rec.gyro_radps), 0.99); }

AccelUnit resolve_accel_unit(ImuRecording& rec, AccelUnit declared, const std::string& where) {
  if (rec.accel_mps2.empty()) return declared == AccelUnit::Auto ? AccelUnit::Mps2 : declared;
  const double median = median_accel_norm(rec);
  const InputError::Where file{rec.source, {}, {}};
  switch (declared) {
    case AccelUnit::G:
      if (looks_like_mps2(median))
        throw InputError(file, fmt::format("accelerometer declared in g ({}) but the median |a| is {:.3g}, which "
                                           "is gravity in m/s^2; expected about 1 g at rest (use --accel-unit mps2?)",
                                           where, median));
      return declared;
    case AccelUnit::Mps2:
      if (looks_like_g(median))
        throw InputError(file, fmt::format("accelerometer declared in m/s^2 ({}) but the median |a| is {:.3g}, "
                                           "which is gravity in g; expected about 9.8 m/s^2 at rest "
                                           "(use --accel-unit g?)",
                                           where, median));
      return declared;
    case AccelUnit::Auto:
      break;
  }
  AccelUnit unit;
  if (looks_like_g(median)) unit = AccelUnit::G;
  else if (looks_like_mps2(median)) unit = AccelUnit::Mps2;
  else
    throw InputError(file, fmt::format("cannot infer the accelerometer unit: the median |a| is {:.3g}, neither "
                                       "about 1 (g) nor about 9.8 (m/s^2); give --accel-unit g or mps2",
                                       median));
  rec.warnings.push_back({"inferred_unit",
                          fmt::format("accelerometer unit inferred as {}: median |a| = {:.3g} (give --accel-unit to "
                                      "override)",
                                      unit == AccelUnit::G ? "g" : "m/s^2", median),
                          std::nullopt});
  return unit;
}

GyroUnit resolve_gyro_unit(ImuRecording& rec, GyroUnit declared, AccelUnit accel) {
  if (declared != GyroUnit::Auto) return declared;
  const double p99 = rec.gyro_radps.empty() ? 0.0 : p99_gyro_norm(rec);
  GyroUnit unit;
  std::string reason;
  if (p99 > 50.0) {
    unit = GyroUnit::Dps;
    reason = fmt::format("99th percentile of |w| = {:.3g}, more than 50 rad/s is beyond a foot's motion", p99);
  } else {
    unit = accel == AccelUnit::G ? GyroUnit::Dps : GyroUnit::Radps;
    reason = fmt::format(
        "99th percentile of |w| = {:.3g} fits either unit; taken to match the accelerometer's "
        "{} ({})",
        p99, accel == AccelUnit::G ? "g" : "m/s^2", accel == AccelUnit::G ? "x-io style" : "SI");
  }
  rec.warnings.push_back({"inferred_unit",
                          fmt::format("gyroscope unit inferred as {}: {} (give --gyro-unit to override)",
                                      unit == GyroUnit::Dps ? "deg/s" : "rad/s", reason),
                          std::nullopt});
  return unit;
}

void scale_high_g_to_si(ImuRecording& rec, AccelUnit unit, Cursor first_row) {
  const double factor = unit == AccelUnit::G ? kStandardGravity_mps2 : 1.0;
  const double limit = kMaxPlausibleAccel_g * kStandardGravity_mps2;
  for (std::size_t i = 0; i < rec.high_g_accel_mps2.size(); ++i) {
    Vec3& a = rec.high_g_accel_mps2[i];
    a *= factor;
    if (!(a.norm() <= limit))
      fail_at(rec.source, line_of_row(first_row, i),
              fmt::format("high-g accelerometer |a| = {:.4g} g is beyond any MEMS part ({} g): is --high-g-unit right?",
                          a.norm() / kStandardGravity_mps2, kMaxPlausibleAccel_g));
  }
}

void scale_to_si(ImuRecording& rec, AccelUnit accel, GyroUnit gyro) {
  if (accel == AccelUnit::G)
    for (Vec3& a : rec.accel_mps2) a *= kStandardGravity_mps2;
  if (gyro == GyroUnit::Dps)
    for (Vec3& w : rec.gyro_radps) w *= kDegToRad;
}

namespace {
constexpr double kMaxAccel_mps2 = kMaxPlausibleAccel_g * kStandardGravity_mps2;
constexpr double kMaxGyro_radps = kMaxPlausibleGyro_dps * kDegToRad;
// Squared norms against slightly lowered squared limits first (no square root per sample);
// only a sample near or beyond a limit gets the exact test of its norm.
constexpr double kScreenAccel2 = kMaxAccel_mps2 * kMaxAccel_mps2 * (1.0 - 1e-9);
constexpr double kScreenGyro2 = kMaxGyro_radps * kMaxGyro_radps * (1.0 - 1e-9);
}  // namespace

void scale_to_si_and_check(ImuRecording& rec, AccelUnit accel, GyroUnit gyro, Cursor first_row) {
  const bool g = accel == AccelUnit::G, dps = gyro == GyroUnit::Dps;
  bool near_limit = false;
  for (std::size_t i = 0; i < rec.accel_mps2.size(); ++i) {
    Vec3& a = rec.accel_mps2[i];
    Vec3& w = rec.gyro_radps[i];
    if (g) a *= kStandardGravity_mps2;  // as scale_to_si
    if (dps) w *= kDegToRad;
    near_limit |= a.squaredNorm() > kScreenAccel2 || w.squaredNorm() > kScreenGyro2;
  }
  if (near_limit) check_magnitudes(rec, first_row);  // throws, naming the line, if one is beyond
}

void check_magnitudes(const ImuRecording& rec, Cursor first_row) {
  const double max_a = kMaxAccel_mps2, max_w = kMaxGyro_radps;
  const double screen_a2 = kScreenAccel2, screen_w2 = kScreenGyro2;
  for (std::size_t i = 0; i < rec.accel_mps2.size(); ++i) {
    if (!(rec.accel_mps2[i].squaredNorm() > screen_a2) && !(rec.gyro_radps[i].squaredNorm() > screen_w2)) continue;
    const double a = rec.accel_mps2[i].norm(), w = rec.gyro_radps[i].norm();
    if (a > max_a)
      fail_at(rec.source, line_of_row(first_row, i),
              fmt::format("|accel| = {:.4g} m/s^2 ({:.4g} g) is beyond any MEMS accelerometer (at most {} g "
                          "expected); is the unit right?",
                          a, a / kStandardGravity_mps2, kMaxPlausibleAccel_g));
    if (w > max_w)
      fail_at(rec.source, line_of_row(first_row, i),
              fmt::format("|gyro| = {:.4g} rad/s ({:.4g} deg/s) is beyond any MEMS gyroscope (at most {} deg/s "
                          "expected); is the unit right?",
                          w, w * kRadToDeg, kMaxPlausibleGyro_dps));
  }
}

}  // namespace kt::io::detail

namespace kt::io {

void check_sensor_alive(ImuRecording& rec) {
  const std::size_t n = rec.size();
  // a few rows (a snippet, a test table) say nothing about the sensor
  if (n < kMinSamplesToJudgeSensor || rec.t_s.back() - rec.t_s.front() < 1.0) return;
  const InputError::Where file{rec.source, {}, {}};
  Vec3 amin = rec.accel_mps2[0], amax = amin, gmin = rec.gyro_radps[0], gmax = gmin;
  for (std::size_t i = 1; i < n; ++i) {
    amin = amin.cwiseMin(rec.accel_mps2[i]);
    amax = amax.cwiseMax(rec.accel_mps2[i]);
    gmin = gmin.cwiseMin(rec.gyro_radps[i]);
    gmax = gmax.cwiseMax(rec.gyro_radps[i]);
  }
  const double median_g = detail::median_accel_norm(rec) / kStandardGravity_mps2;
  if (!(median_g >= kMinMedianAccel_g && median_g <= kMaxMedianAccel_g))
    throw InputError(
        file,
        fmt::format(
            "the median |accel| is {:.3g} g over the sensor's stillest moments; a foot IMU "
            "reads about 1 g at rest (from {:g} to {:g}): the unit is wrong (m/s^2 given as g?), or the sensor is faulty or "
            "saturated",
            median_g, kMinMedianAccel_g, kMaxMedianAccel_g));
  const char* names[6] = {"accelerometer x", "accelerometer y", "accelerometer z",
                          "gyroscope x",     "gyroscope y",     "gyroscope z"};
  std::string stuck;
  for (int k = 0; k < 6; ++k) {
    const bool constant = k < 3 ? amin[k] == amax[k] : gmin[k - 3] == gmax[k - 3];
    if (constant) stuck += (stuck.empty() ? "" : ", ") + std::string(names[k]);
  }
  if (!stuck.empty())
    rec.warnings.push_back({"stuck_axis",
                            fmt::format("{} never change{} over the {} samples: a stuck or missing "
                                        "channel; the reconstruction cannot be trusted",
                                        stuck, stuck.find(',') == std::string::npos ? "s" : "", n),
                            std::nullopt});
}

}  // namespace kt::io
