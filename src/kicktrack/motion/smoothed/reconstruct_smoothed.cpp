// The default method: stationary detection (SHOE), initial alignment, ESKF with
// zero-velocity updates and an RTS smoother per motion. See
// docs/method-smoothed.md and eskf_smoother.hpp for the maths.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/sample_timing.hpp"
#include "kicktrack/motion/high_g_fill.hpp"
#include "kicktrack/motion/saturation_bridge.hpp"
#include "kicktrack/motion/smoothed/eskf_smoother.hpp"
#include "kicktrack/motion/smoothed/initial_alignment.hpp"
#include "kicktrack/motion/smoothed/output_frame.hpp"
#include "kicktrack/motion/stationary/gravity_check.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"
#include "kicktrack/sensor/saturation.hpp"

namespace kt {

namespace {
/// velocity_noise_scale (a variance factor) above which the user is warned: 2x in sigma.
constexpr double kVelocityNoiseWarnScale = 4.0;
}  // namespace

void SmoothedNoise::validate() const {
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InputError({}, std::string("smoothed method: ") + name + " must be >= 0");
  };
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError({}, std::string("smoothed method: ") + name + " must be > 0");
  };
  positive(accel_noise_density_mps2_per_sqrthz, "accel_noise_density_mps2_per_sqrthz");
  positive(gyro_noise_density_radps_per_sqrthz, "gyro_noise_density_radps_per_sqrthz");
  non_negative(accel_relative_noise_per_sqrthz, "accel_relative_noise_per_sqrthz");
  non_negative(gyro_relative_noise_per_sqrthz, "gyro_relative_noise_per_sqrthz");
  non_negative(accel_bias_walk_mps3_per_sqrthz, "accel_bias_walk_mps3_per_sqrthz");
  non_negative(gyro_bias_walk_radps2_per_sqrthz, "gyro_bias_walk_radps2_per_sqrthz");
  positive(accel_bias_sigma_mps2, "accel_bias_sigma_mps2");
  non_negative(accel_scale_sigma_fraction, "accel_scale_sigma_fraction");
  non_negative(accel_cross_axis_sigma_fraction, "accel_cross_axis_sigma_fraction");
  non_negative(gyro_scale_sigma_fraction, "gyro_scale_sigma_fraction");
  non_negative(gyro_cross_axis_sigma_fraction, "gyro_cross_axis_sigma_fraction");
  positive(gyro_bias_sigma_floor_radps, "gyro_bias_sigma_floor_radps");
  positive(zupt_sigma_mps, "zupt_sigma_mps");
  non_negative(zupt_lever_arm_m, "zupt_lever_arm_m");
  positive(zaru_sigma_radps, "zaru_sigma_radps");
  non_negative(zaru_min_still_s, "zaru_min_still_s");
  non_negative(zaru_gate_chi2, "zaru_gate_chi2");
  non_negative(saturation_excess_fraction, "saturation_excess_fraction");
  non_negative(saturation_bridged_excess_fraction, "saturation_bridged_excess_fraction");
  non_negative(saturation_bridged_relative, "saturation_bridged_relative");
  non_negative(saturation_bridged_sigma_scale, "saturation_bridged_sigma_scale");
  non_negative(level_ground_sigma_m, "level_ground_sigma_m");
  if (velocity_noise_batch < 0) throw InputError({}, "smoothed method: velocity_noise_batch must be >= 0");
  if (!(velocity_noise_min_scale > 0.0) || !(velocity_noise_max_scale >= velocity_noise_min_scale) || !std::isfinite(velocity_noise_max_scale))
    throw InputError({}, "smoothed method: velocity_noise_min_scale must be > 0 and <= velocity_noise_max_scale");
  positive(gravity_mps2, "gravity_mps2");
  non_negative(gravity_sigma_mps2, "gravity_sigma_mps2");
}

void SmoothedSettings::validate() const {
  stationary.validate();
  gravity_check.validate();
  noise.validate();
  saturation_bridge.validate();
  high_g.validate();
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError({}, std::string("smoothed method: ") + name + " must be > 0");
  };
  positive(covariance_step_s, "covariance_step_s");
  positive(still_covariance_step_s, "still_covariance_step_s");
  positive(max_window_s, "max_window_s");
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InputError({}, std::string("smoothed method: ") + name + " must be >= 0");
  };
  non_negative(smoothing_rest_s, "smoothing_rest_s");
  non_negative(transition_substep_s, "transition_substep_s");
  positive(min_initial_still_s, "min_initial_still_s");
  positive(fallback_initial_s, "fallback_initial_s");
}

