#pragma once
// Readers for the three input formats (docs/input-formats.md).
// Every reader converts raw units to SI once, here; everything downstream is SI.
//
//  * ICM-20649 raw hex (Yu et al. 2022's log): six big-endian two's-complement
//    16-bit words per line, ACCEL_X..Z then GYRO_X..Z, optionally after a time
//    column in s. LSB -> SI with the datasheet sensitivities (hex_codec.hpp).
//  * x-io CSV (NGIMU, x-IMU3): "Time (s),Gyroscope X (deg/s),...,Accelerometer Z (g)";
//    further columns (magnetometer) are ignored.
//  * Generic CSV or whitespace table: `columns` names the columns, units from
//    the settings or inferred (documented heuristic, reported as a Warning).
//
// Times are kept as given (converted to s): methods integrate with the
// measured steps. Repeated time stamps and gaps are Warnings; time going
// backwards is an InputError with its line.
#include <optional>
#include <string>
#include <string_view>

#include "kicktrack/core/types.hpp"

namespace kt::io {

enum class Format { Auto, Icm20649Hex, XioCsv, Csv };
enum class AccelUnit { Auto, G, Mps2 };
enum class GyroUnit { Auto, Dps, Radps };
enum class TimeUnit { S, Ms, Us, Ns };

struct ReadSettings {
  Format format = Format::Auto;
  int accel_range_g = 30;       ///< ICM-20649 full scale: 4, 8, 16, 30 g
  int gyro_range_dps = 4000;    ///< ICM-20649 full scale: 500, 1000, 2000, 4000 deg/s
  std::optional<double> rate_hz;  ///< sample rate when there is no time column (hex default 100)
  std::string columns;          ///< generic CSV column names, e.g. "t,ax,ay,az,gx,gy,gz"; "-" skips
  AccelUnit accel_unit = AccelUnit::Auto;
  GyroUnit gyro_unit = GyroUnit::Auto;
  TimeUnit time_unit = TimeUnit::S;
  double gap_warning_periods = 3.0;  ///< a time step above this many nominal periods is a gap warning

  /// Throws kt::InputError explaining the first invalid field.
  void validate() const;
};

/// Reads a recording from a file; throws kt::InputError (file, line, what was expected).
ImuRecording read_recording(const std::string& path, const ReadSettings& settings);

/// The same on text already in memory; `source` names it in messages.
ImuRecording parse_recording(std::string_view text, const std::string& source, const ReadSettings& settings);

/// Which format the content looks like (never returns Auto; throws when nothing fits).
Format detect_format(std::string_view text, const std::string& source);

std::string to_string(Format f);
Format parse_format(const std::string& name);  ///< "auto", "icm20649-hex", "xio-csv", "csv"

// Names of the option values (CLI --accel-unit, --gyro-unit, --time-unit).
// The parse_* functions throw kt::InputError listing the accepted names.
std::string to_string(AccelUnit u);            ///< "auto", "g", "mps2"
std::string to_string(GyroUnit u);             ///< "auto", "dps", "radps"
std::string to_string(TimeUnit u);             ///< "s", "ms", "us", "ns"
AccelUnit parse_accel_unit(const std::string& name);
GyroUnit parse_gyro_unit(const std::string& name);
TimeUnit parse_time_unit(const std::string& name);

/// Seconds per unit of a time column (1, 1e-3, 1e-6, 1e-9).
double seconds_per(TimeUnit u);

}  // namespace kt::io
