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

/// The sample rates (Hz) a foot IMU recording can have: below, the time stamps
/// are in another unit than stated (ms read as s) or are sample numbers; above,
/// beyond any MEMS IMU's output rate.
inline constexpr double kMinPlausibleRate_hz = 1.0;
inline constexpr double kMaxPlausibleRate_hz = 100000.0;

struct ReadSettings {
  Format format = Format::Auto;
  /// Full-scale range of the accelerometer (g) and gyroscope (deg/s). Hex input:
  /// the ICM-20649 range setting (4, 8, 16, 30 g; 500, 1000, 2000, 4000 deg/s),
  /// unset = 30 g / 4000 deg/s. CSV input: any positive range, unset = unknown
  /// (saturation is then judged from the values, sensor/saturation.hpp).
  std::optional<double> accel_range_g;
  std::optional<double> gyro_range_dps;
  /// Sample rate (Hz) when there is no time column (hex default 100); with a time
  /// column it must agree with the time stamps' rate (within 5 %).
  std::optional<double> rate_hz;
  std::string columns;  ///< generic CSV column names, e.g. "t,ax,ay,az,gx,gy,gz"; "-" skips
  AccelUnit accel_unit = AccelUnit::Auto;
  GyroUnit gyro_unit = GyroUnit::Auto;
  TimeUnit time_unit = TimeUnit::S;
  double gap_warning_periods = 3.0;  ///< a time step above this many nominal periods is a gap warning
  /// High-g accelerometer columns (hax,hay,haz in `columns`): their unit
  /// (Auto: the main accelerometer's) and full-scale range in g (unset: unknown).
  AccelUnit high_g_unit = AccelUnit::Auto;
  std::optional<double> high_g_range_g;
  /// The samples' timing and the output filter's group delay (s); unset: the
  /// format's default (default_sample_timing, docs/input-formats.md).
  std::optional<SampleTiming> sample_timing;
  std::optional<double> sensor_delay_s;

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
std::string to_string(AccelUnit u);  ///< "auto", "g", "mps2"
std::string to_string(GyroUnit u);   ///< "auto", "dps", "radps"
std::string to_string(TimeUnit u);   ///< "s", "ms", "us", "ns"
AccelUnit parse_accel_unit(const std::string& name);
GyroUnit parse_gyro_unit(const std::string& name);
TimeUnit parse_time_unit(const std::string& name);

/// Seconds per unit of a time column (1, 1e-3, 1e-6, 1e-9).
double seconds_per(TimeUnit u);

/// The ICM-20649 ranges a hex file is read with (the settings' or 30 g / 4000 deg/s);
/// throw kt::InputError when the setting is not one of the part's ranges.
int hex_accel_range_g(const ReadSettings& settings);
int hex_gyro_range_dps(const ReadSettings& settings);

/// The sample timing a format has unless --sample-timing says otherwise:
/// IntervalEnd for the ICM-20649 hex log and x-io CSV (decimating MEMS parts that
/// average each output period), Instant for generic CSV (unknown source).
SampleTiming default_sample_timing(Format format);
std::string to_string(SampleTiming timing);  ///< "instant", "interval-end"
SampleTiming parse_sample_timing(const std::string& name);

}  // namespace kt::io
