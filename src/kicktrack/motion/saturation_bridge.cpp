#include "kicktrack/motion/saturation_bridge.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/runs.hpp"
#include "kicktrack/motion/constrained_lsq.hpp"

namespace kt {

void SaturationBridgeSettings::validate() const {
  auto fail = [](const std::string& what) { throw InputError({}, "saturation bridge: " + what); };
  if (context_samples < 1) fail("context_samples must be >= 1");
  if (polynomial_degree < 0 || polynomial_degree > 6) fail("polynomial_degree must be in 0..6");
  if (!(rigid_context_s > 0.0) || !std::isfinite(rigid_context_s)) fail("rigid_context_s must be > 0");
  if (rigid_pivot_degree < 0 || rigid_pivot_degree > 3) fail("rigid_pivot_degree must be in 0..3");
  if (rigid_lever_degree < 0 || rigid_lever_degree > 1) fail("rigid_lever_degree must be 0 or 1");
  if (rigid_robust_iterations < 1) fail("rigid_robust_iterations must be >= 1");
  if (!(max_run_s >= 0.0) || !std::isfinite(max_run_s)) fail("max_run_s must be >= 0 (0: bridge nothing)");
  if (min_context_samples < 1 || min_context_samples > 2 * context_samples)
    fail("min_context_samples must be in 1..2*context_samples");
  if (!(max_full_scales >= 1.0) || !std::isfinite(max_full_scales)) fail("max_full_scales must be >= 1");
}

namespace {

constexpr double kHuberK = 2.0;                // Huber threshold, in robust sigmas
constexpr double kRobustSigmaFloorMps2 = 1.0;  // below the model error of any real kick
/// impact_samples: the least share of the leg's peak rate a ball impact takes within one sample
/// (the foot loses 15-30 % of its speed at contact, saturation_bridge.hpp).
constexpr double kImpactRateLossShare = 0.15;

/// The settings' durations in samples of the recording.
struct Limits {
  std::size_t rigid_context = 2;  ///< >= 2
  std::size_t max_run = 0;
};

Limits limits_of(const ImuRecording& rec, const SaturationBridgeSettings& s) {
  const double span = rec.size() > 1 ? rec.t_s.back() - rec.t_s.front() : 0.0;
  const double rate = rec.nominal_rate_hz > 0.0 ? rec.nominal_rate_hz
                      : span > 0.0              ? static_cast<double>(rec.size() - 1) / span
                                                : 100.0;
  Limits l;
  l.rigid_context = static_cast<std::size_t>(std::max(2.0, std::round(s.rigid_context_s * rate)));
  l.max_run = static_cast<std::size_t>(std::max(0.0, std::round(s.max_run_s * rate)));
  return l;
}

/// The value of axis `axis` (0-5) of sample k.
double value_of(const ImuRecording& rec, std::size_t k, int axis) {
  return axis < 3 ? rec.accel_mps2[k][axis] : rec.gyro_radps[k][axis - 3];
}

/// Clamps a fitted value onto the clipped run and records it (header: x̂_k).
void store(const ImuRecording& rec, std::size_t k, int axis, double fitted, double full_scale,
           const SaturationBridgeSettings& s, SaturationBridgeResult& out, double sigma = 0.0, bool truncate = false) {
  const double recorded = value_of(rec, k, axis);
  const double sign = recorded >= 0.0 ? 1.0 : -1.0;
  const double cap = std::max(s.max_full_scales * full_scale, std::abs(recorded));
  // The fit is N(fitted, sigma^2); the truth is at least the clip level: the value and sigma
  // are the mean and deviation of that normal truncated at |recorded| (header), where the
  // residuals exceed the floor of sigma (an exact fit stays exact).
  double level = sign * fitted;
  if (truncate && sigma > 0.0) {
    const double alpha = (std::abs(recorded) - level) / sigma;
    const double tail = 0.5 * std::erfc(alpha / std::sqrt(2.0));
    const double lambda =
        tail > 1e-300 ? std::exp(-0.5 * alpha * alpha) / std::sqrt(2.0 * std::numbers::pi) / tail : alpha + 1.0 / alpha;
    level += sigma * lambda;
    sigma *= std::sqrt(std::max(1.0 + alpha * lambda - lambda * lambda, 0.0));
  }
  out.values.push_back({k, axis, sign * std::min(std::max(level, std::abs(recorded)), cap), sigma});
  if (out.bridged.empty()) out.bridged.assign(rec.size(), 0);
  out.bridged[k] |= saturation_bit(axis);
}

// ---- polynomial model -------------------------------------------------------

/// Least-squares polynomial through the context, evaluated on a..b; false when
/// the context does not determine it.
bool fit_polynomial(const ImuRecording& rec, int axis, const std::vector<std::size_t>& context, std::size_t a,
                    std::size_t b, int degree, std::vector<double>& fitted) {
  const double t_mid = 0.5 * (rec.t_s[a] + rec.t_s[b]);
  const double h = 0.5 * (rec.t_s[context.back()] - rec.t_s[context.front()]);
  if (!(h > 0.0)) return false;
  const auto m = static_cast<Eigen::Index>(context.size());
  Eigen::MatrixXd V(m, degree + 1);
  Eigen::VectorXd y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::size_t k = context[static_cast<std::size_t>(i)];
    const double tau = (rec.t_s[k] - t_mid) / h;
    double p = 1.0;
    for (int j = 0; j <= degree; ++j, p *= tau) V(i, j) = p;
    y(i) = value_of(rec, k, axis);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
  if (qr.rank() < degree + 1) return false;
  const Eigen::VectorXd beta = qr.solve(y);
  fitted.clear();
  for (std::size_t k = a; k <= b; ++k) {
    const double tau = (rec.t_s[k] - t_mid) / h;
    double v = 0.0;
    for (int j = degree; j >= 0; --j) v = v * tau + beta(j);  // Horner
    fitted.push_back(v);
  }
  return true;
}

/// Bridges the run a..b of one axis with the polynomial model, or counts it as left.
void polynomial_run(const ImuRecording& rec, const std::vector<SaturationMask>& saturated, int axis, std::size_t a,
                    std::size_t b, double full_scale, const SaturationBridgeSettings& s, const Limits& lim,
                    SaturationBridgeResult& out) {
  const std::size_t n = rec.size(), run = b - a + 1;
  const SaturationMask bit = saturation_bit(axis);
  const auto c = static_cast<std::size_t>(s.context_samples);
  std::vector<std::size_t> context;
  std::size_t left = 0, right = 0;
  for (std::size_t i = a; i > 0 && left < c && !(saturated[i - 1] & bit); --i, ++left)
    context.insert(context.begin(), i - 1);
  for (std::size_t i = b + 1; i < n && right < c && !(saturated[i] & bit); ++i, ++right) context.push_back(i);
  const int degree = std::min(s.polynomial_degree, static_cast<int>(context.size()) - 1);
  std::vector<double> fitted;
  const bool usable = run <= lim.max_run && left > 0 && right > 0 &&
                      context.size() >= static_cast<std::size_t>(s.min_context_samples) && degree >= 0;
  if (!usable || !fit_polynomial(rec, axis, context, a, b, degree, fitted)) {
    ++out.runs_left;
    out.samples_left += run;
    return;
  }
  for (std::size_t k = a; k <= b; ++k) store(rec, k, axis, fitted[k - a], full_scale, s, out);
  ++out.runs_bridged;
}

/// Calls f(a, b) for every run a..b (inclusive) of `bit` in saturated[from..to].
template <class F>
void for_each_clipped_run(const std::vector<SaturationMask>& saturated, SaturationMask bit, std::size_t from,
                          std::size_t to, F&& f) {
  for_each_run(
      from, std::min(to + 1, saturated.size()), [&](std::size_t k) { return (saturated[k] & bit) != 0; },
      [&](std::size_t begin, std::size_t end) { f(begin, end - 1); });
}

/// Calls f(a, b) for every cluster a..b of samples with a clipped accelerometer axis in
/// saturated[0..n), clipped samples at most `gap` apart merged.
template <class F>
void for_each_accel_cluster(const std::vector<SaturationMask>& saturated, std::size_t n, std::size_t gap, F&& f) {
  std::size_t k = 0;
  while (k < n) {
    if (!(saturated[k] & kAccelSaturationBits)) {
      ++k;
      continue;
    }
    const std::size_t a = k;
    std::size_t b = k;
    for (++k; k < n && k <= b + gap; ++k)
      if (saturated[k] & kAccelSaturationBits) b = k;
    f(a, b);
  }
}

// ---- rigid-body model ---------------------------------------------------------

/// Gyro of sample k after the gyro bridge (`gyro_values`: the bridged gyro entries).
Vec3 gyro_at(const ImuRecording& rec, std::size_t k, const std::vector<BridgedValue>& gyro_values) {
  Vec3 w = rec.gyro_radps[k];
  for (const BridgedValue& v : gyro_values)
    if (v.sample == k) w[v.axis - 3] = v.value;
  return w;
}

/// The lever-arm model's rows over one window: row(k, axis) of f = c(τ) + M (r0 + r1 τ) + 2 [ω]× r1 / h
/// (saturation_bridge.hpp), with τ = (t - t_mid) / h.
struct LeverModel {
  const ImuRecording& rec;
  const std::vector<Vec3>& w;  ///< gyro over [w0 - 1, w1 + 1] (bridged where clipped)
  std::size_t w_first;         ///< sample of w[0]
  double t_mid, h;
  int lever_degree, pivot_degree;
  int unknowns() const { return 3 * (lever_degree + 1) + 3 * (pivot_degree + 1); }
  void row(std::size_t k, int axis, Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> out) const {
    const double span = rec.t_s[k + 1] - rec.t_s[k - 1];
    const Vec3& wk = w[k - w_first];
    const Vec3 wdot = span > 0.0 ? Vec3((w[k + 1 - w_first] - w[k - 1 - w_first]) / span) : Vec3::Zero();
    const Mat3 M = skew(wdot) + skew(wk) * skew(wk);
    const double tau = (rec.t_s[k] - t_mid) / h;
    out.setZero();
    out.head<3>() = M.row(axis);
    if (lever_degree >= 1) out.segment<3>(3) = tau * M.row(axis) + (2.0 / h) * skew(wk).row(axis);
    const int c0 = 3 * (lever_degree + 1);
    double p = 1.0;
    for (int q = 0; q <= pivot_degree; ++q, p *= tau) out(c0 + 3 * q + axis) = p;
  }
};

/// Bridges the accelerometer cluster a..b with the lever-arm model; false
/// (nothing stored) when the model cannot be used there.
bool rigid_body_cluster(const ImuRecording& rec, const std::vector<SaturationMask>& saturated, std::size_t a,
                        std::size_t b, const std::vector<BridgedValue>& gyro_values,
                        const std::vector<SaturationMask>& gyro_bridged, const Vec3& full_scale,
                        const SaturationBridgeSettings& s, const Limits& lim, SaturationBridgeResult& out) {
  const std::size_t n = rec.size();
  const std::size_t C = lim.rigid_context;
  if (b - a + 1 > lim.max_run || a < C + 1 || b + C + 2 > n) return false;
  const std::size_t w0 = a - C, w1 = b + C;
  for (std::size_t k = w0 - 1; k <= w1 + 1; ++k) {
    const auto gyro_clipped = static_cast<SaturationMask>(saturated[k] & kGyroSaturationBits);
    const auto gyro_fixed =
        static_cast<SaturationMask>(gyro_bridged.empty() ? 0 : gyro_bridged[k] & kGyroSaturationBits);
    if (gyro_clipped & ~gyro_fixed) return false;
  }
  std::vector<Vec3> w(w1 - w0 + 3);
  for (std::size_t k = w0 - 1; k <= w1 + 1; ++k) w[k - (w0 - 1)] = gyro_at(rec, k, gyro_values);
  const LeverModel model{rec,
                         w,
                         w0 - 1,
                         0.5 * (rec.t_s[a] + rec.t_s[b]),
                         0.5 * (rec.t_s[w1] - rec.t_s[w0]),
                         s.rigid_lever_degree,
                         s.rigid_pivot_degree};
  if (!(model.h > 0.0)) return false;
  const int unknowns = model.unknowns();
  std::vector<std::pair<std::size_t, int>> rows, clipped;
  for (std::size_t k = w0; k <= w1; ++k)
    for (int axis = 0; axis < 3; ++axis) {
      const bool is_clipped = saturated[k] & saturation_bit(axis);
      if (is_clipped && k >= a && k <= b) clipped.emplace_back(k, axis);
      if (!is_clipped && rec.t_s[k + 1] > rec.t_s[k - 1]) rows.emplace_back(k, axis);
    }
  const auto m = static_cast<Eigen::Index>(rows.size()), mc = static_cast<Eigen::Index>(clipped.size());
  if (m < 2 * unknowns) return false;
  Eigen::MatrixXd A(m, unknowns), Cc(mc, unknowns);
  Eigen::VectorXd y(m), dc(mc);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& [k, axis] = rows[static_cast<std::size_t>(i)];
    model.row(k, axis, A.row(i));
    y(i) = rec.accel_mps2[k][axis];
  }
  // Every clipped axis sample is at least its clip level: sign * f_k >= |x_k|.
  for (Eigen::Index i = 0; i < mc; ++i) {
    const auto& [k, axis] = clipped[static_cast<std::size_t>(i)];
    const double x = rec.accel_mps2[k][axis];
    model.row(k, axis, Cc.row(i));
    if (x < 0.0) Cc.row(i) *= -1.0;
    dc(i) = std::abs(x);
  }
  // Robust (Huber-reweighted) constrained fit.
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(m), theta;
  double sigma = kRobustSigmaFloorMps2;
  for (int pass = 0; pass < s.rigid_robust_iterations; ++pass) {
    const ConstrainedLsq fit = solve_constrained_lsq(weight.asDiagonal() * A, weight.asDiagonal() * y, Cc, dc);
    theta = fit.x;
    const Eigen::VectorXd e = (A * theta - y).cwiseAbs();
    std::vector<double> used(e.data(), e.data() + e.size());
    std::nth_element(used.begin(), used.begin() + static_cast<long>(used.size() / 2), used.end());
    sigma = std::max(1.4826 * used[used.size() / 2], kRobustSigmaFloorMps2);
    for (Eigen::Index i = 0; i < m; ++i) weight(i) = std::sqrt(std::min(1.0, kHuberK * sigma / std::max(e(i), 1e-300)));
  }
  // Does the window determine θ? (no rotation: the polynomial takes over)
  const Eigen::MatrixXd WA = weight.asDiagonal() * A;
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(WA);
  if (cod.rank() < unknowns - (s.rigid_lever_degree + 1))
    return false;  // a fixed rotation axis leaves r0, r1 along it free
  // Covariance of θ from the residual scatter, Σ = σ² (Aᵀ W A)⁺, and of each bridged value.
  const Eigen::MatrixXd cov = sigma * sigma * cod.pseudoInverse() * cod.pseudoInverse().transpose();
  for (int axis = 0; axis < 3; ++axis) {
    for_each_clipped_run(saturated, saturation_bit(axis), a, b, [&](std::size_t ra, std::size_t rb) {
      // The run's error is one error of θ, common to its samples: the sigma of each sample is
      // set so that the run's sum has the variance of the correlated errors (1ᵀ Σ_run 1).
      Eigen::MatrixXd B(static_cast<Eigen::Index>(rb - ra + 1), unknowns);
      for (std::size_t k = ra; k <= rb; ++k) model.row(k, axis, B.row(static_cast<Eigen::Index>(k - ra)));
      const Eigen::MatrixXd run_cov = B * cov * B.transpose();
      const double marginal_sum = run_cov.trace(), sum_var = run_cov.sum();
      for (std::size_t k = ra; k <= rb; ++k) {
        const auto i = static_cast<Eigen::Index>(k - ra);
        const double var = marginal_sum > 0.0 ? run_cov(i, i) * std::max(sum_var, 0.0) / marginal_sum : 0.0;
        store(rec, k, axis, B.row(i).dot(theta), full_scale[axis], s, out, std::hypot(std::sqrt(var), sigma),
              sigma > kRobustSigmaFloorMps2);
      }
      ++out.runs_bridged;
      ++out.runs_rigid_body;
    });
  }
  return true;
}

}  // namespace

