#include "kicktrack/motion/smoothed/error_state.hpp"

namespace kt::eskf {

template <int NA, int NG>
void BlockTransitionT<NA, NG>::add_sample(const MatA& A, const MatG& G, const Vec3& f_world_mps2, double dt,
                                          const SampleNoise& noise) {
  if (!(dt > 0.0)) return;
  // Step blocks (first order in dt, with the dt^2 terms that couple into p):
  //   s_vth = dt S, s_va = -dt A, s_thg = -dt G, s_vg = -dt^2/2 S G,
  //   s_pth = dt^2/2 S, s_pa = -dt^2/2 A,  S = -[f_world]x.
  // Phi_new = Phi_step * Phi_old (rows of p first: they use the old v rows).
  const Mat3 S = -skew(f_world_mps2);
  const double h = 0.5 * dt * dt;
  const MatG S_thg = S * thg_;
  const MatG S_G = S * G;
  pth_ += dt * vth_ + h * S;
  pa_ += dt * va_ - h * A;
  pg_ += dt * vg_ + h * S_thg;
  vg_ += dt * S_thg - h * S_G;
  vth_ += dt * S;
  va_ -= dt * A;
  thg_ -= dt * G;
  T_ += dt;
  // Noise: Q_new = Phi_step Q_old Phi_step^T + Q_step, keeping the p-v coupling
  // (the theta -> v coupling of noise inside one block is second order).
  qpp_ += dt * (qpv_ + qpv_.transpose()) + dt * dt * qvv_ + (dt * dt / 3.0) * noise.accel_vel_var_m2ps2;
  qpv_ += dt * qvv_ + (0.5 * dt) * noise.accel_vel_var_m2ps2;
  qvv_ += noise.accel_vel_var_m2ps2;
  qthth_ += noise.gyro_att_var_rad2;
  qba_ += noise.accel_bias_var;
  qbg_ += noise.gyro_bias_var;
}

template <int NA, int NG>
typename BlockTransitionT<NA, NG>::MatN BlockTransitionT<NA, NG>::phi() const {
  MatN F = MatN::Identity();
  F.template block<3, 3>(kP, kV) = T_ * Mat3::Identity();
  F.template block<3, 3>(kP, kTh) = pth_;
  F.template block<3, NA>(kP, kBa) = pa_;
  F.template block<3, NG>(kP, kG) = pg_;
  F.template block<3, 3>(kV, kTh) = vth_;
  F.template block<3, NA>(kV, kBa) = va_;
  F.template block<3, NG>(kV, kG) = vg_;
  F.template block<3, NG>(kTh, kG) = thg_;
  return F;
}

template <int NA, int NG>
typename BlockTransitionT<NA, NG>::MatN BlockTransitionT<NA, NG>::q() const {
  MatN Q = MatN::Zero();
  Q.template block<3, 3>(kP, kP) = qpp_;
  Q.template block<3, 3>(kP, kV) = qpv_;
  Q.template block<3, 3>(kV, kP) = qpv_.transpose();
  Q.template block<3, 3>(kV, kV) = qvv_;
  Q.template block<3, 3>(kTh, kTh) = qthth_;
  Q.template block<3, 3>(kBa, kBa) = qba_ * Mat3::Identity();
  Q.template block<3, 3>(kG, kG) = qbg_ * Mat3::Identity();
  return Q;
}

template <int NA, int NG>
typename BlockTransitionT<NA, NG>::MatN BlockTransitionT<NA, NG>::propagate(const MatN& P, MatN& A) const {
  // A = Phi P, row blocks: only the rows of p, v and theta change. The 3 x k by
  // k x N products are written as lazy (coefficient-based) products: Eigen's
  // default for these sizes is its general GEMM with packing, which costs more
  // than the arithmetic at this size.
  A = P;
  A.template middleRows<3>(kP).noalias() += T_ * P.template middleRows<3>(kV);
  A.template middleRows<3>(kP).noalias() += pth_.lazyProduct(P.template middleRows<3>(kTh));
  A.template middleRows<3>(kP).noalias() += pa_.lazyProduct(P.template middleRows<NA>(kBa));
  A.template middleRows<3>(kP).noalias() += pg_.lazyProduct(P.template middleRows<NG>(kG));
  A.template middleRows<3>(kV).noalias() += vth_.lazyProduct(P.template middleRows<3>(kTh));
  A.template middleRows<3>(kV).noalias() += va_.lazyProduct(P.template middleRows<NA>(kBa));
  A.template middleRows<3>(kV).noalias() += vg_.lazyProduct(P.template middleRows<NG>(kG));
  A.template middleRows<3>(kTh).noalias() += thg_.lazyProduct(P.template middleRows<NG>(kG));
  // P- = A Phi^T + Q, column blocks: (A Phi^T)(:, c) = sum_d A(:, d) Phi(c, d)^T.
  MatN Pm = A;
  Pm.template middleCols<3>(kP).noalias() += T_ * A.template middleCols<3>(kV);
  Pm.template middleCols<3>(kP).noalias() += A.template middleCols<3>(kTh).lazyProduct(pth_.transpose());
  Pm.template middleCols<3>(kP).noalias() += A.template middleCols<NA>(kBa).lazyProduct(pa_.transpose());
  Pm.template middleCols<3>(kP).noalias() += A.template middleCols<NG>(kG).lazyProduct(pg_.transpose());
  Pm.template middleCols<3>(kV).noalias() += A.template middleCols<3>(kTh).lazyProduct(vth_.transpose());
  Pm.template middleCols<3>(kV).noalias() += A.template middleCols<NA>(kBa).lazyProduct(va_.transpose());
  Pm.template middleCols<3>(kV).noalias() += A.template middleCols<NG>(kG).lazyProduct(vg_.transpose());
  Pm.template middleCols<3>(kTh).noalias() += A.template middleCols<NG>(kG).lazyProduct(thg_.transpose());
  Pm.template block<3, 3>(kP, kP) += qpp_;
  Pm.template block<3, 3>(kP, kV) += qpv_;
  Pm.template block<3, 3>(kV, kP) += qpv_.transpose();
  Pm.template block<3, 3>(kV, kV) += qvv_;
  Pm.template block<3, 3>(kTh, kTh) += qthth_;
  Pm.template block<3, 3>(kBa, kBa).diagonal().array() += qba_;
  Pm.template block<3, 3>(kG, kG).diagonal().array() += qbg_;
  return Pm;
}

template class BlockTransitionT<kBiasOnly, kBiasOnly>;
template class BlockTransitionT<kBiasAndMatrix, kBiasOnly>;
template class BlockTransitionT<kBiasOnly, kBiasAndMatrix>;
template class BlockTransitionT<kBiasAndMatrix, kBiasAndMatrix>;

}  // namespace kt::eskf
