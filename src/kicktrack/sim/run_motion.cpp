#include "kicktrack/sim/run_motion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::sim {

namespace {

void check(const Range& r, const char* name, double min_allowed, double max_allowed) {
  if (!(r.lo <= r.hi) || r.lo < min_allowed || r.hi > max_allowed)
    throw InputError({}, std::string("simulator setting run ") + name + " must satisfy " + std::to_string(min_allowed) +
                             " <= lo <= hi <= " + std::to_string(max_allowed));
}

/// Shares of a stance (heel strike to toe off): foot slap, then foot flat; the push off is the rest.
constexpr double kSlapShare = 0.25;
constexpr double kFlatShare = 0.40;
/// The strike angle's range holds at this speed; faster, it shrinks as (this / speed)^1.5
/// (heel strikes when jogging, flatter mid- and forefoot strikes when sprinting).
constexpr double kStrikeSpeedMps = 3.0;
/// Pitch rate at toe off: this times the mean rate from heel off to toe off (still rising).
constexpr double kToeOffRateFactor = 1.2;
/// The swing's deepest toe-down pitch comes this share of the swing after toe off.
constexpr double kSwingPitchShare = 0.45;
/// The swing's highest point comes within this share of the swing after toe off.
constexpr Range kTopShare{0.35, 0.50};

Vec3 rocker_centre(const Rocker& r, double ankle_height_m) {
  return Vec3(r.contact_m, 0.0, r.radius_m - ankle_height_m);
}

/// C + ρθ x̂ - Ry(θ) C: the ankle's offset from its flat-foot place when the sole has rolled by θ.
VecJet rolled_ankle_offset(const Rocker& r, double ankle_height_m, const ScalarJet& theta) {
  const Vec3 C = rocker_centre(r, ankle_height_m);
  const VecJet rot = rotation_jet(Vec3::UnitY(), theta) * VecJet::constant(C);
  VecJet out;
  out.v = C + Vec3(r.radius_m * theta.v, 0.0, 0.0) - rot.v;
  out.d = Vec3(r.radius_m * theta.d, 0.0, 0.0) - rot.d;
  out.dd = Vec3(r.radius_m * theta.dd, 0.0, 0.0) - rot.dd;
  return out;
}

double deg(Rng& rng, const Range& r) { return r.draw(rng) * kDegToRad; }

/// Index of the stance holding local time t, or -1 in a swing.
int stance_at(const RunMotion& run, double t) {
  const auto& st = run.stances;
  if (t <= st.front().toe_off_s) return 0;
  if (t >= st.back().touchdown_s) return static_cast<int>(st.size()) - 1;
  for (std::size_t i = 1; i + 1 < st.size(); ++i)
    if (t >= st[i].touchdown_s && t <= st[i].toe_off_s) return static_cast<int>(i);
  return -1;
}

/// Ankle above its flat-foot place, as height above the ground: the rolling state of stance s at t.
VecJet stance_ankle(const LegGeometry& leg, const RunMotion& run, int s, double t) {
  VecJet a = rolled_ankle_offset(run.rocker, leg.ankle_height_m, run.pitch_rad.eval(t));
  a.v += Vec3(run.stances[static_cast<std::size_t>(s)].ankle_x_m, 0.0, leg.ankle_height_m);
  return a;
}

struct StanceDraw {
  double contact_s = 0.0, strike_rad = 0.0, toe_off_rad = 0.0, flat_rate_radps = 0.0, swing_pitch_rad = 0.0;
};

}  // namespace

