#pragma once
// Two Tracker views of the foot combined into one 3D video trajectory.
//
// The video frame: x forward (the kick direction), y the kicker's left, z up
// (right-handed). Defaults (Yu et al. 2022, sec. 3.1, front and side cameras):
//   side view:  image x -> +x (forward), image y -> +z (up)
//   front view (camera facing the kicker): image x -> +y (kicker's left), image y -> +z
// Each view may map its image axes to any world axis with either sign; the two
// views must see exactly one world axis in common (normally the height) and
// together cover all three.
//
// The cameras run on their own clocks and Tracker gives each view its own
// origin, so the common axis is used to align them (paper sec. 3.1: "align the
// peaks through the front view and the side view"):
//   tau_fs = argmax_tau corr(z_side(t), z_front(t + tau))        (time_align.hpp)
// on the heights low-passed at sync_cutoff_hz (signal.hpp; the tracking noise
// would otherwise bias the sub-frame peak),
//   c_fs   = mean(z_front(t + tau_fs) - z_side(t))               (origin offset)
//   consistency = RMS(z_front(t + tau_fs) - c_fs - z_side(t))    (reported; too large is an error)
// The merged trajectory lives on a uniform grid at the side view's frame rate,
// on the side view's clock, over the frames both views cover; the common axis
// is the mean of both views. Small gaps (frames not marked) are bridged by
// linear interpolation; longer gaps are an error naming the line.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/rotation.hpp"
#include "kicktrack/validate/tracker_reader.hpp"

namespace kt::validate {

/// Where one image axis goes: world axis (0 x forward, 1 y left, 2 z up) and sign.
struct AxisMap {
  int axis = 0;
  double sign = 1.0;
};

struct ViewMapping {
  AxisMap image_x;
  AxisMap image_y;
};

/// "+x,+z" style text -> mapping (InputError on bad text).
ViewMapping parse_view_mapping(const std::string& text);
std::string to_string(const ViewMapping& m);

enum class ViewSync {
  common_axis,  ///< cross-correlate the axis both views see (default)
  fixed,        ///< use front_minus_side_s as given (e.g. 0 for genlocked cameras)
};

struct TwoViewSettings {
  ViewMapping side{{0, 1.0}, {2, 1.0}};
  ViewMapping front{{1, 1.0}, {2, 1.0}};
  ViewSync sync = ViewSync::common_axis;
  double front_minus_side_s = 0.0;      ///< used when sync == fixed
  double sync_cutoff_hz = 12.0;         ///< low-pass of the common axis before correlating (0: none)
  double max_common_axis_rms_m = 0.05;  ///< views disagreeing more than this on the common axis: error
  double max_gap_s = 0.05;              ///< longest run of unmarked frames bridged by interpolation
  std::size_t min_frames = 20;          ///< fewest frames both views must share

  void validate() const;  ///< throws kt::InputError
};

/// The merged, unfiltered video trajectory and how the views were combined.
struct VideoTrajectory {
  std::vector<double> t_s;      ///< side-view clock, uniform
  std::vector<Vec3> p_video_m;  ///< video frame (x forward, y left, z up), side view's origin on its axes
  double rate_hz = 0.0;         ///< side view's frame rate
  int common_axis = 2;
  double front_minus_side_s = 0.0;            ///< front clock minus side clock
  double front_minus_side_common_m = 0.0;     ///< origin offset on the common axis
  double common_axis_rms_difference_m = 0.0;  ///< consistency of the two views after alignment
  double common_axis_correlation = 1.0;       ///< r at the view offset (1 when fixed)
  std::size_t side_frames = 0, front_frames = 0;
  std::string side_source, front_source;  ///< the files, for messages

  std::size_t size() const { return t_s.size(); }
};

VideoTrajectory merge_views(const TrackerTrack& side, const TrackerTrack& front, const TwoViewSettings& settings);

/// Filtered positions and their derivative (signal.hpp): zero-phase
/// Butterworth low-pass at cutoff_hz, then central differences.
struct VideoKinematics {
  std::vector<double> t_s;
  std::vector<Vec3> p_video_m;
  std::vector<Vec3> v_video_mps;
  std::vector<double> speed_mps;
};

VideoKinematics video_kinematics(const VideoTrajectory& video, double cutoff_hz);

}  // namespace kt::validate
