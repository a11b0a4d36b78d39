#pragma once
// Is the video of the IMU's kick? The checks on a validated kick that refuse
// (kt::InputError) or flag (a warning) a video of another kick, swapped views
// or an implausible clock offset (docs/validation.md, "Pairing checks").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/validate/validate_kick.hpp"

namespace kt::validate {

/// A number for a message: `digits` decimals, or 4 significant digits beyond
/// 1e9 (never a 300-digit number).
std::string num(double v, int digits = 3);

/// The kick's fast part: the time (s) between the half-peak crossings of |v|
/// before and after the peak speed (linear between the instants), over the
/// common instants in the kick (in_kick). Unset when the speed is still at
/// or above half the peak at the first or last of those instants (the video or
/// the kick cuts it) or fewer than 3 instants are in the kick.
std::optional<double> fast_part_s(const std::vector<double>& t_s, const std::vector<Vec3>& v_mps,
                                  const std::vector<std::uint8_t>& in_kick);

/// The side view looks across the kick: the video's kick direction lies along
/// its forward axis x (either way); beyond max_kick_axis_angle_deg the views
/// are swapped or mapped wrongly (an error).
void check_view_roles(const KickValidation& r, const ValidationSettings& s, const std::string& video_src,
                      const std::string& kick);

/// The clock offset, the peak speeds and the fast parts' durations must agree
/// (ValidationSettings): an error beyond the max_ limits, a warning beyond the
/// warn_ ones. Sets r.fast_part_imu_s and r.fast_part_video_s.
void check_pairing(KickValidation& r, const ValidationSettings& s, const std::string& video_src,
                   const std::string& kick);

}  // namespace kt::validate
