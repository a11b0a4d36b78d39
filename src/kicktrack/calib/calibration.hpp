#pragma once
// Sensor calibration from a recording of still poses (docs/calibration.md).
//
//   calibrate():  detect still poses -> reject unusable poses (saturated, not
//   gravity-only, moving, rotating) -> check the sphere coverage -> fit the
//   accelerometer model (accel_fit.hpp) with leave-one-out residual-outlier
//   rejection ->
//   gyroscope bias = mean gyro over the used poses -> gyroscope matrix M_g
//   (scale, misalignment, alignment to the accelerometer) from the turns
//   between the poses (gyro_fit.hpp).
//
// Applying it (apply_calibration):
//     a_c = T K (a - b_a)            (accel_fit.hpp, eq. (1))
//     w_c = M_g (w - b_g)            (gyro_fit.hpp; M_g = I with --gyro-model bias)
//
// Mathematical details, thresholds and the reading of the paper's sphere
// model: docs/calibration.md.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "kicktrack/calib/accel_fit.hpp"
#include "kicktrack/calib/coverage.hpp"
#include "kicktrack/calib/gyro_fit.hpp"
#include "kicktrack/calib/still_poses.hpp"
#include "kicktrack/core/types.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::calib {

enum class AccelModelKind { Paper, Full };
std::string to_string(AccelModelKind k);                    ///< "paper", "full"
AccelModelKind parse_accel_model(const std::string& name);  ///< throws kt::InputError

/// Bias: only the gyroscope bias. Full: also M_g from the turns between poses.
enum class GyroModelKind { Bias, Full };
std::string to_string(GyroModelKind k);                   ///< "bias", "full"
GyroModelKind parse_gyro_model(const std::string& name);  ///< throws kt::InputError

struct CalibrationSettings {
  AccelModelKind model = AccelModelKind::Full;
  GyroModelKind gyro_model = GyroModelKind::Full;
  GyroFitSettings gyro_fit;
  /// Gyro fit: direction misfit RMS per turn above this -> warning "gyro_fit_residual".
  double warn_gyro_residual_rad = 0.5 * kDegToRad;
  StillPoseSettings still;
  AccelFitSettings fit;
  std::size_t min_poses = 9;           ///< fewer usable poses: InputError
  std::size_t recommended_poses = 12;  ///< fewer: warning "few_poses"
  /// A pose whose RMS accel deviation exceeds this many times the median over poses is moving.
  double pose_motion_factor = 3.0;
  /// A pose whose mean gyro differs from the median over poses by more than this is rotating.
  double pose_rotation_radps = 0.01;
  /// A pose whose mean |a| is outside (1 ± this) g is not a gravity-only reading.
  double gravity_tolerance = 0.25;
  /// A pose reaching this fraction of full scale on any axis is saturated.
  double saturation_fraction = 0.999;
  /// Residual outliers (leave-one-out): the pose whose removal lowers the cost most is rejected when its
  /// residual under the fit without it is |r_p - median| > max(factor * σ, floor), σ of the others
  /// (calibration.cpp, worst_pose).
  double outlier_factor = 5.0;
  double outlier_floor_mps2 = 0.02;
  int max_outlier_rounds = 3;
  /// Coverage (coverage.hpp): min_eigenvalue below min_ -> InputError, below warn_ -> warning.
  double min_coverage_eigenvalue = 0.02;
  double warn_coverage_eigenvalue = 0.08;
  double warn_empty_cap_deg = 90.0;
  /// Residual RMS after the fit above this many times the noise floor (plus 1 mg) -> warning.
  double warn_residual_factor = 5.0;

  void validate() const;  ///< throws kt::InputError naming the bad field
};

/// One detected still pose and what became of it.
struct PoseReport {
  StillPose pose;
  bool used = false;
  std::string rejected;  ///< empty when used, else "saturated", "not_gravity", "moving", "rotating", "outlier"
  double residual_before_mps2 = 0.0;  ///< |a_p| - g
  double residual_after_mps2 = 0.0;   ///< |a_c,p| - g (also for rejected poses)
};

