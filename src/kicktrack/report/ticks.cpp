#include "kicktrack/report/ticks.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace kt::report {
namespace {

double nice_step(double raw) {
  const double exponent = std::floor(std::log10(raw));
  const double base = std::pow(10.0, exponent);
  const double f = raw / base;
  const double nice = f < 1.5 ? 1.0 : (f < 3.0 ? 2.0 : (f < 7.0 ? 5.0 : 10.0));
  return nice * base;
}

}  // namespace

Range usable_range(Range r) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max)) return {0.0, 1.0};
  if (r.min > r.max) std::swap(r.min, r.max);
  if (r.max - r.min < 1e-12) {
    const double half = std::max(std::abs(r.min) * 0.1, 0.5);
    return {r.min - half, r.max + half};
  }
  return r;
}

Range padded(Range r, double fraction) {
  r = usable_range(r);
  const double pad = r.span() * fraction;
  return {r.min - pad, r.max + pad};
}

Ticks nice_ticks(Range r, int target_count) {
  r = usable_range(r);
  Ticks t;
  t.step = nice_step(r.span() / std::max(target_count, 2));
  const double first = std::ceil(r.min / t.step - 1e-9) * t.step;
  for (double v = first; v <= r.max + t.step * 1e-9; v += t.step) {
    t.values.push_back(std::abs(v) < t.step * 1e-9 ? 0.0 : v);
    if (t.values.size() > 100) break;  // cannot happen with a finite usable range
  }
  return t;
}

Range rounded_to_ticks(Range r, int target_count) {
  r = usable_range(r);
  const double step = nice_step(r.span() / std::max(target_count, 2));
  return {std::floor(r.min / step + 1e-9) * step, std::ceil(r.max / step - 1e-9) * step};
}

std::string tick_label(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";
  // a typographic minus reads better than a hyphen on an axis
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

Ticks time_ticks(Range r, int target_count) {
  static const double steps[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 14400};
  const Range u = usable_range(r);
  double step = steps[sizeof steps / sizeof steps[0] - 1];
  for (double s : steps)
    if (u.span() / s <= std::max(target_count, 1)) {
      step = s;
      break;
    }
  Ticks t;
  t.step = step;
  for (double v = std::ceil(u.min / step - 1e-9) * step; v <= u.max + 1e-9 * step; v += step) t.values.push_back(v);
  return t;
}

std::string elapsed_label(double t_s) {
  const long s = std::lround(t_s);
  const long a = std::labs(s);
  const std::string sign = s < 0 ? "−" : "";
  if (a >= 3600) return fmt::format("{}{}:{:02d}:{:02d}", sign, a / 3600, (a / 60) % 60, a % 60);
  return fmt::format("{}{}:{:02d}", sign, a / 60, a % 60);
}

std::string clock_label(double clock_s, bool seconds) {
  long s = std::lround(clock_s);
  s = ((s % 86400) + 86400) % 86400;
  return seconds ? fmt::format("{:02d}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                 : fmt::format("{:02d}:{:02d}", s / 3600, (s / 60) % 60);
}

AxisTicks axis_ticks(const AxisUnits& u, Range data_range, int count) {
  const Range shown{u.scale * data_range.min + u.offset, u.scale * data_range.max + u.offset};
  const Ticks t = u.format == AxisUnits::Format::number ? nice_ticks(shown, count) : time_ticks(shown, count);
  AxisTicks out;
  for (double v : t.values) {
    out.data.push_back((v - u.offset) / u.scale);
    out.labels.push_back(u.format == AxisUnits::Format::number    ? tick_label(v, t.step)
                         : u.format == AxisUnits::Format::elapsed ? elapsed_label(v)
                                                                  : clock_label(v, t.step < 60.0));
  }
  return out;
}

}  // namespace kt::report
