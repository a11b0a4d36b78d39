// read_recording(): the input in one block (io/input_file.hpp: a file, a pipe or
// standard input), then parse_recording(): validate the settings, pick the
// format, parse.
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/read_internal.hpp"

namespace kt::io {

ImuRecording read_recording(const std::string& path, const ReadSettings& settings) {
  settings.validate();
  const std::string text = read_input_file(path);
  return parse_recording(text, path == kStdinName ? "standard input" : path, settings);
}

ImuRecording parse_recording(std::string_view raw_text, const std::string& source, const ReadSettings& settings) {
  settings.validate();
  std::string storage;
  const std::string_view text = detail::normalize_line_ends(raw_text, storage);
  const Format format = settings.format == Format::Auto ? detect_format(text, source) : settings.format;
  ImuRecording rec;
  switch (format) {
    case Format::Icm20649Hex:
      rec = detail::parse_icm20649_hex(text, source, settings);
      break;
    case Format::XioCsv:
      rec = detail::parse_xio_csv(text, source, settings);
      break;
    case Format::Csv:
    case Format::Auto:
      rec = detail::parse_csv(text, source, settings);
      break;
  }
  rec.sample_timing = settings.sample_timing.value_or(default_sample_timing(format));
  rec.sensor_delay_s = settings.sensor_delay_s.value_or(0.0);
  if (!rec.high_g_accel_mps2.empty() && settings.high_g_range_g)
    rec.high_g_full_scale_mps2 = *settings.high_g_range_g * kStandardGravity_mps2;
  return rec;
}

}  // namespace kt::io
