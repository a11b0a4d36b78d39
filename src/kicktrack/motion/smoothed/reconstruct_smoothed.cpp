// The default method: stationary detection (SHOE), initial alignment, ESKF with
// zero-velocity updates and an RTS smoother per motion. See
// docs/method-smoothed.md and eskf_smoother.hpp for the maths.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/motion/high_g_fill.hpp"
#include "kicktrack/motion/method.hpp"
#include "kicktrack/motion/sample_timing.hpp"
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

namespace {
constexpr std::string_view kSettingsName = "smoothed method";  ///< prefix of the settings' error messages
}  // namespace

void SmoothedNoise::validate() const {
  require_positive(accel_noise_density_mps2_per_sqrthz, kSettingsName, "accel_noise_density_mps2_per_sqrthz");
  require_positive(gyro_noise_density_radps_per_sqrthz, kSettingsName, "gyro_noise_density_radps_per_sqrthz");
  require_non_negative(accel_relative_noise_per_sqrthz, kSettingsName, "accel_relative_noise_per_sqrthz");
  require_non_negative(gyro_relative_noise_per_sqrthz, kSettingsName, "gyro_relative_noise_per_sqrthz");
  require_non_negative(accel_bias_walk_mps3_per_sqrthz, kSettingsName, "accel_bias_walk_mps3_per_sqrthz");
  require_non_negative(gyro_bias_walk_radps2_per_sqrthz, kSettingsName, "gyro_bias_walk_radps2_per_sqrthz");
  require_positive(accel_bias_sigma_mps2, kSettingsName, "accel_bias_sigma_mps2");
  require_non_negative(accel_scale_sigma_fraction, kSettingsName, "accel_scale_sigma_fraction");
  require_non_negative(accel_cross_axis_sigma_fraction, kSettingsName, "accel_cross_axis_sigma_fraction");
  require_non_negative(gyro_scale_sigma_fraction, kSettingsName, "gyro_scale_sigma_fraction");
  require_non_negative(gyro_cross_axis_sigma_fraction, kSettingsName, "gyro_cross_axis_sigma_fraction");
  require_positive(gyro_bias_sigma_floor_radps, kSettingsName, "gyro_bias_sigma_floor_radps");
  require_positive(zupt_sigma_mps, kSettingsName, "zupt_sigma_mps");
  require_non_negative(zupt_lever_arm_m, kSettingsName, "zupt_lever_arm_m");
  require_non_negative(zupt_contact_height_m, kSettingsName, "zupt_contact_height_m");
  require_positive(zaru_sigma_radps, kSettingsName, "zaru_sigma_radps");
  require_non_negative(zaru_min_still_s, kSettingsName, "zaru_min_still_s");
  require_non_negative(zaru_gate_chi2, kSettingsName, "zaru_gate_chi2");
  require_non_negative(saturation_excess_fraction, kSettingsName, "saturation_excess_fraction");
  require_non_negative(saturation_bridged_excess_fraction, kSettingsName, "saturation_bridged_excess_fraction");
  require_non_negative(saturation_bridged_relative, kSettingsName, "saturation_bridged_relative");
  require_non_negative(saturation_bridged_sigma_scale, kSettingsName, "saturation_bridged_sigma_scale");
  require_non_negative(saturation_impact_fraction, kSettingsName, "saturation_impact_fraction");
  require_non_negative(saturation_clip_speed_sigma_fraction, kSettingsName, "saturation_clip_speed_sigma_fraction");
  require_non_negative(level_ground_sigma_m, kSettingsName, "level_ground_sigma_m");
  require(velocity_noise_batch >= 0, kSettingsName, "velocity_noise_batch must be >= 0");
  require(velocity_noise_min_scale > 0.0 && velocity_noise_max_scale >= velocity_noise_min_scale &&
              std::isfinite(velocity_noise_max_scale),
          kSettingsName, "velocity_noise_min_scale must be > 0 and <= velocity_noise_max_scale");
  require_positive(gravity_mps2, kSettingsName, "gravity_mps2");
  require_non_negative(gravity_sigma_mps2, kSettingsName, "gravity_sigma_mps2");
}

