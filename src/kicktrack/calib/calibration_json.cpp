// JSON form of a Calibration (layout: docs/calibration.md, "Output file").
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/input_file.hpp"
#include "kicktrack/io/json_text.hpp"

namespace kt::calib {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat(const Mat3& m) {
  return json::array({vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())});
}

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json opt(const std::optional<int>& v) { return v ? json(*v) : json(nullptr); }

Vec3 get_vec(const json& j, const char* key, const std::string& src) {
  if (!j.contains(key) || !j.at(key).is_array() || j.at(key).size() != 3)
    throw InputError({src, {}, {}}, std::string("calibration file: '") + key + "' must be an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const json& e = j.at(key).at(static_cast<std::size_t>(i));
    if (!e.is_number())
      throw InputError({src, {}, {}}, std::string("calibration file: '") + key + "' holds a non-number");
    v(i) = e.get<double>();
  }
  return v;
}

const json& get_obj(const json& j, const char* key, const std::string& src) {
  if (!j.contains(key) || !j.at(key).is_object())
    throw InputError({src, {}, {}}, std::string("calibration file: missing object '") + key + "'");
  return j.at(key);
}

template <typename T>
std::optional<T> get_opt(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<T>();
}

json accel_json(const Calibration& c) {
  const double g = c.gravity_mps2;
  json a;
  a["bias_mps2"] = vec(c.accel.bias_mps2);
  a["bias_sigma_mps2"] = vec(c.accel_bias_sigma_mps2);
  a["bias_mg"] = vec(c.accel.bias_mps2 / g * 1e3);
  a["scale"] = vec(c.accel.scale);
  a["scale_sigma"] = vec(c.accel_scale_sigma);
  a["misalignment_t_yx_t_zx_t_zy"] = vec(c.accel.misalignment);
  a["misalignment_sigma"] = vec(c.accel_misalignment_sigma);
  a["misalignment_deg"] = vec(c.accel.misalignment * kRadToDeg);
  const Mat3 M = c.accel.matrix();
  a["matrix_TK"] = json::array({vec(M.row(0).transpose()), vec(M.row(1).transpose()), vec(M.row(2).transpose())});
  if (c.model == "paper") {
    // The paper's own symbols, G = L (g + b): L = 1 / k, b (true units) = bias / L.
    const Vec3 L = c.accel.scale.cwiseInverse();
    a["paper_L"] = vec(L);
    a["paper_b_g"] = vec(c.accel.bias_mps2.cwiseQuotient(L) / g);
  }
  return a;
}

json gyro_json(const Calibration& c) {
  json w;
  w["bias_radps"] = vec(c.gyro_bias_radps);
  w["bias_sigma_radps"] = vec(c.gyro_bias_sigma_radps);
  w["bias_dps"] = vec(c.gyro_bias_radps * kRadToDeg);
  w["matrix"] = mat(c.gyro_matrix);
  w["matrix_sigma"] = mat(c.gyro_matrix_sigma);
  w["scale"] = vec(c.gyro_matrix.diagonal());
  w["scale_estimated"] = c.gyro_matrix_estimated;
  w["turns_used"] = c.gyro_turns_used;
  w["turn_residual_rms_before_deg"] = c.gyro_residual_rms_before_rad * kRadToDeg;
  w["turn_residual_rms_after_deg"] = c.gyro_residual_rms_after_rad * kRadToDeg;
  return w;
}

json poses_json(const std::vector<PoseReport>& reports) {
  json poses = json::array();
  for (const PoseReport& r : reports) {
    poses.push_back({{"start_s", r.pose.start_s},
                     {"end_s", r.pose.end_s},
                     {"samples", r.pose.count()},
                     {"accel_mean_mps2", vec(r.pose.accel_mean_mps2)},
                     {"gyro_mean_radps", vec(r.pose.gyro_mean_radps)},
                     {"accel_std_mps2", vec(r.pose.accel_std_mps2)},
                     {"used", r.used},
                     {"rejected", r.rejected.empty() ? json(nullptr) : json(r.rejected)},
                     {"residual_before_mps2", r.residual_before_mps2},
                     {"residual_after_mps2", r.residual_after_mps2}});
  }
  return poses;
}

}  // namespace

