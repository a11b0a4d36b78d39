// kicktrack.analyze(): pipeline::analyze (the pipeline of `kicktrack analyze`)
// on a Recording, a file or a mapping of arrays, with the GIL released while
// the method runs.
#include <memory>

#include "convert.hpp"
#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "objects.hpp"
#include "options.hpp"

namespace kt::python {

namespace {

/// The recording argument as a PyRecording: a Recording (copied, it is not
/// consumed), a path (read with the reader options in `kw`) or a mapping with
/// t_s, accel_mps2, gyro_radps (and high_g_accel_mps2) arrays.
PyRecording recording_argument(const py::object& obj, Keywords& kw, std::vector<std::string>& accepted) {
  if (py::isinstance<PyRecording>(obj)) {
    const auto source = obj.cast<std::shared_ptr<PyRecording>>();
    py::gil_scoped_release unlocked;
    return *source;  // copied before the GIL is taken back
  }
  const py::module_ os = py::module_::import("os");
  if (py::isinstance<py::str>(obj) || py::isinstance(obj, os.attr("PathLike"))) {
    PyRecording r;
    r.read = take_read_settings(kw);
    accepted.insert(accepted.end(), read_option_names().begin(), read_option_names().end());
    const std::string path = os.attr("fspath")(obj).cast<std::string>();
    py::gil_scoped_release unlocked;
    r.rec = io::read_recording(path, r.read);
    return r;
  }
  if (py::isinstance(obj, py::module_::import("collections.abc").attr("Mapping"))) {
    const py::object get = obj.attr("get");
    const auto array = [&](const char* key) -> py::object {
      py::object a = get(key);
      if (a.is_none() && std::string(key) != "high_g_accel_mps2")
        throw InputError({"arrays", {}, {}},
                         std::string("the mapping has no '") + key +
                             "'; keys t_s, accel_mps2, gyro_radps (and high_g_accel_mps2) expected");
      return a;
    };
    ArrayOptions o;
    o.read = take_array_settings(kw);
    accepted.insert(accepted.end(), array_option_names().begin(), array_option_names().end());
    PyRecording r;
    r.rec =
        recording_from_arrays(array("t_s"), array("accel_mps2"), array("gyro_radps"), array("high_g_accel_mps2"), o);
    r.read = o.read;
    return r;
  }
  throw py::type_error(
      "analyze(): the recording must be a kicktrack.Recording, a path, or a mapping of arrays "
      "t_s, accel_mps2, gyro_radps; got " +
      py::repr(py::type::of(obj)).cast<std::string>());
}

/// The calibration keyword: a path to a `kicktrack calibrate` file or a
/// kicktrack.Calibration, checked against the recording's range setting.
std::optional<calib::Calibration> calibration_argument(Keywords& kw, const PyRecording& r) {
  py::object c = kw.object("calibration");
  if (c.is_none()) return std::nullopt;
  if (py::isinstance<calib::Calibration>(c)) {
    calib::Calibration cal = c.cast<const calib::Calibration&>();
    calib::check_compatible(cal, r.rec, r.read);
    return cal;
  }
  std::string path;
  try {
    path = py::module_::import("os").attr("fspath")(c).cast<std::string>();
  } catch (const py::error_already_set&) {
    throw InputError({}, "calibration = " + py::repr(c).cast<std::string>() +
                             ": a calibration file (str or os.PathLike) or a kicktrack.Calibration expected");
  }
  return calib::load_compatible_calibration(path, r.rec, r.read);
}

std::shared_ptr<PyResult> analyze_call(const py::object& recording, const std::string& method, py::kwargs kwargs) {
  Keywords kw(kwargs);
  std::vector<std::string> accepted = analyze_option_names();
  AnalyzeSettings settings = take_analyze_settings(kw, method);
  PyRecording r = recording_argument(recording, kw, accepted);
  settings.calibration = calibration_argument(kw, r);
  SessionInfo session;  // the CLI's --player, --foot, --session-date
  if (auto t = kw.text("player")) session.player = *t;
  if (auto t = kw.text("foot")) session.foot = *t;
  if (auto t = kw.text("session_date")) session.session_date = *t;
  session.validate();
  kw.finish("analyze", accepted);
  const std::string frame = frame_name(settings.frame);
  py::gil_scoped_release unlocked;
  return std::make_shared<PyResult>(make_result(analyze(std::move(r.rec), settings), frame, session));
}

}  // namespace

void bind_analyze(py::module_& m) {
  m.def("analyze", &analyze_call, py::arg("recording"), py::arg("method") = "smoothed",
        R"(Reconstructs every kick of a recording: the pipeline of `kicktrack analyze`.

recording: a kicktrack.Recording, a path (then the reader options of
kicktrack.read apply), or a mapping with arrays t_s, accel_mps2, gyro_radps (and
high_g_accel_mps2), in SI units (then accel_range_g, gyro_range_dps,
high_g_range_g, rate_hz, sample_timing, sensor_delay_s apply).
method: 'smoothed' (default, docs/method-smoothed.md) or 'paper' (docs/method-paper.md).

Settings are the command line's options without the dashes, same names, units
and values: frame ('world', 'kick'), attitude (keep the paper method's attitude),
calibration (a `kicktrack calibrate` file or a kicktrack.Calibration),
paper_gravity_window_s, paper_accel_deadband_mps2, paper_deadband_mode
('per-axis', 'norm'), paper_reset_samples, paper_velocity_threshold_mps,
paper_velocity_threshold_use ('position', 'velocity', 'off'), paper_levelling
('exact', 'paper'), smoothed_level_ground_sigma_m, smoothed_contact_height_m,
kick_min_peak_speed_mps, kick_min_backswing_height_m, kick_min_backswing_m,
kick_min_peak_to_mean_speed, kick_min_peak_over_next_motion,
kick_lift_over_next_motion; player, foot
('left', 'right'), session_date ('YYYY-MM-DD' or 'YYYY-MM-DDTHH:MM[:SS]'), stored in kicks.json.

A bad value raises kicktrack.InputError (a ValueError) with the command line's
message; the GIL is released while the method runs, so threads analyse several
recordings at once. Returns a kicktrack.Result.)");
}

}  // namespace kt::python
