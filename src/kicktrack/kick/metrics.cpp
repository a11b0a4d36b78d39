#include "kicktrack/kick/metrics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/runs.hpp"

namespace kt {

void KickSettings::validate() const {
  if (!(min_peak_speed_mps > 0.0)) throw InputError({}, "kick detection: min_peak_speed_mps must be > 0");
  if (!(min_backswing_height_m >= 0.0)) throw InputError({}, "kick detection: min_backswing_height_m must be >= 0");
  if (!(min_backswing_retreat_m >= 0.0)) throw InputError({}, "kick detection: min_backswing_retreat_m must be >= 0");
  if (!(min_still_s >= 0.0)) throw InputError({}, "kick detection: min_still_s must be >= 0");
  if (!(min_motion_s >= 0.0)) throw InputError({}, "kick detection: min_motion_s must be >= 0");
  if (!(min_peak_to_mean_speed >= 0.0) || !std::isfinite(min_peak_to_mean_speed))
    throw InputError({}, "kick detection: min_peak_to_mean_speed must be >= 0");
  if (!(min_peak_over_next_motion >= 0.0) || !std::isfinite(min_peak_over_next_motion))
    throw InputError({}, "kick detection: min_peak_over_next_motion must be >= 0");
  if (!(kick_lift_over_next_motion >= 0.0) || !std::isfinite(kick_lift_over_next_motion))
    throw InputError({}, "kick detection: kick_lift_over_next_motion must be >= 0");
}

namespace {

Vec3 horizontal(const Vec3& v) { return {v.x(), v.y(), 0.0}; }

/// A motion between two still phases: [start, end] includes the last still
/// sample before it and the first still sample after it. `flat` is where its
/// metrics start: `start`, or, out of a running stance, that stance's foot flat.
struct Segment {
  std::size_t start, end, flat;
};

/// How far before a detected running stance its foot flat may lie (s): the foot slap from heel strike to foot
/// flat takes a quarter of a 0.1-0.2 s ground contact, and the detector's window finds the stance after it.
constexpr double kFootFlatBeforeStanceS = 0.05;

/// World up in the sensor frame at sample k.
Vec3 up_in_sensor(const Trajectory& tr, std::size_t k) { return tr.q_world_sensor[k].conjugate() * Vec3::UnitZ(); }

/// The foot-flat sample of the running stance that ends at sample `last` (stationary = 2): the sample whose
/// tilt is closest to the foot's standing tilt (the last resting sample, stationary = 1, before the stance).
/// The foot rolls heel to toe through a stance (toe up at heel strike, flat, toe down at toe off), so the
/// tilt from standing falls to its minimum at foot flat and rises again: the minimum over the stance, then
/// followed back while it still falls (the detector's window finds a stance a few samples after the
/// heel-strike's foot slap, so foot flat may lie just before it), at most `back` samples before the stance and
/// never before `floor`. `last` when there is no attitude or no standing tilt to compare with.
std::size_t stance_foot_flat(const Reconstruction& rec, std::size_t last, std::size_t floor, std::size_t back) {
  const Trajectory& tr = rec.trajectory;
  const std::vector<std::uint8_t>& st = rec.stationary;
  if (tr.q_world_sensor.size() != tr.size() || st.size() != tr.size()) return last;
  std::size_t first = last;
  while (first > floor && st[first - 1] == 2) --first;
  std::size_t rest = first;
  while (rest > 0 && st[rest - 1] != 1) --rest;
  if (rest == 0) return last;
  const Vec3 standing = up_in_sensor(tr, rest - 1);
  auto tilt = [&](std::size_t k) { return 1.0 - up_in_sensor(tr, k).dot(standing); };  // monotone in the angle
  std::size_t best = last;
  for (std::size_t k = first; k <= last; ++k)
    if (tilt(k) < tilt(best)) best = k;
  const std::size_t lowest = std::max(floor, first > back ? first - back : 0);
  while (best > lowest && tilt(best - 1) < tilt(best)) --best;
  return best;
}

std::vector<Segment> motion_segments(const Reconstruction& rec, const KickSettings& s) {
  const auto& t = rec.trajectory.t_s;
  const std::size_t n = t.size();
  std::vector<std::uint8_t> still(rec.stationary.begin(), rec.stationary.end());
  still.resize(n, 0);
  // Still runs shorter than min_still_s do not split motion; a running
  // stance (2) always does: it is short by nature.
  for_each_run(
      0, n, [&](std::size_t k) { return still[k] != 0; },
      [&](std::size_t k, std::size_t j) {
        const bool stance = std::find(still.begin() + k, still.begin() + j, 2) != still.begin() + j;
        const bool at_edge = k == 0 || j == n;
        if (!at_edge && !stance && t[j - 1] - t[k] < s.min_still_s) std::fill(still.begin() + k, still.begin() + j, 0);
      });
  std::vector<Segment> segs;
  for_each_run(
      0, n, [&](std::size_t k) { return still[k] == 0; },
      [&](std::size_t k, std::size_t j) {
        const std::size_t start = k > 0 ? k - 1 : 0;
        const std::size_t end = j < n ? j : n - 1;
        if (t[end] - t[start] >= s.min_motion_s) segs.push_back({start, end, start});
      });
  // Out of a running stance a motion's metrics start at the stance's foot flat: the foot is on the ground
  // as it stands there, so its height is the standing height (docs/kick-metrics.md).
  const std::vector<std::uint8_t>& st = rec.stationary;
  const double span_s = t[n - 1] - t[0];
  const auto back =
      span_s > 0.0 ? static_cast<std::size_t>(std::lround(kFootFlatBeforeStanceS / span_s * static_cast<double>(n - 1)))
                   : std::size_t{0};
  for (std::size_t i = 0; i < segs.size(); ++i)
    if (st.size() == n && st[segs[i].start] == 2)
      segs[i].flat = stance_foot_flat(rec, segs[i].start, i > 0 ? segs[i - 1].start + 1 : 0, back);
  return segs;
}

/// The foot's mean horizontal speed over a motion: its displacement from start to end over the duration.
double mean_speed_mps(const Trajectory& tr, const Segment& seg) {
  return horizontal(tr.p_world_m[seg.end] - tr.p_world_m[seg.start]).norm() / (tr.t_s[seg.end] - tr.t_s[seg.start]);
}

/// The peak speed and the backswing height of segs[i + 1] when segs[i] runs straight into it through a running
/// stance (every sample between them is a stance sample, Reconstruction::stationary = 2).
struct NextMotion {
  double peak_mps = 0.0, backswing_height_m = 0.0;
};
std::optional<NextMotion> next_motion(const Reconstruction& rec, const std::vector<Segment>& segs, std::size_t i) {
  const std::vector<std::uint8_t>& st = rec.stationary;
  if (i + 1 >= segs.size() || st.size() != rec.trajectory.size() || segs[i + 1].start < segs[i].end)
    return std::nullopt;
  for (std::size_t k = segs[i].end; k <= segs[i + 1].start; ++k)
    if (st[k] != 2) return std::nullopt;
  const KickMetrics m = kick_metrics(rec, segs[i + 1].flat, segs[i + 1].end);
  return NextMotion{m.peak_speed_mps, m.backswing_height_m};
}

/// Motions that were not kicks, by the rule that rejected them.
struct Rejected {
  std::size_t slow = 0, unrested = 0, low = 0, forward_only = 0, stride = 0;
};

/// The no_kick warning's text: why no motion was a kick.
std::string no_kick_reason(const Rejected& r, const KickSettings& s) {
  std::string why = "no kick found";
  if (r.slow + r.unrested + r.low + r.forward_only + r.stride == 0)
    return why + ": the sensor never moved between still phases";
  return why + ": " + std::to_string(r.slow) + " motion(s) slower than " + std::to_string(s.min_peak_speed_mps) +
         " m/s, " + std::to_string(r.unrested) + " fastest at a still end (velocity not at rest), " +
         std::to_string(r.low) + " with a backswing lower than " + std::to_string(s.min_backswing_height_m) +
         " m (steps?) and " + std::to_string(r.forward_only) + " without a backswing retreat of " +
         std::to_string(s.min_backswing_retreat_m) + " m, " + std::to_string(r.stride) +
         " running stride(s) (peak below " + std::to_string(s.min_peak_to_mean_speed) +
         "x the mean speed, or below the next stride's)";
}

}  // namespace

KickMetrics kick_metrics(const Reconstruction& rec, std::size_t i0, std::size_t i1) {
  const Trajectory& tr = rec.trajectory;
  assert(i0 <= i1 && i1 < tr.size());
  KickMetrics m;
  m.start_index = i0;
  m.end_index = i1;
  m.start_s = tr.t_s[i0];
  m.end_s = tr.t_s[i1];
  // Peak speed: the largest |v| in the motion.
  // (A sample can beat the best only if its squared norm is larger; only then is the
  // square root taken, and compared as before: the same index as comparing norms.)
  std::size_t ipk = i0;
  double best_sq = tr.v_world_mps[i0].squaredNorm(), best = std::sqrt(best_sq);
  for (std::size_t k = i0; k <= i1; ++k) {
    const double sq = tr.v_world_mps[k].squaredNorm();
    if (!(sq > best_sq)) continue;
    const double speed = std::sqrt(sq);
    if (speed > best) {
      ipk = k;
      best_sq = sq;
      best = speed;
    }
  }
  m.peak_index = ipk;
  m.peak_speed_mps = tr.v_world_mps[ipk].norm();
  m.peak_speed_time_s = tr.t_s[ipk];
  m.peak_speed_position_m = tr.p_world_m[ipk];
  // Backswing top: the highest sensor position between the start and the peak.
  std::size_t itop = i0;
  for (std::size_t k = i0; k <= ipk; ++k)
    if (tr.p_world_m[k].z() > tr.p_world_m[itop].z()) itop = k;
  m.backswing_top_index = itop;
  m.backswing_top_time_s = tr.t_s[itop];
  m.backswing_top_position_m = tr.p_world_m[itop];
  m.backswing_height_m = tr.p_world_m[itop].z() - tr.p_world_m[i0].z();
  // Path length: the polyline length of the motion.
  for (std::size_t k = i0 + 1; k <= i1; ++k) m.path_length_m += (tr.p_world_m[k] - tr.p_world_m[k - 1]).norm();
  // Kick direction: horizontal displacement of the forward swing (backswing top
  // -> peak speed), or the horizontal velocity at the peak when that is tiny.
  Vec3 d = horizontal(tr.p_world_m[ipk] - tr.p_world_m[itop]);
  if (d.norm() < 0.05) d = horizontal(tr.v_world_mps[ipk]);
  m.kick_direction_world = d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3(Vec3::UnitX());
  // Saturation and uncertainty, when the reconstruction carries them.
  if (!rec.saturated.empty())
    for (std::size_t k = i0; k <= i1; ++k) m.saturated_samples += rec.saturated[k] != 0;
  if (rec.speed_sigma_mps.size() == tr.size()) m.peak_speed_sigma_mps = rec.speed_sigma_mps[ipk];
  if (rec.p_sigma_m.size() == tr.size()) m.backswing_height_sigma_m = rec.p_sigma_m[itop].z();
  return m;
}

KickDetection detect_kicks(const Reconstruction& rec, const KickSettings& s) {
  s.validate();
  KickDetection out;
  const Trajectory& tr = rec.trajectory;
  if (tr.size() < 2) {
    out.warnings.push_back({"no_kick", "no kick found: the recording is too short", std::nullopt});
    return out;
  }
  Rejected rejected;
  auto& [slow, unrested, low, forward_only, stride] = rejected;
  const std::vector<Segment> segs = motion_segments(rec, s);
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Segment& seg = segs[i];
    KickMetrics m = kick_metrics(rec, seg.flat, seg.end);
    if (m.peak_speed_mps < s.min_peak_speed_mps) {
      ++slow;
      continue;
    }
    // The motion runs from rest to rest, so its peak speed lies inside it. A
    // peak on the first or last (still) sample means the reconstruction's
    // velocity did not come back to rest (drift cut off by a reset), not a kick.
    if (m.peak_index <= seg.start || m.peak_index == seg.end) {
      ++unrested;
      continue;
    }
    // A kick's backswing lifts the foot (knee flexion) before the fast forward
    // swing; a walking step barely does. The height is the metric's own
    // backswing height (top before the peak minus the rest height at start).
    if (m.backswing_height_m < s.min_backswing_height_m) {
      ++low;
      continue;
    }
    // A running stride also lifts the foot and reaches 2-3.4x the running
    // speed at mid-swing; a kick's peak is far above the foot's mean speed
    // over its motion (docs/kick-metrics.md, "Strides and kicks").
    if (m.peak_speed_mps < s.min_peak_to_mean_speed * mean_speed_mps(tr, seg)) {
      ++stride;
      continue;
    }
    // The first stride of a run from rest has a low mean speed, but the strides
    // after it are faster; a kick is faster than the motion it runs into.
    // A shot followed straight by running lifts the foot far above the strides after it.
    if (s.min_peak_over_next_motion > 0.0)
      if (const auto next = next_motion(rec, segs, i);
          next && m.peak_speed_mps < s.min_peak_over_next_motion * next->peak_mps &&
          !(s.kick_lift_over_next_motion > 0.0 &&
            m.backswing_height_m >= s.kick_lift_over_next_motion * next->backswing_height_m)) {
        ++stride;
        continue;
      }
    // Optionally the foot must also retreat against the kick direction between
    // its start and the peak.
    if (s.min_backswing_retreat_m > 0.0) {
      double retreat = 0.0;
      const Vec3 p0 = tr.p_world_m[seg.flat];
      for (std::size_t k = seg.flat; k <= m.peak_index; ++k)
        retreat = std::min(retreat, horizontal(tr.p_world_m[k] - p0).dot(m.kick_direction_world));
      if (-retreat < s.min_backswing_retreat_m) {
        ++forward_only;
        continue;
      }
    }
    if (m.saturated_samples > 0)
      out.warnings.push_back({"saturation",
                              "kick at " + std::to_string(m.start_s) + " s: " + std::to_string(m.saturated_samples) +
                                  " samples are saturated (at the sensor's full scale); the peak speed is less certain",
                              m.peak_speed_time_s});
    out.kicks.push_back(m);
  }
  if (out.kicks.empty()) out.warnings.push_back({"no_kick", no_kick_reason(rejected, s), std::nullopt});
  return out;
}

}  // namespace kt