SaturationBridgeResult bridge_saturation(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                                         const Vec3& accel_full_scale_mps2, const Vec3& gyro_full_scale_radps,
                                         const SaturationBridgeSettings& s) {
  s.validate();
  if (saturated.size() != rec.size())
    throw InputError({rec.source, {}, {}},
                     "saturation bridge: the saturation mask has " + std::to_string(saturated.size()) +
                         " entries, expected one per sample (" + std::to_string(rec.size()) + ")");
  SaturationBridgeResult out;
  const std::size_t n = rec.size();
  if (std::none_of(saturated.begin(), saturated.end(), [](SaturationMask m) { return m != 0; })) return out;
  const Limits lim = limits_of(rec, s);
  // Gyro first: the rigid-body accelerometer model uses the bridged gyro.
  for (int c = 0; c < 3; ++c)
    for_each_clipped_run(saturated, saturation_bit(c + 3), 0, n - 1, [&](std::size_t a, std::size_t b) {
      polynomial_run(rec, saturated, c + 3, a, b, gyro_full_scale_radps[c], s, lim, out);
    });
  const std::vector<BridgedValue> gyro_values = out.values;
  const std::vector<SaturationMask> gyro_bridged = out.bridged;
  auto polynomial_accel = [&](std::size_t from, std::size_t to) {
    for (int c = 0; c < 3; ++c)
      for_each_clipped_run(saturated, saturation_bit(c), from, to, [&](std::size_t a, std::size_t b) {
        polynomial_run(rec, saturated, c, a, b, accel_full_scale_mps2[c], s, lim, out);
      });
  };
  if (s.accel_model == AccelBridgeModel::Polynomial) {
    polynomial_accel(0, n - 1);
    return out;
  }
  // Clusters of clipped accelerometer samples (any axis), runs closer than C merged.
  for_each_accel_cluster(saturated, n, lim.rigid_context, [&](std::size_t a, std::size_t b) {
    if (!rigid_body_cluster(rec, saturated, a, b, gyro_values, gyro_bridged, accel_full_scale_mps2, s, lim, out))
      polynomial_accel(a, b);
  });
  return out;
}