void RunRanges::validate() const {
  check(speed_mps, "speed_mps", 1.0, 12.0);
  if (!(speed_jitter >= 0.0 && speed_jitter < 0.5))
    throw InputError({}, "simulator setting run speed_jitter must be in [0, 0.5)");
  check(contact_length_m, "contact_length_m", 0.1, 2.0);
  check(stance_s, "stance_s", 0.05, 1.0);
  check(swing_s, "swing_s", 0.1, 1.5);
  check(swing_limit_s, "swing_limit_s", 0.1, 1.5);
  check(stride_m, "stride_m", 0.3, 6.0);
  check(strike_pitch_deg, "strike_pitch_deg", 0.0, 30.0);
  check(toe_off_pitch_deg, "toe_off_pitch_deg", 5.0, 60.0);
  check(swing_pitch_deg, "swing_pitch_deg", 10.0, 120.0);
  check(flat_rate_radps, "flat_rate_radps", 0.0, 3.0);
  check(rocker_radius_m, "rocker_radius_m", 0.05, 0.5);
  check(rocker_contact_m, "rocker_contact_m", -0.1, 0.1);
  check(rise_m, "rise_m", 0.02, 1.0);
  check(touchdown_down_share, "touchdown_down_share", 0.0, 0.5);
  check(touchdown_fwd_share, "touchdown_fwd_share", 0.0, 0.5);
  check(impact_s, "impact_s", 0.003, 0.05);
  check(push_off_s, "push_off_s", 0.05, 1.0);
  check(kick_fade_s, "kick_fade_s", 0.05, 1.0);
}

