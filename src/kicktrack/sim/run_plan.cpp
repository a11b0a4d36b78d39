// The run-up and training plans (motion_plan.hpp): segments laid on the
// recording's time line one after another, with the hip (and the foot at rest)
// advancing by each segment's travel.
#include <algorithm>
#include <array>
#include <memory>
#include <utility>

#include "kicktrack/sim/motion_plan.hpp"

namespace kt::sim {

namespace {

class PlanBuilder {
 public:
  PlanBuilder(MotionPlan plan, double t0_s)
      : plan_(std::move(plan)), t_(t0_s), hip_(0.0, 0.0, plan_.leg.hip_height_m()) {}

  const LegGeometry& leg() const { return plan_.leg; }
  void rest(double dt_s) { t_ += dt_s; }

  void step(const StepDraw& d) {
    Segment seg;
    seg.kind = SegmentKind::Step;
    seg.motion = d.motion;
    add(std::move(seg), d.advance_m);
  }

  void kick(const KickDraw& d, Approach approach, double truth_start_s = -1.0) {
    Segment seg;
    seg.kind = SegmentKind::Kick;
    seg.motion = d.motion;
    seg.target_peak_speed_mps = d.target_peak_speed_mps;
    seg.approach = approach;
    seg.truth_start_s = truth_start_s;
    add(std::move(seg), d.hip_advance_m);
  }

  /// A run ending at rest (its last stance's flat foot).
  std::shared_ptr<const RunMotion> run(RunMotion r) {
    auto p = std::make_shared<const RunMotion>(std::move(r));
    Segment seg;
    seg.kind = SegmentKind::Run;
    seg.run = p;
    seg.motion.duration_s = p->duration_s;
    add(std::move(seg), p->end_ankle_x_m());
    return p;
  }

  /// A run whose last stance rolls on into the kick: the kick's leg motion
  /// starts at that stance's heel off, its truth at the stance's foot flat.
  void run_into_kick(RunMotion r, const KickDraw& d) {
    const double t_run = t_;
    const std::shared_ptr<const RunMotion> p = run(std::move(r));
    const Stance& last = p->stances.back();
    plan_.rolls.push_back({t_run + last.flat_s, t_run + p->roll_end_s, t_run, p});
    t_ = t_run + last.heel_off_s;
    kick(d, Approach::Run, t_run + last.flat_s);
  }

  double t() const { return t_; }
  MotionPlan finish(double trail_s) {
    plan_.duration_s = t_ + trail_s;
    return std::move(plan_);
  }

 private:
  void add(Segment seg, double advance_m) {
    seg.t0_s = t_;
    seg.hip_start_K_m = hip_;
    hip_ += Vec3(advance_m, 0.0, 0.0);
    seg.hip_end_K_m = hip_;
    t_ = seg.end_s();
    plan_.segments.push_back(std::move(seg));
  }

  MotionPlan plan_;
  double t_;
  Vec3 hip_;
};

void walk(PlanBuilder& b, const MotionSettings& s, Rng& rng) {
  const int steps = rng.uniform_int(s.walk_steps_min, s.walk_steps_max);
  for (int i = 0; i < steps; ++i) {
    b.step(draw_step(s.step, b.leg(), rng));
    b.rest(s.plant_s.draw(rng));
  }
}

void bout(PlanBuilder& b, const MotionSettings& s, const Range& speed_mps, Rng& rng) {
  RunRanges r = s.run;
  r.speed_mps = speed_mps;
  b.run(draw_run(r, b.leg(), rng.uniform_int(s.bout_strides_min, s.bout_strides_max), RunEnd::Stop, rng));
}

void runup_kick(PlanBuilder& b, const MotionSettings& s, Rng& rng) {
  RunMotion run =
      draw_run(s.run, b.leg(), rng.uniform_int(s.runup_strides_min, s.runup_strides_max), RunEnd::Kick, rng);
  b.run_into_kick(std::move(run), draw_kick(s.runup_kick, b.leg(), rng));
}

enum class Block { Rest, Walk, Jog, Sprint, KickAfterRest, KickAfterWalk, KickFromRun, KickThenRun, Count };

void block(PlanBuilder& b, Block k, const MotionSettings& s, Rng& rng) {
  switch (k) {
    case Block::Rest:
      b.rest(s.rest_s.draw(rng));
      break;
    case Block::Walk:
      walk(b, s, rng);
      break;
    case Block::Jog:
      bout(b, s, s.jog_speed_mps, rng);
      break;
    case Block::Sprint:
      bout(b, s, s.sprint_speed_mps, rng);
      break;
    case Block::KickAfterRest:
      b.rest(s.rest_s.draw(rng));
      b.kick(draw_kick(s.kick, b.leg(), rng), Approach::Rest);
      break;
    case Block::KickAfterWalk:
      walk(b, s, rng);
      b.kick(draw_kick(s.kick, b.leg(), rng), Approach::Walk);
      break;
    case Block::KickFromRun:
      runup_kick(b, s, rng);
      break;
    case Block::KickThenRun:  // a shot, then straight off on a jog or a sprint from the landing foot
      b.rest(s.rest_s.draw(rng));
      b.kick(draw_kick(s.kick, b.leg(), rng), Approach::Rest);
      bout(b, s, rng.uniform(0.0, 1.0) < 0.5 ? s.jog_speed_mps : s.sprint_speed_mps, rng);
      break;
    case Block::Count:
      break;
  }
}

}  // namespace

MotionPlan draw_runup_plan(const MotionSettings& s, Rng& rng) {
  PlanBuilder b(draw_leg(s, rng), s.lead_still_s.draw(rng));
  runup_kick(b, s, rng);
  return b.finish(s.trail_still_s.draw(rng));
}

MotionPlan draw_training_plan(const MotionSettings& s, Rng& rng) {
  PlanBuilder b(draw_leg(s, rng), s.lead_still_s.draw(rng));
  const double until_s = b.t() + s.training_s.draw(rng);
  // Every kind of block once, in random order, then random blocks until the time is up.
  constexpr int kinds = static_cast<int>(Block::Count);
  std::array<Block, kinds> order{};
  for (int i = 0; i < kinds; ++i) order[static_cast<std::size_t>(i)] = static_cast<Block>(i);
  for (int i = kinds - 1; i > 0; --i)
    std::swap(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(rng.uniform_int(0, i))]);
  for (int i = 0; i < kinds || b.t() < until_s; ++i) {
    const Block k = i < kinds ? order[static_cast<std::size_t>(i)] : static_cast<Block>(rng.uniform_int(0, kinds - 1));
    block(b, k, s, rng);
    b.rest(s.pause_after_kick_s.draw(rng));
  }
  return b.finish(s.trail_still_s.draw(rng));
}

}  // namespace kt::sim
