#pragma once
// The joint-angle profiles of one instep kick and of one walking step, drawn
// at random within the ranges of docs/simulator.md.
//
// A kick runs through five knots (local times T0..T4):
//   T0 rest -> T1 top of the backswing (hip extended, knee flexed, foot high
//   behind) -> T2 ball contact at the bottom of the swing, knee extending
//   fast -> T3 top of the follow-through -> T4 back at rest, foot on the ground
//   under the hip, which has advanced by `hip_advance_m`.
// The knee additionally passes a "lock" knot shortly after T2 where its fast
// extension has stopped (so the spline never hyperextends the knee), and, for
// the whip of maximal kicks, a knot `knee_peak_lead_s` before T2 where its
// extension is fastest (KickRanges, docs/simulator.md "Whip").
// Velocities at T2 are set so the shank whips through the bottom (peak foot
// speed there); other interior knot rates are Catmull-Rom (central secants).
// The forward swing (T1..T3) is then stretched or compressed in time until the
// sensor's peak speed equals the drawn target (a few secant iterations:
// speed scales nearly as 1/duration); a backswing faster than 3/4 of that
// peak is stretched (the peak is in the forward swing).
#include "kicktrack/sim/leg_model.hpp"
#include "kicktrack/sim/random.hpp"

namespace kt::sim {

struct Range {
  double lo = 0.0, hi = 0.0;
  double draw(Rng& rng) const { return rng.uniform(lo, hi); }
};

struct KickRanges {
  Range peak_speed_mps{5.0, 9.0};         ///< sensor's peak speed (target of the time scaling)
  Range backswing_s{0.35, 0.60};          ///< T1 - T0
  Range follow_through_s{0.15, 0.25};     ///< T3 - T2 before the speed scaling
  Range return_s{0.40, 0.70};             ///< T4 - T3
  Range thigh_extension_deg{15.0, 35.0};  ///< hip extension at the top of the backswing
  Range knee_flexion_deg{80.0, 130.0};    ///< knee flexion at the top of the backswing
  Range thigh_contact_deg{15.0, 30.0};    ///< hip flexion at contact
  Range knee_contact_deg{20.0, 40.0};     ///< knee flexion at contact
  Range knee_lock_deg{3.0, 10.0};         ///< knee flexion when its extension has stopped
  Range thigh_follow_deg{45.0, 75.0};     ///< hip flexion at the top of the follow-through
  Range knee_follow_deg{8.0, 25.0};
  Range ankle_backswing_deg{15.0, 35.0};  ///< plantar flexion
  Range ankle_contact_deg{35.0, 55.0};
  Range ankle_follow_deg{15.0, 35.0};
  double abduction_max_deg = 8.0;       ///< swing-plane tilt (lateral deviation), ±
  double hip_yaw_max_deg = 10.0;        ///< ±
  double foot_roll_max_deg = 15.0;      ///< ±
  Range hip_advance_m{0.3, 0.9};        ///< forward travel of the hip over the kick
  Range hip_rise_m{0.0, 0.05};          ///< hip raised at contact
  double impact_probability = 0.0;      ///< share of kicks that hit a ball
  Range impact_speed_loss{0.15, 0.30};  ///< fraction of foot speed lost at contact
  Range impact_contact_s{0.008, 0.012};
  // The whip through contact (maximal kicks, docs/simulator.md "Whip"): the
  // knee's extension rate peaks `knee_peak_lead_s` before contact, is down to
  // `knee_contact_rate_share` of that peak at contact and stops at full
  // extension shortly after, while the thigh still flexes at
  // `thigh_contact_rate_factor` times its mean forward-swing rate, so the
  // instep's effective radius |v|/|ω| grows from the shank's towards the whole
  // leg's. A lead of 0 puts the knee's peak rate at contact (gentle kicks).
  Range knee_peak_lead_s{0.0, 0.0};
  Range knee_contact_rate_share{1.0, 1.0};
  Range thigh_contact_rate_factor{0.8, 0.8};

  void validate() const;  ///< throws kt::InputError naming the first bad field
};

struct StepRanges {
  Range duration_s{0.45, 0.65};  ///< swing of the foot, rest to rest
  Range advance_m{0.5, 0.8};     ///< forward travel (hip and foot)
  Range knee_flexion_deg{45.0, 65.0};
  Range thigh_flexion_deg{20.0, 30.0};
  void validate() const;
};

/// A kick drawn from the ranges, with its peak sensor speed matched to the
/// drawn target (within 0.5 %). `achieved_peak_speed_mps` reports it.
struct KickDraw {
  LimbMotion motion;
  double target_peak_speed_mps = 0.0;
  double achieved_peak_speed_mps = 0.0;
  double hip_advance_m = 0.0;
};
KickDraw draw_kick(const KickRanges& ranges, const LegGeometry& leg, Rng& rng);

struct StepDraw {
  LimbMotion motion;
  double advance_m = 0.0;
};
StepDraw draw_step(const StepRanges& ranges, const LegGeometry& leg, Rng& rng);

/// Peak |v| of the sensor over a motion, sampled every `dt_s` from local time 0,
/// counting the samples in [from_s, to_s].
double peak_sensor_speed(const LegGeometry& leg, const LimbMotion& motion, double dt_s = 5e-4, double from_s = 0.0,
                         double to_s = 1e9);

}  // namespace kt::sim