namespace {

double sample_rate_hz(const ImuRecording& rec) {
  if (rec.nominal_rate_hz > 0.0) return rec.nominal_rate_hz;
  std::vector<double> dt;
  dt.reserve(rec.size());
  for (std::size_t i = 1; i < rec.size(); ++i)
    if (rec.t_s[i] > rec.t_s[i - 1]) dt.push_back(rec.t_s[i] - rec.t_s[i - 1]);
  if (dt.empty()) throw InputError({rec.source, {}, {}}, "time stamps do not advance; expected increasing times");
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return 1.0 / dt[dt.size() / 2];
}

/// Full scale per axis: the reader's when known, else the largest magnitude seen on the axis.
FullScale full_scale_of(const ImuRecording& rec) {
  FullScale fs;
  Vec3 amax = Vec3::Zero(), gmax = Vec3::Zero();
  for (std::size_t i = 0; i < rec.size(); ++i) {
    amax = amax.cwiseMax(rec.accel_mps2[i].cwiseAbs());
    gmax = gmax.cwiseMax(rec.gyro_radps[i].cwiseAbs());
  }
  fs.accel_mps2 = rec.accel_full_scale_mps2 ? Vec3::Constant(*rec.accel_full_scale_mps2) : amax;
  fs.gyro_radps = rec.gyro_full_scale_radps ? Vec3::Constant(*rec.gyro_full_scale_radps) : gmax;
  return fs;
}

/// The filter's noise on each bridged sample (smoothed_settings.hpp, saturation_bridged_*):
/// sigma = hypot(saturation_bridged_sigma_scale x the lever-arm fit's sigma, relative x |bridged - recorded|)
/// where the fit gives one, else hypot(fraction x full scale, relative x |bridged - recorded|): what the
/// model may miss grows with what it adds to the clipped value, the clipped area. A value from the
/// high-g accelerometer keeps its own sigma (high_g_fill.hpp). Sorted by sample.
std::vector<BridgedNoise> bridged_noise(const ImuRecording& rec, const SaturationBridgeResult& bridge, const HighGFill& high_g,
                                        const FullScale& fs, const SmoothedNoise& nz) {
  std::vector<BridgedNoise> out;
  out.reserve(bridge.values.size() + high_g.values.size());
  for (const BridgedValue& b : bridge.values) {
    const bool accel = b.axis < 3;
    const double recorded = accel ? rec.accel_mps2[b.sample][b.axis] : rec.gyro_radps[b.sample][b.axis - 3];
    const double scale = accel ? fs.accel_mps2[b.axis] : fs.gyro_radps[b.axis - 3];
    const double added = nz.saturation_bridged_relative * std::abs(b.value - recorded);
    const double sigma = b.sigma > 0.0 ? std::hypot(nz.saturation_bridged_sigma_scale * b.sigma, added)
                                       : std::hypot(nz.saturation_bridged_excess_fraction * scale, added);
    out.push_back({b.sample, b.axis, sigma});
  }
  for (const BridgedValue& h : high_g.values) out.push_back({h.sample, h.axis, h.sigma});
  std::stable_sort(out.begin(), out.end(), [](const BridgedNoise& a, const BridgedNoise& b) { return a.sample < b.sample; });
  return out;
}

Warning saturation_warning(const ImuRecording& rec, const std::vector<SaturationMask>& saturated, const SaturationBridgeResult& bridge,
                           const HighGFill& high_g) {
  std::size_t count = 0, first = 0;
  int axes = 0;
  for (std::size_t i = 0; i < saturated.size(); ++i) {
    if (!saturated[i]) continue;
    if (count == 0) first = i;
    ++count;
    axes |= saturated[i];
  }
  std::string names;
  const char* axis_names[6] = {"accel x", "accel y", "accel z", "gyro x", "gyro y", "gyro z"};
  for (int a = 0; a < 6; ++a)
    if (axes & (1 << a)) names += std::string(names.empty() ? "" : ", ") + axis_names[a];
  return {"saturation",
          std::to_string(count) + " samples saturated (" + names + "), first at t = " + std::to_string(rec.t_s[first]) +
              " s; " + (high_g.values.empty() ? std::string() : std::to_string(high_g.values.size()) + " axis samples taken from the high-g accelerometer, ") +
              std::to_string(bridge.runs_bridged) + " clipped runs reconstructed from their neighbours" +
              (bridge.runs_left ? ", " + std::to_string(bridge.runs_left) + " runs (" + std::to_string(bridge.samples_left) +
                                      " axis samples) too long or at an end, left as recorded"
                                : std::string()) +
              "; the filter bridges them with inflated process noise",
          rec.t_s[first]};
}

}  // namespace

