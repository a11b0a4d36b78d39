#pragma once
// Kick detection and the kick metrics of kicks.json (definitions: docs/kick-metrics.md).
#include <optional>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct KickMetrics {
  double start_s = 0.0;  ///< end of the still phase before the kick; out of a running stance, its foot flat
  double end_s = 0.0;    ///< start of the still phase after it
  double peak_speed_mps = 0.0;
  double peak_speed_time_s = 0.0;
  Vec3 peak_speed_position_m = Vec3::Zero();
  /// Highest sensor position between start_s and peak_speed_time_s, relative
  /// to the sensor's rest height just before the kick.
  double backswing_height_m = 0.0;
  double backswing_top_time_s = 0.0;
  Vec3 backswing_top_position_m = Vec3::Zero();
  double path_length_m = 0.0;  ///< sum of |p_k - p_{k-1}| from start_s to end_s
  std::size_t start_index = 0, end_index = 0, peak_index = 0, backswing_top_index = 0;
  std::size_t saturated_samples = 0;               ///< samples in [start, end] with any saturated axis
  std::optional<double> peak_speed_sigma_mps;      ///< 1-sigma, when the method gives covariance
  std::optional<double> backswing_height_sigma_m;  ///< 1-sigma, when the method gives covariance
  /// Unit horizontal direction of the kick (world frame): horizontal
  /// displacement of the forward swing (backswing top -> end of follow-through).
  Vec3 kick_direction_world = Vec3::UnitX();
};

struct KickSettings {
  // A motion is a kick when all of these hold (reasons: docs/kick-metrics.md).
  /// Its peak speed reaches this: above the swing foot's peak speed in
  /// ordinary walking (~3-4 m/s), below the gentlest kicks.
  double min_peak_speed_mps = 4.0;
  /// Its backswing lifts the foot: the highest point between the start and the
  /// peak is at least this above the rest height before the motion (knee
  /// flexion of the backswing; a walking step lifts the foot far less).
  double min_backswing_height_m = 0.25;
  /// The foot moves back against the kick direction by at least this before the
  /// peak. 0 (the default) does not require it: with a step into the kick the
  /// foot lifts behind the body without going behind its own start point.
  double min_backswing_retreat_m = 0.0;
  /// Its peak speed is at least this many times the foot's mean horizontal
  /// speed over the motion (displacement / duration): a running stride's
  /// peak is 2-3.4x it, a kick's 5x and more. 0 turns the rule off.
  double min_peak_to_mean_speed = 4.0;
  /// A motion that runs on through a running stance into the next motion is a
  /// kick only when its peak speed is at least this many times the next
  /// motion's: the first stride of a run from rest is slower than the strides
  /// after it, a shot is the fastest motion of its run. 0 turns the rule off.
  double min_peak_over_next_motion = 1.0;
  /// ... unless its backswing height is at least this many times the next
  /// motion's: a kick lifts the foot far above the strides it runs off into, the
  /// first stride of a run from rest about as high as the strides after it. 0: no exemption.
  double kick_lift_over_next_motion = 1.25;
  /// Still phases shorter than this do not split a motion segment (a running
  /// stance, Reconstruction::stationary = 2, always does). 0: every still phase
  /// splits, as each is a moment the method took the foot's velocity as zero.
  double min_still_s = 0.0;
  /// Motion segments shorter than this are ignored (a twitch, not a kick).
  double min_motion_s = 0.15;

  void validate() const;
};

struct KickDetection {
  std::vector<KickMetrics> kicks;
  std::vector<Warning> warnings;
};

/// Segments the reconstruction into motions between still phases and keeps
/// those that look like kicks; computes each kick's metrics.
KickDetection detect_kicks(const Reconstruction& rec, const KickSettings& settings);

/// The metrics of one motion [start_index, end_index] (inclusive) of a trajectory.
KickMetrics kick_metrics(const Reconstruction& rec, std::size_t start_index, std::size_t end_index);

}  // namespace kt
