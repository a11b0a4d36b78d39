#pragma once
// The updates of the filter of eskf_smoother.hpp at the end of a still block:
//   ZUPT  y = w_world x h e_z - v_nom,   H = [I on dv, -h [e_z]x R(q_nom) on db_g],
//         R = zupt_sigma^2 I
//         (w_world = R(q_nom) (I - Mg)(mean gyro - b_g): a foot on the ground rolls
//         about its contact point, h = zupt_contact_height_m below the sensor; the
//         instantaneous centre of a rolling body is its contact point, so the sensor
//         moves at w x (p_sensor - p_contact); the contact's place along the sole,
//         heel to toe, is unknown and zero on average, it widens the sigma:
//         zupt_sigma = hypot(zupt_sigma_mps, zupt_lever_arm_m |w|). A gyro bias error
//         db_g reads as a roll, hence its column in H.)
//   ZARU  y = mean(gyro) - b_g,nom,  H on db_g, R = zaru_sigma^2 I
//         (rests of at least zaru_min_still_s, when y passes the chi-square gate)
//   level ground  y = -p_nom,z,      H on dp_z, R = level_ground_sigma^2
//         (once per still phase after a motion)
// each injected into the nominal state (reset). The pseudo-measurement sigmas
// are per block of covariance_step_s: a longer still block of L samples stands
// for L / block_samples independent updates, sigma / sqrt(L / block_samples).
// The velocity process-noise scale adapts to the normalised innovations of
// the ZUPTs at the start of each still phase (VelocityNoiseAdaptation).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "kicktrack/motion/smoothed/filter_state.hpp"

namespace kt::eskf {

/// Velocity process-noise scale from the zero-velocity innovations at the
/// start of each still phase (SmoothedNoise::velocity_noise_batch): the
/// normalised innovation y^T S^-1 y / 3 should average 1; every `batch`
/// still phases the scale is multiplied by their mean, within
/// [velocity_noise_min_scale, velocity_noise_max_scale].
struct VelocityNoiseAdaptation {
  double scale = 1.0;
  double nis_sum = 0.0;
  int nis_count = 0;

