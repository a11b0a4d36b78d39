#include "options.hpp"

#include <fmt/format.h>

#include <array>
#include <utility>

#include "kicktrack/core/error.hpp"

namespace kt::python {

namespace {

[[noreturn]] void bad_value(const char* name, const py::handle& value, const char* expected) {
  throw InputError({}, fmt::format("{} = {}: {} expected", name, py::repr(value).cast<std::string>(), expected));
}

/// `name`'s value among `table`'s names, or InputError listing them.
template <typename E, std::size_t N>
E choice(const char* name, const std::string& value, const std::array<std::pair<const char*, E>, N>& table) {
  std::string accepted;
  for (const auto& [text, e] : table) {
    if (value == text) return e;
    accepted += fmt::format("{}{}", accepted.empty() ? "" : ", ", text);
  }
  throw InputError({}, fmt::format("unknown {} '{}'; expected one of {}", name, value, accepted));
}

}  // namespace

Keywords::Keywords(const py::kwargs& kwargs) : left_(py::dict(kwargs)) {}

bool Keywords::has(const char* name) const { return left_.contains(name) && !left_[name].is_none(); }

py::object Keywords::object(const char* name) {
  if (!left_.contains(name)) return py::none();
  return left_.attr("pop")(name);
}

std::optional<double> Keywords::number(const char* name) {
  const py::object v = object(name);
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(v) || py::isinstance<py::bool_>(v) || !PyNumber_Check(v.ptr()))
    bad_value(name, v, "a number");
  try {
    return py::float_(v).cast<double>();
  } catch (const py::error_already_set&) {
    bad_value(name, v, "a real number");
  }
}

std::optional<int> Keywords::integer(const char* name) {
  const py::object v = object(name);
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(v)) bad_value(name, v, "an integer");
  PyObject* index = PyNumber_Index(v.ptr());
  if (!index) {
    PyErr_Clear();
    bad_value(name, v, "an integer");
  }
  const long long x = PyLong_AsLongLong(index);
  Py_DECREF(index);
  if (PyErr_Occurred() || x < -2147483647LL || x > 2147483647LL) {
    PyErr_Clear();
    bad_value(name, v, "an integer in the range of a 32-bit int");
  }
  return static_cast<int>(x);
}

std::optional<bool> Keywords::flag(const char* name) {
  const py::object v = object(name);
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::bool_>(v)) bad_value(name, v, "True or False");
  return v.cast<bool>();
}

std::optional<std::string> Keywords::text(const char* name) {
  const py::object v = object(name);
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(v)) bad_value(name, v, "a str");
  return v.cast<std::string>();
}

std::optional<std::string> Keywords::path(const char* name) {
  const py::object v = object(name);
  if (v.is_none()) return std::nullopt;
  try {
    return py::module_::import("os").attr("fspath")(v).cast<std::string>();
  } catch (const py::error_already_set&) {
    bad_value(name, v, "a path (str or os.PathLike)");
  } catch (const py::cast_error&) {
    bad_value(name, v, "a path (str or os.PathLike)");
  }
}

void Keywords::finish(const std::string& function, const std::vector<std::string>& accepted) const {
  if (left_.empty()) return;
  std::string unknown, names;
  for (const auto& item : left_)
    unknown += fmt::format("{}{}", unknown.empty() ? "" : ", ", py::str(item.first).cast<std::string>());
  for (const std::string& a : accepted) names += fmt::format("{}{}", names.empty() ? "" : ", ", a);
  throw py::type_error(
      fmt::format("{}() got unexpected keyword argument(s) {}; it accepts {}", function, unknown, names));
}

namespace {

void take_array_part(Keywords& kw, io::ReadSettings& s) {
  s.accel_range_g = kw.number("accel_range_g");
  s.gyro_range_dps = kw.number("gyro_range_dps");
  s.high_g_range_g = kw.number("high_g_range_g");
  s.rate_hz = kw.number("rate_hz");
  s.sensor_delay_s = kw.number("sensor_delay_s");
  if (auto t = kw.text("sample_timing")) s.sample_timing = io::parse_sample_timing(*t);
}

}  // namespace

io::ReadSettings take_read_settings(Keywords& kw) {
  io::ReadSettings s;
  take_array_part(kw, s);
  if (auto f = kw.text("format")) s.format = io::parse_format(*f);
  if (auto c = kw.text("columns")) s.columns = *c;
  if (auto u = kw.text("accel_unit")) s.accel_unit = io::parse_accel_unit(*u);
  if (auto u = kw.text("gyro_unit")) s.gyro_unit = io::parse_gyro_unit(*u);
  if (auto u = kw.text("time_unit")) s.time_unit = io::parse_time_unit(*u);
  if (auto u = kw.text("high_g_unit")) s.high_g_unit = io::parse_accel_unit(*u);
  s.validate();
  return s;
}

