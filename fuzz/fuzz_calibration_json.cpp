// libFuzzer target: the calibration file reader (calib/calibration.hpp).
// Malformed or implausible input must throw kt::InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/json_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto j = kt::io::parse_json_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    (void)kt::calib::calibration_from_json(j, "fuzz");
  } catch (const kt::InputError&) {
  }
  return 0;
}
