#include "kicktrack/motion/attitude/rotation_vector.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace kt {
namespace {

constexpr double kSeriesMaxA2 = kExpSeriesMaxAngleRad * kExpSeriesMaxAngleRad;
// The batch loops read the gyro as 3 and write quaternions as 4 packed doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Quat) == 4 * sizeof(double));

// c = cos(a/4) and s = sin(a/4)/a from a2 = a^2 <= kSeriesMaxA2, the Taylor
// series in y = (a/4)^2 up to y^7 (header comment), by Horner.
inline void quarter_angle_series(double a2, double& c, double& s) {
  const double y = a2 * (1.0 / 16.0);
  c = 1.0 +
      y * (-1.0 / 2.0 +
           y * (1.0 / 24.0 +
                y * (-1.0 / 720.0 + y * (1.0 / 40320.0 + y * (-1.0 / 3628800.0 +
                                                              y * (1.0 / 479001600.0 + y * (-1.0 / 87178291200.0)))))));
  s = 0.25 *
      (1.0 + y * (-1.0 / 6.0 +
                  y * (1.0 / 120.0 +
                       y * (-1.0 / 5040.0 +
                            y * (1.0 / 362880.0 +
                                 y * (-1.0 / 39916800.0 + y * (1.0 / 6227020800.0 + y * (-1.0 / 1307674368000.0))))))));
}

// Exp(phi/2) = [c, v] with v = s phi, and Exp(phi) = Exp(phi/2)^2 = [c^2 - |v|^2, 2 c v].
inline void exp_from_series(double px, double py, double pz, double a2, double& fw, double& fx, double& fy, double& fz,
                            double& hw, double& hx, double& hy, double& hz) {
  double c, s;
  quarter_angle_series(a2, c, s);
  hw = c;
  hx = s * px;
  hy = s * py;
  hz = s * pz;
  const double c2 = 2.0 * c;
  fw = c * c - s * s * a2;
  fx = c2 * hx;
  fy = c2 * hy;
  fz = c2 * hz;
}

inline void exp_full_half_into(const Vec3& phi, Quat& full, Quat& half) {
  const double a2 = phi.squaredNorm();
  if (a2 <= kSeriesMaxA2) {
    exp_from_series(phi.x(), phi.y(), phi.z(), a2, full.w(), full.x(), full.y(), full.z(), half.w(), half.x(), half.y(),
                    half.z());
  } else {  // more than 2 rad in one sample: beyond any gyro's range at >= 50 Hz
    full = quat_exp(phi);
    half = quat_exp(0.5 * phi);
  }
}

inline double coning_factor(AttitudeUpdate update) {
  return update == AttitudeUpdate::ConingCorrected ? 1.0 / 12.0 : 0.0;
}

// The per-block working arrays of integrate_rotation_vector (structure of
// arrays, so that the compiler vectorises the passes that do not depend on the
// attitude). 128 samples: 15 KB, in L1.
constexpr std::size_t kBlock = 128;
struct BlockScratch {
  alignas(64) double ax[kBlock + 1], ay[kBlock + 1], az[kBlock + 1];  // [0]: the interval before the block
  alignas(64) double bx[kBlock], by[kBlock], bz[kBlock];              // previous alpha, if a time stamp repeats
  alignas(64) double fw[kBlock], fx[kBlock], fy[kBlock], fz[kBlock];  // Exp(phi_k)
  alignas(64) double hw[kBlock], hx[kBlock], hy[kBlock], hz[kBlock];  // Exp(phi_k / 2)
};

// Exp(phi_k) and Exp(phi_k / 2) of the m samples k0 .. k0 + m - 1 into b.f*, b.h*;
// alpha_prev is the last interval's alpha before k0 on entry, the block's last on return.
void block_increments(const double* t, const double* gyro, const Vec3& bias, double coning, std::size_t m,
                      Vec3& alpha_prev, BlockScratch& b) {
  // alpha_k = (w_k - b_g) dt_k into ax[j + 1] ...; a repeated (or NaN) time step gives alpha = 0, so Exp = identity.
  double repeated = 0.0;
  b.ax[0] = alpha_prev.x();
  b.ay[0] = alpha_prev.y();
  b.az[0] = alpha_prev.z();
  for (std::size_t j = 0; j < m; ++j) {
    const double dt = t[j] - t[j - 1];
    const double h = dt > 0.0 ? dt : 0.0;
    b.ax[j + 1] = (gyro[3 * j] - bias.x()) * h;
    b.ay[j + 1] = (gyro[3 * j + 1] - bias.y()) * h;
    b.az[j + 1] = (gyro[3 * j + 2] - bias.z()) * h;
    repeated += dt > 0.0 ? 0.0 : 1.0;
  }
  // The coning term uses the previous interval's alpha: ax[j], unless a
  // repeated time stamp came between (then the last real interval's, as attitude_step).
  const double *px = b.ax, *py = b.ay, *pz = b.az;
  if (repeated > 0.0) {
    for (std::size_t j = 0; j < m; ++j) {
      b.bx[j] = alpha_prev.x();
      b.by[j] = alpha_prev.y();
      b.bz[j] = alpha_prev.z();
      if (t[j] - t[j - 1] > 0.0) alpha_prev = Vec3(b.ax[j + 1], b.ay[j + 1], b.az[j + 1]);
    }
    px = b.bx;
    py = b.by;
    pz = b.bz;
  } else {
    alpha_prev = Vec3(b.ax[m], b.ay[m], b.az[m]);
  }
  // phi_k = alpha_k + c alpha_{k-1} x alpha_k, then the series (vectorised: no branch).
  const double *ax = b.ax + 1, *ay = b.ay + 1, *az = b.az + 1;
  double beyond = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const double phx = ax[j] + coning * (py[j] * az[j] - pz[j] * ay[j]);
    const double phy = ay[j] + coning * (pz[j] * ax[j] - px[j] * az[j]);
    const double phz = az[j] + coning * (px[j] * ay[j] - py[j] * ax[j]);
    const double a2 = phx * phx + phy * phy + phz * phz;
    beyond += a2 > kSeriesMaxA2 ? 1.0 : 0.0;
    exp_from_series(phx, phy, phz, a2, b.fw[j], b.fx[j], b.fy[j], b.fz[j], b.hw[j], b.hx[j], b.hy[j], b.hz[j]);
  }
  if (beyond > 0.0) {  // the exact path for the samples over 2 rad
    for (std::size_t j = 0; j < m; ++j) {
      const Vec3 a(ax[j], ay[j], az[j]);
      const Vec3 phi = a + coning * Vec3(px[j], py[j], pz[j]).cross(a);
      if (!(phi.squaredNorm() > kSeriesMaxA2)) continue;
      const Quat e = quat_exp(phi), h = quat_exp(0.5 * phi);
      b.fw[j] = e.w(), b.fx[j] = e.x(), b.fy[j] = e.y(), b.fz[j] = e.z();
      b.hw[j] = h.w(), b.hx[j] = h.x(), b.hy[j] = h.y(), b.hz[j] = h.z();
    }
  }
}

