#include "kicktrack/pipeline/analyze.hpp"

#include "kicktrack/core/error.hpp"
#include "kicktrack/kick/kick_frame.hpp"

namespace kt {

void AnalyzeSettings::validate() const {
  method.validate();
  kicks.validate();
  plausibility.validate();
}

Analysis analyze(ImuRecording rec, const AnalyzeSettings& s) {
  s.validate();
  Analysis a;
  a.recording = s.calibration ? calib::apply_calibration(rec, *s.calibration) : std::move(rec);
  a.reconstruction = reconstruct(a.recording, s.method);
  KickDetection det = detect_kicks(a.reconstruction, s.kicks);
  a.kicks = std::move(det.kicks);
  a.warnings = a.recording.warnings;
  a.warnings.insert(a.warnings.end(), a.reconstruction.warnings.begin(), a.reconstruction.warnings.end());
  a.warnings.insert(a.warnings.end(), det.warnings.begin(), det.warnings.end());
  PlausibilityResult plausible = check_plausibility(a.recording, a.reconstruction, a.kicks, s.plausibility);
  a.plausibility = std::move(plausible.kicks);
  a.warnings.insert(a.warnings.end(), plausible.warnings.begin(), plausible.warnings.end());
  if (s.frame == OutputFrame::Kick) {
    to_kick_frame(a.reconstruction, a.kicks);  // kick/kick_frame.hpp: frame of the first kick
  }
  return a;
}

}  // namespace kt
