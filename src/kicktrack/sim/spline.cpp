#include "kicktrack/sim/spline.hpp"

#include <algorithm>
#include <cassert>

namespace kt::sim {

QuinticSpline::QuinticSpline(std::vector<Knot> knots) : knots_(std::move(knots)) {
  for (std::size_t i = 1; i < knots_.size(); ++i)
    assert(knots_[i].t_s > knots_[i - 1].t_s && "spline knots must have increasing times");
}

ScalarJet QuinticSpline::eval(double t_s) const {
  if (knots_.empty()) return {};
  if (t_s <= knots_.front().t_s) return {knots_.front().value, 0.0, 0.0};
  if (t_s >= knots_.back().t_s) return {knots_.back().value, 0.0, 0.0};
  const auto it =
      std::upper_bound(knots_.begin(), knots_.end(), t_s, [](double t, const Knot& k) { return t < k.t_s; });
  const Knot& k1 = *it;
  const Knot& k0 = *(it - 1);
  const double h = k1.t_s - k0.t_s;
  const double u = (t_s - k0.t_s) / h;
  const double P = k1.value - k0.value;
  const double V0 = k0.rate * h, V1 = k1.rate * h;
  const double A0 = k0.accel * h * h, A1 = k1.accel * h * h;
  const double c0 = k0.value, c1 = V0, c2 = 0.5 * A0;
  const double c3 = 10.0 * P - 6.0 * V0 - 4.0 * V1 - 1.5 * A0 + 0.5 * A1;
  const double c4 = -15.0 * P + 8.0 * V0 + 7.0 * V1 + 1.5 * A0 - A1;
  const double c5 = 6.0 * P - 3.0 * V0 - 3.0 * V1 - 0.5 * A0 + 0.5 * A1;
  ScalarJet j;
  j.v = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  j.d = (c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
  j.dd = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
  return j;
}

std::vector<Knot> knots_with_central_accel(const std::vector<Knot>& knots) {
  std::vector<Knot> out = knots;
  for (std::size_t i = 0; i < out.size(); ++i) out[i].accel = 0.0;
  for (std::size_t i = 1; i + 1 < out.size(); ++i)
    out[i].accel = (knots[i + 1].rate - knots[i - 1].rate) / (knots[i + 1].t_s - knots[i - 1].t_s);
  return out;
}

}  // namespace kt::sim
