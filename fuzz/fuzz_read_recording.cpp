// libFuzzer target: the recording readers (io/read.hpp) on arbitrary bytes,
// with the format forced (KT_FUZZ_FORMAT) or detected (Auto). A malformed input
// must throw kt::InputError; anything else (a crash, a sanitizer report, another
// exception, a non-finite sample in a returned recording) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  kt::io::ReadSettings s;
  s.format = kt::io::Format::KT_FUZZ_FORMAT;
  try {
    const kt::ImuRecording rec =
        kt::io::parse_recording(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz", s);
    if (rec.accel_mps2.size() != rec.size() || rec.gyro_radps.size() != rec.size()) std::abort();
    for (std::size_t i = 0; i < rec.size(); ++i)
      if (!std::isfinite(rec.t_s[i]) || !rec.accel_mps2[i].allFinite() || !rec.gyro_radps[i].allFinite()) std::abort();
    if (!(rec.nominal_rate_hz > 0.0) || !std::isfinite(rec.nominal_rate_hz)) std::abort();
  } catch (const kt::InputError&) {
  }
  return 0;
}
