#include "kicktrack/sim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "kicktrack/core/units.hpp"

namespace kt::sim {

namespace {

const Vec3 kGravity_world_mps2(0.0, 0.0, -kStandardGravity_mps2);

using Node = Eigen::Matrix<double, 9, 1>;  // clipped f, f, ω

}  // namespace

SampledSignals sampled_signals(const MotionPlan& plan, double t_s, const CausalSampling& sampling, const Vec3& clip,
                               const SensorErrors& accel_errors) {
  auto node = [&](double t) {
    Vec3 f, w;
    ideal_signals(plan, t, f, w);
    f = apply_accel_errors(accel_errors, f);  // the sensing element, before the front end clips
    Node n;
    n << f.cwiseMax(-clip).cwiseMin(clip), f, w;
    return n;
  };
  SampledSignals out;
  Node n;
  if (plan.still_over(t_s - sampling.support_s(), t_s)) n = node(t_s);  // constant over the kernel's support
  else n = causal_sample(node, t_s, sampling, Node::Zero().eval());
  out.accel_mps2 = n.segment<3>(0);
  out.accel_unclipped_mps2 = n.segment<3>(3);
  out.gyro_radps = n.segment<3>(6);
  return out;
}

void ideal_signals(const MotionPlan& plan, double t_s, Vec3& accel_mps2, Vec3& gyro_radps) {
  const SensorJet j = plan.at(t_s);
  accel_mps2 = j.R_world_sensor.v.transpose() * (j.p_world_m.dd - kGravity_world_mps2);
  gyro_radps = body_rate(j.R_world_sensor);
}

namespace {

/// The sample instants and the true signals there (stages 1-2 of sensor_model.hpp).
struct TrueSamples {
  std::vector<double> t_s;
  TrueSignal signal;
  std::vector<Vec3> high_g_accel_mps2;       ///< empty without a high-g accelerometer
  std::vector<std::uint8_t> analog_clipped;  ///< the clip moved the sample by > 1/2 LSB (bits 0-2)
};

TrueSamples sample_true_signals(const MotionPlan& plan, const SimulationSettings& settings, const Vec3& analog_clip,
                                bool high_g, const SensorErrors& errors) {
  const SensorSettings& ss = settings.sensor;
  const Vec3 high_g_clip = Vec3::Constant(settings.high_g.range_g * kStandardGravity_mps2);
  CausalSampling high_g_sampling = ss.sampling();
  high_g_sampling.lowpass_group_delay_s = settings.high_g.lowpass_group_delay_s;
  const double rate = ss.rate_hz, dt = 1.0 / rate;
  const auto n = static_cast<std::size_t>(std::floor(plan.duration_s * rate)) + 1;
  TrueSamples out;
  out.t_s.resize(n);
  out.signal.accel_mps2.resize(n);
  out.signal.gyro_radps.resize(n);
  out.high_g_accel_mps2.resize(high_g ? n : 0);
  out.analog_clipped.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    out.t_s[k] = static_cast<double>(k) * dt;
    if (ss.ideal) {
      ideal_signals(plan, out.t_s[k], out.signal.accel_mps2[k], out.signal.gyro_radps[k]);
      continue;
    }
    const SampledSignals x = sampled_signals(plan, out.t_s[k], ss.sampling(), analog_clip, errors);
    out.signal.accel_mps2[k] = x.accel_mps2;
    out.signal.gyro_radps[k] = x.gyro_radps;
    for (int a = 0; a < 3; ++a)
      if (std::abs(x.accel_mps2[a] - x.accel_unclipped_mps2[a]) > 0.5 * ss.accel_lsb_mps2())
        out.analog_clipped[k] |= 1u << a;
    if (high_g) out.high_g_accel_mps2[k] = sampled_signals(plan, out.t_s[k], high_g_sampling, high_g_clip).accel_mps2;
  }
  return out;
}

/// The truth at each recorded sample (`kept` of the true samples), in the output frame: the first kept
/// sample's position as origin, its x axis' heading as world x. Saturation: the analog clip, or the
/// recorded value at full scale.
void truth_at_samples(Simulation& sim, const TrueSamples& true_samples, const std::vector<std::size_t>& kept) {
  const MotionPlan& plan = sim.plan;
  const SensorSettings& ss = sim.settings.sensor;
  const std::vector<double>& t_true = true_samples.t_s;
  const SensorJet first = plan.at(t_true[kept.front()]);
  const Vec3 x_axis = first.R_world_sensor.v.col(0);
  const double yaw0 = std::atan2(x_axis.y(), x_axis.x());
  const Mat3 R_out_world = Eigen::AngleAxisd(-yaw0, Vec3::UnitZ()).toRotationMatrix();
  const Vec3 p0 = first.p_world_m.v;
  Reconstruction& truth = sim.truth;
  Trajectory& traj = truth.trajectory;
  const std::size_t m = kept.size();
  traj.t_s.resize(m);
  traj.p_world_m.resize(m);
  traj.v_world_mps.resize(m);
  traj.q_world_sensor.resize(m);
  truth.stationary.resize(m);
  truth.saturated.assign(m, 0);
  sim.truth_t_s.resize(m);
  const double fs_a = ss.accel_full_scale_mps2(), fs_g = ss.gyro_full_scale_radps();
  for (std::size_t i = 0; i < m; ++i) {
    const double t = t_true[kept[i]];
    const SensorJet j = plan.at(t);
    sim.truth_t_s[i] = t;
    traj.t_s[i] = sim.recording.t_s[i];
    traj.p_world_m[i] = R_out_world * (j.p_world_m.v - p0);
    traj.v_world_mps[i] = R_out_world * j.p_world_m.d;
    traj.q_world_sensor[i] = Quat(R_out_world * j.R_world_sensor.v).normalized();
    truth.stationary[i] = plan.moving(t) ? 0 : 1;
    if (!ss.ideal)
      for (int a = 0; a < 3; ++a) {
        truth.saturated[i] |= true_samples.analog_clipped[kept[i]] & (1u << a);
        if (std::abs(sim.recording.accel_mps2[i][a]) >= fs_a * (1.0 - 1e-9)) truth.saturated[i] |= (1u << a);
        if (std::abs(sim.recording.gyro_radps[i][a]) >= fs_g * (1.0 - 1e-9)) truth.saturated[i] |= (8u << a);
      }
  }
}

/// The true kicks: from the last still sample before to the first still sample after.
std::vector<TrueKick> true_kicks(const Simulation& sim) {
  std::vector<TrueKick> kicks;
  const std::size_t m = sim.truth_t_s.size();
  for (const Segment& s : sim.plan.segments) {
    if (s.kind != SegmentKind::Kick) continue;
    TrueKick k;
    k.start_s = s.truth_start_s >= 0.0 ? s.truth_start_s : s.t0_s;
    k.end_s = s.end_s();
    k.target_peak_speed_mps = s.target_peak_speed_mps;
    k.approach = s.approach;
    const auto first_after = std::upper_bound(sim.truth_t_s.begin(), sim.truth_t_s.end(), k.start_s);
    k.start_index =
        first_after == sim.truth_t_s.begin() ? 0 : static_cast<std::size_t>(first_after - sim.truth_t_s.begin()) - 1;
    const auto end_it = std::lower_bound(sim.truth_t_s.begin(), sim.truth_t_s.end(), k.end_s);
    k.end_index = std::min(static_cast<std::size_t>(end_it - sim.truth_t_s.begin()), m - 1);
    k.metrics = kick_metrics(sim.truth, k.start_index, k.end_index);
    kicks.push_back(k);
  }
  return kicks;
}

}  // namespace

