#include "kicktrack/sensor/saturation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "kicktrack/core/runs.hpp"
#include "kicktrack/core/units.hpp"

namespace kt {

namespace {

/// Marks bit `bit` where |value| >= limit.
void mark_full_scale(const std::vector<Vec3>& x, int axis, double limit, std::uint8_t bit,
                     std::vector<std::uint8_t>& mask) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k][axis]) >= limit) mask[k] |= bit;
}

/// The per-channel constants of the plateau test. Channel c: axis c / 2, the maximum
/// (even c) or the minimum (odd c); an extreme of 0, or one below the smallest full
/// scale there is, is never a plateau (tolerance -1: nothing is within it).
struct PlateauLevels {
  double extreme[6];
  double tol[6];
};

PlateauLevels plateau_levels(const Vec3& hi, const Vec3& lo, const SaturationSettings& s, double min_level) {
  PlateauLevels l;
  for (int c = 0; c < 6; ++c) {
    l.extreme[c] = c % 2 == 0 ? hi[c / 2] : lo[c / 2];
    l.tol[c] =
        l.extreme[c] != 0.0 && std::abs(l.extreme[c]) >= min_level ? std::abs(l.extreme[c]) * s.plateau_rel_tol : -1.0;
  }
  return l;
}

/// Bit c: sample v sits at channel c's extreme (branch-free).
inline unsigned at_extremes(const Vec3& v, const PlateauLevels& l) {
  unsigned at = 0;
  for (int c = 0; c < 6; ++c) at |= static_cast<unsigned>(std::abs(v[c / 2] - l.extreme[c]) <= l.tol[c]) << c;
  return at;
}

/// Marks the runs of >= min_run samples at a channel's extreme, given the samples that may be
/// at one (`index(i)`, increasing; every sample not listed is at none): a run is marked back to
/// its start when it reaches min_run samples, and sample by sample after that.
template <typename Index>
void mark_runs(const std::vector<Vec3>& x, std::size_t count, Index index, const PlateauLevels& l, std::size_t min_run,
               std::uint8_t first_bit, std::vector<std::uint8_t>& mask) {
  std::size_t run[6] = {};
  unsigned in_run = 0;  // bit c: channel c's run is going on
  std::size_t prev = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t k = index(i);
    if (i > 0 && k != prev + 1) {  // a sample at no extreme in between ends every run
      for (std::size_t& r : run) r = 0;
      in_run = 0;
    }
    prev = k;
    const unsigned at = at_extremes(x[k], l);
    if ((at | in_run) == 0) continue;  // the common case: at no extreme, no run to end
    for (int c = 0; c < 6; ++c) {
      if (!((at >> c) & 1u)) {
        run[c] = 0;
        continue;
      }
      const auto bit = static_cast<std::uint8_t>(first_bit << (c / 2));
      if (++run[c] == min_run)
        for (std::size_t j = k + 1 - min_run; j <= k; ++j) mask[j] |= bit;
      else if (run[c] > min_run) mask[k] |= bit;
    }
    in_run = at;
  }
}