namespace {

/// Speeds and stance draws of a run, kept for the swings.
struct RunDraws {
  std::vector<double> speed;       ///< per stride
  std::vector<StanceDraw> stance;  ///< per stance, [0] the standing start
  double stride_speed(std::size_t stance_index) const {
    return speed[std::min(stance_index == 0 ? 0 : stance_index - 1, speed.size() - 1)];
  }
};

/// Strides 1..n (speed, swing) and stances 0..n+1 (contact time, angles), laid on the run's time line.
RunDraws draw_time_line(const RunRanges& R, std::size_t n, RunMotion& run, Rng& rng) {
  RunDraws d;
  const double bout_speed = R.speed_mps.draw(rng);
  d.speed.resize(n);
  std::vector<double> swing(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.speed[i] =
        std::clamp(bout_speed * (1.0 + rng.uniform(-R.speed_jitter, R.speed_jitter)), R.speed_mps.lo, R.speed_mps.hi);
    swing[i] = R.swing_s.draw(rng);
  }
  d.stance.resize(n + 2);
  for (std::size_t s = 0; s < n + 2; ++s) {
    const double v = d.stride_speed(s);
    StanceDraw& sd = d.stance[s];
    sd.contact_s = std::clamp(R.contact_length_m.draw(rng) / v, R.stance_s.lo, R.stance_s.hi);
    sd.strike_rad = deg(rng, R.strike_pitch_deg) * std::min(1.0, std::pow(kStrikeSpeedMps / v, 1.5));
    sd.toe_off_rad = deg(rng, R.toe_off_pitch_deg);
    sd.flat_rate_radps = R.flat_rate_radps.draw(rng);
    sd.swing_pitch_rad = deg(rng, R.swing_pitch_deg);
  }
  // Stride i runs from stance i's flat foot to stance i+1's: its time is the rest of stance i, the swing and
  // the start of stance i+1; its length the speed times that, kept in the stride bounds by the swing.
  std::vector<double> length(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double fixed = (1.0 - kSlapShare) * d.stance[i + 1].contact_s + kSlapShare * d.stance[i + 2].contact_s;
    const double lo = std::max(R.swing_limit_s.lo, R.stride_m.lo / d.speed[i] - fixed);
    const double hi = std::min(R.swing_limit_s.hi, R.stride_m.hi / d.speed[i] - fixed);
    swing[i] = std::clamp(swing[i], lo, std::max(lo, hi));
    length[i] = d.speed[i] * (fixed + swing[i]);
  }
  const double start_length = rng.uniform(0.4, 0.6) * length[0];

  run.stances.resize(n + 2);
  run.stances[0].toe_off_s = R.push_off_s.draw(rng);
  double t = run.stances[0].toe_off_s, x = 0.0;
  for (std::size_t s = 1; s < n + 2; ++s) {
    Stance& st = run.stances[s];
    t += s == 1 ? swing[0] : swing[s - 2];
    x += s == 1 ? start_length : length[s - 2];
    const double tc = d.stance[s].contact_s;
    st.touchdown_s = t;
    st.flat_s = t + kSlapShare * tc;
    st.heel_off_s = st.flat_s + kFlatShare * tc;
    st.toe_off_s = t + tc;
    st.ankle_x_m = x;
    t = st.toe_off_s;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Stance& a = run.stances[i + 1];
    const Stance& b = run.stances[i + 2];
    run.strides.push_back(
        {length[i] / (b.flat_s - a.flat_s), length[i], a.toe_off_s - a.touchdown_s, b.touchdown_s - a.toe_off_s});
  }
  return d;
}

/// Pitch knots: the stances and each swing's deepest toe down; into a kick, the last stance's roll.
QuinticSpline pitch_spline(const RunRanges& R, const RunDraws& d, RunMotion& run, Rng& rng) {
  const std::size_t last = run.stances.size() - 1;
  auto toe_off_rate = [](const Stance& st, const StanceDraw& sd, double theta_heel_off) {
    return kToeOffRateFactor * (sd.toe_off_rad - theta_heel_off) / (st.toe_off_s - st.heel_off_s);
  };
  const Stance& s0 = run.stances[0];
  std::vector<Knot> pk = {{0.0, 0.0, 0.0, 0.0},
                          {s0.toe_off_s, d.stance[0].toe_off_rad, toe_off_rate(s0, d.stance[0], 0.0), 0.0}};
  for (std::size_t s = 1; s <= last; ++s) {
    const Stance& prev = run.stances[s - 1];
    const Stance& st = run.stances[s];
    const StanceDraw& sd = d.stance[s];
    const double sw = st.touchdown_s - prev.toe_off_s;
    pk.push_back({prev.toe_off_s + kSwingPitchShare * sw, d.stance[s - 1].swing_pitch_rad, 0.0, -pk.back().rate / sw});
    pk.push_back({st.touchdown_s, -sd.strike_rad, 0.0, 0.0});
    const bool stops = s == last && run.end == RunEnd::Stop;
    const double flat_rate = stops ? 0.0 : sd.flat_rate_radps;
    pk.push_back({st.flat_s, 0.0, flat_rate, 0.0});
    if (stops) break;
    const double theta_ho = flat_rate * (st.heel_off_s - st.flat_s);
    pk.push_back({st.heel_off_s, theta_ho, flat_rate, 0.0});
    // Into a kick the roll does not go on into a running swing: it ends at toe off at its mean rate.
    const double rate_share = s == last ? 1.0 / kToeOffRateFactor : 1.0;
    pk.push_back({st.toe_off_s, sd.toe_off_rad, rate_share * toe_off_rate(st, sd, theta_ho), 0.0});
    if (s == last) {
      run.roll_end_s = st.toe_off_s + R.kick_fade_s.draw(rng);
      pk.push_back({run.roll_end_s, 0.0, 0.0, 0.0});
    }
  }
  return QuinticSpline(pk);
}

/// Ankle knots of the swings: rolling state at toe off, top, approach, rolling state at heel strike.
void set_swings(const RunRanges& R, const LegGeometry& leg, const RunDraws& d, RunMotion& run, Rng& rng) {
  std::vector<Knot> xk, zk;
  const Vec3 r = leg.sensor_in_foot_m;
  const double standing_sensor_z = leg.ankle_height_m + r.z();
  for (std::size_t s = 1; s < run.stances.size(); ++s) {
    const Stance& prev = run.stances[s - 1];
    const Stance& st = run.stances[s];
    const double v = d.speed[std::min(s - 1, d.speed.size() - 1)];
    const VecJet a0 = stance_ankle(leg, run, static_cast<int>(s - 1), prev.toe_off_s);
    const VecJet a1 = stance_ankle(leg, run, static_cast<int>(s), st.touchdown_s);
    const double tau = R.impact_s.draw(rng);
    const double v_down = R.touchdown_down_share.draw(rng) * v, v_fwd = R.touchdown_fwd_share.draw(rng) * v;
    const double t_pre = st.touchdown_s - tau;
    const double sw = st.touchdown_s - prev.toe_off_s;
    const double t_top = prev.toe_off_s + kTopShare.draw(rng) * sw;
    const double rise = R.rise_m.draw(rng) + R.rise_per_mps_m * std::max(0.0, v - 3.0);
    const double sensor_dz = (Eigen::AngleAxisd(run.pitch_rad.eval(t_top).v, Vec3::UnitY()) * r).z();
    const double z_top = standing_sensor_z + rise - sensor_dz;
    const double z_pre = a1.v.z() + 0.5 * v_down * tau, x_pre = a1.v.x() - 0.5 * v_fwd * tau;
    xk.push_back({prev.toe_off_s, a0.v.x(), a0.d.x(), a0.dd.x()});
    xk.push_back({t_pre, x_pre, v_fwd, 0.0});
    xk.push_back({st.touchdown_s, a1.v.x(), a1.d.x(), a1.dd.x()});
    zk.push_back({prev.toe_off_s, a0.v.z(), a0.d.z(), a0.dd.z()});
    zk.push_back({t_top, z_top, 0.0, -8.0 * (z_top - 0.5 * (a0.v.z() + z_pre)) / (sw * sw)});
    zk.push_back({t_pre, z_pre, -v_down, 0.0});
    zk.push_back({st.touchdown_s, a1.v.z(), a1.d.z(), a1.dd.z()});
  }
  run.ankle_x_m = QuinticSpline(xk);
  run.ankle_z_m = QuinticSpline(zk);
}

}  // namespace

