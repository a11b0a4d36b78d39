#pragma once
// The steps every reader shares after parsing the rows: time stamps (given
// or synthesised), nominal rate, repeated-time / gap warnings, unit
// inference and plausibility of the values in their stated units.
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/text_scan.hpp"

namespace kt::io::detail {

/// Largest plausible magnitudes for any MEMS IMU: beyond these the unit is
/// wrong or the file is corrupt (consumer and sports IMUs top out at ±400 g
/// and ±4000 deg/s; a kicking foot reaches ~30 g and ~3000 deg/s).
inline constexpr double kMaxPlausibleAccel_g = 1000.0;
inline constexpr double kMaxPlausibleGyro_dps = 50000.0;

/// t_s[i] = i / rate_hz (file without a time column).
void synthesize_times(ImuRecording& rec, double rate_hz);

/// Sets rec.nominal_rate_hz (rate_hz if given, else 1 / median of the
/// positive time steps) and appends the "repeated_timestamps" and "time_gap"
/// warnings (a step above gap_warning_periods nominal periods is a gap).
/// Throws kt::InputError when the rate cannot be measured (fewer than two
/// distinct times and no rate_hz).
void finish_times(ImuRecording& rec, std::optional<double> rate_hz, double gap_warning_periods);

/// The k-th smallest (0-based) of the positive steps t[i] - t[i-1], found
/// without an array of the steps: four passes over t, each a histogram of 16
/// bits of the steps' IEEE bit patterns (which order positive doubles like
/// their values), most significant first (radix selection). The same value as
/// std::nth_element on the array of positive steps. Requires k < their count.
double kth_smallest_positive_step(const std::vector<double>& t, std::size_t k);

/// Median |accel| over the sensor's stillest samples (the fifth of the samples with the
/// smallest |gyro|; all samples when there is no gyroscope), over at most ~200 000 evenly
/// spaced samples, in the units the values are in. A foot at rest or in a stance reads about
/// 1 g there, however much of the recording is running (whose median over all samples
/// reaches 3-4 g).
double median_accel_norm(const ImuRecording& rec);
/// The 99th percentile of |gyro| (same sampling), in the units the values are in.
double p99_gyro_norm(const ImuRecording& rec);

/// Resolves AccelUnit::Auto from the median |accel| (about 1 -> g, about
/// 9.8 -> m/s^2, adding an "inferred_unit" warning) and checks a declared
/// unit against it. Throws kt::InputError (file) when the values cannot be
/// in the unit. `where` names the unit's origin for messages (e.g. "--accel-unit g").
AccelUnit resolve_accel_unit(ImuRecording& rec, AccelUnit declared, const std::string& where);
/// Resolves GyroUnit::Auto (p99 |gyro| above 50 -> deg/s, else the unit that
/// goes with the accelerometer's: g -> deg/s, m/s^2 -> rad/s), with a warning.
GyroUnit resolve_gyro_unit(ImuRecording& rec, GyroUnit declared, AccelUnit accel);

/// The full scales of a table format from --accel-range-g / --gyro-range-dps, when given.
void set_full_scales(ImuRecording& rec, const ReadSettings& settings);

/// Multiplies the high-g accelerometer's values into SI and throws kt::InputError
/// at the line of the first beyond kMaxPlausibleAccel_g.
void scale_high_g_to_si(ImuRecording& rec, AccelUnit unit, Cursor first_row);

/// Multiplies the values in place into SI.
void scale_to_si(ImuRecording& rec, AccelUnit accel, GyroUnit gyro);

/// Throws kt::InputError at the line of the first sample beyond the
/// plausible magnitudes above (values already in SI). `first_row` is the
/// cursor at the first data row, to name the line.
void check_magnitudes(const ImuRecording& rec, Cursor first_row);

/// scale_to_si then check_magnitudes in one pass over the samples (each
/// sample's squared norms are screened as it is scaled; only when one comes
/// near a limit does check_magnitudes run, to find and name it).
void scale_to_si_and_check(ImuRecording& rec, AccelUnit accel, GyroUnit gyro, Cursor first_row);

}  // namespace kt::io::detail
