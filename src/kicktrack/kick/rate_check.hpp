#pragma once
// The sample rate and the gyroscope's unit checked against the still phases.
//
// A foot at rest has zero velocity, so over each motion between two still
// phases the specific force integrated in the world frame comes back to zero:
//   v_end = sum_i (R_i f_i - g e_z) dt_i = 0,   R_{i+1} = R_i Exp((w_i - b) dt_i),
// with R levelled on the mean specific force of the still phase before the
// motion, b the mean angular rate of the last rest of at least min_rest_s before
// it and g = |f| of that rest (an accelerometer scale error cancels). Noise,
// bias and tilt errors leave a few per cent of the motion's peak speed,
// |v_end| / max |v| ~ 0.02-0.3 on walks, runs and kicks. A time step off by a
// factor c (a wrong --rate-hz or --time-unit) scales every dt and every angle;
// a gyroscope read in the wrong unit scales the angles. Either turns the
// attitude wrong mid-motion, gravity is removed along the wrong axis and most
// of the peak speed is left at the next still phase.
//
// The check integrates each motion of at least min_stride_s (as read) inside
// the spans of at most max_motion_s between rests, the velocity restarting at
// every still sample, and takes the median of |v_end| / max |v| over them with
// the data as read and for each usual slip (rate x2, x4, x10 either way; s
// against ms; deg/s against rad/s). When at least min_strides motions are
// compared, the median as read exceeds max_closure_share and one slip brings it
// under both max_fit_share and fit_ratio of the median as read, the rate or
// the unit is wrong: the recording is refused (kt::InputError naming the slip
// and the rate it implies). Otherwise nothing is said: a clipped accelerometer
// or a loose sensor leaves a large closure that no slip explains.
#include <cstdint>
#include <optional>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

struct RateCheckSettings {
  double min_rest_s = 0.25;        ///< a rest that gives the gyro bias lasts at least this, s
  double rest_window_s = 0.5;      ///< still samples averaged at the end of that rest, s
  double max_motion_s = 30.0;      ///< longer spans between rests are not compared, s
  double min_stride_s = 0.2;       ///< a motion between still samples shorter than this (as read) is left out, s
  std::size_t min_strides = 1;     ///< motions needed before the rate is judged
  double max_closure_share = 0.5;  ///< median |v_end| / max |v| as read above which the rate is suspect
  double max_fit_share = 0.15;     ///< a slip explains the data when its median is under this ...
  double fit_ratio = 0.25;         ///< ... and under this fraction of the median as read
  void validate() const;           ///< throws kt::InputError naming the field
};

struct RateCheckResult {
  std::size_t strides = 0;                     ///< motions compared
  std::optional<double> median_closure_share;  ///< median |v_end| / max |v| as read; empty without motions
};

/// Integrates the motions between the still samples of `still` (1 = still) of
/// `rec` and throws kt::InputError when a rate or unit slip explains why the
/// foot does not come to rest (see above).
RateCheckResult check_rate_against_rests(const ImuRecording& rec, const std::vector<std::uint8_t>& still,
                                         const RateCheckSettings& settings = {});

}  // namespace kt