/// Without a known full scale: runs of >= min_run samples sitting at the
/// axis's recording-wide maximum (or minimum) value. A clipped ADC produces
/// exactly such plateaus; a smooth signal touches its extreme once.
///
/// One pass over x for its three axes in the common case: the running extremes and,
/// on the way, the samples that may sit at the final ones (candidates); the runs are then
/// found among the candidates alone. A sample within the tolerance of the final maximum E,
/// E - v <= |E| r (r = plateau_rel_tol), is within 2 |M| r of the running maximum M <= E
/// that includes it: E - M <= E - v <= |E| r gives |E| <= |M| / (1 - r) (|E| <= |M| when
/// E < 0), so M - v <= E - v <= |M| r / (1 - r) <= 2 |M| r for r <= 1/2, and the factor 2
/// also covers the rounding of both tests; likewise for the minimum. The candidates are
/// therefore a superset of the samples at an extreme, and the exact test is applied to them.
/// When they are many (a signal that keeps reaching new extremes, or sits at them for a
/// large share of the recording), or r is outside {0} u [1e-12, 1/4] or an extreme is tiny, the runs
/// are found by a second pass over all samples instead. The result is the same either way.
void mark_plateaus(const std::vector<Vec3>& x, const SaturationSettings& s, double min_level, std::uint8_t first_bit,
                   std::vector<std::uint8_t>& mask, Vec3& hi_out, Vec3& lo_out) {
  if (x.empty()) return;
  const double r = s.plateau_rel_tol;
  const bool candidates_ok = r == 0.0 || (r >= 1e-12 && r <= 0.25);  // (no underflow in |M| 2r, see above)
  const double c2 = 2.0 * r;
  const std::size_t max_candidates = x.size() / 16 + 64;
  std::vector<std::uint32_t> candidates;
  bool use_candidates = candidates_ok && x.size() < (std::size_t{1} << 32);
  Vec3 hi = x[0], lo = x[0];
  const std::size_t n = x.size();
  const Vec3* const data = x.data();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& v = data[k];
    // 1.5 KB ahead: this streaming pass is memory-bound, and on the benchmark machine the hardware
    // prefetcher alone left it waiting on the loads (mark_plateaus 7 % -> 2 % of `analyze --method paper`
    // on 1 h at 1 kHz; a hint only, no effect on the result)
    __builtin_prefetch(data + k + 64);
    hi = hi.cwiseMax(v);
    lo = lo.cwiseMin(v);
    if (!use_candidates) continue;
    bool near = false;
    for (int a = 0; a < 3; ++a) near |= (hi[a] - v[a] <= std::abs(hi[a]) * c2) | (v[a] - lo[a] <= std::abs(lo[a]) * c2);
    if (near) [[unlikely]] {
      candidates.push_back(static_cast<std::uint32_t>(k));
      if (candidates.size() > max_candidates) {
        use_candidates = false;
        candidates = {};
      }
    }
  }
  hi_out = hi;
  lo_out = lo;
  const PlateauLevels levels = plateau_levels(hi, lo, s, min_level);
  for (int c = 0; c < 6; ++c)  // (away from underflow, where the rounding argument above holds)
    if (levels.tol[c] >= 0.0 && std::abs(levels.extreme[c]) < 1e-250) use_candidates = false;
  const std::size_t min_run = static_cast<std::size_t>(std::max(1, s.min_run));
  if (use_candidates)
    mark_runs(
        x, candidates.size(), [&](std::size_t i) { return std::size_t{candidates[i]}; }, levels, min_run, first_bit,
        mask);
  else
    mark_runs(
        x, x.size(), [](std::size_t i) { return i; }, levels, min_run, first_bit, mask);
}

/// The per-axis maximum and minimum of x (x not empty).
void extremes(const std::vector<Vec3>& x, Vec3& hi, Vec3& lo) {
  hi = lo = x[0];
  for (const Vec3& v : x) {
    hi = hi.cwiseMax(v);
    lo = lo.cwiseMin(v);
  }
}

/// A span of plausible full scale in SI units.
struct RailSpan {
  double low, high;
};

/// Rule 2 of the header: rail touches. `spans`: the plausible full scales (SI);
/// `digital_limit`: fraction * the known full scale (a channel that reaches it takes the narrower band), or +inf.
void mark_rail_touches(const std::vector<Vec3>& x, const Vec3& hi, const Vec3& lo, const std::vector<RailSpan>& spans,
                       double digital_limit, const SaturationSettings& s, int first_channel,
                       std::vector<SaturationMask>& mask) {
  const double tol = s.rail_tolerance_fraction;
  // One range for all axes: a rail is never below what another axis (or sign) reached, by more than
  // the span's width (each axis saturates where its own front end does) and the tolerance.
  const double sensor_max = std::max(hi.cwiseAbs().maxCoeff(), lo.cwiseAbs().maxCoeff());
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      const double e = sign > 0.0 ? hi[axis] : -lo[axis];  // |E| when E has this sign
      if (!(e > 0.0)) continue;
      const bool rail = std::any_of(spans.begin(), spans.end(), [&](const RailSpan& f) {
        return e >= f.low * (1.0 - tol) && e <= f.high * (1.0 + tol) && sensor_max <= f.high * (1.0 + tol) &&
               e >= (sensor_max - (f.high - f.low)) * (1.0 - tol);
      });
      if (!rail) continue;
      const double level = e * (1.0 - (e >= digital_limit ? s.digital_rail_band_fraction : s.rail_band_fraction));
      const SaturationMask bit = saturation_bit(first_channel + axis);
      for (std::size_t k = 0; k < x.size(); ++k)
        if (sign * x[k][axis] >= level) mask[k] |= bit;
    }
  }
}

