#include "kicktrack/sim/kick_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::sim {

namespace {

void check_range(const Range& r, const char* name, double min_allowed, double max_allowed) {
  if (!(r.lo <= r.hi) || r.lo < min_allowed || r.hi > max_allowed)
    throw InputError({}, std::string("simulator setting ") + name + " must satisfy " + std::to_string(min_allowed) +
                             " <= lo <= hi <= " + std::to_string(max_allowed));
}

/// Knots (t, value) with Catmull-Rom rates at interior knots (zero at the ends),
/// then central accelerations.
QuinticSpline catmull_rom(const std::vector<std::pair<double, double>>& tv) {
  std::vector<Knot> k(tv.size());
  for (std::size_t i = 0; i < tv.size(); ++i) k[i] = {tv[i].first, tv[i].second, 0.0, 0.0};
  for (std::size_t i = 1; i + 1 < k.size(); ++i)
    k[i].rate = (k[i + 1].value - k[i - 1].value) / (k[i + 1].t_s - k[i - 1].t_s);
  return QuinticSpline(knots_with_central_accel(k));
}

QuinticSpline with_rates(const std::vector<Knot>& knots) { return QuinticSpline(knots_with_central_accel(knots)); }

/// A kick shape in angles (rad) and nominal durations, before the time scaling.
struct KickShape {
  double t_back = 0, t_fwd = 0, t_follow = 0, t_return = 0;
  double th_ext = 0, kn_max = 0, th_c = 0, kn_c = 0, kn_lock = 0, th_ft = 0, kn_ft = 0;
  double an_b = 0, an_c = 0, an_ft = 0;
  double abd[3] = {0, 0, 0}, yaw[3] = {0, 0, 0}, roll[3] = {0, 0, 0};
  double advance = 0, rise = 0;
  bool impact = false;
  double impact_loss = 0, impact_contact = 0;
  double knee_lead = 0, knee_share = 1, thigh_factor = 0.8;  // the whip
};

/// The knee's peak extension rate: ~1.8 of its mean forward-swing rate (knee
/// extension velocity peaks just before contact, Nunome et al. 2002).
constexpr double kKneePeakRateFactor = 1.8;
/// The knee's lock knot is placed so its mean rate to it is this share of the contact rate.
constexpr double kKneeLockRateShare = 0.55;
/// The backswing's peak foot speed stays below this share of the kick's peak speed.
constexpr double kMaxBackswingSpeedShare = 0.75;
/// ... by stretching the backswing up to this duration.
constexpr double kMaxBackswingS = 1.5;

/// Knee knots: flexed at the backswing top, extending fastest at contact (or
/// `knee_lead` before it, then slowing to `knee_share` of that rate at contact),
/// fully extended at the lock knot, flexing a little into the follow-through.
std::vector<Knot> knee_knots(const KickShape& k, double T0, double T1, double T2, double T3, double T4) {
  const double fwd = T2 - T1;
  const double peak_rate = kKneePeakRateFactor * (k.kn_max - k.kn_c) / fwd;  // extension, > 0
  std::vector<Knot> knots = {{T0, 0.0, 0.0, 0.0}, {T1, k.kn_max, 0.0, 0.0}};
  double contact_rate = peak_rate;
  if (k.knee_lead > 0.0) {
    const double lead = std::min(k.knee_lead, 0.5 * fwd);
    contact_rate = k.knee_share * peak_rate;
    // the angle the two rates sweep (trapezoid), kept below the backswing's flexion
    const double angle = std::min(k.kn_c + 0.5 * lead * (peak_rate + contact_rate), 0.5 * (k.kn_c + k.kn_max));
    knots.push_back({T2 - lead, angle, -peak_rate, 0.0});
  }
  const double lock_share = k.knee_lead > 0.0 ? 0.5 : kKneeLockRateShare;
  const double lock_dt = std::min((k.kn_c - k.kn_lock) / (lock_share * contact_rate), 0.6 * (T3 - T2));
  knots.push_back({T2, k.kn_c, -contact_rate, 0.0});
  knots.push_back({T2 + lock_dt, k.kn_lock, 0.0, 0.0});
  knots.push_back({T3, k.kn_ft, 0.0, 0.0});
  knots.push_back({T4, 0.0, 0.0, 0.0});
  return knots;
}

LimbMotion build_kick(const KickShape& k, double scale) {
  const double T0 = 0.0, T1 = k.t_back;
  const double T2 = T1 + scale * k.t_fwd;
  const double T3 = T2 + scale * k.t_follow;
  const double T4 = T3 + k.t_return;
  const double fwd = T2 - T1;
  LimbMotion m;
  m.thigh_rad = with_rates({{T0, 0.0, 0.0, 0.0},
                            {T1, -k.th_ext, 0.0, 0.0},
                            {T2, k.th_c, k.thigh_factor * (k.th_c + k.th_ext) / fwd, 0.0},
                            {T3, k.th_ft, 0.0, 0.0},
                            {T4, 0.0, 0.0, 0.0}});
  m.knee_rad = with_rates(knee_knots(k, T0, T1, T2, T3, T4));
  m.ankle_rad = catmull_rom({{T0, 0.0}, {T1, k.an_b}, {T2, k.an_c}, {T3, k.an_ft}, {T4, 0.0}});
  m.abduction_rad = catmull_rom({{T0, 0.0}, {T1, k.abd[0]}, {T2, k.abd[1]}, {T3, k.abd[2]}, {T4, 0.0}});
  m.hip_yaw_rad = catmull_rom({{T0, 0.0}, {T1, k.yaw[0]}, {T2, k.yaw[1]}, {T3, k.yaw[2]}, {T4, 0.0}});
  m.foot_roll_rad = catmull_rom({{T0, 0.0}, {T1, k.roll[0]}, {T2, k.roll[1]}, {T3, k.roll[2]}, {T4, 0.0}});
  m.hip_x_m =
      catmull_rom({{T0, 0.0}, {T1, 0.25 * k.advance}, {T2, 0.55 * k.advance}, {T3, 0.85 * k.advance}, {T4, k.advance}});
  m.hip_y_m = QuinticSpline({{T0, 0.0, 0.0, 0.0}, {T4, 0.0, 0.0, 0.0}});
  m.hip_z_m = catmull_rom({{T0, 0.0}, {T1, 0.3 * k.rise}, {T2, k.rise}, {T3, 0.5 * k.rise}, {T4, 0.0}});
  if (k.impact) {
    m.impact.enabled = true;
    m.impact.start_s = T2 - 0.5 * k.impact_contact;
    m.impact.speed_loss = k.impact_loss;
    m.impact.contact_s = k.impact_contact;
    m.impact.recovery_s = 0.15;
  }
  m.duration_s = T4 + m.impact.total_lag_s();
  return m;
}

double rad(double deg) { return deg * kDegToRad; }
double sym(Rng& rng, double max_deg) { return rad(rng.uniform(-max_deg, max_deg)); }

}  // namespace

