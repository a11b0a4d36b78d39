#pragma once
// Joint-angle and hip-position profiles: piecewise quintic Hermite splines.
//
// Between knots (t0, p0, v0, a0) and (t1, p1, v1, a1), with h = t1 - t0,
// u = (t - t0)/h and P = p1 - p0, V0 = v0 h, V1 = v1 h, A0 = a0 h², A1 = a1 h²:
//   p(u) = p0 + V0 u + A0/2 u² + c3 u³ + c4 u⁴ + c5 u⁵
//   c3 =  10P - 6V0 - 4V1 - 1.5A0 + 0.5A1
//   c4 = -15P + 8V0 + 7V1 + 1.5A0 -     A1
//   c5 =   6P - 3V0 - 3V1 - 0.5A0 + 0.5A1
// which matches value, velocity and acceleration at both ends, so the
// profile is C² (continuous acceleration, hence continuous specific force).
// Before the first knot and after the last the profile holds the end value
// (the knots there have zero velocity and acceleration: the foot is still).
// With zero end velocities and accelerations one piece is the minimum-jerk
// profile of Flash & Hogan (1985).
#include <vector>

#include "kicktrack/sim/jet.hpp"

namespace kt::sim {

struct Knot {
  double t_s = 0.0;
  double value = 0.0;
  double rate = 0.0;   ///< d value / dt at the knot
  double accel = 0.0;  ///< d² value / dt² at the knot
};

class QuinticSpline {
 public:
  QuinticSpline() = default;
  /// Knots with strictly increasing times (asserted).
  explicit QuinticSpline(std::vector<Knot> knots);

  /// Value, rate and acceleration at t (held constant outside the knots).
  ScalarJet eval(double t_s) const;
  const std::vector<Knot>& knots() const { return knots_; }

 private:
  std::vector<Knot> knots_;
};

/// Knots from (time, value, rate) triples; the acceleration at each interior
/// knot is the central difference of the neighbouring knot rates,
/// a_i = (v_{i+1} - v_{i-1}) / (t_{i+1} - t_{i-1}); zero at the two ends.
std::vector<Knot> knots_with_central_accel(const std::vector<Knot>& knots);

}  // namespace kt::sim
