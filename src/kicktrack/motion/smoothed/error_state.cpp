#include "kicktrack/motion/smoothed/error_state.hpp"

namespace kt::eskf {

void BlockTransition::add_sample(const Mat3& R, const Mat3& A, const Vec3& f_world_mps2, double dt, const SampleNoise& noise) {
  if (!(dt > 0.0)) return;
  // Step blocks (first order in dt, with the dt^2 terms that couple into p).
  const Mat3 S = -skew(f_world_mps2);
  const Mat3 s_vth = dt * S, s_va = -dt * A, s_thg = -dt * R;
  const Mat3 s_vg = -0.5 * dt * dt * S * R;
  const Mat3 s_pth = 0.5 * dt * dt * S, s_pa = -0.5 * dt * dt * A;
  // Phi_new = Phi_step * Phi_old (rows of p first: they use the old v rows).
  pth_ += dt * vth_ + s_pth;
  pa_ += dt * va_ + s_pa;
  pg_ += dt * vg_ + s_pth * thg_;
  vg_ += s_vth * thg_ + s_vg;
  vth_ += s_vth;
  va_ += s_va;
  thg_ += s_thg;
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

Mat15 BlockTransition::phi() const {
  Mat15 F = Mat15::Identity();
  F.block<3, 3>(kP, kV) = T_ * Mat3::Identity();
  F.block<3, 3>(kP, kTh) = pth_;
  F.block<3, 3>(kP, kBa) = pa_;
  F.block<3, 3>(kP, kBg) = pg_;
  F.block<3, 3>(kV, kTh) = vth_;
  F.block<3, 3>(kV, kBa) = va_;
  F.block<3, 3>(kV, kBg) = vg_;
  F.block<3, 3>(kTh, kBg) = thg_;
  return F;
}

Mat15 BlockTransition::q() const {
  Mat15 Q = Mat15::Zero();
  Q.block<3, 3>(kP, kP) = qpp_;
  Q.block<3, 3>(kP, kV) = qpv_;
  Q.block<3, 3>(kV, kP) = qpv_.transpose();
  Q.block<3, 3>(kV, kV) = qvv_;
  Q.block<3, 3>(kTh, kTh) = qthth_;
  Q.block<3, 3>(kBa, kBa) = qba_ * Mat3::Identity();
  Q.block<3, 3>(kBg, kBg) = qbg_ * Mat3::Identity();
  return Q;
}

Mat15 BlockTransition::propagate(const Mat15& P, Mat15& A) const {
  // A = Phi P, row blocks: only the rows of p, v and theta change. The 3x3 by
  // 3x15 products are written as lazy (coefficient-based) products: Eigen's
  // default for these sizes is its general GEMM with packing, which costs more
  // than the arithmetic at this size.
  A = P;
  A.middleRows<3>(kP).noalias() += T_ * P.middleRows<3>(kV);
  A.middleRows<3>(kP).noalias() += pth_.lazyProduct(P.middleRows<3>(kTh));
  A.middleRows<3>(kP).noalias() += pa_.lazyProduct(P.middleRows<3>(kBa));
  A.middleRows<3>(kP).noalias() += pg_.lazyProduct(P.middleRows<3>(kBg));
  A.middleRows<3>(kV).noalias() += vth_.lazyProduct(P.middleRows<3>(kTh));
  A.middleRows<3>(kV).noalias() += va_.lazyProduct(P.middleRows<3>(kBa));
  A.middleRows<3>(kV).noalias() += vg_.lazyProduct(P.middleRows<3>(kBg));
  A.middleRows<3>(kTh).noalias() += thg_.lazyProduct(P.middleRows<3>(kBg));
  // P- = A Phi^T + Q, column blocks: (A Phi^T)(:, c) = sum_d A(:, d) Phi(c, d)^T.
  Mat15 Pm = A;
  Pm.middleCols<3>(kP).noalias() += T_ * A.middleCols<3>(kV);
  Pm.middleCols<3>(kP).noalias() += A.middleCols<3>(kTh).lazyProduct(pth_.transpose());
  Pm.middleCols<3>(kP).noalias() += A.middleCols<3>(kBa).lazyProduct(pa_.transpose());
  Pm.middleCols<3>(kP).noalias() += A.middleCols<3>(kBg).lazyProduct(pg_.transpose());
  Pm.middleCols<3>(kV).noalias() += A.middleCols<3>(kTh).lazyProduct(vth_.transpose());
  Pm.middleCols<3>(kV).noalias() += A.middleCols<3>(kBa).lazyProduct(va_.transpose());
  Pm.middleCols<3>(kV).noalias() += A.middleCols<3>(kBg).lazyProduct(vg_.transpose());
  Pm.middleCols<3>(kTh).noalias() += A.middleCols<3>(kBg).lazyProduct(thg_.transpose());
  Pm.block<3, 3>(kP, kP) += qpp_;
  Pm.block<3, 3>(kP, kV) += qpv_;
  Pm.block<3, 3>(kV, kP) += qpv_.transpose();
  Pm.block<3, 3>(kV, kV) += qvv_;
  Pm.block<3, 3>(kTh, kTh) += qthth_;
  Pm.block<3, 3>(kBa, kBa).diagonal().array() += qba_;
  Pm.block<3, 3>(kBg, kBg).diagonal().array() += qbg_;
  return Pm;
}

}  // namespace kt::eskf
