// libFuzzer target: the Tracker export reader (validate/tracker_reader.hpp).
// Malformed input must throw kt::InputError; a returned track has increasing, finite times.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/tracker_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const kt::validate::TrackerTrack t = kt::validate::parse_tracker_export(text, "fuzz", {});
    for (std::size_t i = 0; i < t.t_s.size(); ++i) {
      if (!std::isfinite(t.t_s[i]) || !std::isfinite(t.x_m[i]) || !std::isfinite(t.y_m[i])) std::abort();
      if (i > 0 && !(t.t_s[i] > t.t_s[i - 1])) std::abort();
    }
  } catch (const kt::InputError&) {
  }
  return 0;
}
