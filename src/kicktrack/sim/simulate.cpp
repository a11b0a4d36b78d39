#include "kicktrack/sim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "kicktrack/core/units.hpp"

namespace kt::sim {

namespace {

const Vec3 kGravity_world_mps2(0.0, 0.0, -kStandardGravity_mps2);

/// 3-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussNode = 0.7745966692414834;  // sqrt(3/5)
constexpr double kGaussW0 = 8.0 / 9.0, kGaussW1 = 5.0 / 9.0;

/// Is the foot still during the whole of [a, b]?
bool still_over(const MotionPlan& plan, double a, double b) {
  for (const Segment& s : plan.segments)
    if (s.t0_s < b && s.end_s() > a) return false;
  return true;
}

}  // namespace

/// Average of the ideal signals over [a, b] (Gauss-Legendre on sub-steps).
void averaged_signals(const MotionPlan& plan, double a, double b, double substep_s, Vec3& f, Vec3& w) {
  const int m = std::max(1, static_cast<int>(std::ceil((b - a) / substep_s - 1e-9)));
  const double h = (b - a) / m;
  f.setZero();
  w.setZero();
  Vec3 fi, wi;
  for (int j = 0; j < m; ++j) {
    const double mid = a + (j + 0.5) * h;
    const double nodes[3] = {mid - kGaussNode * 0.5 * h, mid, mid + kGaussNode * 0.5 * h};
    const double weights[3] = {kGaussW1, kGaussW0, kGaussW1};
    for (int q = 0; q < 3; ++q) {
      ideal_signals(plan, nodes[q], fi, wi);
      f += weights[q] * 0.5 * fi;
      w += weights[q] * 0.5 * wi;
    }
  }
  f /= m;
  w /= m;
}

void ideal_signals(const MotionPlan& plan, double t_s, Vec3& accel_mps2, Vec3& gyro_radps) {
  const SensorJet j = plan.at(t_s);
  accel_mps2 = j.R_world_sensor.v.transpose() * (j.p_world_m.dd - kGravity_world_mps2);
  gyro_radps = body_rate(j.R_world_sensor);
}

Simulation simulate(std::uint64_t seed, const SimulationSettings& settings) {
  settings.validate();
  Simulation sim;
  sim.seed = seed;
  sim.settings = settings;
  Rng rng(seed);
  Rng motion_rng(rng.child_seed());
  Rng sensor_rng(rng.child_seed());
  sim.plan = draw_motion_plan(settings.motion, motion_rng);
  const MotionPlan& plan = sim.plan;

  // Sample instants and the true signals at (or around) them.
  const double rate = settings.sensor.rate_hz, dt = 1.0 / rate;
  const auto n = static_cast<std::size_t>(std::floor(plan.duration_s * rate)) + 1;
  std::vector<double> t_true(n);
  TrueSignal signal;
  signal.accel_mps2.resize(n);
  signal.gyro_radps.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    t_true[k] = static_cast<double>(k) * dt;
    if (settings.sensor.ideal || still_over(plan, t_true[k] - 0.5 * dt, t_true[k] + 0.5 * dt))
      ideal_signals(plan, t_true[k], signal.accel_mps2[k], signal.gyro_radps[k]);
    else
      averaged_signals(plan, t_true[k] - 0.5 * dt, t_true[k] + 0.5 * dt, settings.sensor.antialias_substep_s,
                       signal.accel_mps2[k], signal.gyro_radps[k]);
  }

  SensedRecording sensed = sense(t_true, signal, settings.sensor, sensor_rng);
  sim.errors = sensed.errors;
  sim.recording = std::move(sensed.recording);
  sim.recording.source = "simulated seed " + std::to_string(seed) + " (" + settings.scenario + ")";
  for (double& t : sim.recording.t_s) t = std::nearbyint(t * 1e6) * 1e-6;  // the files keep microseconds

  // Truth at each recorded sample, in the output frame.
  const SensorJet first = plan.at(t_true[sensed.kept.front()]);
  const Vec3 x_axis = first.R_world_sensor.v.col(0);
  const double yaw0 = std::atan2(x_axis.y(), x_axis.x());
  const Mat3 R_out_world = Eigen::AngleAxisd(-yaw0, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 p0 = first.p_world_m.v;
  Reconstruction& truth = sim.truth;
  Trajectory& traj = truth.trajectory;
  const std::size_t m = sensed.kept.size();
  traj.t_s.resize(m);
  traj.p_world_m.resize(m);
  traj.v_world_mps.resize(m);
  traj.q_world_sensor.resize(m);
  truth.stationary.resize(m);
  truth.saturated.assign(m, 0);
  sim.truth_t_s.resize(m);
  const double fs_a = settings.sensor.accel_full_scale_mps2(), fs_g = settings.sensor.gyro_full_scale_radps();
  for (std::size_t i = 0; i < m; ++i) {
    const double t = t_true[sensed.kept[i]];
    const SensorJet j = plan.at(t);
    sim.truth_t_s[i] = t;
    traj.t_s[i] = sim.recording.t_s[i];
    traj.p_world_m[i] = R_out_world * (j.p_world_m.v - p0);
    traj.v_world_mps[i] = R_out_world * j.p_world_m.d;
    traj.q_world_sensor[i] = Quat(R_out_world * j.R_world_sensor.v).normalized();
    truth.stationary[i] = plan.moving_segment(t) == nullptr ? 1 : 0;
    if (!settings.sensor.ideal)
      for (int a = 0; a < 3; ++a) {
        if (std::abs(sim.recording.accel_mps2[i][a]) >= fs_a * (1.0 - 1e-9)) truth.saturated[i] |= (1u << a);
        if (std::abs(sim.recording.gyro_radps[i][a]) >= fs_g * (1.0 - 1e-9)) truth.saturated[i] |= (8u << a);
      }
  }

  // The true kicks: from the last still sample before to the first still sample after.
  for (const Segment& s : plan.segments) {
    if (s.kind != SegmentKind::Kick) continue;
    TrueKick k;
    k.start_s = s.t0_s;
    k.end_s = s.end_s();
    k.target_peak_speed_mps = s.target_peak_speed_mps;
    const auto first_after = std::upper_bound(sim.truth_t_s.begin(), sim.truth_t_s.end(), k.start_s);
    k.start_index = first_after == sim.truth_t_s.begin() ? 0 : static_cast<std::size_t>(first_after - sim.truth_t_s.begin()) - 1;
    const auto end_it = std::lower_bound(sim.truth_t_s.begin(), sim.truth_t_s.end(), k.end_s);
    k.end_index = std::min(static_cast<std::size_t>(end_it - sim.truth_t_s.begin()), m - 1);
    k.metrics = kick_metrics(truth, k.start_index, k.end_index);
    sim.kicks.push_back(k);
  }
  return sim;
}

}  // namespace kt::sim
