#include "kicktrack/motion/saturation.hpp"

#include <algorithm>
#include <cmath>

namespace kt {

namespace {

/// Marks bit `bit` where |value| >= limit.
void mark_full_scale(const std::vector<Vec3>& x, int axis, double limit, std::uint8_t bit,
                     std::vector<std::uint8_t>& mask) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::abs(x[k][axis]) >= limit) mask[k] |= bit;
}

/// Without a known full scale: runs of >= min_run samples sitting at the
/// axis's recording-wide maximum (or minimum) value. A clipped ADC produces
/// exactly such plateaus; a smooth signal touches its extreme once.
/// Two passes over x for its three axes: the extremes, then the runs (a run is
/// marked back to its start when it reaches min_run samples, and sample by
/// sample after that), which marks exactly the runs of length >= min_run.
void mark_plateaus(const std::vector<Vec3>& x, const SaturationSettings& s, double min_level, std::uint8_t first_bit,
                   std::vector<std::uint8_t>& mask) {
  if (x.empty()) return;
  Vec3 hi = x[0], lo = x[0];
  for (const Vec3& v : x) {
    hi = hi.cwiseMax(v);
    lo = lo.cwiseMin(v);
  }
  // channel c: axis c / 2, the maximum (even c) or the minimum (odd c); an extreme of 0,
  // or one below the smallest full scale there is, is never a plateau (tolerance -1:
  // nothing is within it)
  double extreme[6], tol[6];
  std::size_t run[6] = {};
  for (int c = 0; c < 6; ++c) {
    extreme[c] = c % 2 == 0 ? hi[c / 2] : lo[c / 2];
    tol[c] = extreme[c] != 0.0 && std::abs(extreme[c]) >= min_level ? std::abs(extreme[c]) * s.plateau_rel_tol : -1.0;
  }
  const std::size_t min_run = static_cast<std::size_t>(std::max(1, s.min_run));
  unsigned in_run = 0;  // bit c: channel c's run is going on
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3& v = x[k];
    unsigned at = 0;  // bit c: sample k sits at channel c's extreme (branch-free)
    for (int c = 0; c < 6; ++c) at |= static_cast<unsigned>(std::abs(v[c / 2] - extreme[c]) <= tol[c]) << c;
    if ((at | in_run) == 0) continue;  // the common case: at no extreme, no run to end
    for (int c = 0; c < 6; ++c) {
      if (!((at >> c) & 1u)) {
        run[c] = 0;
        continue;
      }
      const auto bit = static_cast<std::uint8_t>(first_bit << (c / 2));
      if (++run[c] == min_run)
        for (std::size_t j = k + 1 - min_run; j <= k; ++j) mask[j] |= bit;
      else if (run[c] > min_run)
        mask[k] |= bit;
    }
    in_run = at;
  }
}

}  // namespace

std::vector<std::uint8_t> detect_saturation(const ImuRecording& rec, const SaturationSettings& s) {
  // A calibrated recording carries the raw sensor's mask: after the scale and
  // cross-axis correction a clipped axis no longer sits at one level.
  if (!rec.saturated_mask.empty() && rec.saturated_mask.size() == rec.size()) return rec.saturated_mask;
  std::vector<std::uint8_t> mask(rec.size(), 0);
  if (rec.accel_full_scale_mps2) {
    for (int axis = 0; axis < 3; ++axis)
      mark_full_scale(rec.accel_mps2, axis, s.full_scale_fraction * *rec.accel_full_scale_mps2,
                      static_cast<std::uint8_t>(1u << axis), mask);
  } else {
    mark_plateaus(rec.accel_mps2, s, s.min_plateau_accel_mps2, 1u, mask);  // bits 0-2
  }
  if (rec.gyro_full_scale_radps) {
    for (int axis = 0; axis < 3; ++axis)
      mark_full_scale(rec.gyro_radps, axis, s.full_scale_fraction * *rec.gyro_full_scale_radps,
                      static_cast<std::uint8_t>(1u << (axis + 3)), mask);
  } else {
    mark_plateaus(rec.gyro_radps, s, s.min_plateau_gyro_radps, 1u << 3, mask);  // bits 3-5
  }
  return mask;
}

}  // namespace kt
