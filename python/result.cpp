// kicktrack.Result: what `kicktrack analyze` writes, in memory. The tables come
// from the same writers as the files (io/write_results.hpp), so the names and
// values are those of kicks.json and trajectory.csv.
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "convert.hpp"
#include "objects.hpp"

namespace kt::python {

static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles (x, y, z, w)");

PyResult make_result(Analysis a, const std::string& frame, const SessionInfo& session) {
  PyResult r;
  r.analysis = std::move(a);
  r.method = r.analysis.reconstruction.method ? to_string(*r.analysis.reconstruction.method) : "truth";
  r.frame = frame;
  r.session = session;
  const Trajectory& tr = r.analysis.reconstruction.trajectory;
  r.trajectory_rows.resize(tr.size() * kTrajectoryColumns);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    double* row = &r.trajectory_rows[k * kTrajectoryColumns];
    row[0] = tr.t_s[k];
    for (int c = 0; c < 3; ++c) {
      row[1 + c] = tr.p_world_m[k][c];
      row[4 + c] = tr.v_world_mps[k][c];
    }
  }
  r.json = io::kicks_json(analysis_result(r));
  return r;
}

io::AnalysisResult analysis_result(const PyResult& r) {
  io::AnalysisResult out;
  out.method = r.method;
  out.sample_rate_hz = r.analysis.recording.nominal_rate_hz;
  out.frame = r.frame;
  out.recording = &r.analysis.recording;
  out.reconstruction = &r.analysis.reconstruction;
  out.kicks = r.analysis.kicks;
  out.plausibility = r.analysis.plausibility;  // kicks.json's flags and rest_tilt_change_deg, as the CLI writes them
  out.warnings = r.analysis.warnings;
  out.session = r.session;
  return out;
}

namespace {

using ResultPtr = std::shared_ptr<PyResult>;

const std::vector<std::string> kTrajectoryNames{"t_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"};

py::array trajectory(const py::object& self) {
  const PyResult& r = self.cast<const PyResult&>();
  std::vector<std::size_t> offsets;
  for (std::size_t c = 0; c < kTrajectoryColumns; ++c) offsets.push_back(c * sizeof(double));
  return view_records(r.trajectory_rows.data(), r.trajectory_rows.size() / kTrajectoryColumns,
                      kTrajectoryColumns * sizeof(double), kTrajectoryNames, offsets, self);
}

py::object attitude(const py::object& self) {
  const Trajectory& tr = self.cast<const PyResult&>().analysis.reconstruction.trajectory;
  if (tr.q_world_sensor.empty()) return py::none();
  // Eigen stores a quaternion as x, y, z, w: the fields name them in attitude.csv's order
  return view_records(tr.q_world_sensor.front().coeffs().data(), tr.q_world_sensor.size(), sizeof(Quat),
                      {"qw", "qx", "qy", "qz"}, {3 * sizeof(double), 0, sizeof(double), 2 * sizeof(double)}, self);
}

/// The kicks of the JSON text as a DataFrame with the columns of kicks.json, in its order.
py::object kicks_frame(const PyResult& r) {
  KickMetrics typed;  // a kick with every optional field set, to learn the columns and their types
  typed.peak_speed_sigma_mps = 0.0;
  typed.backswing_height_sigma_m = 0.0;
  io::AnalysisResult one;
  one.kicks = {typed};
  const py::dict layout = from_json(io::kicks_json(one))["kicks"][py::int_(0)];
  const py::list kicks = from_json(r.json)["kicks"];
  py::list columns;
  for (const auto& item : layout) columns.append(item.first);
  const py::module_ pd = py::module_::import("pandas");
  py::object df = pd.attr("DataFrame")(kicks, py::arg("columns") = columns);
  for (const auto& item : layout) {
    const py::str name(item.first);
    if (py::isinstance<py::float_>(item.second))
      df[name] = pd.attr("to_numeric")(df[name], py::arg("errors") = "coerce").attr("astype")("float64");
    else if (py::isinstance<py::int_>(item.second)) df[name] = df[name].attr("astype")("int64");
  }
  return df;
}

void write(const PyResult& r, const py::object& dir, bool attitude, bool signals) {
  const std::string path = py::module_::import("os").attr("fspath")(dir).cast<std::string>();
  io::AnalysisResult out = analysis_result(r);
  out.write_attitude = attitude;
  out.write_signals = signals;
  py::gil_scoped_release unlocked;
  io::write_analysis(out, path);
}

}  // namespace