const std::vector<std::string>& read_option_names() {
  static const std::vector<std::string> names{"format",         "accel_range_g", "gyro_range_dps", "sample_timing",
                                              "sensor_delay_s", "rate_hz",       "columns",        "accel_unit",
                                              "gyro_unit",      "time_unit",     "high_g_unit",    "high_g_range_g"};
  return names;
}

io::ReadSettings take_array_settings(Keywords& kw) {
  io::ReadSettings s;
  take_array_part(kw, s);
  s.validate();
  return s;
}

const std::vector<std::string>& array_option_names() {
  static const std::vector<std::string> names{"accel_range_g", "gyro_range_dps", "high_g_range_g",
                                              "rate_hz",       "sensor_delay_s", "sample_timing"};
  return names;
}

AnalyzeSettings take_analyze_settings(Keywords& kw, const std::string& method) {
  AnalyzeSettings s;
  s.method.method = parse_method(method);
  if (auto f = kw.text("frame"))
    s.frame =
        choice("frame", *f, std::array{std::pair{"world", OutputFrame::World}, std::pair{"kick", OutputFrame::Kick}});
  // the paper method's attitude per sample is only kept when asked for (analyze --attitude)
  s.method.paper.attitude_per_sample = kw.flag("attitude").value_or(false);

  PaperSettings& p = s.method.paper;
  if (auto v = kw.number("paper_gravity_window_s")) p.gravity_window_s = *v;
  if (auto v = kw.number("paper_accel_deadband_mps2")) p.accel_deadband_mps2 = *v;
  if (auto v = kw.text("paper_deadband_mode"))
    p.deadband_mode =
        choice("paper_deadband_mode", *v,
               std::array{std::pair{"per-axis", ThresholdMode::PerAxis}, std::pair{"norm", ThresholdMode::Norm}});
  if (auto v = kw.integer("paper_reset_samples")) p.reset_after_zero_samples = *v;
  if (auto v = kw.number("paper_velocity_threshold_mps")) p.velocity_threshold_mps = *v;
  if (auto v = kw.text("paper_velocity_threshold_use"))
    p.velocity_threshold_use = choice("paper_velocity_threshold_use", *v,
                                      std::array{std::pair{"position", VelocityThresholdUse::PositionInput},
                                                 std::pair{"velocity", VelocityThresholdUse::VelocityState},
                                                 std::pair{"off", VelocityThresholdUse::Off}});
  if (auto v = kw.text("paper_levelling"))
    p.levelling =
        choice("paper_levelling", *v,
               std::array{std::pair{"exact", LevellingFormula::Exact}, std::pair{"paper", LevellingFormula::PaperEq8}});

  if (auto v = kw.number("smoothed_level_ground_sigma_m")) s.method.smoothed.noise.level_ground_sigma_m = *v;
  if (auto v = kw.number("smoothed_contact_height_m")) s.method.smoothed.noise.zupt_contact_height_m = *v;

  KickSettings& k = s.kicks;
  if (auto v = kw.number("kick_min_peak_speed_mps")) k.min_peak_speed_mps = *v;
  if (auto v = kw.number("kick_min_backswing_height_m")) k.min_backswing_height_m = *v;
  if (auto v = kw.number("kick_min_backswing_m")) k.min_backswing_retreat_m = *v;
  if (auto v = kw.number("kick_min_peak_to_mean_speed")) k.min_peak_to_mean_speed = *v;
  if (auto v = kw.number("kick_min_peak_over_next_motion")) k.min_peak_over_next_motion = *v;
  if (auto v = kw.number("kick_lift_over_next_motion")) k.kick_lift_over_next_motion = *v;
  s.validate();
  return s;
}

const std::vector<std::string>& analyze_option_names() {
  static const std::vector<std::string> names{"frame",
                                              "attitude",
                                              "calibration",
                                              "paper_gravity_window_s",
                                              "paper_accel_deadband_mps2",
                                              "paper_deadband_mode",
                                              "paper_reset_samples",
                                              "paper_velocity_threshold_mps",
                                              "paper_velocity_threshold_use",
                                              "paper_levelling",
                                              "smoothed_level_ground_sigma_m",
                                              "smoothed_contact_height_m",
                                              "kick_min_peak_speed_mps",
                                              "kick_min_backswing_height_m",
                                              "kick_min_backswing_m",
                                              "kick_min_peak_to_mean_speed",
                                              "kick_min_peak_over_next_motion",
                                              "kick_lift_over_next_motion",
                                              "player",
                                              "foot",
                                              "session_date"};
  return names;
}

std::string frame_name(OutputFrame f) { return f == OutputFrame::Kick ? "kick" : "world"; }

}  // namespace kt::python
