#pragma once
// The reconstruction methods and the one entry point that dispatches to them.
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/motion/paper/paper_settings.hpp"
#include "kicktrack/motion/smoothed/smoothed_settings.hpp"

namespace kt {

struct MethodSettings {
  Method method = Method::Smoothed;  ///< the default of `kicktrack analyze` too
  PaperSettings paper;
  SmoothedSettings smoothed;
  void validate() const;
};

std::string to_string(Method m);
Method parse_method(const std::string& name);  ///< throws kt::InputError on an unknown name
/// Every method, for benchmarks and tests.
std::vector<Method> all_methods();

Reconstruction reconstruct_paper(const ImuRecording& rec, const PaperSettings& settings);
Reconstruction reconstruct_smoothed(const ImuRecording& rec, const SmoothedSettings& settings);

/// Runs the selected method.
Reconstruction reconstruct(const ImuRecording& rec, const MethodSettings& settings);

}  // namespace kt
