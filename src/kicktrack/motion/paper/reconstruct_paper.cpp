// The reference paper's pipeline, step by step (Yu, Huang & Ma 2022, section 2).
#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/paper/paper_stages.hpp"
#include "kicktrack/motion/sample_timing.hpp"
#include "kicktrack/sensor/saturation.hpp"

namespace kt {

void PaperSettings::validate() const {
  constexpr std::string_view what = "paper method";
  require(gravity_window_s > 0.0 && std::isfinite(gravity_window_s), what,
          "gravity_window_s must be a positive number");
  require(accel_deadband_mps2 >= 0.0, what, "accel_deadband_mps2 must be >= 0");
  require(velocity_threshold_mps >= 0.0, what, "velocity_threshold_mps must be >= 0");
  require(reset_after_zero_samples >= 1, what, "reset_after_zero_samples must be >= 1");
}

Reconstruction reconstruct_paper(const ImuRecording& rec, const PaperSettings& s) {
  s.validate();
  Reconstruction out;
  out.method = Method::Paper;
  const std::size_t n = rec.size();
  if (n < 2) throw InputError({rec.source, {}, {}}, "the recording holds fewer than 2 samples");

  // 2.2: attitude from the gyro (eqs. 4-6), and the acceleration in the initial frame (eq. 7), in one pass.
  paper::InitialFrameAccel initial =
      paper::integrate_and_rotate_to_initial(rec.t_s, rec.gyro_radps, rec.accel_mps2, s.attitude_per_sample);
  std::vector<Quat> q_init_sensor = std::move(initial.q_init_sensor);  // empty unless s.attitude_per_sample
  paper::GravityOffset g;
  Mat3 T_world_init;
  std::vector<Vec3> accel_db;
  {  // (a scope, so that the intermediate arrays are freed before integration: peak memory)
    std::vector<Vec3> accel_init = std::move(initial.accel_init_mps2);

    // 2.3: gravity offset from the still start, then levelling by roll and pitch (eqs. 8-10).
    g = paper::gravity_offset(rec.t_s, accel_init, s.gravity_window_s);
    const double covered_s = rec.t_s.back() - rec.t_s.front();
    if (covered_s < s.gravity_window_s)
      throw InputError({rec.source, {}, n},
                       "the paper method takes gravity from the first " + std::to_string(s.gravity_window_s) +
                           " s of stillness, but the recording lasts only " + std::to_string(covered_s) + " s");
    // The window should be still: a large spread in it means gravity was taken from motion.
    double spread2 = 0.0;
    for (std::size_t k = 0; k < g.samples; ++k) spread2 += (accel_init[k] - g.offset_init_mps2).squaredNorm();
    const double spread = std::sqrt(spread2 / std::max<std::size_t>(1, g.samples));
    if (spread > 0.5)
      out.warnings.push_back({"gravity_window_not_still",
                              "the first " + std::to_string(s.gravity_window_s) +
                                  " s, from which the paper method takes gravity, are not still (RMS deviation " +
                                  std::to_string(spread) + " m/s^2); expect tilt and drift",
                              rec.t_s.front()});
    T_world_init = paper::levelling_rotation(g.offset_init_mps2, s.levelling);
    // (each array is moved into the next stage, which transforms it in place: peak memory and page faults)
    std::vector<Vec3> accel_world =
        paper::remove_gravity_and_level(std::move(accel_init), g.offset_init_mps2, T_world_init);

    // 2.4: dead-band ...
    accel_db = paper::apply_deadband(std::move(accel_world), s.accel_deadband_mps2, s.deadband_mode);
  }
  // ... and trapezoidal double integration with the stationary rule (eq. 11).
  const int reset_n = paper::reset_sample_count(s, nominal_rate_hz(rec));  // the reader's rate (core/require.hpp)
  paper::IntegrationResult integ = paper::integrate_with_resets(rec.t_s, std::move(accel_db), reset_n, s);

  out.trajectory.t_s = rec.t_s;
  out.trajectory.p_world_m = std::move(integ.p_world_m);
  out.trajectory.v_world_mps = std::move(integ.v_world_mps);
  // q_world_sensor = q_world_init * q_init_sensor, in place (peak memory); empty unless s.attitude_per_sample.
  const Quat q_world_init(T_world_init);
  for (std::size_t k = 0; k < q_init_sensor.size(); ++k)
    q_init_sensor[k] = (q_world_init * q_init_sensor[k]).normalized();
  out.trajectory.q_world_sensor = std::move(q_init_sensor);
  out.stationary = std::move(integ.stationary);
  out.saturated = detect_saturation(rec);
  // Each sample taken as the instant it describes (sample_timing.hpp): t_k - delay,
  // half a sample earlier still for interval-end samples.
  const double half_period_s = rec.nominal_rate_hz > 0.0 ? 0.5 / rec.nominal_rate_hz : 0.0;
  const double advance_s = rec.sensor_delay_s + (rec.sample_timing == SampleTiming::IntervalEnd ? half_period_s : 0.0);
  if (advance_s > 0.0) {
    advance_trajectory(out.trajectory, advance_s);
    const Vec3 p0 = out.trajectory.p_world_m.front();  // the origin stays the sensor at the first row
    for (Vec3& p : out.trajectory.p_world_m) p -= p0;
  }
  return out;
}

}  // namespace kt
