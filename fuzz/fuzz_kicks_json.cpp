// libFuzzer target: the kicks.json reader (io/read_results.hpp). Malformed
// input must throw kt::InputError (never a json exception or a crash).
#include <cstddef>
#include <cstdint>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read_results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)kt::io::parse_kicks_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const kt::InputError&) {
  }
  return 0;
}
