#include "kicktrack/sim/motion_plan.hpp"

#include <algorithm>
#include <numbers>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::sim {

void MotionSettings::validate() const {
  kick.validate();
  step.validate();
  if (!(lead_still_s.lo >= 0.2 && lead_still_s.lo <= lead_still_s.hi))
    throw InputError({}, "simulator setting lead_still_s must be >= 0.2 s with lo <= hi");
  if (!(trail_still_s.lo >= 0.2 && trail_still_s.lo <= trail_still_s.hi))
    throw InputError({}, "simulator setting trail_still_s must be >= 0.2 s with lo <= hi");
  if (kicks_min < 1 || kicks_max < kicks_min || kicks_max > 50)
    throw InputError({}, "simulator setting kicks_min/kicks_max must satisfy 1 <= min <= max <= 50");
  if (steps_between_min < 0 || steps_between_max < steps_between_min)
    throw InputError({}, "simulator setting steps_between_min/max must satisfy 0 <= min <= max");
  if (!(plant_s.lo > 0.0 && plant_s.lo <= plant_s.hi && pause_after_kick_s.lo > 0.0 &&
        pause_after_kick_s.lo <= pause_after_kick_s.hi))
    throw InputError({}, "simulator settings plant_s and pause_after_kick_s must be positive ranges");
  if (plan != PlanKind::Kicks) {
    run.validate();
    runup_kick.validate();
    if (runup_strides_min < 1 || runup_strides_max < runup_strides_min || runup_strides_max > 30)
      throw InputError({}, "simulator setting runup_strides_min/max must satisfy 1 <= min <= max <= 30");
    if (bout_strides_min < 1 || bout_strides_max < bout_strides_min || bout_strides_max > 100)
      throw InputError({}, "simulator setting bout_strides_min/max must satisfy 1 <= min <= max <= 100");
    if (walk_steps_min < 1 || walk_steps_max < walk_steps_min)
      throw InputError({}, "simulator setting walk_steps_min/max must satisfy 1 <= min <= max");
    if (!(training_s.lo > 0.0 && training_s.lo <= training_s.hi && rest_s.lo > 0.0 && rest_s.lo <= rest_s.hi))
      throw InputError({}, "simulator settings training_s and rest_s must be positive ranges");
  }
}

const Segment* MotionPlan::moving_segment(double t_s) const {
  auto it =
      std::upper_bound(segments.begin(), segments.end(), t_s, [](double t, const Segment& s) { return t < s.t0_s; });
  if (it == segments.begin()) return nullptr;
  const Segment& s = *(it - 1);
  return t_s < s.end_s() ? &s : nullptr;
}

bool MotionPlan::moving(double t_s) const {
  if (moving_segment(t_s) != nullptr) return true;
  for (const FootRoll& r : rolls)
    if (t_s >= r.start_s && t_s < r.end_s) return true;
  return false;
}

bool MotionPlan::still_over(double a_s, double b_s) const {
  for (const Segment& s : segments)
    if (s.t0_s < b_s && s.end_s() > a_s) return false;
  for (const FootRoll& r : rolls)
    if (r.start_s < b_s && r.end_s > a_s) return false;
  return true;
}

SensorJet MotionPlan::at(double t_s) const {
  auto it =
      std::upper_bound(segments.begin(), segments.end(), t_s, [](double t, const Segment& s) { return t < s.t0_s; });
  SensorJet pose;
  if (it == segments.begin()) {
    pose = rest_pose(leg, heading_rad, Vec3(0.0, 0.0, leg.hip_height_m()));
  } else {
    const Segment& s = *(it - 1);
    if (t_s >= s.end_s()) pose = rest_pose(leg, heading_rad, s.hip_end_K_m);
    else if (s.kind == SegmentKind::Run) pose = run_pose(leg, *s.run, heading_rad, s.hip_start_K_m, t_s - s.t0_s);
    else pose = sensor_pose(leg, s.motion, heading_rad, s.hip_start_K_m, t_s - s.t0_s);
  }
  for (const FootRoll& r : rolls)
    if (t_s >= r.start_s && t_s < r.end_s) pose = roll_foot(leg, r.run->rocker, pose, r.theta(t_s));
  return pose;
}

namespace {

Mat3 random_rotation(Rng& rng) {
  Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized().toRotationMatrix();
}

Mat3 draw_mount(const MotionSettings& s, Rng& rng) {
  if (s.mount == Mount::Any) return random_rotation(rng);
  // Sensor x toward the toes along the sloping instep (pitched down), z out of the dorsum.
  const double slope = s.instep_slope_deg.draw(rng) * kDegToRad;
  const double roll = rng.uniform(-s.mount_tilt_max_deg, s.mount_tilt_max_deg) * kDegToRad;
  const double yaw = rng.uniform(-s.mount_tilt_max_deg, s.mount_tilt_max_deg) * kDegToRad;
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(slope, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

MotionPlan draw_leg(const MotionSettings& settings, Rng& rng) {
  MotionPlan plan;
  plan.leg.thigh_m = settings.thigh_m.draw(rng);
  plan.leg.shank_m = settings.shank_m.draw(rng);
  plan.leg.sensor_in_foot_m = Vec3(rng.uniform(0.04, 0.10), rng.uniform(-0.01, 0.01), rng.uniform(0.04, 0.06));
  plan.leg.R_foot_sensor = draw_mount(settings, rng);
  plan.heading_rad = rng.uniform(-std::numbers::pi, std::numbers::pi);
  return plan;
}

MotionPlan draw_motion_plan(const MotionSettings& settings, Rng& rng) {
  settings.validate();
  if (settings.plan == PlanKind::Runup) return draw_runup_plan(settings, rng);
  if (settings.plan == PlanKind::Training) return draw_training_plan(settings, rng);
  MotionPlan plan = draw_leg(settings, rng);

  const int kicks = rng.uniform_int(settings.kicks_min, settings.kicks_max);
  double t = settings.lead_still_s.draw(rng);
  Vec3 hip(0.0, 0.0, plan.leg.hip_height_m());
  auto add = [&](Segment seg, double advance_m) {
    seg.t0_s = t;
    seg.hip_start_K_m = hip;
    hip += Vec3(advance_m, 0.0, 0.0);
    seg.hip_end_K_m = hip;
    t = seg.end_s();
    plan.segments.push_back(std::move(seg));
  };
  for (int k = 0; k < kicks; ++k) {
    if (k > 0) {
      t += settings.pause_after_kick_s.draw(rng);
      const int steps = rng.uniform_int(settings.steps_between_min, settings.steps_between_max);
      for (int s = 0; s < steps; ++s) {
        const StepDraw step = draw_step(settings.step, plan.leg, rng);
        Segment seg;
        seg.kind = SegmentKind::Step;
        seg.motion = step.motion;
        add(std::move(seg), step.advance_m);
        t += settings.plant_s.draw(rng);
      }
    }
    const KickDraw kick = draw_kick(settings.kick, plan.leg, rng);
    Segment seg;
    seg.kind = SegmentKind::Kick;
    seg.motion = kick.motion;
    seg.target_peak_speed_mps = kick.target_peak_speed_mps;
    add(std::move(seg), kick.hip_advance_m);
  }
  plan.duration_s = t + settings.trail_still_s.draw(rng);
  return plan;
}

}  // namespace kt::sim
