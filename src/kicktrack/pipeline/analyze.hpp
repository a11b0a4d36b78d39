#pragma once
// The whole analysis of one recording, as the paper orders it:
//   (optional) calibrate -> reconstruct (method) -> detect kicks -> kick metrics -> plausibility
//   -> (optional) kick frame.
#include <optional>
#include <vector>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/kick/plausibility.hpp"
#include "kicktrack/motion/method.hpp"

namespace kt {

enum class OutputFrame {
  World,  ///< z up, origin at the first sample, x = heading of the sensor x axis at the first sample
  Kick,   ///< x along the kick direction, y to the left, z up (paper Fig. 4 side view)
};

struct AnalyzeSettings {
  /// Applied to the recording first (calib::apply_calibration; `analyze
  /// --calibration FILE.json`, loaded by calib::load_compatible_calibration).
  std::optional<calib::Calibration> calibration;
  MethodSettings method;
  KickSettings kicks;
  PlausibilitySettings plausibility;  ///< per-kick flags (kick/plausibility.hpp)
  OutputFrame frame = OutputFrame::World;
  /// A time step longer than this (s; and than 5 sample periods) splits the
  /// recording into segments reconstructed separately (pipeline/segments.hpp).
  double max_gap_s = 0.05;
  /// A segment between gaps shorter than this (s) is left out, with a warning.
  double min_segment_s = 1.0;
  void validate() const;
};

struct Analysis {
  /// The recording the method ran on: the input, calibrated when a calibration
  /// was given, without the segments left out between time gaps.
  ImuRecording recording;
  Reconstruction reconstruction;
  std::vector<KickMetrics> kicks;
  std::vector<KickPlausibility> plausibility;  ///< one per kick (kick/plausibility.hpp)
  std::vector<Warning> warnings;               ///< reader + method + kick detection + plausibility, in that order
};

/// Segments between time gaps are reconstructed and searched for kicks
/// separately (their positions start again at each segment's first rest) and
/// concatenated; kick indices are into the concatenation. A reconstruction
/// that is not finite is refused (kt::InputError).
/// Takes the recording by value (move it in: it comes back in Analysis::recording).
Analysis analyze(ImuRecording rec, const AnalyzeSettings& settings);

}  // namespace kt
