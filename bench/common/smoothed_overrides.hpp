#pragma once
// `--smoothed NAME=VALUE` of the benchmarks: overrides a field of the smoothed
// method's settings by name: a field of SmoothedNoise, or one of the
// SmoothedSettings steps (covariance_step_s, transition_substep_s, ...),
// for tuning on seeds or recordings that are then not the reported ones.
#include <string>
#include <vector>

#include "kicktrack/motion/smoothed/smoothed_settings.hpp"

namespace kt::bench {

/// Splits "NAME=NUMBER"; false unless both parts are there and the number is
/// all of the rest and finite.
bool split_name_number(const std::string& option, std::string& name, double& value);

/// Applies each NAME=VALUE; throws kt::InputError naming the bad entry (and
/// the known names) or the field that fails SmoothedSettings::validate().
void apply_smoothed_overrides(SmoothedSettings& settings, const std::vector<std::string>& overrides);

}  // namespace kt::bench
