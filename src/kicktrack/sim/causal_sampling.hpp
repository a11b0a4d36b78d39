#pragma once
// Causal sample timing of a decimating MEMS sensor: what the sample stamped
// t_k holds.
//
// The sensor's digital chain runs a low-pass filter, then decimates to the
// output rate by averaging; both only see the past. The simulator models the
// low-pass as first order, h(u) = e^{-u/τ}/τ (H(s) = 1/(1 + sτ), group delay τ
// at low frequency), and the decimation as the mean over the sample interval
// that ENDS at the time stamp:
//     y_k = (1/Δt) ∫_{t_k-Δt}^{t_k} (h * x)(s) ds = ∫_0^∞ x(t_k - u) K(u) du
//     K(u) = (1 - e^{-u/τ}) / Δt                  0 <= u <= Δt
//          = (e^{Δt/τ} - 1) e^{-u/τ} / Δt         u > Δt
//     τ = 0:  K(u) = 1/Δt on [0, Δt]  (the plain interval-end mean)
// K integrates to 1; for a signal linear in time y_k = x(t_k - Δt/2 - τ), so the
// sample describes the signal Δt/2 + τ before its stamp (5 ms at 100 Hz with
// τ = 0). docs/simulator.md ("Sample timing") gives the datasheet facts.
//
// The integral is 3-point Gauss-Legendre on sub-steps of at most `substep_s`
// (of at most τ/2 where the kernel bends: u < 10τ and the tail), the tail truncated
// at u = Δt + kTailTimeConstants τ (e^{-15}: 3e-7 of the weight), the discrete
// weights normalised to sum 1 so that a constant signal comes out exact.
#include <algorithm>
#include <cmath>

namespace kt::sim {

struct CausalSampling {
  double interval_s = 0.01;            ///< Δt, the output sample period
  double lowpass_group_delay_s = 0.0;  ///< τ, 0: no low-pass
  double substep_s = 2.5e-4;           ///< largest quadrature sub-step

  static constexpr double kTailTimeConstants = 15.0;
  /// Length of the past that the sample depends on: [t_k - support, t_k].
  double support_s() const { return interval_s + kTailTimeConstants * lowpass_group_delay_s; }
  /// K(u) (1/s).
  double kernel(double u_s) const {
    const double dt = interval_s, tau = lowpass_group_delay_s;
    if (u_s < 0.0) return 0.0;
    if (tau <= 0.0) return u_s <= dt ? 1.0 / dt : 0.0;
    if (u_s <= dt) return -std::expm1(-u_s / tau) / dt;
    return std::expm1(dt / tau) * std::exp(-u_s / tau) / dt;
  }
};

/// y_k = ∫ x(t_s - u) K(u) du for any value type N with N + N and double * N
/// (Vec3, fixed-size Eigen vectors); `signal(t)` returns x(t), `zero` is N's zero.
template <class N, class F>
N causal_sample(F&& signal, double t_s, const CausalSampling& s, const N& zero) {
  constexpr double kNode = 0.7745966692414834;  // sqrt(3/5)
  constexpr double kW0 = 8.0 / 9.0, kW1 = 5.0 / 9.0;
  const double tau = s.lowpass_group_delay_s;
  const double h_fine = tau > 0.0 ? std::min(s.substep_s, 0.5 * tau) : s.substep_s;
  N sum = zero;
  double weight_sum = 0.0;
  // u in [a, b] on sub-steps of at most h_max.
  auto integrate = [&](double a, double b, double h_max) {
    if (b <= a) return;
    const int m = std::max(1, static_cast<int>(std::ceil((b - a) / h_max - 1e-9)));
    const double h = (b - a) / m;
    for (int j = 0; j < m; ++j) {
      const double mid = a + (j + 0.5) * h;
      const double nodes[3] = {mid - kNode * 0.5 * h, mid, mid + kNode * 0.5 * h};
      const double weights[3] = {kW1, kW0, kW1};
      for (int q = 0; q < 3; ++q) {
        const double w = weights[q] * 0.5 * h * s.kernel(nodes[q]);
        sum = sum + w * signal(t_s - nodes[q]);
        weight_sum += w;
      }
    }
  };
  const double bend_end = std::min(s.interval_s, 10.0 * tau);  // K rises as 1 - e^{-u/τ} up to here
  integrate(0.0, bend_end, h_fine);
  integrate(bend_end, s.interval_s, s.substep_s);
  integrate(s.interval_s, s.support_s(), h_fine);  // the low-pass tail (empty when τ = 0)
  return (1.0 / weight_sum) * sum;
}

}  // namespace kt::sim