void bind_result(py::module_& m) {
  py::class_<PyResult, ResultPtr>(m, "Result",
                                  R"(The analysis of one recording (kicktrack.analyze), or the simulator's truth.

Holds what `kicktrack analyze` writes: .kicks (kicks.json), .trajectory
(trajectory.csv), .warnings, and the per-sample masks. Array attributes are
read-only views of this object's memory (their .base is the Result).)")
      .def_property_readonly(
          "method", [](const PyResult& r) { return r.method; }, "'smoothed', 'paper' or 'truth'")
      .def_property_readonly(
          "frame", [](const PyResult& r) { return r.frame; }, "'world' or 'kick' (README, Coordinate frame)")
      .def_property_readonly(
          "sample_rate_hz", [](const PyResult& r) { return r.analysis.recording.nominal_rate_hz; },
          "the recording's nominal sample rate, Hz")
      .def_property_readonly("trajectory", &trajectory,
                             "(N,) structured array with the fields of trajectory.csv: t_s, x_m, y_m, z_m, vx_mps, "
                             "vy_mps, vz_mps (m, m/s, output frame); one record per input sample")
      .def(
          "to_pandas",
          [](py::object self) { return py::module_::import("pandas").attr("DataFrame")(trajectory(self)); },
          "The trajectory as a DataFrame with the columns of trajectory.csv (a copy).")
      .def_property_readonly("attitude", &attitude,
                             "(N,) structured array qw, qx, qy, qz: the sensor-to-world rotation per sample "
                             "(Hamilton), or None when the method gives none (paper method without attitude=True)")
      .def_property_readonly(
          "t_s",
          [](py::object self) {
            return view_of(self.cast<const PyResult&>().analysis.reconstruction.trajectory.t_s, self);
          },
          "(N,) sample times, s")
      .def_property_readonly(
          "p_world_m",
          [](py::object self) {
            return view_of(self.cast<const PyResult&>().analysis.reconstruction.trajectory.p_world_m, self);
          },
          "(N, 3) sensor position, m, output frame")
      .def_property_readonly(
          "v_world_mps",
          [](py::object self) {
            return view_of(self.cast<const PyResult&>().analysis.reconstruction.trajectory.v_world_mps, self);
          },
          "(N, 3) sensor velocity, m/s, output frame")
      .def_property_readonly(
          "speed_sigma_mps",
          [](py::object self) -> py::object {
            const auto& v = self.cast<const PyResult&>().analysis.reconstruction.speed_sigma_mps;
            if (v.empty()) return py::none();
            return view_of(v, self);
          },
          "(N,) 1-sigma of the speed, m/s, or None when the method gives none")
      .def_property_readonly(
          "stationary",
          [](py::object self) {
            return view_of(self.cast<const PyResult&>().analysis.reconstruction.stationary, self);
          },
          "(N,) uint8: 1 where the method judged the sensor still, 2 on a running stance, 0 otherwise")
      .def_property_readonly(
          "saturated",
          [](py::object self) { return view_of(self.cast<const PyResult&>().analysis.reconstruction.saturated, self); },
          "(N,) uint8 bit mask of the saturated axes: bits 0-2 accelerometer x, y, z, bits 3-5 gyroscope x, y, z")
      .def_property_readonly(
          "kicks", [](const PyResult& r) { return kicks_frame(r); },
          "DataFrame, one row per kick, the columns of kicks.json (docs/kick-metrics.md); vectors as 3-lists")
      .def_property_readonly(
          "warnings", [](const PyResult& r) -> py::object { return from_json(r.json)["warnings"]; },
          "all warnings (reader, method, kick detection): dicts {code, message, time_s} as in kicks.json")
      .def(
          "kicks_json", [](const PyResult& r) { return r.json; },
          "The text of kicks.json (of truth.json for the simulator's truth), as `kicktrack analyze` writes it.")
      .def("write", &write, py::arg("dir"), py::arg("attitude") = false, py::arg("signals") = false,
           "Writes the folder `kicktrack analyze --out DIR` writes (kicks.json, trajectory.csv; attitude.csv and "
           "signals.csv when asked), atomically.")
      .def("__len__", [](const PyResult& r) { return r.analysis.reconstruction.trajectory.size(); })
      .def("__repr__", [](const PyResult& r) {
        return fmt::format("<kicktrack.Result {} ({} frame): {} samples, {} kick(s), {} warning(s)>", r.method, r.frame,
                           r.analysis.reconstruction.trajectory.size(), r.analysis.kicks.size(),
                           r.analysis.warnings.size());
      });
}

}  // namespace kt::python
