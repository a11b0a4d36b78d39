#pragma once
// Ball impact as a time warp of the kick motion.
//
// The foot meeting the ball loses part of its speed within about 10 ms
// (Nunome et al. 2006; Shinkai et al. 2009; docs/simulator.md). The simulator
// models this kinematically: the whole leg motion is played along a warped
// time s(t) whose rate drops from 1 to 1 - Δ during the contact time τc and
// returns to 1 over a recovery time τr:
//     ds/dt = 1 - Δ w(t),   w rises 0 -> 1 on [ti, ti+τc] as S((t-ti)/τc),
//                           falls 1 -> 0 on [ti+τc, ti+τc+τr] as 1 - S(.)
//     S(u) = 10u³ - 15u⁴ + 6u⁵ (smoothstep, S' = S'' = 0 at both ends)
//     s(t) = t - Δ ∫ w,   ∫₀ᵘ S = 2.5u⁴ - 3u⁵ + u⁶
// Every velocity in the motion then drops by the factor 1 - Δ, with the
// deceleration -Δ dw/dt · (velocity): continuous (C¹ rate), so the specific
// force stays continuous. Chain rule for a profile f played along s:
//     df/dt = f'(s) ṡ,   d²f/dt² = f''(s) ṡ² + f'(s) s̈.
#include "kicktrack/sim/jet.hpp"

namespace kt::sim {

struct ImpactWarp {
  bool enabled = false;
  double start_s = 0.0;      ///< ti, local time of first contact
  double speed_loss = 0.0;   ///< Δ in [0, 1): fraction of speed lost
  double contact_s = 0.010;  ///< τc
  double recovery_s = 0.15;  ///< τr

  /// (s, ds/dt, d²s/dt²) at local time t.
  ScalarJet eval(double t_s) const;
  /// Total time lost: t - s(t) for t after the recovery, Δ (τc + τr)/2.
  double total_lag_s() const { return enabled ? speed_loss * 0.5 * (contact_s + recovery_s) : 0.0; }
};

/// f(s(t)) from f's derivatives with respect to s and the warp jet.
inline ScalarJet compose(const ScalarJet& f_of_s, const ScalarJet& s) {
  return {f_of_s.v, f_of_s.d * s.d, f_of_s.dd * s.d * s.d + f_of_s.d * s.dd};
}

}  // namespace kt::sim