struct Calibration {
  int format_version = 1;
  std::string model = "full";        ///< "paper" or "full"
  std::string source;                ///< the recording it was computed from
  std::string format;                ///< the recording's format
  std::optional<int> accel_range_g;  ///< range setting of the recording (hex input), else unknown
  std::optional<int> gyro_range_dps;
  std::optional<double> temperature_c;  ///< none of the supported formats carries it
  double gravity_mps2 = kStandardGravity_mps2;

  AccelModel accel;
  Vec3 accel_bias_sigma_mps2 = Vec3::Zero();
  Vec3 accel_scale_sigma = Vec3::Zero();
  Vec3 accel_misalignment_sigma = Vec3::Zero();
  Vec3 gyro_bias_radps = Vec3::Zero();
  Vec3 gyro_bias_sigma_radps = Vec3::Zero();
  Mat3 gyro_matrix = Mat3::Identity();  ///< M_g (gyro_fit.hpp)
  Mat3 gyro_matrix_sigma = Mat3::Zero();
  bool gyro_matrix_estimated = false;
  std::size_t gyro_turns_used = 0;
  double gyro_residual_rms_before_rad = 0.0;  ///< turn direction misfit with M_g = I
  double gyro_residual_rms_after_rad = 0.0;

  double residual_rms_before_mps2 = 0.0;        ///< over used poses, |a_p| - g
  double residual_rms_after_mps2 = 0.0;         ///< over used poses, |a_c,p| - g
  double residual_noise_floor_mps2 = 0.0;       ///< RMS noise of a pose-mean magnitude (what "after" can reach)
  double sample_residual_rms_after_mps2 = 0.0;  ///< over every sample of the used poses
  double sample_noise_mps2 = 0.0;               ///< per-sample noise along gravity, RMS over poses
  double condition_number = 0.0;
  int iterations = 0;
  bool converged = true;
  bool uncertainty_from_noise_only = false;

  std::size_t poses_found = 0;
  std::size_t poses_used = 0;
  std::vector<PoseReport> poses;
  SphereCoverage coverage;
  StillPoseDetection detection;  ///< thresholds used (poses are in `poses`)
  std::vector<Warning> warnings;
};

/// Fits a calibration. Throws kt::InputError when the recording cannot give a
/// trustworthy one (too few usable poses, poses near one plane); anything
/// doubtful that still allows a fit is a Warning in the result.
Calibration calibrate(const ImuRecording& rec, const CalibrationSettings& settings = {});

/// The corrected recording: a_c = T K (a - b_a), w_c = M_g (w - b_g).
/// Full-scale fields become the smallest calibrated value a raw full-scale
/// reading can map to on its own axis, min_i |M_ii| (FS - |b_i|), so the
/// saturation detector still flags every saturated sample. Adds a warning
/// when the range setting of the calibration or of the recording is unknown.
ImuRecording apply_calibration(const ImuRecording& rec, const Calibration& cal);

/// Throws kt::InputError when the calibration was made at a different range
/// setting than the one the recording is read with (both known), since the
/// bias and scale differ between ranges.
void check_compatible(const Calibration& cal, const ImuRecording& rec, const io::ReadSettings& settings);

/// What `kicktrack analyze --calibration FILE.json` does for every input:
/// load_calibration(path), then check_compatible with the recording (throws for
/// another range setting). Throws kt::InputError naming the file. The result is
/// applied as the first stage of pipeline::analyze (AnalyzeSettings::calibration).
Calibration load_compatible_calibration(const std::string& path, const ImuRecording& rec,
                                        const io::ReadSettings& settings);

/// The range setting a recording was read with, from its full-scale field
/// (hex input only; 32767 / sensitivity, hex_codec.hpp); nullopt if unknown.
std::optional<int> accel_range_g_of(const ImuRecording& rec);
std::optional<int> gyro_range_dps_of(const ImuRecording& rec);

// JSON (calibration_json.cpp; the file layout is in docs/calibration.md).
nlohmann::json to_json(const Calibration& cal);
Calibration calibration_from_json(const nlohmann::json& j, const std::string& source);
/// Reads FILE.json; throws kt::InputError naming the file and the bad field.
Calibration load_calibration(const std::string& path);
/// Writes atomically (temporary file next to `path`, then rename): nothing on error.
void write_calibration(const Calibration& cal, const std::string& path);

}  // namespace kt::calib
