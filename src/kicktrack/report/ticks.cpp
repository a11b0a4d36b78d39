#include "kicktrack/report/ticks.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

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

}  // namespace kt::report