RunMotion draw_run(const RunRanges& R, const LegGeometry& leg, int strides, RunEnd end, Rng& rng) {
  R.validate();
  RunMotion run;
  run.end = end;
  run.rocker.contact_m = R.rocker_contact_m.draw(rng);
  run.rocker.radius_m = R.rocker_radius_m.draw(rng);
  const RunDraws d = draw_time_line(R, static_cast<std::size_t>(strides), run, rng);
  run.pitch_rad = pitch_spline(R, d, run, rng);
  run.duration_s = run.stances.back().flat_s;
  set_swings(R, leg, d, run, rng);
  return run;
}

SensorJet run_pose(const LegGeometry& leg, const RunMotion& run, double heading_rad, const Vec3& hip_start_K_m,
                   double t_local_s) {
  const int s = stance_at(run, t_local_s);
  VecJet ankle;
  if (s >= 0) {
    ankle = stance_ankle(leg, run, s, t_local_s);
  } else {
    const ScalarJet x = run.ankle_x_m.eval(t_local_s), z = run.ankle_z_m.eval(t_local_s);
    ankle = {Vec3(x.v, 0.0, z.v), Vec3(x.d, 0.0, z.d), Vec3(x.dd, 0.0, z.dd)};
  }
  // Frame K: ground at the rest pose's ankle height below the hip's standing height.
  ankle.v += Vec3(hip_start_K_m.x(), hip_start_K_m.y(), hip_start_K_m.z() - leg.hip_height_m());
  const MatJet R_K_F = rotation_jet(Vec3::UnitY(), run.pitch_rad.eval(t_local_s));
  const MatJet R_W_K = MatJet::constant(Eigen::AngleAxisd(heading_rad, Vec3::UnitZ()).toRotationMatrix());
  SensorJet out;
  out.p_world_m = R_W_K * (ankle + R_K_F * VecJet::constant(leg.sensor_in_foot_m));
  out.R_world_sensor = R_W_K * R_K_F * MatJet::constant(leg.R_foot_sensor);
  return out;
}

SensorJet roll_foot(const LegGeometry& leg, const Rocker& rocker, const SensorJet& base, const ScalarJet& theta) {
  const MatJet R_W_F = base.R_world_sensor * MatJet::constant(leg.R_foot_sensor.transpose());
  const VecJet r = VecJet::constant(leg.sensor_in_foot_m);
  const MatJet Ry = rotation_jet(Vec3::UnitY(), theta);
  const VecJet lever_base = R_W_F * r;
  VecJet ankle_W;
  ankle_W.v = base.p_world_m.v - lever_base.v;
  ankle_W.d = base.p_world_m.d - lever_base.d;
  ankle_W.dd = base.p_world_m.dd - lever_base.dd;
  SensorJet out;
  out.p_world_m = ankle_W + (R_W_F * (rolled_ankle_offset(rocker, leg.ankle_height_m, theta) + Ry * r));
  out.R_world_sensor = R_W_F * Ry * MatJet::constant(leg.R_foot_sensor);
  return out;
}

}  // namespace kt::sim
