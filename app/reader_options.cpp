#include "reader_options.hpp"

#include "cli_errors.hpp"

#include <map>
#include <string>

namespace kt::app {

void add_reader_options(CLI::App* cmd, io::ReadSettings& s) {
  using io::AccelUnit;
  using io::Format;
  using io::GyroUnit;
  using io::TimeUnit;
  using kt::SampleTiming;
  const std::map<std::string, Format> formats{
      {"auto", Format::Auto}, {"icm20649-hex", Format::Icm20649Hex}, {"xio-csv", Format::XioCsv}, {"csv", Format::Csv}};
  const std::map<std::string, AccelUnit> accel_units{
      {"auto", AccelUnit::Auto}, {"g", AccelUnit::G}, {"mps2", AccelUnit::Mps2}};
  const std::map<std::string, GyroUnit> gyro_units{
      {"auto", GyroUnit::Auto}, {"dps", GyroUnit::Dps}, {"radps", GyroUnit::Radps}};
  const std::map<std::string, TimeUnit> time_units{
      {"s", TimeUnit::S}, {"ms", TimeUnit::Ms}, {"us", TimeUnit::Us}, {"ns", TimeUnit::Ns}};

  cmd->add_option("--format", s.format, "input format (auto-detected from the content by default)")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->group("Input");
  cmd->add_option_function<double>(
         "--accel-range-g", [&s](double r) { s.accel_range_g = r; },
         "accelerometer full scale, g: hex input 4, 8, 16 or 30 (default 30); CSV input any "
         "(default unknown: clipping is judged from the values)")
      ->check(positive_finite())
      ->group("Input");
  cmd->add_option_function<double>(
         "--gyro-range-dps", [&s](double r) { s.gyro_range_dps = r; },
         "gyroscope full scale, deg/s: hex input 500, 1000, 2000 or 4000 (default 4000); CSV "
         "input any (default unknown)")
      ->check(positive_finite())
      ->group("Input");
  const std::map<std::string, SampleTiming> timings{{"instant", SampleTiming::Instant},
                                                    {"interval-end", SampleTiming::IntervalEnd}};
  cmd->add_option_function<SampleTiming>(
         "--sample-timing", [&s](SampleTiming t) { s.sample_timing = t; },
         "what a sample is: the signal at its time stamp (instant) or the mean over the "
         "interval ending there (interval-end); default: hex and x-io interval-end, "
         "CSV instant")
      ->transform(CLI::CheckedTransformer(timings, CLI::ignore_case))
      ->group("Input");
  cmd->add_option_function<double>(
         "--sensor-delay-s", [&s](double d) { s.sensor_delay_s = d; },
         "the sensor's output-filter group delay, s (default 0): sample k describes the "
         "motion at t_k minus this")
      ->check(finite_in(0.0, 1.0))
      ->group("Input");
  cmd->add_option_function<double>(
         "--rate-hz", [&s](double r) { s.rate_hz = r; },
         "sample rate when the input has no time column (hex default 100)")
      ->check(positive_finite())
      ->group("Input");
  cmd->add_option("--columns", s.columns,
                  "generic CSV: column names in order from t,ax,ay,az,gx,gy,gz and the optional high-g hax,hay,haz "
                  "('-' skips one)")
      ->group("Input");
  cmd->add_option("--accel-unit", s.accel_unit, "generic CSV accelerometer unit {g,mps2} (default: inferred)")
      ->transform(CLI::CheckedTransformer(accel_units, CLI::ignore_case))
      ->group("Input");
  cmd->add_option("--gyro-unit", s.gyro_unit, "generic CSV gyroscope unit {dps,radps} (default: inferred)")
      ->transform(CLI::CheckedTransformer(gyro_units, CLI::ignore_case))
      ->group("Input");
  cmd->add_option("--time-unit", s.time_unit, "generic CSV time unit {s,ms,us,ns}")
      ->transform(CLI::CheckedTransformer(time_units, CLI::ignore_case))
      ->group("Input");
  cmd->add_option("--high-g-unit", s.high_g_unit,
                  "generic CSV high-g accelerometer unit {g,mps2} (default: as --accel-unit)")
      ->transform(CLI::CheckedTransformer(accel_units, CLI::ignore_case))
      ->group("Input");
  cmd->add_option_function<double>(
         "--high-g-range-g", [&s](double r) { s.high_g_range_g = r; },
         "high-g accelerometer full scale, g (e.g. 200; default unknown)")
      ->check(positive_finite())
      ->group("Input");
}

}  // namespace kt::app
