#include "smoothed_overrides.hpp"

#include <cmath>
#include <cstdlib>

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

void apply_smoothed_overrides(SmoothedSettings& settings, const std::vector<std::string>& overrides) {
  struct Field {
    const char* name;
    double SmoothedNoise::* member;
  };
  static const Field fields[] = {
      {"accel_noise_density_mps2_per_sqrthz", &SmoothedNoise::accel_noise_density_mps2_per_sqrthz},
      {"gyro_noise_density_radps_per_sqrthz", &SmoothedNoise::gyro_noise_density_radps_per_sqrthz},
      {"accel_relative_noise_per_sqrthz", &SmoothedNoise::accel_relative_noise_per_sqrthz},
      {"gyro_relative_noise_per_sqrthz", &SmoothedNoise::gyro_relative_noise_per_sqrthz},
      {"accel_bias_walk_mps3_per_sqrthz", &SmoothedNoise::accel_bias_walk_mps3_per_sqrthz},
      {"gyro_bias_walk_radps2_per_sqrthz", &SmoothedNoise::gyro_bias_walk_radps2_per_sqrthz},
      {"accel_bias_sigma_mps2", &SmoothedNoise::accel_bias_sigma_mps2},
      {"accel_scale_sigma_fraction", &SmoothedNoise::accel_scale_sigma_fraction},
      {"accel_cross_axis_sigma_fraction", &SmoothedNoise::accel_cross_axis_sigma_fraction},
      {"gyro_scale_sigma_fraction", &SmoothedNoise::gyro_scale_sigma_fraction},
      {"gyro_cross_axis_sigma_fraction", &SmoothedNoise::gyro_cross_axis_sigma_fraction},
      {"gravity_sigma_mps2", &SmoothedNoise::gravity_sigma_mps2},
      {"gyro_bias_sigma_floor_radps", &SmoothedNoise::gyro_bias_sigma_floor_radps},
      {"zupt_sigma_mps", &SmoothedNoise::zupt_sigma_mps},
      {"zupt_lever_arm_m", &SmoothedNoise::zupt_lever_arm_m},
      {"zaru_sigma_radps", &SmoothedNoise::zaru_sigma_radps},
      {"zaru_min_still_s", &SmoothedNoise::zaru_min_still_s},
      {"zaru_gate_chi2", &SmoothedNoise::zaru_gate_chi2},
      {"level_ground_sigma_m", &SmoothedNoise::level_ground_sigma_m},
      {"velocity_noise_max_scale", &SmoothedNoise::velocity_noise_max_scale},
      {"velocity_noise_min_scale", &SmoothedNoise::velocity_noise_min_scale},
  };
  struct IntField {
    const char* name;
    int SmoothedNoise::* member;
  };
  static const IntField int_fields[] = {
      {"velocity_noise_batch", &SmoothedNoise::velocity_noise_batch},
  };
  struct TopField {
    const char* name;
    double SmoothedSettings::* member;
  };
  static const TopField top_fields[] = {
      {"covariance_step_s", &SmoothedSettings::covariance_step_s},
      {"transition_substep_s", &SmoothedSettings::transition_substep_s},
      {"still_covariance_step_s", &SmoothedSettings::still_covariance_step_s},
      {"smoothing_rest_s", &SmoothedSettings::smoothing_rest_s},
      {"max_window_s", &SmoothedSettings::max_window_s},
  };
  for (const std::string& o : overrides) {
    std::string name;
    double value = 0.0;
    const bool parsed = split_name_number(o, name, value);
    const Field* f = nullptr;
    const TopField* top = nullptr;
    const IntField* integer = nullptr;
    for (const IntField& c : int_fields)
      if (name == c.name && value == std::round(value)) integer = &c;
    for (const Field& c : fields)
      if (name == c.name) f = &c;
    for (const TopField& c : top_fields)
      if (name == c.name) top = &c;
    if (!parsed || (f == nullptr && top == nullptr && integer == nullptr)) {
      std::string names;
      for (const Field& c : fields) names += std::string(names.empty() ? "" : ", ") + c.name;
      for (const IntField& c : int_fields) names += std::string(", ") + c.name + " (integer)";
      for (const TopField& c : top_fields) names += std::string(", ") + c.name;
      throw InputError({}, "--smoothed '" + o + "': expected NAME=NUMBER with NAME one of: " + names);
    }
    if (integer != nullptr)
      settings.noise.*(integer->member) = static_cast<int>(value);
    else if (f != nullptr)
      settings.noise.*(f->member) = value;
    else
      settings.*(top->member) = value;
  }
  settings.validate();
}

}  // namespace kt::bench
