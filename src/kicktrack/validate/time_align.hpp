#pragma once
// Finding the offset between two clocks from two recordings of one motion.
//
// Cross-correlation (used between the IMU and the video on speed profiles,
// and between the two views on the height both see): for a trial offset tau,
//     r(tau) = Pearson correlation of  a(t_i)  and  b(t_i + tau)
// over the reference samples t_i of `a` whose shifted time lies inside b's
// span (b linearly interpolated). The offset is the tau maximising r:
//   1. a grid search over [tau_min, tau_max] with step h (at most half a frame);
//      a range of more than 400 steps is searched at 4 h first, then at h
//      around the 3 best coarse local maxima (r is smooth on that scale for
//      motions lasting tens of frames),
//   2. golden-section search of the continuous r(tau) on [tau* - h, tau* + h]
//      down to 1e-6 s, which gives the sub-frame offset (r is smooth near its
//      peak because b is interpolated; the golden section needs no derivative).
// Pearson correlation (not the raw product) is used so that a scale error of
// either system (IMU speed drift, video calibration) does not move the peak.
// Sign: b(t + tau) ~ a(t), i.e. tau = (time on b's clock) - (time on a's clock).
//
// Start of motion (Yu et al. 2022, sec. 3.2: "the two trajectories are aligned
// from the beginning of the motion"): the first time each speed profile
// reaches a threshold, linearly interpolated between samples.
#include <cstddef>
#include <optional>
#include <vector>

namespace kt::validate {

struct OffsetSearch {
  double tau_min_s = 0.0;
  double tau_max_s = 0.0;
  double step_s = 0.001;         ///< coarse grid step
  std::size_t min_overlap = 10;  ///< fewest reference samples inside b's span for a trial tau
};

struct OffsetEstimate {
  double offset_s = 0.0;     ///< tau: b's clock minus a's clock
  double correlation = 0.0;  ///< r at the offset
  std::size_t overlap = 0;   ///< reference samples used at the offset
};

/// Pearson correlation of a(t_i) and b(t_i + tau); nullopt when fewer than
/// `min_overlap` samples overlap or either side is constant.
std::optional<double> shifted_correlation(const std::vector<double>& ta, const std::vector<double>& a,
                                          const std::vector<double>& tb, const std::vector<double>& b, double tau_s,
                                          std::size_t min_overlap, std::size_t* overlap = nullptr);

/// The offset maximising shifted_correlation (grid + golden section). nullopt
/// when no trial offset in the range has enough overlap.
std::optional<OffsetEstimate> estimate_offset(const std::vector<double>& ta, const std::vector<double>& a,
                                              const std::vector<double>& tb, const std::vector<double>& b,
                                              const OffsetSearch& search);

/// First time at or after from_s where y reaches threshold (linear
/// interpolation between samples); nullopt if it never does.
std::optional<double> first_crossing(const std::vector<double>& t_s, const std::vector<double>& y, double threshold,
                                     double from_s);

}  // namespace kt::validate
