#pragma once
// Reading back what `kicktrack analyze` wrote (for `validate`, `report`, tests).
//
// An analysis folder holds:
//   kicks.json      the contract: method, sample_rate_hz, samples, warnings, kicks[...]
//   trajectory.csv  t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps   (world frame, one row per sample)
//   attitude.csv    t_s,qw,qx,qy,qz                        (q_world_sensor, Hamilton)
//   signals.csv     t_s,ax_mps2,ay_mps2,az_mps2,gx_radps,gy_radps,gz_radps,stationary,saturated
//                   (the input in SI, sensor frame; stationary 0/1; saturated = axis bit mask,
//                    bits 0-2 accel x,y,z, bits 3-5 gyro x,y,z)
#include <filesystem>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/kick/plausibility.hpp"
#include "kicktrack/kick/session_info.hpp"

namespace kt::io {

struct AnalysisDir {
  std::filesystem::path dir;
  std::string method;
  std::string frame;  ///< "world" or "kick"
  double sample_rate_hz = 0.0;
  std::vector<Warning> warnings;
  std::vector<KickMetrics> kicks;                   ///< fields of kicks.json (indices recomputed from times)
  std::vector<KickPlausibility> plausibility;       ///< one per kick ("flags", "rest_tilt_change_deg")
  SessionInfo session;                              ///< "player", "foot", "session_date" (empty when absent or null)
  std::string source;                               ///< the recording analyzed ("source"; may be empty)
  double duration_s = 0.0;                          ///< of the recording ("duration_s"; 0 when absent)
  Trajectory trajectory;                            ///< q_world_sensor filled from attitude.csv when present
  ImuRecording signals;                             ///< from signals.csv when present (else empty)
  std::vector<std::uint8_t> stationary, saturated;  ///< from signals.csv when present
};

/// Reads an analysis folder; throws kt::InputError naming the file and line on bad content.
AnalysisDir read_analysis_dir(const std::filesystem::path& dir);

/// Parses kicks.json text (throws kt::InputError with `source` on bad content).
AnalysisDir parse_kicks_json(const std::string& text, const std::string& source);

/// Reads a trajectory.csv (or truth.csv: extra columns after the seven are ignored).
Trajectory read_trajectory_csv(const std::filesystem::path& file);

}  // namespace kt::io