void SmoothedSettings::validate() const {
  stationary.validate();
  gravity_check.validate();
  noise.validate();
  saturation_bridge.validate();
  high_g.validate();
  require(partial_clip_noise_fraction >= 0.0 && partial_clip_noise_fraction <= 1.0, kSettingsName,
          "partial_clip_noise_fraction must be within 0..1");
  require_positive(covariance_step_s, kSettingsName, "covariance_step_s");
  require_positive(still_covariance_step_s, kSettingsName, "still_covariance_step_s");
  require_positive(max_window_s, kSettingsName, "max_window_s");
  require_non_negative(smoothing_rest_s, kSettingsName, "smoothing_rest_s");
  require_positive(stance_gate_speed_mps, kSettingsName, "stance_gate_speed_mps");
  require_non_negative(stance_gate_speed_sigmas, kSettingsName, "stance_gate_speed_sigmas");
  require_non_negative(stance_gate_height_m, kSettingsName, "stance_gate_height_m");
  require_non_negative(stance_gate_height_sigmas, kSettingsName, "stance_gate_height_sigmas");
  require_non_negative(transition_substep_s, kSettingsName, "transition_substep_s");
  require_positive(min_initial_still_s, kSettingsName, "min_initial_still_s");
  require_positive(fallback_initial_s, kSettingsName, "fallback_initial_s");
}

namespace {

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
std::vector<BridgedNoise> bridged_noise(const ImuRecording& rec, const SaturationBridgeResult& bridge,
                                        const HighGFill& high_g, const std::vector<std::size_t>& impacts,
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
  if (nz.saturation_impact_fraction > 0.0 && high_g.values.empty()) {
    const double sigma = nz.saturation_impact_fraction * fs.accel_mps2.maxCoeff();
    for (std::size_t k : impacts) out.push_back({k, kImpactAxis, sigma});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const BridgedNoise& a, const BridgedNoise& b) { return a.sample < b.sample; });
  return out;
}

}  // namespace

void widen_speed_sigma_for_clips(const std::vector<SaturationMask>& saturated, const HighGFill& high_g,
                                 const std::vector<std::uint8_t>& stationary, const Vec3& accel_full_scale_mps2,
                                 double fraction, double dt_s, std::vector<double>& speed_sigma_mps) {
  const std::size_t n = speed_sigma_mps.size();
  if (fraction <= 0.0 || saturated.size() != n || stationary.size() != n) return;
  for (std::size_t i = 0; i < n;) {
    if (stationary[i] != 0) {
      ++i;
      continue;
    }
    std::size_t end = i;
    double area_mps = 0.0;  // the motion's clipped area
    for (; end < n && stationary[end] == 0; ++end) {
      SaturationMask clipped = saturated[end] & kAccelSaturationBits;
      if (end < high_g.filled.size()) clipped &= static_cast<SaturationMask>(~high_g.filled[end]);
      double level_mps2 = 0.0;
      for (int a = 0; a < 3; ++a)
        if (clipped & saturation_bit(a)) level_mps2 = std::max(level_mps2, accel_full_scale_mps2[a]);
      area_mps += level_mps2 * dt_s;
    }
    if (area_mps > 0.0)
      for (std::size_t k = i; k < end; ++k) speed_sigma_mps[k] = std::hypot(speed_sigma_mps[k], fraction * area_mps);
    i = end;
  }
}

namespace {

Warning saturation_warning(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                           const SaturationBridgeResult& bridge, const HighGFill& high_g) {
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
              " s; " +
              (high_g.values.empty()
                   ? std::string()
                   : std::to_string(high_g.values.size()) + " axis samples taken from the high-g accelerometer, ") +
              std::to_string(bridge.runs_bridged) + " clipped runs reconstructed from their neighbours" +
              (bridge.runs_left
                   ? ", " + std::to_string(bridge.runs_left) + " runs (" + std::to_string(bridge.samples_left) +
                         " axis samples) too long or at an end, left as recorded"
                   : std::string()) +
              "; the filter bridges them with inflated process noise",
          rec.t_s[first]};
}

/// What the filter measures: the recording with its clipped runs filled (from the high-g
/// accelerometer first, then bridged from their neighbours), and the masks that say where.
struct FilledMeasurements {
  std::vector<SaturationMask> to_fill;  ///< clipped, plus partly clipped axes with a high-g channel
  std::vector<SaturationMask> noisy;    ///< to_fill, plus partly clipped axes that only get a clip's noise
  HighGFill high_g;
  SaturationBridgeResult bridge;
  std::optional<ImuRecording> filled;   ///< with the high-g values, when there are any
  std::optional<ImuRecording> bridged;  ///< with the bridged values too, when there are any

  const ImuRecording& measured(const ImuRecording& rec) const { return filled ? *filled : rec; }
  const ImuRecording& imu(const ImuRecording& rec) const { return bridged ? *bridged : measured(rec); }
};

