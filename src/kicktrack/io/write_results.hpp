#pragma once
// The output contract of `kicktrack analyze` (README "Output files").
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/kick/plausibility.hpp"
#include "kicktrack/kick/session_info.hpp"

namespace kt::io {

/// Everything `analyze` writes about one recording.
struct AnalysisResult {
  std::string method;
  double sample_rate_hz = 0.0;
  std::string frame = "world";  ///< "world" or "kick"
  const ImuRecording* recording = nullptr;
  const Reconstruction* reconstruction = nullptr;
  std::vector<KickMetrics> kicks;
  std::vector<KickPlausibility> plausibility;  ///< one per kick, or empty (no flags)
  SessionInfo session;                         ///< player, foot, session date (may be empty)
  std::vector<Warning> warnings;               ///< all warnings (reader, method, kick detection, plausibility)
  /// Also write attitude.csv (q_world_sensor per sample, when the method gives one;
  /// `analyze --attitude`, implied by --report). Not a contract file: 52 B/sample.
  bool write_attitude = false;
  /// Also write signals.csv (the input in SI units with the stationary and saturated
  /// flags; `analyze --signals`, implied by --report). Needs `recording`.
  bool write_signals = false;
};

/// kicks.json as a JSON text (the contract: method, sample_rate_hz, samples, warnings, kicks).
std::string kicks_json(const AnalysisResult& result);

/// One kick of kicks.json (its "kicks" entry, the same fields) as a one-line JSON
/// object; `number` is the kick's number from 1, `plausibility` may be null.
std::string kick_json_text(const KickMetrics& kick, std::size_t number, const KickPlausibility* plausibility);

/// kicks.csv as text: one row per kick, units in the headers (io/write_kicks_csv.cpp).
std::string kicks_csv(const AnalysisResult& result);

/// Writes kicks.json, kicks.csv and trajectory.csv (the contract files), and, when asked,
/// attitude.csv (result.write_attitude, when the method gives an attitude) and
/// signals.csv (result.write_signals) into `dir` atomically: everything goes to a
/// temporary sibling folder first and is moved into place only when all files are complete.
/// `before_commit`, when given, runs with the staging folder once every file is
/// written there (e.g. to render the report from it into staging/report), so
/// that it is all or nothing together with the analysis.
void write_analysis(const AnalysisResult& result, const std::filesystem::path& dir,
                    const std::function<void(const std::filesystem::path& staging)>& before_commit = {});

/// trajectory.csv text: header exactly "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps".
void write_trajectory_csv(const Trajectory& traj, const std::filesystem::path& file);

}  // namespace kt::io