Reconstruction reconstruct_smoothed(const ImuRecording& rec, const SmoothedSettings& settings) {
  settings.validate();
  if (rec.size() < 2) throw InputError({rec.source, {}, {}}, "the smoothed method needs at least 2 samples");
  const double rate_hz = sample_rate_hz(rec);

  Reconstruction out;
  out.method = "smoothed";
  out.saturated = detect_saturation(rec);
  // Clipped runs reconstructed from their neighbours (saturation_bridge.hpp); `imu` is what the filter sees.
  const FullScale full_scale = full_scale_of(rec);
  // A high-g accelerometer's values first where it is not saturated itself (high_g_fill.hpp);
  // they then count as measured for the bridge, which fills what is left.
  const HighGFill high_g = fill_from_high_g(rec, out.saturated, settings.high_g);
  std::vector<SaturationMask> unfilled = out.saturated;
  SaturationBridgeResult high_g_values;
  high_g_values.values = high_g.values;
  for (std::size_t k = 0; k < high_g.filled.size(); ++k) unfilled[k] &= static_cast<SaturationMask>(~high_g.filled[k]);
  const ImuRecording filled_rec = high_g.values.empty() ? ImuRecording{} : apply_bridge(rec, high_g_values);
  const ImuRecording& measured = high_g.values.empty() ? rec : filled_rec;
  const SaturationBridgeResult bridge =
      bridge_saturation(measured, unfilled, full_scale.accel_mps2, full_scale.gyro_radps, settings.saturation_bridge);
  const ImuRecording bridged_rec = bridge.values.empty() ? ImuRecording{} : apply_bridge(measured, bridge);
  const ImuRecording& imu = bridge.values.empty() ? measured : bridged_rec;
  const ShoeResult shoe = detect_stationary(imu, rate_hz, out.saturated, settings.stationary);
  const auto min_still = static_cast<std::size_t>(std::lround(settings.min_initial_still_s * rate_hz));
  const auto fallback = static_cast<std::size_t>(std::lround(settings.fallback_initial_s * rate_hz));
  // Only the part of the first rest whose rate is consistent with zero (to the
  // zero-rate update's sigma for a still block, gated as the filter gates it)
  // gives the gyro bias and the level (initial_alignment.hpp).
  StillConsistency consistency;
  if (settings.noise.zaru_gate_chi2 > 0.0) {
    const double step_samples = std::max(1.0, std::round(settings.covariance_step_s * rate_hz));
    consistency.block_samples = static_cast<std::size_t>(std::max(step_samples, std::round(settings.still_covariance_step_s * rate_hz)));
    consistency.block_rate_sigma_radps = settings.noise.zaru_sigma_radps / std::sqrt(static_cast<double>(consistency.block_samples) / step_samples);
    consistency.gate_chi2 = settings.noise.zaru_gate_chi2;
  }
  const InitialAlignment alignment = initial_alignment(imu, shoe.stationary, min_still, fallback, consistency);
  const GravityCheckResult still = gravity_check(imu, shoe.stationary, alignment.q_world_sensor, alignment.gyro_bias_radps, alignment.gravity_mps2,
                                                 shoe.accel_sigma_mps2, settings.stationary.false_alarm_z, settings.gravity_check);
  SmoothedTrack track = eskf_smooth(imu, still.stationary, out.saturated, full_scale, alignment, rate_hz, settings,
                                    bridged_noise(rec, bridge, high_g, full_scale, settings.noise));
  // The state at each sample's true instant (sample_timing.hpp): the integration ends each
  // interval at its time stamp, the centre of an instant sample's interval is half a sample earlier.
  if (rec.sample_timing == SampleTiming::Instant) to_sample_instants(track.trajectory);
  advance_trajectory(track.trajectory, rec.sensor_delay_s, &track.speed_sigma_mps, &track.p_sigma_m);
  anchor_output_frame(track.trajectory);

  out.trajectory = std::move(track.trajectory);
  out.speed_sigma_mps = std::move(track.speed_sigma_mps);
  out.p_sigma_m = std::move(track.p_sigma_m);
  out.stationary = still.stationary;
  if (!alignment.from_still_period)
    out.warnings.push_back({"no_initial_still",
                            "the recording does not start with a still period of " + std::to_string(settings.min_initial_still_s) +
                                " s; gyro bias assumed zero and level taken from the first samples, accuracy is reduced",
                            rec.t_s[0]});
  // The adaptive velocity noise (SmoothedNoise::velocity_noise_batch) raised
  // the accelerometer's noise by more than 2x in sigma: the recording
  // integrates far worse than the model of the sensor says (gaitmap's
  // NilsPods: 3.5x / 1.9x). The results stand with widened sigmas, but the
  // user should know.
  if (track.velocity_noise_scale > kVelocityNoiseWarnScale) {
    char msg[320];
    std::snprintf(msg, sizeof msg,
                  "the velocity at the start of the still phases was off by %.1fx (in sigma) what the sensor noise model "
                  "predicts; the velocity process noise was raised to match, so the trajectory and its sigmas are less "
                  "certain than for a sensor the model fits",
                  std::sqrt(track.velocity_noise_scale));
    out.warnings.push_back({"noise_model_inflated", msg, {}});
  }
  if (std::none_of(out.stationary.begin(), out.stationary.end(), [](std::uint8_t s) { return s != 0; }))
    out.warnings.push_back({"no_still_phase", "no still phase found: no zero-velocity update possible, the trajectory drifts", {}});
  if (std::any_of(out.saturated.begin(), out.saturated.end(), [](std::uint8_t s) { return s != 0; }))
    out.warnings.push_back(saturation_warning(rec, out.saturated, bridge, high_g));
  return out;
}

}  // namespace kt