/// A high-g accelerometer's values first where it is not saturated itself (high_g_fill.hpp);
/// they then count as measured for the bridge, which fills what is left (saturation_bridge.hpp).
/// The axes that may hide a clip inside their interval (sensor/saturation.hpp, rule 4): with a
/// high-g channel they take its values; without one, they stay as recorded with the noise of a
/// clip (partial_clip_noise_fraction) where a sample is the mean of its interval (instant samples
/// have no partly clipped interval).
FilledMeasurements fill_clipped(const ImuRecording& rec, const std::vector<SaturationMask>& saturated,
                                const FullScale& full_scale, const SmoothedSettings& settings) {
  FilledMeasurements f;
  f.to_fill = saturated;
  std::vector<SaturationMask> noisy_only;
  if (!rec.high_g_accel_mps2.empty()) {
    const std::vector<SaturationMask> partial = partly_clipped(rec, saturated);
    for (std::size_t k = 0; k < partial.size(); ++k) f.to_fill[k] |= partial[k];
  } else if (settings.partial_clip_noise_fraction > 0.0 && rec.sample_timing == SampleTiming::IntervalEnd) {
    SaturationSettings partial_settings;
    partial_settings.partial_interval_fraction = settings.partial_clip_noise_fraction;
    noisy_only = partly_clipped(rec, saturated, partial_settings);
  }
  f.high_g = fill_from_high_g(rec, f.to_fill, settings.high_g);
  std::vector<SaturationMask> unfilled = f.to_fill;
  SaturationBridgeResult high_g_values;
  high_g_values.values = f.high_g.values;
  for (std::size_t k = 0; k < f.high_g.filled.size(); ++k)
    unfilled[k] &= static_cast<SaturationMask>(~f.high_g.filled[k]);
  if (!f.high_g.values.empty()) f.filled = apply_bridge(rec, high_g_values);
  f.bridge = bridge_saturation(f.measured(rec), unfilled, full_scale.accel_mps2, full_scale.gyro_radps,
                               settings.saturation_bridge);
  if (!f.bridge.values.empty()) f.bridged = apply_bridge(f.measured(rec), f.bridge);
  f.noisy = f.to_fill;
  for (std::size_t k = 0; k < noisy_only.size(); ++k) f.noisy[k] |= noisy_only[k];
  return f;
}

/// The first rest's consistency test (initial_alignment.hpp): only the part of the first rest
/// whose rate is consistent with zero (to the zero-rate update's sigma for a still block,
/// gated as the filter gates it) gives the gyro bias and the level.
StillConsistency first_rest_consistency(const SmoothedSettings& settings, double rate_hz) {
  StillConsistency consistency;
  if (settings.noise.zaru_gate_chi2 > 0.0) {
    const double step_samples = std::max(1.0, std::round(settings.covariance_step_s * rate_hz));
    consistency.block_samples =
        static_cast<std::size_t>(std::max(step_samples, std::round(settings.still_covariance_step_s * rate_hz)));
    consistency.block_rate_sigma_radps =
        settings.noise.zaru_sigma_radps / std::sqrt(static_cast<double>(consistency.block_samples) / step_samples);
    consistency.gate_chi2 = settings.noise.zaru_gate_chi2;
  }
  return consistency;
}

/// The detector's statistics for signals.csv, relative to its threshold.
void store_still_tests(const ShoeResult& shoe, Reconstruction& out) {
  out.still_test.resize(shoe.test_statistic.size());
  for (std::size_t i = 0; i < shoe.test_statistic.size(); ++i)
    out.still_test[i] = static_cast<float>(shoe.test_statistic[i] / shoe.threshold);
  out.stance_test.resize(shoe.stance_statistic.size());
  for (std::size_t i = 0; i < shoe.stance_statistic.size(); ++i)
    out.stance_test[i] = static_cast<float>(shoe.stance_statistic[i] / shoe.threshold);
}

