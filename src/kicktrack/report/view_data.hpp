#pragma once
// The data of the page's interactive 3D view (web/viewer.js), as JSON text:
//   {"kicks": [{"id", "t": [s], "p": [x,y,z,...] (m, world), "q": [w,x,y,z,...]
//    (q_world_sensor, empty when unknown), "speed": [m/s], "peak", "top" (indices
//    into t), "dir": [dx, dy] (kick direction), "video": [x,y,z,...] | null (in the analysis
//    frame, overlay_frame.hpp), "vt": [s] | null (the video samples' IMU times)}]}
// Each kick's motion [start_s, end_s] is decimated to at most
// settings.view_max_points samples by a uniform stride that always keeps the
// peak-speed and backswing-top samples. Numbers carry 4 significant decimals
// (0.1 mm, 0.1 ms), which keeps the page light.
#include <string>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/report/validation_data.hpp"

namespace kt::report {

/// The first `kicks` kicks (all by default).
std::string view_data_json(const io::AnalysisDir& a, const ValidationData* v, const ReportSettings& s,
                           std::size_t kicks = static_cast<std::size_t>(-1));

/// One kick's object of the list above (k 0-based).
std::string kick_view_json(const io::AnalysisDir& a, const ValidationData* v, const ReportSettings& s, std::size_t k);

}  // namespace kt::report
