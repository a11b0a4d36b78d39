#pragma once
// Shared helpers of the calibration tests: recordings built in memory.
#include <vector>

#include "kicktrack/calib/accel_fit.hpp"
#include "kicktrack/calib/simulate_calibration.hpp"
#include "kicktrack/core/types.hpp"
#include "kicktrack/core/units.hpp"

namespace kt::calib::test {

inline constexpr double kG = kStandardGravity_mps2;
inline constexpr double kMg = 1e-3 * kStandardGravity_mps2;

/// Raw reading that the correction `m` maps to the true specific force f:
/// a = (T K)^-1 f + b.
inline Vec3 raw_from_true(const AccelModel& m, const Vec3& f) { return m.matrix().inverse() * f + m.bias_mps2; }

/// A model with the given bias (mg), scale and misalignment (deg).
inline AccelModel model(const Vec3& bias_mg, const Vec3& scale, const Vec3& mis_deg) {
  AccelModel m;
  m.bias_mps2 = bias_mg * kMg;
  m.scale = scale;
  m.misalignment = mis_deg * kDegToRad;
  return m;
}

/// Recording of `n` poses from the simulator, errors within the ranges of docs/calibration.md.
inline SimulatedCalibration sim(std::uint64_t seed, int n = 18) {
  CalibrationSimSettings s;
  s.seed = seed;
  s.poses = n;
  return simulate_calibration(s);
}

}  // namespace kt::calib::test