/// The warnings of a reconstruction: no first rest, an inflated noise model, a re-acquired attitude,
/// no still phase, saturation.
void add_warnings(const ImuRecording& rec, const SmoothedSettings& settings, const InitialAlignment& alignment,
                  const GravityCheckResult& still, double velocity_noise_scale, const FilledMeasurements& f,
                  Reconstruction& out) {
  if (!alignment.from_still_period)
    out.warnings.push_back(
        {"no_initial_still",
         "the recording does not start with a still period of " + std::to_string(settings.min_initial_still_s) +
             " s; gyro bias assumed zero and level taken from the first samples, accuracy is reduced",
         rec.t_s[0]});
  // The adaptive velocity noise (SmoothedNoise::velocity_noise_batch) raised
  // the accelerometer's noise by more than 2x in sigma: the recording
  // integrates far worse than the model of the sensor says. The results stand
  // with widened sigmas, but the user should know.
  if (velocity_noise_scale > kVelocityNoiseWarnScale) {
    char msg[320];
    std::snprintf(
        msg, sizeof msg,
        "the velocity at the start of the still phases was off by %.1fx (in sigma) what the sensor noise model "
        "predicts; the velocity process noise was raised to match, so the trajectory and its sigmas are less "
        "certain than for a sensor the model fits",
        std::sqrt(velocity_noise_scale));
    out.warnings.push_back({"noise_model_inflated", msg, {}});
  }
  if (still.reacquired_runs > 0) {
    char msg[400];
    std::snprintf(
        msg, sizeof msg,
        "the sensor's tilt could not be followed from one rest to the next (%zu %s, first at t = %.2f s): the "
        "gyroscope's offset changed (a restarted sensor, recordings joined) or the sensor was knocked; it "
        "was measured again at a long rest, and the kicks around it are less certain",
        still.reacquired_runs, still.reacquired_runs == 1 ? "time" : "times", still.first_reacquired_t_s);
    out.warnings.push_back({"attitude_reacquired", msg, still.first_reacquired_t_s});
  }
  if (std::none_of(out.stationary.begin(), out.stationary.end(), [](std::uint8_t s) { return s != 0; }))
    out.warnings.push_back(
        {"no_still_phase", "no still phase found: no zero-velocity update possible, the trajectory drifts", {}});
  if (std::any_of(out.saturated.begin(), out.saturated.end(), [](std::uint8_t s) { return s != 0; }))
    out.warnings.push_back(saturation_warning(rec, out.saturated, f.bridge, f.high_g));
}

}  // namespace

Reconstruction reconstruct_smoothed(const ImuRecording& rec, const SmoothedSettings& settings) {
  settings.validate();
  if (rec.size() < 2) throw InputError({rec.source, {}, {}}, "the smoothed method needs at least 2 samples");
  const double rate_hz = nominal_rate_hz(rec);  // the reader's (core/require.hpp)

  Reconstruction out;
  out.method = Method::Smoothed;
  out.saturated = detect_saturation(rec);
  const FullScale full_scale = full_scale_of(rec);
  const FilledMeasurements f = fill_clipped(rec, out.saturated, full_scale, settings);
  const ImuRecording& imu = f.imu(rec);  // what the filter sees
  ShoeResult shoe = detect_stationary(imu, rate_hz, out.saturated, settings.stationary);
  const auto min_still = static_cast<std::size_t>(std::lround(settings.min_initial_still_s * rate_hz));
  const auto fallback = static_cast<std::size_t>(std::lround(settings.fallback_initial_s * rate_hz));
  InitialAlignment alignment;
  {
    // The first rest is a still phase, never a candidate stance.
    std::vector<std::uint8_t> strict = shoe.stationary;
    for (std::uint8_t& s : strict) s = s == kStill;
    alignment = initial_alignment(imu, strict, min_still, fallback, first_rest_consistency(settings, rate_hz));
  }
  const GravityCheckResult still = gravity_check(
      imu, shoe.stationary, alignment.q_world_sensor, alignment.gyro_bias_radps, alignment.gravity_mps2,
      shoe.accel_sigma_mps2, shoe.stance_accel_sigma_mps2, settings.stationary.false_alarm_z, settings.gravity_check);
  if (settings.still_test_per_sample) store_still_tests(shoe, out);
  shoe = ShoeResult{};  // its per-sample statistics are not needed further (peak memory)
  SmoothedTrack track = eskf_smooth(
      imu, still.stationary, f.noisy, full_scale, alignment, rate_hz, settings,
      bridged_noise(rec, f.bridge, f.high_g,
                    impact_samples(rec, out.saturated, static_cast<std::size_t>(SaturationSettings{}.partial_min_run)),
                    full_scale, settings.noise));
  widen_speed_sigma_for_clips(out.saturated, f.high_g, track.stationary, full_scale.accel_mps2,
                              settings.noise.saturation_clip_speed_sigma_fraction, 1.0 / rate_hz,
                              track.speed_sigma_mps);
  // The state at each sample's true instant (sample_timing.hpp): the integration ends each
  // interval at its time stamp, the centre of an instant sample's interval is half a sample earlier.
  if (rec.sample_timing == SampleTiming::Instant) to_sample_instants(track.trajectory);
  advance_trajectory(track.trajectory, rec.sensor_delay_s, &track.speed_sigma_mps, &track.p_sigma_m);
  anchor_output_frame(track.trajectory);
  if (!settings.attitude_per_sample) track.trajectory.q_world_sensor = {};  // kept only for the heading above

  out.trajectory = std::move(track.trajectory);
  out.speed_sigma_mps = std::move(track.speed_sigma_mps);
  out.p_sigma_m = std::move(track.p_sigma_m);
  out.stationary = std::move(track.stationary);
  add_warnings(rec, settings, alignment, still, track.velocity_noise_scale, f, out);
  return out;
}

}  // namespace kt