// The rotation-vector updates of integrate_attitude, block by block: first all
// increments (block_increments), then the chain p_k = p_{k-1} (x) Exp(phi_k),
// the only loop-carried dependency. Off the chain, each output is
// q_k = p_k (3 - |p_k|^2) / 2 and q_mid_k = q_{k-1} (x) Exp(phi_k / 2). The
// chain itself is not normalised inside a block (the product is bilinear, so
// the norm does not change the direction); it restarts from the corrected
// q_k at each block's end, so |p_k|^2 - 1 stays below 128 steps' rounding
// (< 1e-13) and the correction's residual 3/4 (|p|^2 - 1)^2 is far below rounding.
// Samples 0 .. m-1 of a span: t and gyro point at the span's first sample (t[-1]
// is the sample before it), q_last is the attitude at t[-1]; writes q_out[j],
// h_out[j] (Eigen's x, y, z, w order) and returns the attitude at the last sample.
Quat integrate_rotation_vector_span(const double* t, const Vec3* gyro, std::size_t n_span, const Vec3& bias,
                                    double coning, Quat q_last, Vec3& alpha_prev, Quat* q_span, Quat* h_span) {
  BlockScratch b;
  q_last.normalize();
  for (std::size_t k0 = 0; k0 < n_span; k0 += kBlock) {
    const std::size_t m = std::min(n_span - k0, kBlock);
    block_increments(t + k0, gyro[k0].data(), bias, coning, m, alpha_prev, b);
    // In scalars: Eigen's packet operations on a Quat that was just written as
    // scalars stall on store forwarding here.
    double pw = q_last.w(), px = q_last.x(), py = q_last.y(), pz = q_last.z();  // p_{k-1}
    double qw = pw, qx = px, qy = py, qz = pz;                                  // q_{k-1}
    double* q_out = q_span[k0].coeffs().data();                                 // x, y, z, w
    double* h_out = h_span[k0].coeffs().data();
    for (std::size_t j = 0; j < m; ++j) {
      const double ew = b.fw[j], ex = b.fx[j], ey = b.fy[j], ez = b.fz[j];
      // p_k = p_{k-1} (x) Exp(phi_k), each sum as a balanced tree (3 additions deep, not 4)
      const double nw = (pw * ew - px * ex) - (py * ey + pz * ez);
      const double nx = (pw * ex + px * ew) + (py * ez - pz * ey);
      const double ny = (pw * ey + py * ew) + (pz * ex - px * ez);
      const double nz = (pw * ez + pz * ew) + (px * ey - py * ex);
      pw = nw, px = nx, py = ny, pz = nz;
      const double hw = b.hw[j], hx = b.hx[j], hy = b.hy[j], hz = b.hz[j];
      h_out[4 * j + 3] = (qw * hw - qx * hx) - (qy * hy + qz * hz);  // q_mid_k = q_{k-1} (x) Exp(phi_k / 2)
      h_out[4 * j + 0] = (qw * hx + qx * hw) + (qy * hz - qz * hy);
      h_out[4 * j + 1] = (qw * hy + qy * hw) + (qz * hx - qx * hz);
      h_out[4 * j + 2] = (qw * hz + qz * hw) + (qx * hy - qy * hx);
      const double f = 1.5 - 0.5 * ((pw * pw + px * px) + (py * py + pz * pz));  // q_k = p_k (3 - |p_k|^2) / 2
      qw = f * pw, qx = f * px, qy = f * py, qz = f * pz;
      q_out[4 * j + 0] = qx;
      q_out[4 * j + 1] = qy;
      q_out[4 * j + 2] = qz;
      q_out[4 * j + 3] = qw;
    }
    q_last = Quat(qw, qx, qy, qz);
  }
  return q_last;
}

