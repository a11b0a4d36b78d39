#include "smoothed_overrides.hpp"

#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "kicktrack/core/error.hpp"

namespace kt::bench {

bool split_name_number(const std::string& option, std::string& name, double& value) {
  const auto eq = option.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == option.size()) return false;
  name = option.substr(0, eq);
  const char* begin = option.c_str() + eq + 1;
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return end == option.c_str() + option.size() && std::isfinite(value);
}

namespace {

/// A settable field: its name, whether it takes integers only, and how to set it.
struct Field {
  const char* name;
  bool integer;
  void (*set)(SmoothedSettings&, double);
};
template <auto Member>
void set_noise(SmoothedSettings& s, double v) {
  s.noise.*Member = static_cast<std::remove_reference_t<decltype(s.noise.*Member)>>(v);
}
template <auto Member>
void set_bridge(SmoothedSettings& s, double v) {
  s.saturation_bridge.*Member = static_cast<int>(v);
}
template <auto Member>
void set_bridge_duration(SmoothedSettings& s, double v) {
  s.saturation_bridge.*Member = v;
}
template <auto Member>
void set_top(SmoothedSettings& s, double v) {
  s.*Member = v;
}
// The name is the member's own (no second spelling to drift apart).
#define KT_NOISE_FIELD(f) \
  Field { #f, std::is_integral_v < decltype(SmoothedNoise::f)>, &set_noise < &SmoothedNoise::f> }
#define KT_TOP_FIELD(f) \
  Field { #f, false, &set_top < &SmoothedSettings::f> }
#define KT_BRIDGE_FIELD(f) \
  Field { #f, true, &set_bridge < &SaturationBridgeSettings::f> }
#define KT_BRIDGE_DURATION(f) \
  Field { #f, false, &set_bridge_duration < &SaturationBridgeSettings::f> }
const Field kFields[] = {
    KT_NOISE_FIELD(accel_noise_density_mps2_per_sqrthz),
    KT_NOISE_FIELD(gyro_noise_density_radps_per_sqrthz),
    KT_NOISE_FIELD(accel_relative_noise_per_sqrthz),
    KT_NOISE_FIELD(gyro_relative_noise_per_sqrthz),
    KT_NOISE_FIELD(accel_bias_walk_mps3_per_sqrthz),
    KT_NOISE_FIELD(gyro_bias_walk_radps2_per_sqrthz),
    KT_NOISE_FIELD(accel_bias_sigma_mps2),
    KT_NOISE_FIELD(accel_scale_sigma_fraction),
    KT_NOISE_FIELD(accel_cross_axis_sigma_fraction),
    KT_NOISE_FIELD(gyro_scale_sigma_fraction),
    KT_NOISE_FIELD(gyro_cross_axis_sigma_fraction),
    KT_NOISE_FIELD(gravity_sigma_mps2),
    KT_NOISE_FIELD(gyro_bias_sigma_floor_radps),
    KT_NOISE_FIELD(zupt_sigma_mps),
    KT_NOISE_FIELD(zupt_lever_arm_m),
    KT_NOISE_FIELD(zupt_contact_height_m),
    KT_NOISE_FIELD(zaru_sigma_radps),
    KT_NOISE_FIELD(zaru_min_still_s),
    KT_NOISE_FIELD(zaru_gate_chi2),
    KT_NOISE_FIELD(level_ground_sigma_m),
    KT_NOISE_FIELD(velocity_noise_batch),
    KT_NOISE_FIELD(velocity_noise_max_scale),
    KT_NOISE_FIELD(velocity_noise_min_scale),
    KT_NOISE_FIELD(saturation_excess_fraction),
    KT_NOISE_FIELD(saturation_bridged_excess_fraction),
    KT_NOISE_FIELD(saturation_bridged_relative),
    KT_NOISE_FIELD(saturation_bridged_sigma_scale),
    KT_NOISE_FIELD(saturation_impact_fraction),
    KT_NOISE_FIELD(saturation_clip_speed_sigma_fraction),
    KT_BRIDGE_FIELD(rigid_lever_degree),
    KT_BRIDGE_FIELD(rigid_pivot_degree),
    KT_BRIDGE_DURATION(rigid_context_s),
    KT_BRIDGE_DURATION(max_run_s),
    KT_TOP_FIELD(covariance_step_s),
    KT_TOP_FIELD(transition_substep_s),
    KT_TOP_FIELD(still_covariance_step_s),
    KT_TOP_FIELD(smoothing_rest_s),
    KT_TOP_FIELD(max_window_s),
};
#undef KT_NOISE_FIELD
#undef KT_TOP_FIELD
#undef KT_BRIDGE_FIELD
#undef KT_BRIDGE_DURATION

}  // namespace

void apply_smoothed_overrides(SmoothedSettings& settings, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    std::string name;
    double value = 0.0;
    const bool parsed = split_name_number(o, name, value);
    const Field* field = nullptr;
    for (const Field& c : kFields)
      if (name == c.name && (!c.integer || value == std::round(value))) field = &c;
    if (!parsed || field == nullptr) {
      std::string names;
      for (const Field& c : kFields)
        names += std::string(names.empty() ? "" : ", ") + c.name + (c.integer ? " (integer)" : "");
      throw InputError({}, "--smoothed '" + o + "': expected NAME=NUMBER with NAME one of: " + names);
    }
    field->set(settings, value);
  }
  settings.validate();
}

}  // namespace kt::bench
