#pragma once
// Smooth motion profiles for constructed trajectories (raised cosines).
#include <cmath>
#include <numbers>

namespace kt::test {

/// 0 -> 1 over [a, b]: 0.5 - 0.5 cos(pi (t - a) / (b - a)), constant outside.
inline double ramp(double t, double a, double b) {
  if (t <= a) return 0.0;
  if (t >= b) return 1.0;
  return 0.5 - 0.5 * std::cos(std::numbers::pi * (t - a) / (b - a));
}

/// 0 -> 1 -> 0 over [a, b]: 0.5 - 0.5 cos(2 pi (t - a) / (b - a)), 0 outside.
inline double bump(double t, double a, double b) {
  if (t <= a || t >= b) return 0.0;
  return 0.5 - 0.5 * std::cos(2 * std::numbers::pi * (t - a) / (b - a));
}

}  // namespace kt::test