void KickRanges::validate() const {
  check_range(peak_speed_mps, "peak_speed_mps", 1.0, 40.0);
  check_range(backswing_s, "backswing_s", 0.1, 2.0);
  check_range(follow_through_s, "follow_through_s", 0.05, 1.0);
  check_range(return_s, "return_s", 0.1, 2.0);
  check_range(thigh_extension_deg, "thigh_extension_deg", 0.0, 60.0);
  check_range(knee_flexion_deg, "knee_flexion_deg", 30.0, 150.0);
  check_range(thigh_contact_deg, "thigh_contact_deg", -10.0, 60.0);
  check_range(knee_contact_deg, "knee_contact_deg", 5.0, 80.0);
  check_range(knee_lock_deg, "knee_lock_deg", 0.0, 30.0);
  if (knee_lock_deg.hi >= knee_contact_deg.lo)
    throw InputError({}, "simulator setting knee_lock_deg must stay below knee_contact_deg");
  check_range(thigh_follow_deg, "thigh_follow_deg", 0.0, 110.0);
  check_range(knee_follow_deg, "knee_follow_deg", 0.0, 90.0);
  check_range(hip_advance_m, "hip_advance_m", 0.0, 2.0);
  check_range(hip_rise_m, "hip_rise_m", -0.1, 0.2);
  check_range(impact_speed_loss, "impact_speed_loss", 0.0, 0.9);
  check_range(impact_contact_s, "impact_contact_s", 0.002, 0.05);
  check_range(knee_peak_lead_s, "knee_peak_lead_s", 0.0, 0.1);
  check_range(knee_contact_rate_share, "knee_contact_rate_share", 0.05, 1.0);
  check_range(thigh_contact_rate_factor, "thigh_contact_rate_factor", 0.0, 3.0);
  if (!(impact_probability >= 0.0 && impact_probability <= 1.0))
    throw InputError({}, "simulator setting impact_probability must be in [0, 1]");
}

