#include "kicktrack/validate/time_align.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "kicktrack/validate/signal.hpp"

namespace kt::validate {

std::optional<double> shifted_correlation(const std::vector<double>& ta, const std::vector<double>& a,
                                          const std::vector<double>& tb, const std::vector<double>& b, double tau_s,
                                          std::size_t min_overlap, std::size_t* overlap) {
  assert(ta.size() == a.size() && tb.size() == b.size());
  if (tb.size() < 2) return std::nullopt;
  const double lo = tb.front(), hi = tb.back();
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ta.size(); ++i) {
    const double t = ta[i] + tau_s;
    if (t < lo || t > hi) continue;
    const double x = a[i], y = interp_linear(tb, b, t);
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
    sab += x * y;
    ++n;
  }
  if (overlap) *overlap = n;
  if (n < std::max<std::size_t>(min_overlap, 3)) return std::nullopt;
  const double dn = static_cast<double>(n);
  const double va = saa - sa * sa / dn, vb = sbb - sb * sb / dn, cab = sab - sa * sb / dn;
  if (!(va > 1e-300) || !(vb > 1e-300)) return std::nullopt;
  return cab / std::sqrt(va * vb);
}

std::optional<OffsetEstimate> estimate_offset(const std::vector<double>& ta, const std::vector<double>& a,
                                              const std::vector<double>& tb, const std::vector<double>& b,
                                              const OffsetSearch& s) {
  assert(s.step_s > 0.0 && s.tau_max_s >= s.tau_min_s);
  const auto r = [&](double tau) { return shifted_correlation(ta, a, tb, b, tau, s.min_overlap); };
  // Grid search. A long range is searched coarsely first (4 steps apart), then
  // at the full step within one coarse step of the 3 best coarse local maxima.
  const auto grid = [&](double from, double to, double step, std::vector<std::pair<double, double>>* all) {
    const auto steps = static_cast<std::size_t>(std::floor((to - from) / step));
    for (std::size_t k = 0; k <= steps + 1; ++k) {
      const double tau = std::min(from + static_cast<double>(k) * step, to);
      const auto rk = r(tau);
      if (rk) all->push_back({tau, *rk});
    }
  };
  std::vector<std::pair<double, double>> trials;
  const double coarse = 4.0 * s.step_s;
  if ((s.tau_max_s - s.tau_min_s) / s.step_s > 400.0) {
    std::vector<std::pair<double, double>> c;
    grid(s.tau_min_s, s.tau_max_s, coarse, &c);
    std::vector<std::pair<double, double>> peaks;
    for (std::size_t k = 0; k < c.size(); ++k)
      if ((k == 0 || c[k].second >= c[k - 1].second) && (k + 1 == c.size() || c[k].second >= c[k + 1].second))
        peaks.push_back(c[k]);
    std::sort(peaks.begin(), peaks.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
    if (peaks.size() > 3) peaks.resize(3);
    for (const auto& p : peaks)
      grid(std::max(s.tau_min_s, p.first - coarse), std::min(s.tau_max_s, p.first + coarse), s.step_s, &trials);
  } else {
    grid(s.tau_min_s, s.tau_max_s, s.step_s, &trials);
  }
  std::optional<double> best_tau;
  double best_r = -2.0;
  for (const auto& [tau, rk] : trials)
    if (rk > best_r) {
      best_r = rk;
      best_tau = tau;
    }
  if (!best_tau) return std::nullopt;
  // Golden-section search for the maximum on [tau* - h, tau* + h] within the range.
  const auto score = [&](double tau) {
    const auto v = r(tau);
    return v ? *v : -2.0;
  };
  double lo = std::max(s.tau_min_s, *best_tau - s.step_s), hi = std::min(s.tau_max_s, *best_tau + s.step_s);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
  double fc = score(c), fd = score(d);
  while (hi - lo > 1e-6) {
    if (fc > fd) {
      hi = d;
      d = c;
      fd = fc;
      c = hi - g * (hi - lo);
      fc = score(c);
    } else {
      lo = c;
      c = d;
      fc = fd;
      d = lo + g * (hi - lo);
      fd = score(d);
    }
  }
  double tau = 0.5 * (lo + hi);
  double rt = score(tau);
  if (rt < best_r) {  // the polish never loses the grid optimum
    tau = *best_tau;
    rt = best_r;
  }
  OffsetEstimate e;
  e.offset_s = tau;
  e.correlation = rt;
  shifted_correlation(ta, a, tb, b, tau, s.min_overlap, &e.overlap);
  return e;
}

std::optional<double> first_crossing(const std::vector<double>& t_s, const std::vector<double>& y, double threshold,
                                     double from_s) {
  assert(t_s.size() == y.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] < from_s || y[i] < threshold) continue;
    if (i == 0 || t_s[i - 1] < from_s || y[i - 1] >= threshold) return t_s[i];
    const double u = (threshold - y[i - 1]) / (y[i] - y[i - 1]);
    return t_s[i - 1] + u * (t_s[i] - t_s[i - 1]);
  }
  return std::nullopt;
}

}  // namespace kt::validate
