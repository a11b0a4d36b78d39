#include "kicktrack/motion/smoothed/initial_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kt {

Mat3 level_from_specific_force(const Vec3& f_sensor_mps2) {
  const Vec3 u = f_sensor_mps2.normalized();
  Vec3 x = Vec3::UnitX() - u.x() * u;
  if (x.norm() < std::sin(1.0 * M_PI / 180.0)) {  // sensor x near vertical: use sensor y for world y
    const Vec3 y = (Vec3::UnitY() - u.y() * u).normalized();
    x = y.cross(u);
  }
  x.normalize();
  const Vec3 y = u.cross(x);
  Mat3 R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = u.transpose();
  return R;
}

InitialAlignment initial_alignment(const ImuRecording& rec, const std::vector<std::uint8_t>& stationary,
                                   std::size_t min_still_samples, std::size_t fallback_samples,
                                   const StillConsistency& consistency) {
  InitialAlignment out;
  const std::size_t n = rec.size();
  fallback_samples = std::clamp<std::size_t>(fallback_samples, 1, n);
  std::size_t begin = 0, end = 0;  // [begin, end)
  while (begin < fallback_samples && begin < n && !stationary[begin]) ++begin;
  if (begin < fallback_samples && begin < n) {
    end = begin;
    while (end < n && stationary[end]) ++end;
  }
  if (end > begin && end - begin >= std::max<std::size_t>(min_still_samples, 1)) {
    out.from_still_period = true;
  } else {
    begin = 0;
    end = fallback_samples;
  }
  // Blocks [b0, b1) of the period; with consistency checking, only those
  // whose mean rate agrees with the median block's.
  const std::size_t L =
      out.from_still_period && consistency.block_samples > 0 ? consistency.block_samples : end - begin;
  std::vector<std::pair<std::size_t, std::size_t>> blocks;
  for (std::size_t b0 = begin; b0 < end; b0 += L) blocks.emplace_back(b0, std::min(end, b0 + L));
  if (blocks.size() > 1 && end - blocks.back().first < L / 2) {  // a short tail joins the block before it
    blocks[blocks.size() - 2].second = end;
    blocks.pop_back();
  }
  std::vector<Vec3> block_mean(blocks.size(), Vec3::Zero());
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    for (std::size_t i = blocks[j].first; i < blocks[j].second; ++i) block_mean[j] += rec.gyro_radps[i];
    block_mean[j] /= static_cast<double>(blocks[j].second - blocks[j].first);
  }
  std::vector<std::uint8_t> keep(blocks.size(), 1);
  if (blocks.size() > 2 && consistency.block_rate_sigma_radps > 0.0 && consistency.gate_chi2 > 0.0) {
    Vec3 median;
    std::vector<double> axis(blocks.size());
    for (int a = 0; a < 3; ++a) {
      for (std::size_t j = 0; j < blocks.size(); ++j) axis[j] = block_mean[j](a);
      std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(axis.size() / 2), axis.end());
      median(a) = axis[axis.size() / 2];
    }
    const double s2 = consistency.block_rate_sigma_radps * consistency.block_rate_sigma_radps;
    std::size_t kept = 0, closest = 0;
    for (std::size_t j = 0; j < blocks.size(); ++j) {
      const double chi2 = (block_mean[j] - median).squaredNorm() / s2;
      keep[j] = chi2 <= consistency.gate_chi2;
      kept += keep[j];
      if ((block_mean[j] - median).squaredNorm() < (block_mean[closest] - median).squaredNorm()) closest = j;
    }
    if (kept == 0) keep[closest] = 1;
  }
  Vec3 f = Vec3::Zero(), g = Vec3::Zero(), g2 = Vec3::Zero();
  std::size_t used = 0;
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    if (!keep[j]) continue;
    for (std::size_t i = blocks[j].first; i < blocks[j].second; ++i) {
      f += rec.accel_mps2[i];
      g += rec.gyro_radps[i];
      g2 += rec.gyro_radps[i].cwiseAbs2();
    }
    used += blocks[j].second - blocks[j].first;
  }
  out.rejected_samples = (end - begin) - used;
  const double m = static_cast<double>(used);
  f /= m;
  g /= m;
  const Vec3 var = (g2 / m - g.cwiseAbs2()).cwiseMax(0.0);
  out.still_samples = used;
  out.gyro_bias_radps = out.from_still_period ? g : Vec3::Zero();
  out.gyro_bias_sigma_radps = out.from_still_period ? std::sqrt(var.sum() / 3.0 / m) : 0.02;
  out.gravity_mps2 = f.norm();
  // The sensor may be tilted but the level must come from a plausible gravity.
  if (!(out.gravity_mps2 > 0.5 * 9.80665 && out.gravity_mps2 < 1.5 * 9.80665)) {
    out.gravity_mps2 = 9.80665;
    out.from_still_period = false;
  }
  out.q_world_sensor = Quat(level_from_specific_force(f.norm() > 0.0 ? f : Vec3::UnitZ()));
  out.q_world_sensor.normalize();
  return out;
}

}  // namespace kt
