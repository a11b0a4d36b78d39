// kicktrack.Recording and kicktrack.read(): a recording read by the library's
// readers (io/read.hpp) or made from numpy arrays, with zero-copy array views.
#include <fmt/format.h>

#include <memory>

#include "convert.hpp"
#include "objects.hpp"
#include "options.hpp"

namespace kt::python {

namespace {

using RecordingPtr = std::shared_ptr<PyRecording>;

std::shared_ptr<PyRecording> from_arrays(py::object t, py::object accel, py::object gyro, py::object high_g,
                                         py::kwargs kwargs) {
  Keywords kw(kwargs);
  ArrayOptions o;
  if (auto s = kw.text("source")) o.source = *s;
  o.read = take_array_settings(kw);
  std::vector<std::string> accepted = array_option_names();
  accepted.push_back("source");
  kw.finish("Recording", accepted);
  auto r = std::make_shared<PyRecording>();
  r->rec = recording_from_arrays(t, accel, gyro, high_g, o);
  r->read = o.read;
  return r;
}

py::object optional_number(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); }

py::object to_pandas(const py::object& self) {
  const ImuRecording& rec = self.cast<const PyRecording&>().rec;
  py::dict columns;
  columns["t_s"] = view_of(rec.t_s, self);
  const py::array a = view_of(rec.accel_mps2, self);
  const py::array g = view_of(rec.gyro_radps, self);
  const char* axes[] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) columns[fmt::format("a{}_mps2", axes[c]).c_str()] = a[py::make_tuple(py::ellipsis(), c)];
  for (int c = 0; c < 3; ++c) columns[fmt::format("g{}_radps", axes[c]).c_str()] = g[py::make_tuple(py::ellipsis(), c)];
  if (!rec.high_g_accel_mps2.empty()) {
    const py::array h = view_of(rec.high_g_accel_mps2, self);
    for (int c = 0; c < 3; ++c)
      columns[fmt::format("ha{}_mps2", axes[c]).c_str()] = h[py::make_tuple(py::ellipsis(), c)];
  }
  return py::module_::import("pandas").attr("DataFrame")(columns);
}

}  // namespace