/// The plausible full scales of rule 2 (SI): with a known full scale F, F and the
/// standard spans that reach into [0.9 F, F], cut at F; else every standard span.
std::vector<RailSpan> rail_spans(const std::optional<double>& full_scale, const std::vector<FullScaleSpan>& standard,
                                 double si_per_unit) {
  std::vector<RailSpan> out;
  if (full_scale) out.push_back({*full_scale, *full_scale});
  for (const FullScaleSpan& r : standard) {
    RailSpan f{r.low * si_per_unit, r.high * si_per_unit};
    if (full_scale) {
      if (f.high < 0.9 * *full_scale || f.low > *full_scale) continue;
      f.low = std::max(f.low, 0.9 * *full_scale);
      f.high = std::min(f.high, *full_scale);
    }
    out.push_back(f);
  }
  return out;
}

/// All three rules for one sensor (accelerometer: first_channel 0, gyroscope: 3).
void detect_sensor(const std::vector<Vec3>& x, const std::optional<double>& full_scale,
                   const std::vector<FullScaleSpan>& standard, double si_per_unit, double min_plateau,
                   int first_channel, const SaturationSettings& s, std::vector<SaturationMask>& mask) {
  if (x.empty()) return;
  Vec3 hi, lo;
  double digital_limit = HUGE_VAL;
  if (full_scale) {
    digital_limit = s.full_scale_fraction * *full_scale;
    for (int axis = 0; axis < 3; ++axis)
      mark_full_scale(x, axis, digital_limit, saturation_bit(first_channel + axis), mask);
    extremes(x, hi, lo);
  } else {
    mark_plateaus(x, s, min_plateau, saturation_bit(first_channel), mask, hi, lo);
  }
  mark_rail_touches(x, hi, lo, rail_spans(full_scale, standard, si_per_unit), digital_limit, s, first_channel, mask);
}

}  // namespace

std::vector<SaturationMask> partly_clipped(const ImuRecording& rec, const std::vector<SaturationMask>& clipped,
                                           const SaturationSettings& s) {
  const std::vector<Vec3>& x = rec.accel_mps2;
  std::vector<SaturationMask> add(x.size(), 0);
  if (!(s.partial_interval_fraction > 0.0) || clipped.size() != x.size()) return add;
  const SaturationMask bits = 0x7u;
  // The clipped samples in runs of at least partial_min_run samples on their axis (the
  // band of rule 2 may hold a genuine peak of one or two samples).
  const std::size_t n = x.size();
  std::vector<SaturationMask> runs(n, 0);
  const auto min_run = static_cast<std::size_t>(std::max(1, s.partial_min_run));
  for (int a = 0; a < 3; ++a) {
    const SaturationMask bit = saturation_bit(a);
    for_each_run(
        0, n, [&](std::size_t k) { return (clipped[k] & bit) != 0; },
        [&](std::size_t begin, std::size_t end) {
          if (end - begin >= min_run)
            for (std::size_t i = begin; i < end; ++i) runs[i] |= bit;
        });
  }
  double rail = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a)
      if (runs[k] & saturation_bit(a)) rail = std::max(rail, std::abs(x[k][a]));
  if (!(rail > 0.0)) return add;
  const double level = s.partial_interval_fraction * rail;
  for (std::size_t k = 0; k < n; ++k) {
    const bool near = (runs[k] & bits) || (k > 0 && (runs[k - 1] & bits)) || (k + 1 < n && (runs[k + 1] & bits));
    if (!near) continue;
    for (int a = 0; a < 3; ++a)
      if (!(clipped[k] & saturation_bit(a)) && std::abs(x[k][a]) >= level) add[k] |= saturation_bit(a);
  }
  return add;
}

std::vector<SaturationMask> detect_saturation(const ImuRecording& rec, const SaturationSettings& s) {
  // A calibrated recording carries the raw sensor's mask: after the scale and
  // cross-axis correction a clipped axis no longer sits at one level.
  if (!rec.saturated_mask.empty() && rec.saturated_mask.size() == rec.size()) return rec.saturated_mask;
  std::vector<SaturationMask> mask(rec.size(), 0);
  detect_sensor(rec.accel_mps2, rec.accel_full_scale_mps2, s.standard_accel_ranges_g, kStandardGravity_mps2,
                s.min_plateau_accel_mps2, 0, s, mask);
  detect_sensor(rec.gyro_radps, rec.gyro_full_scale_radps, s.standard_gyro_ranges_dps, kDegToRad,
                s.min_plateau_gyro_radps, 3, s, mask);
  return mask;
}

}  // namespace kt
