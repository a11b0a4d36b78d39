#include "kicktrack/motion/method.hpp"

#include "kicktrack/core/error.hpp"

namespace kt {

void MethodSettings::validate() const {
  paper.validate();
  smoothed.validate();
}

std::string to_string(Method m) {
  switch (m) {
    case Method::Paper:
      return "paper";
    case Method::Smoothed:
      return "smoothed";
  }
  return "?";
}

Method parse_method(const std::string& name) {
  for (Method m : all_methods())
    if (to_string(m) == name) return m;
  throw InputError({}, "unknown method '" + name + "' (expected one of: paper, smoothed)");
}

std::vector<Method> all_methods() { return {Method::Paper, Method::Smoothed}; }

Reconstruction reconstruct(const ImuRecording& rec, const MethodSettings& settings) {
  settings.validate();
  switch (settings.method) {
    case Method::Paper:
      return reconstruct_paper(rec, settings.paper);
    case Method::Smoothed:
      return reconstruct_smoothed(rec, settings.smoothed);
  }
  throw InputError({}, "unknown method");
}

}  // namespace kt
