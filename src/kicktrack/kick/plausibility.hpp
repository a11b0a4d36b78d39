#pragma once
// Per-kick plausibility flags (kicks.json "flags", kicks.csv, the terminal and
// the report; definitions in docs/kick-metrics.md "Plausibility"):
//   foot_speed_above_human_limit  peak_speed_mps > max_foot_speed_mps. The
//       fastest measured instep kicks reach about 25-30 m/s of foot speed
//       (Lees & Nolan 1998, J. Sports Sci. 16(3):211); far above is a
//       knocked or loose sensor, not a foot.
//   sensor_moved  the sensor's resting tilt, the direction of gravity in the
//       sensor frame g_s = mean(accel_mps2) / |mean(accel_mps2)| over a still
//       phase, changes by more than max_rest_tilt_change_deg between the still
//       phase before the kick and the one after it, or the one before the
//       previous kick (the recording's first still phase for the first kick):
//       angle = acos(g_a . g_b). A foot at rest on the ground has one tilt;
//       its heading does not enter g_s. A jump means the strap slipped or the
//       sensor was re-attached.
// Before the kicks are judged, the motions between rests are integrated
// again (rate_check.hpp): a wrong sample rate or gyroscope unit is refused.
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/kick/rate_check.hpp"

namespace kt {

struct PlausibilitySettings {
  double max_foot_speed_mps = 40.0;        ///< above this a peak speed is not a foot's
  double max_rest_tilt_change_deg = 25.0;  ///< resting tilt change that means the sensor moved, deg
  double rest_window_s = 0.5;              ///< still samples averaged next to a kick, s
  double min_rest_s = 0.1;                 ///< a still phase shorter than this gives no tilt, s
  RateCheckSettings rate;                  ///< the sample rate and gyro unit against the rests (rate_check.hpp)

  void validate() const;  ///< throws kt::InputError naming the field
};

struct KickPlausibility {
  std::vector<std::string> flags;  ///< "foot_speed_above_human_limit", "sensor_moved"
  /// Largest resting tilt change next to the kick (deg); empty without still phases to compare.
  std::optional<double> rest_tilt_change_deg;
};

struct PlausibilityResult {
  std::vector<KickPlausibility> kicks;  ///< one per kick, same order
  std::vector<Warning> warnings;        ///< plain language, naming the kick number (from 1)
};

/// Flags each kick of `kicks`; `rec` is the recording the method ran on and
/// `recon.stationary` its still samples (1 = still).
PlausibilityResult check_plausibility(const ImuRecording& rec, const Reconstruction& recon,
                                      const std::vector<KickMetrics>& kicks, const PlausibilitySettings& settings = {});

}  // namespace kt
