#pragma once
// A recording read one line at a time (a live stream): the same formats and
// row rules as the file readers (read.hpp), which share them through
// read_internal.hpp: the format is detected and the header read from the
// first lines of the stream, then every further line is parsed on its own.
//  * x-io CSV: g and deg/s (the header's units) to SI.
//  * ICM-20649 hex: LSB to SI with the datasheet sensitivities of the range setting.
//  * Generic CSV: --accel-unit / --gyro-unit, or the units inferred from the
//    head's samples by the readers' rule (recording_checks.hpp).
// Without a time column, t = n / rate (the n-th sample of the stream).
// A line's time is not checked against the previous one: a stream's gaps and
// jumps are the caller's to handle.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {

struct LineSample {
  double t_s = 0.0;
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 gyro_radps = Vec3::Zero();
  bool has_high_g = false;
  Vec3 high_g_accel_mps2 = Vec3::Zero();
};

/// What every sample of the stream shares (the metadata of a recording).
struct StreamFormat {
  Format format = Format::Csv;
  std::optional<double> accel_full_scale_mps2, gyro_full_scale_radps, high_g_full_scale_mps2;
  SampleTiming sample_timing = SampleTiming::Instant;
  double sensor_delay_s = 0.0;
  std::vector<Warning> warnings;  ///< inferred units
};

class LineParser {
 public:
  /// `head`: the first complete lines of the stream, with at least one data row
  /// (the header lines of x-io and generic CSV, and enough data rows to infer
  /// the units of a generic CSV). Throws kt::InputError as the readers do.
  LineParser(std::string_view head, const std::string& source, const ReadSettings& settings);

  const StreamFormat& format() const { return format_; }
  /// The 1-based line of the head's first data row: the lines before it are headers.
  std::size_t first_data_line() const { return first_data_line_; }

  /// Parses one line (without its line end; `line_number` for messages).
  /// Returns false for a blank or comment line. Throws kt::InputError naming
  /// the line for a malformed one or for values beyond any MEMS sensor.
  bool parse(std::string_view line, std::size_t line_number, LineSample& out);

  ~LineParser();
  LineParser(LineParser&&) noexcept;
  LineParser& operator=(LineParser&&) noexcept;

 private:
  struct Impl;  // the layout of read_internal.hpp's table or hex rows
  std::unique_ptr<Impl> impl_;
  StreamFormat format_;
  std::size_t first_data_line_ = 1;
};

}  // namespace kt::io
