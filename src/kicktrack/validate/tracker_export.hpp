#pragma once
// Synthetic Tracker exports of a known trajectory, for end-to-end tests of
// `kicktrack validate` (the simulator writes side.txt and front.txt next to
// truth.csv).
//
// What a lab's two cameras would give:
//   * the truth rotated about z so that the video frame's x is the kick
//     direction (horizontal velocity at peak speed) plus an optional camera
//     yaw error:  p_video = R_z(heading) p_world
//   * each view's own origin, image axes mapped as in TwoViewSettings (inverse
//     of merge_views), values in the video's units (metres / scale_to_m);
//   * frames at `fps` on each camera's clock:
//         t_side  = t_truth + clock_offset_s,   t_front = t_side + front_minus_side_s,
//     frame times k / fps, positions from a cubic Hermite interpolation of
//     the truth (positions and velocities), plus white tracking noise noise_m
//     (1 sigma, per image axis, fixed seed);
//   * the file layout of Tracker 6 (tracker_reader.hpp), numbers as Java's
//     "0.000000E0" pattern, optionally with a decimal comma.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "kicktrack/core/types.hpp"
#include "kicktrack/validate/tracker_reader.hpp"
#include "kicktrack/validate/two_views.hpp"

namespace kt::validate {

/// The fastest camera a synthetic export simulates (fps) and the largest clock offset (s).
inline constexpr double kMaxVideoFps = 10000.0;
inline constexpr double kMaxVideoClockOffset_s = 3600.0;

struct VideoExportSettings {
  double fps = 240.0;
  double noise_m = 0.003;               ///< tracking noise, 1 sigma per image axis
  double clock_offset_s = 0.4321;       ///< side video time minus truth (IMU) time
  double front_minus_side_s = 0.0123;   ///< front camera clock minus side camera clock
  double camera_yaw_error_rad = 0.0;    ///< the cameras' x axis off the kick direction
  Vec3 side_origin_m{0.8, 0.0, -0.05};  ///< each view's origin in the video frame
  Vec3 front_origin_m{0.0, -0.3, 0.02};
  double scale_to_m = 1.0;  ///< file units: metres / scale_to_m
  ViewMapping side{{0, 1.0}, {2, 1.0}};
  ViewMapping front{{1, 1.0}, {2, 1.0}};
  Delimiter delimiter = Delimiter::tab;  ///< not automatic
  bool decimal_comma = false;
  std::string track_name = "mass_A";
  std::uint64_t seed = 1;
  /// The span of truth time the cameras film, [first, second]; unset: all of it.
  std::optional<std::pair<double, double>> filmed_truth_s;

  void validate() const;  ///< throws kt::InputError
};

struct VideoExport {
  std::string side_text, front_text;
  double time_offset_s = 0.0;  ///< side video time minus truth time
  double front_minus_side_s = 0.0;
  double heading_rad = 0.0;  ///< truth world -> video frame rotation about z
  std::size_t side_frames = 0, front_frames = 0;
};

/// Both views of the truth trajectory (t_s, p_world_m and v_world_mps used).
VideoExport export_views(const Trajectory& truth, const VideoExportSettings& settings);

/// Writes side.txt, front.txt and video-truth.json (the true offsets and
/// settings) into `dir`, which must exist.
void write_video_exports(const Trajectory& truth, const VideoExportSettings& settings,
                         const std::filesystem::path& dir);

/// Java DecimalFormat "0.000000E0": 1.234568E-2, -5.000000E0, 0.000000E0.
std::string java_scientific(double v, bool decimal_comma = false);

}  // namespace kt::validate