// The rotation-vector updates of integrate_attitude, block by block: first all
// increments (block_increments), then the chain p_k = p_{k-1} (x) Exp(phi_k),
// the only loop-carried dependency. Off the chain, each output is
// q_k = p_k (3 - |p_k|^2) / 2 and q_mid_k = q_{k-1} (x) Exp(phi_k / 2). The
// chain itself is not normalised inside a block (the product is bilinear, so
// the norm does not change the direction); it restarts from the corrected
// q_k at each block's end, so |p_k|^2 - 1 stays below 128 steps' rounding
// (< 1e-13) and the correction's residual 3/4 (|p|^2 - 1)^2 is far below rounding.
void integrate_rotation_vector(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps, const Vec3& bias,
                               AttitudeUpdate update, AttitudeTrack& out) {
  Vec3 alpha_prev = Vec3::Zero();
  integrate_rotation_vector_span(t_s.data() + 1, gyro_radps.data() + 1, t_s.size() - 1, bias, coning_factor(update),
                                 out.q_world_sensor[0], alpha_prev, out.q_world_sensor.data() + 1,
                                 out.q_mid.data() + 1);
}

}  // namespace

ExpFullHalf exp_full_and_half(const Vec3& phi_rad) {
  ExpFullHalf e;
  exp_full_half_into(phi_rad, e.full, e.half);
  return e;
}

