#include "cli_errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace kt::app {

std::string clip_for_message(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return text;
  return text.substr(0, max_chars) + fmt::format("... ({} characters)", text.size());
}

void check_not_inside(const std::string& input, const std::string& out, const char* option) {
  namespace fs = std::filesystem;
  if (input.empty() || input == "-" || out.empty()) return;
  std::error_code ec;
  const fs::path in = fs::weakly_canonical(fs::absolute(input), ec);
  const fs::path o = fs::weakly_canonical(fs::absolute(out), ec);
  const auto [end_o, end_in] = std::mismatch(o.begin(), o.end(), in.begin(), in.end());
  if (end_o == o.end())  // every part of out is a leading part of the input
    throw UsageError(
        fmt::format("{} {} is inside the --out folder {}, which is replaced whole by the output; "
                    "write the output elsewhere",
                    option, clip_for_message(input, 200), clip_for_message(out, 200)));
}

namespace {

/// The value of `s` when it is one finite number and nothing else.
bool finite_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

CLI::Validator number_check(std::string name, double lo, double hi, bool open_lo, std::string want) {
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double v = 0.0;
        if (!finite_number(s, v) || v < lo || v > hi || (open_lo && v == lo))
          return fmt::format("'{}' is not {}", clip_for_message(s, 40), want);
        return {};
      },
      name);
}

}  // namespace

CLI::Validator positive_finite() { return number_check("POSITIVE", 0.0, HUGE_VAL, true, "a positive number"); }

CLI::Validator non_negative_finite() { return number_check("NON-NEGATIVE", 0.0, HUGE_VAL, false, "a number >= 0"); }

CLI::Validator finite_in(double lo, double hi) {
  return number_check(fmt::format("{:g}..{:g}", lo, hi), lo, hi, false,
                      fmt::format("a number in [{:g}, {:g}]", lo, hi));
}

}  // namespace kt::app
