#include "kicktrack/pipeline/analyze.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/sensor_checks.hpp"
#include "kicktrack/kick/kick_frame.hpp"
#include "kicktrack/pipeline/segments.hpp"

namespace kt {

void AnalyzeSettings::validate() const {
  method.validate();
  kicks.validate();
  if (!(max_gap_s > 0.0 && std::isfinite(max_gap_s))) throw InputError({}, "max_gap_s must be a positive time in s");
  if (!(min_segment_s >= 0.0 && std::isfinite(min_segment_s))) throw InputError({}, "min_segment_s must be >= 0 s");
  plausibility.validate();
}

namespace {

/// A reconstruction with no still phase has no zero-velocity reference: its path is the
/// integrated drift of the sensor's errors, not a measurement. Refused (kt::InputError).
void require_a_rest(const Reconstruction& r, const ImuRecording& rec) {
  if (std::any_of(r.stationary.begin(), r.stationary.end(), [](std::uint8_t s) { return s != 0; })) return;
  throw InputError({rec.source, {}, {}},
                   fmt::format("the foot never stood still in these {:.1f} s (no still phase found): without a rest "
                               "there is no zero-velocity reference and the path only drifts; record with the foot "
                               "at rest before and after each kick",
                               rec.size() ? rec.t_s.back() - rec.t_s.front() : 0.0));
}

/// One segment: reconstruct, detect kicks, kick frame; kick indices offset by `first_index`.
void analyze_segment(const ImuRecording& seg, const AnalyzeSettings& s, std::size_t first_index, Analysis& a) {
  Reconstruction r = reconstruct(seg, s.method);
  require_a_rest(r, seg);
  KickDetection det = detect_kicks(r, s.kicks);
  if (s.frame == OutputFrame::Kick) to_kick_frame(r, det.kicks);  // kick/kick_frame.hpp: frame of the first kick
  require_finite(r, seg);
  for (KickMetrics& k : det.kicks) {
    k.start_index += first_index;
    k.end_index += first_index;
    k.peak_index += first_index;
    k.backswing_top_index += first_index;
    a.kicks.push_back(k);
  }
  append(a.reconstruction, r);
  a.warnings.insert(a.warnings.end(), det.warnings.begin(), det.warnings.end());
}

/// The per-kick plausibility flags of the whole analysis (kick/plausibility.hpp) and their warnings.
void add_plausibility(Analysis& a, const AnalyzeSettings& s) {
  PlausibilityResult plausible = check_plausibility(a.recording, a.reconstruction, a.kicks, s.plausibility);
  a.plausibility = std::move(plausible.kicks);
  a.warnings.insert(a.warnings.end(), plausible.warnings.begin(), plausible.warnings.end());
}

std::string span_text(const ImuRecording& rec, const Segment& g) {
  return fmt::format("{:.6g}-{:.6g} s ({} samples)", rec.t_s[g.begin], rec.t_s[g.end - 1], g.size());
}

}  // namespace

Analysis analyze(ImuRecording rec, const AnalyzeSettings& s) {
  s.validate();
  io::check_sensor_alive(rec);  // a dead, saturated or mislabelled sensor is refused before any work
  Analysis a;
  ImuRecording input = s.calibration ? calib::apply_calibration(rec, *s.calibration) : std::move(rec);
  const std::vector<Segment> segments = split_at_gaps(input, s.max_gap_s);
  if (segments.size() <= 1) {  // the whole recording at once
    a.recording = std::move(input);
    a.reconstruction = reconstruct(a.recording, s.method);
    require_a_rest(a.reconstruction, a.recording);
    KickDetection det = detect_kicks(a.reconstruction, s.kicks);
    a.kicks = std::move(det.kicks);
    a.warnings = a.recording.warnings;
    a.warnings.insert(a.warnings.end(), a.reconstruction.warnings.begin(), a.reconstruction.warnings.end());
    a.warnings.insert(a.warnings.end(), det.warnings.begin(), det.warnings.end());
    add_plausibility(a, s);
    if (s.frame == OutputFrame::Kick) to_kick_frame(a.reconstruction, a.kicks);  // frame of the first kick
    require_finite(a.reconstruction, a.recording);
    return a;
  }
  a.recording = slice(input, {0, 0});
  a.recording.warnings = input.warnings;
  a.warnings = input.warnings;
  std::vector<Warning> kick_warnings;
  std::string first_error;
  for (const Segment& g : segments) {
    const double span_s = input.t_s[g.end - 1] - input.t_s[g.begin];
    if (g.size() < 2 || span_s < s.min_segment_s) {
      a.warnings.push_back(
          {"segment_left_out",
           "the samples " + span_text(input, g) + " between time gaps are too short to reconstruct; left out",
           input.t_s[g.begin]});
      continue;
    }
    const ImuRecording seg = slice(input, g);
    Analysis part;
    try {
      analyze_segment(seg, s, a.recording.size(), part);
    } catch (const InputError& e) {
      if (first_error.empty()) first_error = e.what();
      a.warnings.push_back({"segment_left_out",
                            "the samples " + span_text(input, g) + " between time gaps cannot be reconstructed (" +
                                e.detail() + "); left out",
                            input.t_s[g.begin]});
      continue;
    }
    a.warnings.push_back(
        {"segment", "the samples " + span_text(input, g) + " are reconstructed on their own (time gaps around them)",
         input.t_s[g.begin]});
    const std::vector<std::uint8_t>& still = part.reconstruction.stationary;
    if (!still.empty() && ((g.begin > 0 && still.front() == 0) || (g.end < input.size() && still.back() == 0)))
      a.warnings.push_back({"gap_in_motion",
                            "a time gap at an end of the samples " + span_text(input, g) +
                                " interrupts a motion: a kick through the gap is not measured",
                            input.t_s[still.back() == 0 && g.end < input.size() ? g.end - 1 : g.begin]});
    append(a.recording, seg);
    append(a.reconstruction, part.reconstruction);
    a.kicks.insert(a.kicks.end(), part.kicks.begin(), part.kicks.end());
    kick_warnings.insert(kick_warnings.end(), part.warnings.begin(), part.warnings.end());
  }
  if (a.recording.size() == 0)
    throw InputError({input.source, {}, {}}, "no segment between the time gaps can be reconstructed" +
                                                 (first_error.empty() ? std::string(" (all shorter than the minimum)")
                                                                      : " (" + first_error + ")"));
  a.warnings.insert(a.warnings.end(), a.reconstruction.warnings.begin(), a.reconstruction.warnings.end());
  a.warnings.insert(a.warnings.end(), kick_warnings.begin(), kick_warnings.end());
  add_plausibility(a, s);
  return a;
}

}  // namespace kt