AttitudeStep attitude_step(const Quat& q_prev, const Vec3& gyro_unbiased_radps, double dt_s, const Vec3& alpha_prev,
                           AttitudeUpdate update) {
  AttitudeStep s;
  if (!(dt_s > 0.0)) {  // repeated time stamp: no interval, no rotation
    s.q_end = q_prev;
    s.q_mid = q_prev;
    s.alpha = alpha_prev;
    return s;
  }
  s.alpha = gyro_unbiased_radps * dt_s;
  switch (update) {
    case AttitudeUpdate::FirstOrder: {
      Quat dq(0.0, 0.5 * s.alpha.x(), 0.5 * s.alpha.y(), 0.5 * s.alpha.z());
      Quat q = q_prev * dq;
      q.coeffs() += q_prev.coeffs();
      s.q_end = q.normalized();
      Quat dqh(0.0, 0.25 * s.alpha.x(), 0.25 * s.alpha.y(), 0.25 * s.alpha.z());
      Quat qh = q_prev * dqh;
      qh.coeffs() += q_prev.coeffs();
      s.q_mid = qh.normalized();
      return s;
    }
    case AttitudeUpdate::RotationVector:
    case AttitudeUpdate::ConingCorrected: {
      const Vec3 phi = s.alpha + coning_factor(update) * alpha_prev.cross(s.alpha);
      Quat full, half;
      exp_full_half_into(phi, full, half);
      s.q_end = (q_prev * full).normalized();
      s.q_mid = q_prev * half;
      return s;
    }
  }
  assert(false && "unknown AttitudeUpdate");
  return s;
}

Quat integrate_attitude_span(const double* t_s, const Vec3* gyro_unbiased_radps, std::size_t m, const Quat& q0,
                             Vec3& alpha_prev, Quat* q_end, Quat* q_mid, AttitudeUpdate update) {
  assert(update != AttitudeUpdate::FirstOrder);
  if (m == 0) return q0;
  return integrate_rotation_vector_span(t_s + 1, gyro_unbiased_radps, m, Vec3::Zero(), coning_factor(update), q0,
                                        alpha_prev, q_end, q_mid);
}

AttitudeTrack integrate_attitude(const std::vector<double>& t_s, const std::vector<Vec3>& gyro_radps,
                                 const Vec3& gyro_bias_radps, const Quat& q0, AttitudeUpdate update) {
  assert(t_s.size() == gyro_radps.size());
  AttitudeTrack out;
  const std::size_t n = t_s.size();
  out.q_world_sensor.resize(n);
  out.q_mid.resize(n);
  if (n == 0) return out;
  out.q_world_sensor[0] = q0;
  out.q_mid[0] = q0;
  if (update != AttitudeUpdate::FirstOrder) {
    integrate_rotation_vector(t_s, gyro_radps, gyro_bias_radps, update, out);
    return out;
  }
  Vec3 alpha_prev = Vec3::Zero();
  for (std::size_t k = 1; k < n; ++k) {
    const AttitudeStep s = attitude_step(out.q_world_sensor[k - 1], gyro_radps[k] - gyro_bias_radps,
                                         t_s[k] - t_s[k - 1], alpha_prev, update);
    out.q_world_sensor[k] = s.q_end;
    out.q_mid[k] = s.q_mid;
    alpha_prev = s.alpha;
  }
  return out;
}

}  // namespace kt
