#include "kicktrack/core/error.hpp"

namespace kt {

std::string format_location(const InputError::Where& where) {
  std::string s = where.file;
  if (where.line) s += (s.empty() ? "line " : ":") + std::to_string(*where.line);
  if (where.sample) s += (s.empty() ? "sample " : ": sample ") + std::to_string(*where.sample);
  return s;
}

InputError::InputError(Where where, const std::string& what_expected)
    : std::runtime_error([&] {
        const std::string loc = format_location(where);
        return loc.empty() ? what_expected : loc + ": " + what_expected;
      }()),
      where_(std::move(where)),
      detail_(what_expected) {}

OutputError::OutputError(const std::string& path, const std::string& what_failed)
    : std::runtime_error(path.empty() ? what_failed : path + ": " + what_failed) {}

}  // namespace kt
