#pragma once
// The kinematic leg that carries the sensor: hip (translating), thigh, shank,
// foot; the sensor strapped to the instep.
//
// Frames: the world W has z up. The kick frame K is W turned by the heading ψ
// about z (x_K = the kick direction, y_K to the left). The leg chain is
//   R_W_leg  = Rz(ψ) Rz(ζ) Rx(φ)            hip yaw ζ, hip abduction φ (swing-plane tilt)
//   thigh    = L_t Ry(-α_t) (0,0,-1)         α_t thigh angle from the vertical, + = flexed forward
//   shank    = L_s Ry(-α_s) (0,0,-1)         α_s = α_t - β, β knee flexion
//   R_leg_foot = Ry(γ - α_s) Rx(ρ)           γ plantar flexion, ρ foot roll about its long axis
//   p_sensor = Rz(ψ) h_K + R_W_leg (thigh + shank + R_leg_foot r_foot)
//   R_W_sensor = R_W_leg R_leg_foot R_foot_sensor
// with h_K the hip position in K and r_foot the sensor's place on the instep
// in the foot frame (x heel->toe, z out of the dorsum), measured from the
// ankle joint. With every angle zero the leg stands upright and the foot is
// flat: the rest pose. Every angle and the hip position are C² functions of
// time (spline.hpp), evaluated as jets (jet.hpp), so velocity, acceleration
// and body rate are exact.
#include "kicktrack/sim/jet.hpp"
#include "kicktrack/sim/spline.hpp"
#include "kicktrack/sim/time_warp.hpp"

namespace kt::sim {

struct LegGeometry {
  double thigh_m = 0.44;                          ///< hip to knee
  double shank_m = 0.43;                          ///< knee to ankle
  double ankle_height_m = 0.08;                   ///< ankle joint above the ground when standing
  Vec3 sensor_in_foot_m = Vec3(0.07, 0.0, 0.05);  ///< instep point, from the ankle, foot frame
  Mat3 R_foot_sensor = Mat3::Identity();          ///< the mount
  double hip_height_m() const { return thigh_m + shank_m + ankle_height_m; }
};

/// One movement of the leg from rest to rest (a kick or a walking step), in
/// its own local time starting at 0. Angles in rad, hip offsets in m (frame K,
/// relative to the hip position at the segment's start).
struct LimbMotion {
  QuinticSpline thigh_rad, knee_rad, ankle_rad, abduction_rad, hip_yaw_rad, foot_roll_rad;
  QuinticSpline hip_x_m, hip_y_m, hip_z_m;
  ImpactWarp impact;
  double duration_s = 0.0;  ///< local end of the motion (warp lag included): at rest after it
};

/// Position and attitude jets of the sensor in the world.
struct SensorJet {
  VecJet p_world_m;
  MatJet R_world_sensor;
};

/// The sensor pose at local time t of `motion`, the hip at `hip_start_K` (frame K) when it starts.
SensorJet sensor_pose(const LegGeometry& leg, const LimbMotion& motion, double heading_rad, const Vec3& hip_start_K_m,
                      double t_local_s);

/// The rest pose (leg upright, foot flat) with the hip at `hip_K_m`.
SensorJet rest_pose(const LegGeometry& leg, double heading_rad, const Vec3& hip_K_m);

}  // namespace kt::sim
