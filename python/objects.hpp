#pragma once
// The C++ objects behind kicktrack.Recording and kicktrack.Result, and the
// binding functions of the module's parts (module.cpp calls them in order).
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_results.hpp"
#include "kicktrack/kick/session_info.hpp"
#include "kicktrack/pipeline/analyze.hpp"

namespace kt::python {

namespace py = pybind11;

/// kicktrack.Recording: a recording and the reader options it was read with
/// (a calibration's range setting is checked against them, as `analyze --calibration` does).
struct PyRecording {
  ImuRecording rec;
  io::ReadSettings read;
};

/// kicktrack.Result: one analysis (or the simulator's truth) with the texts the
/// CLI would write, made once while the GIL is released.
struct PyResult {
  Analysis analysis;
  std::string method;   ///< "smoothed", "paper" or "truth"
  std::string frame;    ///< "world" or "kick"
  std::string json;     ///< kicks.json (truth.json for the simulator's truth)
  SessionInfo session;  ///< player, foot, session date (analyze's keywords)
  /// t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps per sample: the buffer of Result.trajectory.
  std::vector<double> trajectory_rows;
};

inline constexpr std::size_t kTrajectoryColumns = 7;

/// The result of `a` (its kicks.json text and trajectory rows filled in; no GIL needed).
PyResult make_result(Analysis a, const std::string& frame, const SessionInfo& session = {});

/// io::AnalysisResult over `r` (what `kicktrack analyze` writes for it).
io::AnalysisResult analysis_result(const PyResult& r);

void bind_recording(py::module_& m);
void bind_result(py::module_& m);
void bind_analyze(py::module_& m);
void bind_simulate(py::module_& m);
void bind_calibrate(py::module_& m);
void bind_validate(py::module_& m);

}  // namespace kt::python