json to_json(const Calibration& c) {
  json j;
  j["kicktrack_calibration"] = c.format_version;
  j["model"] = c.model;
  j["source"] = c.source;
  j["format"] = c.format;
  j["accel_range_g"] = opt(c.accel_range_g);
  j["gyro_range_dps"] = opt(c.gyro_range_dps);
  j["temperature_c"] = opt(c.temperature_c);
  j["gravity_mps2"] = c.gravity_mps2;
  j["correction"] =
      "a_c = T K (a - bias), T = [[1,0,0],[t_yx,1,0],[t_zx,t_zy,1]], K = diag(scale); "
      "w_c = gyro matrix (w - gyro bias)";
  j["accel"] = accel_json(c);
  j["gyro"] = gyro_json(c);
  j["residual_rms_before_mps2"] = c.residual_rms_before_mps2;
  j["residual_rms_after_mps2"] = c.residual_rms_after_mps2;
  j["residual_noise_floor_mps2"] = c.residual_noise_floor_mps2;
  j["sample_residual_rms_after_mps2"] = c.sample_residual_rms_after_mps2;
  j["sample_noise_mps2"] = c.sample_noise_mps2;
  j["fit"] = {{"iterations", c.iterations},
              {"converged", c.converged},
              {"condition_number", c.condition_number},
              {"uncertainty_from_noise_only", c.uncertainty_from_noise_only}};
  j["coverage"] = {
      {"min_eigenvalue", c.coverage.min_eigenvalue},
      {"min_eigenvalue_of", "second moment (1/n) sum u u^T of unit pose gravity directions; 1/3 ideal, 0 = one plane"},
      {"octants_covered", c.coverage.octants_covered},
      {"largest_empty_cap_deg", c.coverage.largest_empty_cap_deg}};
  j["still_detection"] = {{"accel_noise_floor_mps2", c.detection.accel_noise_floor_mps2},
                          {"gyro_noise_floor_radps", c.detection.gyro_noise_floor_radps},
                          {"accel_threshold_mps2", c.detection.accel_threshold_mps2},
                          {"gyro_threshold_radps", c.detection.gyro_threshold_radps}};
  j["poses_found"] = c.poses_found;
  j["poses_used"] = c.poses_used;
  j["poses"] = poses_json(c.poses);
  json warns = json::array();
  for (const Warning& w : c.warnings)
    warns.push_back({{"code", w.code}, {"message", w.message}, {"time_s", opt(w.time_s)}});
  j["warnings"] = warns;
  return j;
}

namespace {

// The largest calibration parameters a working MEMS IMU can have (datasheet
// tolerances with a wide margin: ICM-20649 zero-g offset +-50 mg, sensitivity
// +-3 %, cross-axis 2 %, gyro offset +-5 deg/s); beyond them the file is
// corrupt or belongs to something else.
constexpr double kMaxAccelBias_g = 0.5;
constexpr double kMaxScaleError = 0.2;  // |scale - 1|
constexpr double kMaxMisalignment_rad = 0.1;
constexpr double kMaxGyroBias_dps = 30.0;
constexpr double kMinGravity_mps2 = 9.7, kMaxGravity_mps2 = 9.9;  // Earth's surface: 9.76-9.84

void check_plausible(const Calibration& c, const std::string& src) {
  const auto fail = [&](const std::string& what) {
    throw InputError({src, {}, {}}, "calibration file: " + what + "; not the calibration of a working IMU");
  };
  const auto off_diag_max = [](const Mat3& m) { return (m - Mat3(m.diagonal().asDiagonal())).cwiseAbs().maxCoeff(); };
  if (c.accel.bias_mps2.cwiseAbs().maxCoeff() > kMaxAccelBias_g * kStandardGravity_mps2)
    fail(fmt::format("accelerometer bias {:.3g} g is beyond {:g} g",
                     c.accel.bias_mps2.cwiseAbs().maxCoeff() / kStandardGravity_mps2, kMaxAccelBias_g));
  if ((c.accel.scale.array() - 1.0).abs().maxCoeff() > kMaxScaleError)
    fail(fmt::format("an accelerometer scale is off 1 by more than {:g}", kMaxScaleError));
  if (c.accel.misalignment.cwiseAbs().maxCoeff() > kMaxMisalignment_rad)
    fail(fmt::format("an accelerometer misalignment is beyond {:g} rad", kMaxMisalignment_rad));
  if (c.gyro_bias_radps.cwiseAbs().maxCoeff() * kRadToDeg > kMaxGyroBias_dps)
    fail(fmt::format("gyroscope bias {:.3g} deg/s is beyond {:g} deg/s",
                     c.gyro_bias_radps.cwiseAbs().maxCoeff() * kRadToDeg, kMaxGyroBias_dps));
  if ((c.gyro_matrix.diagonal().array() - 1.0).abs().maxCoeff() > kMaxScaleError ||
      off_diag_max(c.gyro_matrix) > kMaxMisalignment_rad)
    fail("the gyroscope matrix is far from the identity");
  if (!(c.gravity_mps2 >= kMinGravity_mps2 && c.gravity_mps2 <= kMaxGravity_mps2))
    fail(fmt::format("gravity_mps2 {:g} is not Earth's ({:g}-{:g})", c.gravity_mps2, kMinGravity_mps2,
                     kMaxGravity_mps2));
}

}  // namespace

