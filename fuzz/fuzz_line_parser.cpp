// libFuzzer target: the live stream's line parser (io/line_parser.hpp) on
// arbitrary bytes. The first lines are the head the parser is built from (as
// `kicktrack live` does), every later line is parsed on its own. A malformed
// head or line must throw kt::InputError; anything else (a crash, a sanitizer
// report, another exception, a non-finite value in a parsed sample) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/line_parser.hpp"

namespace {

/// The number of lines the head is made of (live reads a few before it starts).
constexpr std::size_t kHeadLines = 8;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t head_end = 0;
  for (std::size_t lines = 0; lines < kHeadLines && head_end < text.size(); ++lines) {
    const std::size_t nl = text.find('\n', head_end);
    head_end = nl == std::string_view::npos ? text.size() : nl + 1;
  }
  try {
    kt::io::LineParser parser(text.substr(0, head_end), "fuzz", kt::io::ReadSettings{});
    std::size_t line_number = kHeadLines;
    for (std::size_t pos = head_end; pos < text.size();) {
      const std::size_t nl = text.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
      ++line_number;
      kt::io::LineSample s;
      try {
        if (parser.parse(text.substr(pos, end - pos), line_number, s) &&
            (!std::isfinite(s.t_s) || !s.accel_mps2.allFinite() || !s.gyro_radps.allFinite() ||
             !s.high_g_accel_mps2.allFinite()))
          std::abort();
      } catch (const kt::InputError&) {  // a bad line: live skips and counts it
      }
      pos = end + 1;
    }
  } catch (const kt::InputError&) {
  }
  return 0;
}
