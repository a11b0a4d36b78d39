// kicktrack.calibrate() and kicktrack.Calibration: `kicktrack calibrate`
// (calib/calibration.hpp) in memory; a Calibration goes into
// kicktrack.analyze(..., calibration=...) like a calibration file.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "convert.hpp"
#include "kicktrack/calib/calibration.hpp"
#include "objects.hpp"
#include "options.hpp"

namespace kt::python {

namespace {

calib::Calibration calibrate_call(const py::object& recording, const std::string& model, const std::string& gyro_model,
                                  double min_pose_s, py::kwargs kwargs) {
  Keywords kw(kwargs);
  calib::CalibrationSettings s;
  s.model = calib::parse_accel_model(model);
  s.gyro_model = calib::parse_gyro_model(gyro_model);
  s.still.min_duration_s = min_pose_s;
  s.validate();
  ImuRecording rec;
  if (py::isinstance<PyRecording>(recording)) {
    kw.finish("calibrate", {});
    rec = recording.cast<const PyRecording&>().rec;
  } else {
    const io::ReadSettings read = take_read_settings(kw);
    kw.finish("calibrate", read_option_names());
    const std::string path = py::module_::import("os").attr("fspath")(recording).cast<std::string>();
    py::gil_scoped_release unlocked;
    rec = io::read_recording(path, read);
  }
  py::gil_scoped_release unlocked;
  calib::Calibration c = calib::calibrate(rec, s);
  c.warnings.insert(c.warnings.begin(), rec.warnings.begin(), rec.warnings.end());  // as the command line
  return c;
}

}  // namespace

void bind_calibrate(py::module_& m) {
  py::class_<calib::Calibration>(m, "Calibration", R"(An accelerometer and gyroscope calibration (docs/calibration.md).

Made by kicktrack.calibrate(...) or Calibration.load(path) (a `kicktrack calibrate`
file); used by kicktrack.analyze(..., calibration=cal).)")
      .def_static(
          "load",
          [](const py::object& path) {
            return calib::load_calibration(py::module_::import("os").attr("fspath")(path).cast<std::string>());
          },
          py::arg("path"), "Reads a calibration file written by `kicktrack calibrate` (or Calibration.write).")
      .def_property_readonly(
          "model", [](const calib::Calibration& c) { return c.model; }, "'paper' or 'full'")
      .def_property_readonly(
          "warnings", [](const calib::Calibration& c) { return warnings_list(c.warnings); },
          "dicts {code, message, time_s}")
      .def(
          "to_dict", [](const calib::Calibration& c) { return from_json(calib::to_json(c).dump()); },
          "The calibration file's content (docs/calibration.md) as a dict.")
      .def(
          "write",
          [](const calib::Calibration& c, const py::object& path) {
            calib::write_calibration(c, py::module_::import("os").attr("fspath")(path).cast<std::string>());
          },
          py::arg("path"), "Writes the calibration file, as `kicktrack calibrate --out FILE.json` (atomically).")
      .def("__repr__", [](const calib::Calibration& c) {
        return fmt::format("<kicktrack.Calibration {} model: {} of {} still poses used, {} warning(s)>", c.model,
                           c.poses_used, c.poses_found, c.warnings.size());
      });

  m.def("calibrate", &calibrate_call, py::arg("recording"), py::arg("model") = "full", py::arg("gyro_model") = "full",
        py::arg("min_pose_s") = 1.0,
        R"(Calibrates the accelerometer and gyroscope from still poses, as `kicktrack calibrate`.

recording: a kicktrack.Recording or a path (then the reader options of
kicktrack.read apply). model: 'full' (bias, scale, misalignment) or 'paper'
(sphere model of Yu et al. 2022); gyro_model: 'full' or 'bias'; min_pose_s:
shortest still pose, s. Raises kicktrack.InputError when the recording cannot
give a trustworthy calibration. Returns a kicktrack.Calibration.)");
}

}  // namespace kt::python