void bind_recording(py::module_& m) {
  py::class_<PyRecording, RecordingPtr>(m, "Recording", R"(One IMU recording in SI units, sensor frame.

Made by kicktrack.read(path), kicktrack.simulate(...), or from arrays:

    Recording(t_s, accel_mps2, gyro_radps, high_g_accel_mps2=None, *,
              accel_range_g=None, gyro_range_dps=None, high_g_range_g=None,
              rate_hz=None, sample_timing="instant", sensor_delay_s=None, source="arrays")

t_s: (N,) times in s, non-decreasing (repeated times and gaps are warnings);
accel_mps2: (N, 3) specific force in m/s^2 (+9.81 on the axis pointing up when
still); gyro_radps: (N, 3) angular rate in rad/s. Any real dtype; the values
are copied once into the library. The keywords are the reader options of the
command line (docs/input-formats.md). A bad array raises kicktrack.InputError
naming the array and the sample.

The array attributes are read-only views of the library's data (no copy).)")
      .def(py::init(&from_arrays), py::arg("t_s"), py::arg("accel_mps2"), py::arg("gyro_radps"),
           py::arg("high_g_accel_mps2") = py::none())
      .def_property_readonly(
          "t_s", [](py::object self) { return view_of(self.cast<const PyRecording&>().rec.t_s, self); },
          "(N,) sample times, s, as in the input")
      .def_property_readonly(
          "accel_mps2", [](py::object self) { return view_of(self.cast<const PyRecording&>().rec.accel_mps2, self); },
          "(N, 3) specific force, m/s^2, sensor frame")
      .def_property_readonly(
          "gyro_radps", [](py::object self) { return view_of(self.cast<const PyRecording&>().rec.gyro_radps, self); },
          "(N, 3) angular rate, rad/s, sensor frame")
      .def_property_readonly(
          "high_g_accel_mps2",
          [](py::object self) -> py::object {
            const ImuRecording& rec = self.cast<const PyRecording&>().rec;
            if (rec.high_g_accel_mps2.empty()) return py::none();
            return view_of(rec.high_g_accel_mps2, self);
          },
          "(N, 3) the high-g accelerometer, m/s^2, or None")
      .def_property_readonly(
          "rate_hz", [](const PyRecording& r) { return r.rec.nominal_rate_hz; },
          "nominal sample rate, Hz (rate_hz option, else 1 / the median time step)")
      .def_property_readonly(
          "source", [](const PyRecording& r) { return r.rec.source; }, "file path or description")
      .def_property_readonly(
          "format", [](const PyRecording& r) { return r.rec.format; },
          "'icm20649-hex', 'xio-csv', 'csv', 'simulated' or 'arrays'")
      .def_property_readonly(
          "accel_full_scale_mps2", [](const PyRecording& r) { return optional_number(r.rec.accel_full_scale_mps2); },
          "accelerometer full scale, m/s^2, or None when unknown")
      .def_property_readonly(
          "gyro_full_scale_radps", [](const PyRecording& r) { return optional_number(r.rec.gyro_full_scale_radps); },
          "gyroscope full scale, rad/s, or None when unknown")
      .def_property_readonly(
          "sample_timing", [](const PyRecording& r) { return io::to_string(r.rec.sample_timing); },
          "'instant' or 'interval-end' (docs/clipping-and-timing.md)")
      .def_property_readonly(
          "sensor_delay_s", [](const PyRecording& r) { return r.rec.sensor_delay_s; },
          "the output filter's group delay, s")
      .def_property_readonly(
          "warnings", [](const PyRecording& r) { return warnings_list(r.rec.warnings); },
          "the reader's warnings: dicts {code, message, time_s} as in kicks.json")
      .def("to_pandas", &to_pandas,
           "The samples as a DataFrame: t_s, ax_mps2, ay_mps2, az_mps2, gx_radps, gy_radps, gz_radps "
           "(and hax_mps2, hay_mps2, haz_mps2 with a high-g channel), the columns of signals.csv.")
      .def("__len__", [](const PyRecording& r) { return r.rec.size(); })
      .def("__repr__", [](const PyRecording& r) {
        const ImuRecording& rec = r.rec;
        const double dur = rec.size() ? rec.t_s.back() - rec.t_s.front() : 0.0;
        return fmt::format("<kicktrack.Recording '{}' ({}): {} samples at {:g} Hz, {:.2f} s, {} warning(s)>",
                           rec.source, rec.format, rec.size(), rec.nominal_rate_hz, dur, rec.warnings.size());
      });

  m.def(
      "read",
      [](py::object path, py::kwargs kwargs) {
        Keywords kw(kwargs);
        const io::ReadSettings read = take_read_settings(kw);
        kw.finish("read", read_option_names());
        const std::string file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
        auto r = std::make_shared<PyRecording>();
        r->read = read;
        {
          py::gil_scoped_release unlocked;
          r->rec = io::read_recording(file, read);
        }
        return r;
      },
      py::arg("path"), R"(Reads a recording file, as `kicktrack analyze` does (docs/input-formats.md).

Keywords are the command line's reader options without the dashes:
format ('auto', 'icm20649-hex', 'xio-csv', 'csv'), accel_range_g, gyro_range_dps,
sample_timing ('instant', 'interval-end'), sensor_delay_s, rate_hz, columns,
accel_unit ('g', 'mps2'), gyro_unit ('dps', 'radps'), time_unit ('s', 'ms', 'us',
'ns'), high_g_unit, high_g_range_g. A malformed file raises kicktrack.InputError
with the file and line (err.file, err.line).)");
}

}  // namespace kt::python
