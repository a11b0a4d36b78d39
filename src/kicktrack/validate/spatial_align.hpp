#pragma once
// Heading and origin alignment of the IMU trajectory to the video frame.
//
// The IMU world frame has z up but an arbitrary heading (rotation.hpp); the
// video frame has z up too. So one rotation about z and a translation map one
// into the other:  p_video ~ R_z(psi) (p_imu - a_imu) + a_video.
// Given the anchors a (see OriginAlignment), psi is the closed-form 2D
// Procrustes / Kabsch solution on the horizontal displacements
// u_i = (p_imu,i - a_imu)_xy, w_i = (p_video,i - a_video)_xy over the fit
// window (the kick's start to just after its peak speed by default, see
// validate_kick.hpp; IMU drift grows with the time since the start):
//     psi = atan2( sum (u_i x w_i)_z , sum u_i . w_i )
// which minimises sum |w_i - R_z(psi) u_i|^2 (Umeyama 1991, IEEE TPAMI 13:376,
// restricted to rotations about z). The best *reflection* is computed too;
// when it fits clearly better, a view's axis sign is probably wrong.
#include <cstdint>
#include <vector>

#include "kicktrack/core/rotation.hpp"

namespace kt::validate {

enum class OriginAlignment {
  rest_before_kick,  ///< anchors: mean positions in the rest window before the kick (the paper's "from the beginning")
  least_squares,     ///< anchors: centroids over the kick (full Procrustes; makes every mean difference zero)
};

struct SpatialAlignment {
  OriginAlignment origin = OriginAlignment::rest_before_kick;
  double heading_rad = 0.0;  ///< psi, IMU world -> video frame
  Vec3 imu_anchor_m = Vec3::Zero();
  Vec3 video_anchor_m = Vec3::Zero();
  double horizontal_rms_residual_m = 0.0;  ///< of the horizontal fit over the kick
  double mirrored_rms_residual_m = 0.0;    ///< same with the best reflection instead
  bool mirrored_fits_better = false;       ///< reflection residual below half the rotation's

  Mat3 R_video_imu() const { return rot_z(heading_rad); }
  Vec3 to_video(const Vec3& p_imu_m) const { return R_video_imu() * (p_imu_m - imu_anchor_m) + video_anchor_m; }
};

/// kick[i] marks the samples of the kick (the centroids of least_squares),
/// fit[i] those the heading is fitted on, rest[i] those of the rest window
/// before the kick (the anchors of rest_before_kick; when none are marked the
/// first kick sample is the anchor). With centroid anchors over the whole kick
/// the mean difference over the kick is zero whatever the heading.
SpatialAlignment align_space(const std::vector<Vec3>& p_imu_m, const std::vector<Vec3>& p_video_m,
                             const std::vector<std::uint8_t>& kick, const std::vector<std::uint8_t>& fit,
                             const std::vector<std::uint8_t>& rest, OriginAlignment origin);

}  // namespace kt::validate