Simulation simulate(std::uint64_t seed, const SimulationSettings& settings) {
  settings.validate();
  Simulation sim;
  sim.seed = seed;
  sim.settings = settings;
  Rng rng(seed);
  Rng motion_rng(rng.child_seed());
  Rng sensor_rng(rng.child_seed());
  Rng clip_rng(rng.child_seed());
  Rng high_g_rng(rng.child_seed());
  sim.plan = draw_motion_plan(settings.motion, motion_rng);
  const SensorSettings& ss = settings.sensor;
  const bool high_g = settings.high_g.enabled && !ss.ideal;
  if (!ss.ideal)
    for (int a = 0; a < 3; ++a)
      sim.accel_analog_clip_mps2[a] =
          clip_rng.uniform(ss.accel_analog_clip_min_g, ss.accel_analog_clip_max_g) * kStandardGravity_mps2;
  // The errors first from the sensor's stream (as sense() draws them): the accelerometer's
  // act before its analogue clip (sensor_model.hpp, stage 1).
  SensorErrors errors;
  if (!ss.ideal && ss.with_errors) errors = draw_sensor_errors(ss.errors, sensor_rng);
  const TrueSamples true_samples = sample_true_signals(sim.plan, settings, sim.accel_analog_clip_mps2, high_g, errors);

  SensedRecording sensed = sense(true_samples.t_s, true_samples.signal, ss, errors, true, sensor_rng);
  sim.errors = sensed.errors;
  sim.recording = std::move(sensed.recording);
  sim.recording.source = "simulated seed " + std::to_string(seed) + " (" + settings.scenario + ")";
  for (double& t : sim.recording.t_s) t = std::nearbyint(t * 1e6) * 1e-6;  // the files keep microseconds
  if (high_g) {
    SensedHighG h = sense_high_g(true_samples.high_g_accel_mps2, sensed.kept, ss.rate_hz, settings.high_g, high_g_rng);
    sim.high_g_accel_mps2 = std::move(h.accel_mps2);
    sim.high_g_errors = h.errors;
  }
  truth_at_samples(sim, true_samples, sensed.kept);
  sim.kicks = true_kicks(sim);
  return sim;
}

}  // namespace kt::sim