void StepRanges::validate() const {
  check_range(duration_s, "step duration_s", 0.2, 2.0);
  check_range(advance_m, "step advance_m", 0.0, 1.5);
  check_range(knee_flexion_deg, "step knee_flexion_deg", 0.0, 120.0);
  check_range(thigh_flexion_deg, "step thigh_flexion_deg", 0.0, 60.0);
}

double peak_sensor_speed(const LegGeometry& leg, const LimbMotion& motion, double dt_s, double from_s, double to_s) {
  double peak = 0.0;
  for (double t = 0.0; t <= motion.duration_s && t <= to_s; t += dt_s)
    if (t >= from_s) peak = std::max(peak, sensor_pose(leg, motion, 0.0, Vec3::Zero(), t).p_world_m.d.norm());
  return peak;
}

KickDraw draw_kick(const KickRanges& r, const LegGeometry& leg, Rng& rng) {
  KickShape k;
  k.t_back = r.backswing_s.draw(rng);
  k.t_fwd = 0.15;  // nominal, rescaled below
  k.t_follow = r.follow_through_s.draw(rng);
  k.t_return = r.return_s.draw(rng);
  k.th_ext = rad(r.thigh_extension_deg.draw(rng));
  k.kn_max = rad(r.knee_flexion_deg.draw(rng));
  k.th_c = rad(r.thigh_contact_deg.draw(rng));
  k.kn_c = rad(r.knee_contact_deg.draw(rng));
  k.kn_lock = rad(r.knee_lock_deg.draw(rng));
  k.th_ft = rad(r.thigh_follow_deg.draw(rng));
  k.kn_ft = rad(r.knee_follow_deg.draw(rng));
  k.an_b = rad(r.ankle_backswing_deg.draw(rng));
  k.an_c = rad(r.ankle_contact_deg.draw(rng));
  k.an_ft = rad(r.ankle_follow_deg.draw(rng));
  for (int i = 0; i < 3; ++i) {
    k.abd[i] = sym(rng, r.abduction_max_deg);
    k.yaw[i] = sym(rng, r.hip_yaw_max_deg);
    k.roll[i] = sym(rng, r.foot_roll_max_deg);
  }
  k.advance = r.hip_advance_m.draw(rng);
  k.rise = r.hip_rise_m.draw(rng);
  k.impact = rng.bernoulli(r.impact_probability);
  k.impact_loss = r.impact_speed_loss.draw(rng);
  k.impact_contact = r.impact_contact_s.draw(rng);
  k.thigh_factor = r.thigh_contact_rate_factor.lo;
  if (r.knee_peak_lead_s.hi > 0.0) {  // drawn only with the whip on: gentle kicks keep their draws
    k.knee_lead = r.knee_peak_lead_s.draw(rng);
    k.knee_share = r.knee_contact_rate_share.draw(rng);
    k.thigh_factor = r.thigh_contact_rate_factor.draw(rng);
  }

  KickDraw out;
  out.target_peak_speed_mps = r.peak_speed_mps.draw(rng);
  out.hip_advance_m = k.advance;
  // Time scaling of the forward swing: its peak speed ~ c / scale; a few
  // fixed-point steps converge. Then the backswing: the kick's peak speed is
  // at the bottom of the forward swing (Yu et al. 2022, Fig. 4), so a drawn
  // backswing faster than kMaxBackswingSpeedShare of the target (a quick,
  // large knee flexion before a gentle kick) is stretched in time, which slows
  // it nearly in proportion, and the forward swing is scaled again.
  double scale = 1.0;
  for (int round = 0; round < 4; ++round) {
    for (int it = 0; it < 8; ++it) {
      const double v = peak_sensor_speed(leg, build_kick(k, scale), 1e-3, k.t_back);
      const double ratio = v / out.target_peak_speed_mps;
      scale = std::clamp(scale * ratio, 0.2, 6.0);
      if (std::abs(ratio - 1.0) < 1e-3) break;
    }
    const double v_back = peak_sensor_speed(leg, build_kick(k, scale), 1e-3, 0.0, k.t_back);
    const double v_max = kMaxBackswingSpeedShare * out.target_peak_speed_mps;
    if (v_back <= v_max) break;
    k.t_back = std::min(k.t_back * 1.05 * v_back / v_max, kMaxBackswingS);
  }
  out.motion = build_kick(k, scale);
  out.achieved_peak_speed_mps = peak_sensor_speed(leg, out.motion);
  return out;
}

