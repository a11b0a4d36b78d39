// ReadSettings::validate() and the names of the option values.
#include <fmt/format.h>
#include <array>
#include <cmath>
#include <utility>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {
namespace {

template <typename E, std::size_t N>
E parse_name(const std::array<std::pair<E, const char*>, N>& table, const std::string& name, const char* option) {
  std::string accepted;
  for (const auto& [value, text] : table) {
    if (name == text) return value;
    accepted += accepted.empty() ? text : std::string(", ") + text;
  }
  throw InputError({}, fmt::format("unknown {} '{}'; expected one of {}", option, name, accepted));
}

template <typename E, std::size_t N>
std::string name_of(const std::array<std::pair<E, const char*>, N>& table, E value) {
  for (const auto& [v, text] : table)
    if (v == value) return text;
  return "?";
}

constexpr std::array<std::pair<Format, const char*>, 4> kFormats = {
    {{Format::Auto, "auto"}, {Format::Icm20649Hex, "icm20649-hex"}, {Format::XioCsv, "xio-csv"}, {Format::Csv, "csv"}}};
constexpr std::array<std::pair<AccelUnit, const char*>, 3> kAccelUnits = {
    {{AccelUnit::Auto, "auto"}, {AccelUnit::G, "g"}, {AccelUnit::Mps2, "mps2"}}};
constexpr std::array<std::pair<GyroUnit, const char*>, 3> kGyroUnits = {
    {{GyroUnit::Auto, "auto"}, {GyroUnit::Dps, "dps"}, {GyroUnit::Radps, "radps"}}};
constexpr std::array<std::pair<TimeUnit, const char*>, 4> kTimeUnits = {
    {{TimeUnit::S, "s"}, {TimeUnit::Ms, "ms"}, {TimeUnit::Us, "us"}, {TimeUnit::Ns, "ns"}}};
constexpr std::array<std::pair<SampleTiming, const char*>, 2> kTimings = {
    {{SampleTiming::Instant, "instant"}, {SampleTiming::IntervalEnd, "interval-end"}}};

}  // namespace

int hex_accel_range_g(const ReadSettings& s) {
  const double r = s.accel_range_g.value_or(30.0);
  const int ri = static_cast<int>(r);
  if (ri != r || !accel_lsb_per_g(ri))
    throw InputError({}, fmt::format("--accel-range-g {}: the ICM-20649 ranges are 4, 8, 16 or 30 g", r));
  return ri;
}

int hex_gyro_range_dps(const ReadSettings& s) {
  const double r = s.gyro_range_dps.value_or(4000.0);
  const int ri = static_cast<int>(r);
  if (ri != r || !gyro_lsb_per_dps(ri))
    throw InputError({}, fmt::format("--gyro-range-dps {}: the ICM-20649 ranges are 500, 1000, 2000 or 4000 deg/s", r));
  return ri;
}

SampleTiming default_sample_timing(Format format) {
  switch (format) {
    case Format::Icm20649Hex:
    case Format::XioCsv:
      return SampleTiming::IntervalEnd;
    case Format::Csv:
    case Format::Auto:
      break;
  }
  return SampleTiming::Instant;
}

std::string to_string(SampleTiming t) { return name_of(kTimings, t); }
SampleTiming parse_sample_timing(const std::string& name) { return parse_name(kTimings, name, "--sample-timing"); }

void ReadSettings::validate() const {
  auto positive_finite = [](const std::optional<double>& v, const char* option, const char* unit) {
    if (v && !(std::isfinite(*v) && *v > 0.0))
      throw InputError({}, fmt::format("{} {}: a positive range in {} expected", option, *v, unit));
  };
  positive_finite(accel_range_g, "--accel-range-g", "g");
  positive_finite(gyro_range_dps, "--gyro-range-dps", "deg/s");
  positive_finite(high_g_range_g, "--high-g-range-g", "g");
  if (format == Format::Icm20649Hex) {
    (void)hex_accel_range_g(*this);
    (void)hex_gyro_range_dps(*this);
  }
  if (sensor_delay_s && !(std::isfinite(*sensor_delay_s) && *sensor_delay_s >= 0.0 && *sensor_delay_s < 1.0))
    throw InputError(
        {}, fmt::format("--sensor-delay-s {}: a group delay in s, >= 0 and below 1, expected", *sensor_delay_s));
  if (rate_hz && !(*rate_hz >= kMinPlausibleRate_hz && *rate_hz <= kMaxPlausibleRate_hz))
    throw InputError({}, fmt::format("--rate-hz {:g}: a positive sample rate from {:g} to {:g} Hz expected", *rate_hz,
                                     kMinPlausibleRate_hz, kMaxPlausibleRate_hz));
  if (!(std::isfinite(gap_warning_periods) && gap_warning_periods > 1.0))
    throw InputError({},
                     fmt::format("gap_warning_periods {}: more than 1 sample period expected", gap_warning_periods));
  if (!columns.empty()) (void)parse_column_spec(columns);
}

std::string to_string(Format f) { return name_of(kFormats, f); }
std::string to_string(AccelUnit u) { return name_of(kAccelUnits, u); }
std::string to_string(GyroUnit u) { return name_of(kGyroUnits, u); }
std::string to_string(TimeUnit u) { return name_of(kTimeUnits, u); }
Format parse_format(const std::string& name) { return parse_name(kFormats, name, "--format"); }
AccelUnit parse_accel_unit(const std::string& name) { return parse_name(kAccelUnits, name, "--accel-unit"); }
GyroUnit parse_gyro_unit(const std::string& name) { return parse_name(kGyroUnits, name, "--gyro-unit"); }
TimeUnit parse_time_unit(const std::string& name) { return parse_name(kTimeUnits, name, "--time-unit"); }

double seconds_per(TimeUnit u) {
  switch (u) {
    case TimeUnit::S:
      return 1.0;
    case TimeUnit::Ms:
      return 1e-3;
    case TimeUnit::Us:
      return 1e-6;
    case TimeUnit::Ns:
      return 1e-9;
  }
  return 1.0;
}

}  // namespace kt::io