std::vector<std::size_t> impact_samples(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                                        std::size_t min_run) {
  constexpr std::size_t kMergeGap = 3;
  std::vector<std::size_t> out;
  const std::size_t n = std::min(rec.size(), saturated.size());
  for_each_accel_cluster(saturated, n, kMergeGap, [&](std::size_t a, std::size_t b) {
    std::size_t longest = 0;
    for (int axis = 0; axis < 3; ++axis)
      for_each_clipped_run(saturated, saturation_bit(axis), a, b,
                           [&](std::size_t ra, std::size_t rb) { longest = std::max(longest, rb - ra + 1); });
    if (longest < min_run) return;
    double largest = 0.0, peak_rate = 0.0;
    std::size_t at = 0;
    for (std::size_t i = std::max<std::size_t>(a, 1); i <= std::min(b + 2, n - 1); ++i) {
      peak_rate = std::max(peak_rate, rec.gyro_radps[i - 1].norm());
      const double drop = rec.gyro_radps[i - 1].norm() - rec.gyro_radps[i].norm();
      if (drop > largest) {
        largest = drop;
        at = i;
      }
    }
    if (!(largest > 0.0) || largest < kImpactRateLossShare * peak_rate) return;
    if (out.empty() || out.back() < at) out.push_back(at);
  });
  return out;
}

ImuRecording apply_bridge(const ImuRecording& rec, const SaturationBridgeResult& bridge) {
  ImuRecording out = rec;
  for (const BridgedValue& b : bridge.values) {
    assert(b.sample < out.size() && b.axis >= 0 && b.axis < 6 && "bridged value outside the recording");
    (b.axis < 3 ? out.accel_mps2[b.sample][b.axis] : out.gyro_radps[b.sample][b.axis - 3]) = b.value;
  }
  return out;
}

}  // namespace kt
