#pragma once
// Outputs at the input's time stamps, referring to the true instants.
//
// A sensor's sample k describes the motion around t_k - d (d = the output
// filter's group delay, ImuRecording::sensor_delay_s): the instant t_k - d
// (SampleTiming::Instant) or the interval ending there (IntervalEnd, centre
// half a sample earlier). The methods integrate the samples in their own
// time (state x_j at the instant sample j describes), and then every output
// row k is moved to the true instant t_k: the state at t_k + advance_s of the
// integration's time axis. For the smoothed method advance_s = d (its
// integration already puts the state at each interval end or, for Instant
// samples, at the time stamps, output_frame.hpp); for the paper method, whose
// trapezoidal integration takes each sample as an instant, advance_s = d + dt/2
// for interval-end samples.
//
// Between two states the acceleration is taken constant (the integrators'
// model): with h = t_{j+1} - t_j and a = (tau - t_j) / h,
//   v(tau) = (1 - a) v_j + a v_{j+1},
//   p(tau) = cubic Hermite of (p_j, v_j, p_{j+1}, v_{j+1}) at a (exact for constant acceleration),
//   q(tau) = slerp(q_j, q_{j+1}, a),  sigmas linear in a.
// Past the last sample the last state is carried on at its velocity.
#include <vector>

#include "kicktrack/core/types.hpp"

namespace kt {

/// Replaces row k of the trajectory (and of the optional per-sample sigmas, when
/// of the trajectory's size) by its state at t_k + advance_s. advance_s >= 0; 0 leaves it unchanged.
void advance_trajectory(Trajectory& trajectory, double advance_s, std::vector<double>* speed_sigma_mps = nullptr,
                        std::vector<Vec3>* p_sigma_m = nullptr);

}  // namespace kt