Calibration calibration_from_json(const json& j, const std::string& src) {
  try {
    if (!j.is_object() || !j.contains("kicktrack_calibration"))
      throw InputError({src, {}, {}}, "not a kicktrack calibration file (no 'kicktrack_calibration' field)");
    Calibration c;
    c.format_version = j.at("kicktrack_calibration").get<int>();
    if (c.format_version != 1)
      throw InputError({src, {}, {}}, "calibration file version " + std::to_string(c.format_version) +
                                          " is not supported (expected 1)");
    c.model = j.value("model", std::string("full"));
    c.source = j.value("source", std::string());
    c.format = j.value("format", std::string());
    c.accel_range_g = get_opt<int>(j, "accel_range_g");
    c.gyro_range_dps = get_opt<int>(j, "gyro_range_dps");
    c.temperature_c = get_opt<double>(j, "temperature_c");
    c.gravity_mps2 = j.value("gravity_mps2", kStandardGravity_mps2);
    const json& a = get_obj(j, "accel", src);
    c.accel.bias_mps2 = get_vec(a, "bias_mps2", src);
    c.accel.scale = get_vec(a, "scale", src);
    c.accel.misalignment = get_vec(a, "misalignment_t_yx_t_zx_t_zy", src);
    if (a.contains("bias_sigma_mps2")) c.accel_bias_sigma_mps2 = get_vec(a, "bias_sigma_mps2", src);
    if (a.contains("scale_sigma")) c.accel_scale_sigma = get_vec(a, "scale_sigma", src);
    if (a.contains("misalignment_sigma")) c.accel_misalignment_sigma = get_vec(a, "misalignment_sigma", src);
    const json& w = get_obj(j, "gyro", src);
    c.gyro_bias_radps = get_vec(w, "bias_radps", src);
    if (w.contains("bias_sigma_radps")) c.gyro_bias_sigma_radps = get_vec(w, "bias_sigma_radps", src);
    if (w.contains("matrix")) {
      const json& m = w.at("matrix");
      if (!m.is_array() || m.size() != 3)
        throw InputError({src, {}, {}}, "calibration file: 'gyro.matrix' must be 3 rows of 3 numbers");
      for (std::size_t r = 0; r < 3; ++r) {
        json row = json::object({{"row", m.at(r)}});
        c.gyro_matrix.row(static_cast<Eigen::Index>(r)) = get_vec(row, "row", src).transpose();
      }
      c.gyro_matrix_estimated = w.value("scale_estimated", true);
    } else if (w.contains("scale")) {
      c.gyro_matrix = get_vec(w, "scale", src).asDiagonal();
    }
    if (!c.accel.scale.allFinite() || (c.accel.scale.array() <= 0.0).any() || !c.accel.bias_mps2.allFinite() ||
        !c.accel.misalignment.allFinite() || !c.gyro_bias_radps.allFinite() || !c.gyro_matrix.allFinite() ||
        (c.gyro_matrix.diagonal().array() <= 0.0).any())
      throw InputError({src, {}, {}}, "calibration file: scales must be positive and all values finite");
    check_plausible(c, src);
    c.residual_rms_before_mps2 = j.value("residual_rms_before_mps2", 0.0);
    c.residual_rms_after_mps2 = j.value("residual_rms_after_mps2", 0.0);
    c.residual_noise_floor_mps2 = j.value("residual_noise_floor_mps2", 0.0);
    c.poses_found = j.value("poses_found", std::size_t{0});
    c.poses_used = j.value("poses_used", std::size_t{0});
    if (j.contains("warnings") && j.at("warnings").is_array())
      for (const json& x : j.at("warnings"))
        c.warnings.push_back(
            Warning{x.value("code", std::string()), x.value("message", std::string()), get_opt<double>(x, "time_s")});
    return c;
  } catch (const json::exception& e) {
    throw InputError({src, {}, {}}, "calibration file: " + io::json_error_text(e));
  }
}

Calibration load_calibration(const std::string& path) {
  const std::string text = io::read_input_file(path);
  const json j = io::parse_json_text(text, path);  // strict: trailing text after the object is an error
  return calibration_from_json(j, path);
}

void write_calibration(const Calibration& cal, const std::string& path) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec))
    throw OutputError(path, "is a folder; the calibration file to write (FILE.json) expected");
  // a name of this process only (PID and a counter): concurrent runs never share a temporary file
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      target.parent_path() /
      fmt::format(".{}.tmp-{}-{}", target.filename().string().substr(0, 200), ::getpid(), counter++);
  const auto fail = [&](const std::string& what) {
    std::error_code rm;
    std::filesystem::remove(tmp, rm);
    throw OutputError(path, what);
  };
  {
    std::ofstream out(tmp);
    if (!out) fail("cannot create the calibration file (does the folder exist and is it writable?)");
    out << to_json(cal).dump(2) << '\n';
    out.close();
    if (!out) fail("writing the calibration file failed (disk full?)");
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) fail("cannot move the calibration file into place (" + ec.message() + ")");
}

}  // namespace kt::calib
