#pragma once
// A whole recording's motion: stillness, one kick (or a session of kicks and
// walking steps with still plant phases between them), stillness; or, for the
// run-up and training plans (run_plan.cpp), runs, walks, rests and kicks.
//
// The recording starts with `lead_still_s` of complete stillness (the paper
// takes gravity from the first 5 s, Yu et al. 2022 section 2.3) and ends with
// `trail_still_s` of it. Segments (kicks, steps) follow each other on the
// timeline with still phases between them; the hip advances by each
// segment's travel, the heading is fixed for the recording.
#include <cstdint>
#include <memory>
#include <vector>

#include "kicktrack/sim/kick_motion.hpp"
#include "kicktrack/sim/run_motion.hpp"

namespace kt::sim {

enum class Mount {
  Typical,  ///< x along the foot, z out of the instep, tilted by the slope of the instep, small random tilts
  Any,      ///< uniformly random orientation
};

enum class PlanKind {
  Kicks,     ///< one kick, or a session: kicks with walking steps between them
  Runup,     ///< a standing start, running strides, a kick straight out of the last stance
  Training,  ///< rests, walks, jogs, sprints and kicks (after a rest, a walk or a run-up)
};

struct MotionSettings {
  PlanKind plan = PlanKind::Kicks;
  KickRanges kick;
  StepRanges step;
  Range lead_still_s{5.5, 7.0};
  Range trail_still_s{1.5, 3.0};
  Mount mount = Mount::Typical;
  /// Session: this many kicks (1 = a single kick), with walking steps between them.
  int kicks_min = 1, kicks_max = 1;
  int steps_between_min = 1, steps_between_max = 3;
  Range plant_s{0.2, 0.6};             ///< still stance between steps
  Range pause_after_kick_s{0.4, 1.2};  ///< still between a kick and the next step
  Range thigh_m{0.40, 0.48};
  Range shank_m{0.40, 0.46};
  Range instep_slope_deg{15.0, 30.0};  ///< typical mount: sensor tilted forward-down by this
  double mount_tilt_max_deg = 10.0;    ///< typical mount: extra random roll/yaw, ±
  // Run-up and training plans (run_plan.cpp).
  RunRanges run;          ///< the running foot of run-ups
  KickRanges runup_kick;  ///< kicks out of a run-up
  int runup_strides_min = 2, runup_strides_max = 8;
  Range training_s{120.0, 180.0};  ///< training: length of the activity (the last block may end later)
  Range rest_s{2.0, 8.0};          ///< training: a rest block
  int walk_steps_min = 4, walk_steps_max = 10;
  Range jog_speed_mps{3.0, 4.0};                    ///< training: jogging bouts
  Range sprint_speed_mps{5.5, 7.0};                 ///< training: sprints
  int bout_strides_min = 6, bout_strides_max = 14;  ///< training: strides of a jog or sprint

  void validate() const;
};

enum class SegmentKind { Kick, Step, Run };

/// What a kick comes out of.
enum class Approach { Rest, Walk, Run };

struct Segment {
  SegmentKind kind = SegmentKind::Kick;
  double t0_s = 0.0;  ///< start on the recording's timeline
  LimbMotion motion;
  Vec3 hip_start_K_m = Vec3::Zero();
  Vec3 hip_end_K_m = Vec3::Zero();
  double target_peak_speed_mps = 0.0;
  std::shared_ptr<const RunMotion> run;  ///< Run: the running foot (motion unused)
  Approach approach = Approach::Rest;    ///< Kick: what it comes out of
  double truth_start_s = -1.0;           ///< Kick out of a run-up: the last stance's foot flat (else t0_s)
  double end_s() const { return t0_s + motion.duration_s; }
};

struct MotionPlan {
  LegGeometry leg;
  double heading_rad = 0.0;
  std::vector<Segment> segments;  ///< in time order, not overlapping
  std::vector<FootRoll> rolls;    ///< stances rolling on into a kick (applied on top of the segments)
  double duration_s = 0.0;        ///< recording length

  /// Sensor pose jet at time t (rest pose between and around segments).
  SensorJet at(double t_s) const;
  /// The segment moving at t, or nullptr when the foot is at rest.
  const Segment* moving_segment(double t_s) const;
  /// Is the foot moving at t (a segment or a roll)?
  bool moving(double t_s) const;
  /// Is the foot still during the whole of [a_s, b_s]?
  bool still_over(double a_s, double b_s) const;
};

MotionPlan draw_motion_plan(const MotionSettings& settings, Rng& rng);
/// The plan's leg, mount and heading (the first draws of every plan).
MotionPlan draw_leg(const MotionSettings& settings, Rng& rng);
/// run_plan.cpp
MotionPlan draw_runup_plan(const MotionSettings& settings, Rng& rng);
MotionPlan draw_training_plan(const MotionSettings& settings, Rng& rng);

}  // namespace kt::sim