StepDraw draw_step(const StepRanges& r, const LegGeometry& leg, Rng& rng) {
  const double T = r.duration_s.draw(rng);
  const double D = r.advance_m.draw(rng);
  const double kn = rad(r.knee_flexion_deg.draw(rng));
  const double th = rad(r.thigh_flexion_deg.draw(rng));
  // Lift (knee flexes, thigh starts forward), swing (thigh forward, knee
  // extends), land with the leg back under the hip (the rest pose).
  const double T1 = 0.3 * T, T2 = 0.55 * T, T3 = 0.8 * T;
  StepDraw out;
  out.advance_m = D;
  LimbMotion& m = out.motion;
  const double th_knot[5] = {0.0, 0.35 * th, th, 0.5 * th, 0.0}, kn_knot[5] = {0.0, 0.8 * kn, kn, 0.3 * kn, 0.0};
  m.thigh_rad = catmull_rom({{0.0, th_knot[0]}, {T1, th_knot[1]}, {T2, th_knot[2]}, {T3, th_knot[3]}, {T, th_knot[4]}});
  m.knee_rad = catmull_rom({{0.0, kn_knot[0]}, {T1, kn_knot[1]}, {T2, kn_knot[2]}, {T3, kn_knot[3]}, {T, kn_knot[4]}});
  m.ankle_rad = catmull_rom({{0.0, 0.0}, {T1, rad(15.0)}, {T2, rad(5.0)}, {T3, rad(-5.0)}, {T, 0.0}});
  m.abduction_rad = QuinticSpline({{0.0, 0.0, 0.0, 0.0}, {T, 0.0, 0.0, 0.0}});
  m.hip_yaw_rad = m.abduction_rad;
  m.foot_roll_rad = m.abduction_rad;
  // The hip is placed so that the foot (ankle) moves forward only: at the
  // knots the ankle is at 15 / 55 / 92 % of the advance, the hip behind it
  // by the leg's forward reach there, thigh sin(a_t) + shank sin(a_t - knee)
  // (sensor_pose), and never moving back. (A hip that simply led the foot
  // swept the foot ~0.1-0.2 m back before it landed.)
  const double foot_share[3] = {0.15, 0.55, 0.92};
  double hip_knot[5] = {0.0, 0.0, 0.0, 0.0, D};
  for (int i = 1; i <= 3; ++i) {
    const double reach = leg.thigh_m * std::sin(th_knot[i]) + leg.shank_m * std::sin(th_knot[i] - kn_knot[i]);
    hip_knot[i] = std::clamp(foot_share[i - 1] * D - reach, hip_knot[i - 1], D);
  }
  m.hip_x_m =
      catmull_rom({{0.0, hip_knot[0]}, {T1, hip_knot[1]}, {T2, hip_knot[2]}, {T3, hip_knot[3]}, {T, hip_knot[4]}});
  m.hip_y_m = m.abduction_rad;
  m.hip_z_m = m.abduction_rad;
  m.duration_s = T;
  return out;
}

}  // namespace kt::sim
