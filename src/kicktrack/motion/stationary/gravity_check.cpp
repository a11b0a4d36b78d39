#include "kicktrack/motion/stationary/gravity_check.hpp"

#include <cmath>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/motion/attitude/rotation_vector.hpp"
#include "kicktrack/motion/stationary/shoe_detector.hpp"

namespace kt {

void GravityCheckSettings::validate() const {
  constexpr std::string_view what = "gravity check";
  require_non_negative(gyro_relative_sigma, what, "gyro_relative_sigma");
  require_non_negative(gyro_bias_sigma_radps, what, "gyro_bias_sigma_radps");
  require_non_negative(tilt_sigma0_rad, what, "tilt_sigma0_rad");
  require_non_negative(reacquire_min_still_s, what, "reacquire_min_still_s");
}

namespace {

/// Rotates q_world_sensor by the smallest world rotation that takes the
/// measured up direction R f/|f| to e_z, scaled by `gain` (roll/pitch re-levelled, yaw kept).
Quat relevel(const Quat& q, const Vec3& f_sensor_mean, double gain) {
  const Vec3 up = (q * f_sensor_mean).normalized();
  const Eigen::AngleAxisd full(Quat::FromTwoVectors(up, Vec3::UnitZ()));
  return (Quat(Eigen::AngleAxisd(gain * full.angle(), full.axis())) * q).normalized();
}

}  // namespace

GravityCheckResult gravity_check(const ImuRecording& rec, const std::vector<std::uint8_t>& candidates, const Quat& q0,
                                 const Vec3& gyro_bias_radps, double gravity_mps2, double accel_sigma_mps2,
                                 double stance_accel_sigma_mps2, double false_alarm_z,
                                 const GravityCheckSettings& settings) {
  settings.validate();
  const std::size_t n = rec.size();
  GravityCheckResult out;
  out.stationary = candidates;
  if (n == 0) return out;
  const double gate = chi_square_quantile(3.0, false_alarm_z);
  const Vec3 g_world(0.0, 0.0, gravity_mps2);
  Quat q = q0;
  Vec3 bias_radps = gyro_bias_radps;  // re-measured when the attitude is re-acquired
  Vec3 alpha_prev = Vec3::Zero();
  double turned_rad = 0.0, elapsed_s = 0.0;                                // since the last accepted still phase
  double tilt_var0 = settings.tilt_sigma0_rad * settings.tilt_sigma0_rad;  // tilt variance right after it
  std::size_t k = 0;
  while (k < n) {
    if (!candidates[k]) {  // motion: integrate
      if (k > 0) {
        const double dt = rec.t_s[k] - rec.t_s[k - 1];
        if (dt > 0.0) {
          const Vec3 w = rec.gyro_radps[k] - bias_radps;
          const AttitudeStep st = attitude_step(q, w, dt, alpha_prev, AttitudeUpdate::ConingCorrected);
          q = st.q_end;
          alpha_prev = st.alpha;
          turned_rad += w.norm() * dt;
          elapsed_s += dt;
        }
      }
      ++k;
      continue;
    }
    // Candidate run [k, e): world-frame mean acceleration, integrating through it.
    std::size_t e = k;
    Vec3 a_sum = Vec3::Zero(), f_sum = Vec3::Zero(), w_sum = Vec3::Zero();
    Quat qr = q;
    Vec3 alpha_r = alpha_prev;
    double turned_r = 0.0;
    while (e < n && candidates[e] == candidates[k]) {
      Quat q_mid = qr;
      if (e > 0) {
        const double dt = rec.t_s[e] - rec.t_s[e - 1];
        if (dt > 0.0) {
          const AttitudeStep st =
              attitude_step(qr, rec.gyro_radps[e] - bias_radps, dt, alpha_r, AttitudeUpdate::ConingCorrected);
          q_mid = st.q_mid;
          qr = st.q_end;
          turned_r += (rec.gyro_radps[e] - bias_radps).norm() * dt;
          alpha_r = st.alpha;
        }
      }
      a_sum += q_mid * rec.accel_mps2[e] - g_world;
      f_sum += rec.accel_mps2[e];
      w_sum += rec.gyro_radps[e];
      ++e;
    }
    const double m = static_cast<double>(e - k);
    const Vec3 a_mean = a_sum / m;
    const double s_th2 = tilt_var0 + std::pow(settings.gyro_relative_sigma * turned_rad, 2) +
                         std::pow(settings.gyro_bias_sigma_radps * elapsed_s, 2);
    const double sigma_a = candidates[k] == kCandidateStance ? stance_accel_sigma_mps2 : accel_sigma_mps2;
    const double g2 = gravity_mps2 * gravity_mps2, sa2 = sigma_a * sigma_a;
    const double var = sa2 + g2 * s_th2;
    if (a_mean.squaredNorm() / var < gate) {
      // Still: the attitude at the end of the run, re-levelled on its mean specific force.
      // Level measured by the run's mean specific force, 1-sigma ~ sigma_a / g
      // (the residual motion of a planted foot is correlated over the run);
      // fused with the propagated tilt (variance s_th2) by the scalar gain K.
      const double r = sa2 / g2 + settings.tilt_sigma0_rad * settings.tilt_sigma0_rad;
      const double gain = s_th2 / (s_th2 + r);
      q = relevel(qr, f_sum / m, gain);
      tilt_var0 = s_th2 * r / (s_th2 + r);
      turned_rad = elapsed_s = 0.0;
    } else if (settings.reacquire_min_still_s > 0.0 && candidates[k] == kStill &&
               rec.t_s[e - 1] - rec.t_s[k] >= settings.reacquire_min_still_s) {
      // The attitude was lost (see the header): this run's rate is the bias, its specific force the level.
      if (out.reacquired_runs++ == 0) out.first_reacquired_t_s = rec.t_s[k];
      bias_radps = w_sum / m;
      q = relevel(qr, f_sum / m, 1.0);
      tilt_var0 = sa2 / g2 + settings.tilt_sigma0_rad * settings.tilt_sigma0_rad;
      turned_rad = elapsed_s = 0.0;
    } else {
      for (std::size_t i = k; i < e; ++i) out.stationary[i] = 0;
      ++out.rejected_runs;
      q = qr;
      turned_rad += turned_r;
      elapsed_s += rec.t_s[e - 1] - rec.t_s[k];
    }
    alpha_prev = alpha_r;
    k = e;
  }
  return out;
}

}  // namespace kt
