#pragma once
// A recording with long time gaps (a paused logger, a dropout) is split into
// segments at every step t[i] - t[i-1] > gap_s, and each segment is
// reconstructed on its own: no integral (attitude, velocity, position) and no
// kick ever spans a gap. The split points are
//   gap_s = max(AnalyzeSettings::max_gap_s, kMinGapPeriods / nominal_rate_hz),
// so that ordinary time-stamp jitter never splits.
#include <cstddef>
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

/// A step must be at least this many nominal sample periods to split.
inline constexpr double kMinGapPeriods = 5.0;

struct Segment {
  std::size_t begin = 0, end = 0;  ///< samples [begin, end) of the recording
  std::size_t size() const { return end - begin; }
};

/// The segments between the gaps longer than max_gap_s (see above); one
/// segment for a recording without such a gap.
std::vector<Segment> split_at_gaps(const ImuRecording& rec, double max_gap_s);

/// Samples [s.begin, s.end) of `rec` with its metadata (the warnings are not copied).
ImuRecording slice(const ImuRecording& rec, const Segment& s);

/// Appends `part` to `whole` (every per-sample vector; the metadata of `whole` kept).
void append(ImuRecording& whole, const ImuRecording& part);
/// Appends the per-sample vectors of `part` to `whole` (warnings too).
void append(Reconstruction& whole, const Reconstruction& part);

/// Throws kt::InputError naming the first sample whose position, velocity or
/// attitude is not finite: a reconstruction that diverged is refused, never written.
void require_finite(const Reconstruction& r, const ImuRecording& rec);

}  // namespace kt