  void add(double nis, const SmoothedNoise& nz) {
    nis_sum += nis;
    if (++nis_count == nz.velocity_noise_batch) {
      scale = std::clamp(scale * nis_sum / nis_count, nz.velocity_noise_min_scale, nz.velocity_noise_max_scale);
      nis_sum = 0.0;
      nis_count = 0;
    }
  }
};

/// Where a still block sits in its still phase.
struct StillBlock {
  Vec3 gyro_mean_radps = Vec3::Zero();  ///< mean raw gyro over the block
  double length_samples = 0.0;          ///< L
  double block_samples = 1.0;           ///< samples of a covariance_step_s block
  double still_for_s = 0.0;             ///< time since the still phase began
  bool first_of_still = false;          ///< the sample before the block moved
  bool after_motion = false;            ///< a motion came before this still phase
  bool candidate_stance = false;        ///< a running stance (no zero-rate update, no noise adaptation)
};

/// Whether a candidate stance is a stance: at its first block the filtered
/// foot is back on the ground (SmoothedSettings::stance_gate_*), not slow in
/// the air (the top of a follow-through looks still to the sensor alone).
/// After `rejected` candidates in a row without a still phase between them
/// the gate is (1 + rejected) times wider, so that one missed stance, whose
/// drift the next candidate inherits, does not lose every later one.
template <int N>
bool stance_on_ground(const Nominal& x, const MatN<N>& P, const SmoothedSettings& s, bool after_motion, int rejected) {
  const double widen = 1.0 + rejected;
  const double sigma_v = std::sqrt(std::max(0.0, P.template block<3, 3>(kV, kV).trace()));
  if (!(x.v.norm() <= widen * std::min(s.stance_gate_speed_mps, s.stance_gate_speed_sigmas * sigma_v))) return false;
  if (s.noise.level_ground_sigma_m > 0.0 && after_motion)
    return x.p.z() <=
           widen * (s.stance_gate_height_m + s.stance_gate_height_sigmas * std::sqrt(std::max(0.0, P(kP + 2, kP + 2))));
  return true;
}

/// The correction of one still block and which updates made it.
template <int N>
struct StillCorrection {
  VecN<N> dx = VecN<N>::Zero();
  bool zaru = false;          ///< the zero-rate update was applied
  bool level_ground = false;  ///< the level-ground update was applied
};

/// Applies the still-phase updates to (x, P) and returns their sum.
template <int NA, int NG>
StillCorrection<state_size(NA, NG)> still_update(Nominal& x, MatN<state_size(NA, NG)>& P, const StillBlock& b,
                                                 const SmoothedNoise& nz, VelocityNoiseAdaptation& adaptation) {
  constexpr int N = state_size(NA, NG), kG = gyro_index(NA);
  StillCorrection<N> c;
  const double per_step = 1.0 / std::sqrt(std::max(1.0, b.length_samples / b.block_samples));
  Vec3 rate_radps = b.gyro_mean_radps - x.bg;
  if constexpr (NG == kBiasAndMatrix) rate_radps -= x.Mg * rate_radps;
  const double zupt_sigma = per_step * std::hypot(nz.zupt_sigma_mps, nz.zupt_lever_arm_m * rate_radps.norm());
  // The rolling foot's sensor velocity, w_world x (0, 0, h).
  const Vec3 v_roll_mps = (x.q * rate_radps).cross(Vec3(0.0, 0.0, nz.zupt_contact_height_m));
  const Vec3 y_zupt = v_roll_mps - x.v;
  if (nz.velocity_noise_batch > 0 && b.first_of_still && b.after_motion && !b.candidate_stance) {
    const Mat3 S = P.template block<3, 3>(kV, kV) + zupt_sigma * zupt_sigma * Mat3::Identity();
    adaptation.add(y_zupt.dot(S.ldlt().solve(y_zupt)) / 3.0, nz);
  }
  if (nz.zupt_contact_height_m > 0.0) {
    Eigen::Matrix<double, 3, N> H = Eigen::Matrix<double, 3, N>::Zero();
    H.template middleCols<3>(kV).setIdentity();
    Mat3 ez_cross;
    ez_cross << 0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0;
    H.template middleCols<3>(kG) = -nz.zupt_contact_height_m * ez_cross * x.q.toRotationMatrix();
    c.dx = update_rows<N>(P, H, y_zupt, zupt_sigma);
  } else {
    c.dx = update_block<N>(P, kV, y_zupt, zupt_sigma);
  }
  inject<NA, NG>(x, c.dx);
  const Vec3 y_zaru = b.gyro_mean_radps - x.bg;
  const double s_zaru = per_step * nz.zaru_sigma_radps;
  // Gate: a rest whose mean rate is not zero to within the bias and the
  // ZARU noise is a foot that turns while it looks still (a pivot, the
  // roll onto the toes): no zero-rate update there.
  const Mat3 S_zaru = P.template block<3, 3>(kG, kG) + s_zaru * s_zaru * Mat3::Identity();
  const bool zaru_consistent =
      !(nz.zaru_gate_chi2 > 0.0) || y_zaru.dot(S_zaru.ldlt().solve(y_zaru)) <= nz.zaru_gate_chi2;
  if (b.still_for_s >= nz.zaru_min_still_s && zaru_consistent && !b.candidate_stance) {
    const VecN<N> dx2 = update_block<N>(P, kG, y_zaru, s_zaru);
    inject<NA, NG>(x, dx2);
    c.dx += dx2;
    c.zaru = true;
  }
  // Level ground: once per still phase, at its first block, the height is
  // measured to be the first rest's (z = 0 in the nominal frame).
  if (nz.level_ground_sigma_m > 0.0 && b.first_of_still && b.after_motion) {
    const VecN<N> dx3 = update_scalar<N>(P, kP + 2, -x.p.z(), nz.level_ground_sigma_m);
    inject<NA, NG>(x, dx3);
    c.dx += dx3;
    c.level_ground = true;
  }
  return c;
}

}  // namespace kt::eskf
