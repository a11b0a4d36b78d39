#pragma once
// The running foot: stances in which the foot rolls heel to toe on a rocker,
// swings between them, and the stance a kick starts from.
//
// The foot is one rigid body (frame F: origin at the ankle joint, x heel->toe,
// z out of the dorsum, sole at z = -h_a with h_a = LegGeometry::ankle_height_m)
// carrying the sensor at r = sensor_in_foot_m, R_F_sensor = R_foot_sensor. Its
// pose in the kick frame K (z up, ground z = 0, x the running direction):
//     p_K = a_K + Ry(θ) r,   R_K_sensor = Ry(θ) R_F_sensor
// with θ the pitch (+ = toe down) and a_K the ankle position.
//
// Stance: the sole rolls without slipping on the ground along an arc of radius
// ρ (the foot's roll-over shape, Hansen, Childress & Knox 2004, Clin Biomech
// 19:407) whose flat-foot contact lies x_c ahead of the ankle. With the ankle
// at (X, 0, h_a) when the foot is flat, the arc's centre C = (x_c, 0, ρ - h_a)
// (frame F) rolls forward by ρθ, so
//     a_K(θ) = (X, 0, h_a) + C + ρθ x̂ - Ry(θ) C
// (the contact point has zero velocity: v = θ̇ ŷ × (p - contact)). θ(t) runs
// through the phases of a stance: heel strike (toe up by the strike angle,
// pitch rate ~0) -> foot slap -> foot flat (θ = 0, turning slowly at the flat
// rate) -> heel off -> toe off (θ = toe-off angle).
//
// Swing: a_K(t) is a C² quintic spline from the rolling state at toe off
// (position, velocity, acceleration) up to the swing's highest point and on to
// the heel's approach at t_td - τ, moving with the touchdown velocity
// (forward, down); over the impact time τ it is brought to the rolling state
// at heel strike, where the heel stops: the sharp heel-strike deceleration,
// ~1.9 |v_td| / τ at its peak (quintic profile). θ(t) is a quintic spline
// through the stance knots and the swing's deepest toe-down pitch.
//
// Sources of the ranges: docs/simulator.md (Weyand et al. 2000 for the
// contact and swing times, the pyshoe-vicon recordings for the stance).
#include <memory>
#include <vector>

#include "kicktrack/sim/kick_motion.hpp"
#include "kicktrack/sim/leg_model.hpp"
#include "kicktrack/sim/random.hpp"

namespace kt::sim {

struct RunRanges {
  Range speed_mps{3.0, 7.0};               ///< running speed of a bout (each stride within ± speed_jitter of it)
  double speed_jitter = 0.05;              ///< relative stride-to-stride variation of the speed
  Range contact_length_m{0.55, 0.75};      ///< distance the body travels during a stance: stance_s = it / speed
  Range stance_s{0.10, 0.20};              ///< bounds on the stance (heel strike to toe off)
  Range swing_s{0.30, 0.45};               ///< swing drawn here (toe off to heel strike), then kept in swing_limit_s
  Range swing_limit_s{0.30, 0.50};         ///< bounds on the swing after fitting the stride length
  Range stride_m{1.5, 3.5};                ///< bounds on the stride length (flat foot to flat foot)
  Range strike_pitch_deg{3.0, 18.0};       ///< toe up at heel strike at 3 m/s (times (3 m/s / speed)^1.5 faster)
  Range toe_off_pitch_deg{25.0, 40.0};     ///< toe down at toe off
  Range swing_pitch_deg{65.0, 95.0};       ///< deepest toe down in the swing
  Range flat_rate_radps{0.3, 0.8};         ///< pitch rate while the foot is flat
  Range rocker_radius_m{0.18, 0.25};       ///< ρ
  Range rocker_contact_m{-0.01, 0.03};     ///< x_c
  Range rise_m{0.20, 0.30};                ///< swing's highest sensor point above standing at 3 m/s ...
  double rise_per_mps_m = 0.05;            ///< ... plus this per m/s above 3 m/s
  Range touchdown_down_share{0.10, 0.16};  ///< heel's downward speed at touchdown / running speed
  Range touchdown_fwd_share{0.05, 0.12};   ///< heel's forward speed at touchdown / running speed
  Range impact_s{0.012, 0.020};            ///< τ
  Range push_off_s{0.15, 0.25};            ///< from standing: heel rise to toe off of the first step
  Range kick_fade_s{0.10, 0.18};           ///< kick from the run: toe off to the end of the stance's roll
  void validate() const;                   ///< throws kt::InputError naming the first bad field
};

/// Rolling sole: flat contact x_c ahead of the ankle (frame F), radius ρ.
struct Rocker {
  double contact_m = 0.0;
  double radius_m = 0.2;
};

/// One ground contact of the running foot, in the run's local time.
struct Stance {
  double touchdown_s = 0.0, flat_s = 0.0, heel_off_s = 0.0, toe_off_s = 0.0;
  double ankle_x_m = 0.0;  ///< ankle x (frame K, from the run's start hip) while the foot is flat
};

/// From one stance to the next.
struct Stride {
  double speed_mps = 0.0, length_m = 0.0, stance_s = 0.0, swing_s = 0.0;
};

enum class RunEnd {
  Stop,  ///< the last stance rolls to a flat foot at rest
  Kick,  ///< the last stance goes on into a kick (FootRoll below)
};

struct RunMotion {
  QuinticSpline pitch_rad;             ///< θ over the run (and, into a kick, through the last stance)
  QuinticSpline ankle_x_m, ankle_z_m;  ///< a_K in the swings (unused in the stances)
  Rocker rocker;
  std::vector<Stance> stances;  ///< [0]: the standing start; the last: the stance the run ends in
  std::vector<Stride> strides;  ///< strides[i]: stance i+1 to stance i+2 (the start step is not a stride)
  double duration_s = 0.0;      ///< local end: the last stance's foot-flat instant
  RunEnd end = RunEnd::Stop;
  double roll_end_s = 0.0;  ///< into a kick: local end of the last stance's roll
  double end_ankle_x_m() const { return stances.back().ankle_x_m; }
};

/// A run of `strides` strides from a standing start, ending by `end`.
RunMotion draw_run(const RunRanges& ranges, const LegGeometry& leg, int strides, RunEnd end, Rng& rng);

/// The sensor pose at local time t of the run, the run's start hip at `hip_start_K_m` (frame K).
SensorJet run_pose(const LegGeometry& leg, const RunMotion& run, double heading_rad, const Vec3& hip_start_K_m,
                   double t_local_s);

/// The foot of `base` rolled by θ on the rocker of its own sole: the foot
/// frame R_W_F = R_W_sensor R_F_sensorᵀ, ankle a_W = p_W - R_W_F r; then
///     p' = a_W + R_W_F (C + ρθ x̂ - Ry(θ) C + Ry(θ) r),  R' = R_W_F Ry(θ) R_F_sensor.
SensorJet roll_foot(const LegGeometry& leg, const Rocker& rocker, const SensorJet& base, const ScalarJet& theta_rad);

/// The last stance of a run into a kick goes on rolling over the start of the
/// kick (from its foot-flat instant to the end of the roll), on the plan's
/// time line: θ(t) = run.pitch_rad(t - t0_s).
struct FootRoll {
  double start_s = 0.0, end_s = 0.0;  ///< recording time line
  double t0_s = 0.0;                  ///< the run's start on the recording time line
  std::shared_ptr<const RunMotion> run;
  ScalarJet theta(double t_s) const { return run->pitch_rad.eval(t_s - t0_s); }
};

}  // namespace kt::sim
