#pragma once
// What the report reads from a `kicktrack validate` output folder:
//   validation.json   the contract of docs/validation.md (time_offset_s, position_rmse_m, ...,
//                     bland_altman: {x|y|z: {bias_m, loa_lower_m, loa_upper_m, outside_pct}});
//                     optionally "kicks": [ {same fields per kick}, ... ] and "summary"
//                     {the set's numbers} for a batch.
//   the aligned-samples CSV (first of aligned_samples.csv, aligned.csv; for a batch
//   every aligned_<N>.csv, N from 1 in the order of "kicks", each tagged with that
//   entry's kick; else any other *.csv in the folder whose header holds position columns): a time column t_s (or
//   t_imu_s) and, per source (imu, video) and axis, a position column. A column
//   belongs to a source when one of its '_'-separated tokens is "imu" or "video"
//   (or "cam", "camera", "tracker", "ref"), and to an axis by the token x, y or z
//   (position) or vx, vy, vz (velocity): imu_x_m, video_vx_mps, x_video_m all match.
// Everything is optional except validation.json: a field that is absent is
// simply not drawn or tabulated.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kicktrack/core/rotation.hpp"

namespace kt::report {

struct BlandAltmanAxis {
  double bias_m = 0.0;
  double loa_lower_m = 0.0;
  double loa_upper_m = 0.0;
  std::optional<double> outside_pct;
};

/// The numbers of validation.json for the whole set or one kick.
struct ValidationMetrics {
  /// Every numeric field at this level (e.g. "position_rmse_m" -> 0.07).
  std::map<std::string, double> numbers;
  std::array<std::optional<BlandAltmanAxis>, 3> bland_altman;  ///< x, y, z
  std::vector<std::string> warnings;                           ///< the "warnings" messages at this level
  std::optional<double> number(const std::string& key) const;
};

struct AlignedSamples {
  std::string source;       ///< the CSV file
  std::vector<double> t_s;  ///< IMU clock
  std::vector<Vec3> p_imu_m, p_video_m;
  std::vector<Vec3> v_imu_mps, v_video_mps;  ///< empty when the CSV has no velocity columns
  std::vector<int> kick;                     ///< kick index per row when the CSV has a "kick" column, else empty
  /// The video positions in the analysis frame, for the trajectory overlays
  /// (overlay_frame.hpp: prepare_overlay); empty = use p_video_m as it is.
  std::vector<Vec3> p_video_overlay_m;
  std::size_t size() const { return t_s.size(); }
  const std::vector<Vec3>& video_overlay() const { return p_video_overlay_m.empty() ? p_video_m : p_video_overlay_m; }
};

struct ValidationData {
  std::filesystem::path dir;
  ValidationMetrics overall;
  std::vector<ValidationMetrics> per_kick;  ///< from "kicks": [...] when present, in the file's order
  /// The analysis kick (0-based) each per_kick entry is about: its "kick" field (from 1),
  /// else "kick_index" (from 0), else its position.
  std::vector<std::size_t> per_kick_index;
  /// The entry of per_kick about analysis kick k (0-based), or null.
  const ValidationMetrics* for_kick(std::size_t k) const;
  AlignedSamples samples;          ///< empty when no CSV was found
  std::vector<std::string> notes;  ///< what was missing (shown in the report)
};

/// Reads a validate output folder; throws kt::InputError when validation.json
/// is missing or malformed, or when a CSV it picks has bad numbers (file, line).
ValidationData read_validation_dir(const std::filesystem::path& dir);

/// Parses validation.json text (throws kt::InputError naming `source`).
ValidationData parse_validation_json(const std::string& text, const std::string& source);

/// Reads an aligned-samples CSV (header matched as described above).
AlignedSamples read_aligned_samples_csv(const std::filesystem::path& file);

/// Bland-Altman statistics of one axis computed from samples (difference =
/// IMU - video, LoA = bias +- 1.96 SD; Bland & Altman 1986). For when the
/// JSON lacks them.
BlandAltmanAxis bland_altman(const std::vector<double>& imu, const std::vector<double>& video);

}  // namespace kt::report
