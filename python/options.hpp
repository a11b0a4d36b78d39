#pragma once
// Keyword arguments of the Python functions -> the library's settings structs.
// Each keyword is a command-line option's name without the dashes, '-' -> '_'
// (--kick-min-peak-speed-mps -> kick_min_peak_speed_mps), in the same unit and
// with the same values; the structs' own validate() judges them, so a bad value
// raises kicktrack.InputError with the command line's message.
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "kicktrack/io/read.hpp"
#include "kicktrack/pipeline/analyze.hpp"

namespace kt::python {

namespace py = pybind11;

/// The keyword arguments of one call, taken one by one; finish() rejects what is left.
class Keywords {
 public:
  explicit Keywords(const py::kwargs& kwargs);

  bool has(const char* name) const;
  std::optional<double> number(const char* name);
  std::optional<int> integer(const char* name);
  std::optional<bool> flag(const char* name);
  std::optional<std::string> text(const char* name);
  /// A str or os.PathLike (as a str); nullopt when absent or None.
  std::optional<std::string> path(const char* name);
  /// The raw object (removed), or None.
  py::object object(const char* name);

  /// Throws TypeError naming the unknown keywords of `function` and the accepted ones.
  void finish(const std::string& function, const std::vector<std::string>& accepted) const;

 private:
  py::dict left_;
};

/// The reader options (app/reader_options.cpp): format, accel_range_g,
/// gyro_range_dps, sample_timing, sensor_delay_s, rate_hz, columns,
/// accel_unit, gyro_unit, time_unit, high_g_unit, high_g_range_g.
io::ReadSettings take_read_settings(Keywords& kw);
const std::vector<std::string>& read_option_names();

/// The reader options that apply to arrays already in SI units (a subset of the above).
io::ReadSettings take_array_settings(Keywords& kw);
const std::vector<std::string>& array_option_names();

/// `analyze` settings (app/cmd_analyze.cpp): method, frame, attitude, the
/// paper_* constants, smoothed_level_ground_sigma_m and the kick_* thresholds.
/// Validated (AnalyzeSettings::validate). The calibration is not set here.
AnalyzeSettings take_analyze_settings(Keywords& kw, const std::string& method);
const std::vector<std::string>& analyze_option_names();

/// "world" or "kick" (the frame written into kicks.json).
std::string frame_name(OutputFrame f);

}  // namespace kt::python
