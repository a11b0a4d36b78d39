#pragma once
// Command-line errors of the verbs: a bad option value is exit status 2 (as a
// malformed command line), whether CLI11 or a settings validate() finds it.
//   check_options(f): runs f (parsing option strings, settings validate()) and
//     turns its kt::InputError into a UsageError.
//   positive_finite(), non_negative_finite(), finite_in(lo, hi): CLI11 checks
//     that refuse nan, inf and text, with a short message.
#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

#include "kicktrack/core/error.hpp"

namespace kt::app {

/// A bad option value or combination (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename F>
auto check_options(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

/// Throws UsageError when `input` is the output folder `out` or lies inside it:
/// the output replaces its folder whole and would delete the input.
void check_not_inside(const std::string& input, const std::string& out, const char* option);

/// `text` cut to `max_chars` characters with "..." (option values and fields echoed in messages).
std::string clip_for_message(const std::string& text, std::size_t max_chars = 60);

CLI::Validator positive_finite();
CLI::Validator non_negative_finite();
CLI::Validator finite_in(double lo, double hi);

}  // namespace kt::app
