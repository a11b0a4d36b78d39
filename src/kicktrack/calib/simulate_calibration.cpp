#include "kicktrack/calib/simulate_calibration.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "kicktrack/calib/coverage.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/require.hpp"
#include "kicktrack/io/atomic_dir.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/sim/random.hpp"

namespace kt::calib {
namespace {

Mat3 random_misalignment(sim::Rng& rng, double max_rad) {
  Mat3 A = Mat3::Zero();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c) A(r, c) = rng.uniform(-max_rad, max_rad);
  return A;
}

Vec3 random_vec(sim::Rng& rng, double max) {
  return Vec3(rng.uniform(-max, max), rng.uniform(-max, max), rng.uniform(-max, max));
}

double quantise(double x, double lsb) { return std::clamp(std::round(x / lsb), -32768.0, 32767.0) * lsb; }

nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
nlohmann::json mat(const Mat3& m) {
  return nlohmann::json::array({vec(m.row(0).transpose()), vec(m.row(1).transpose()), vec(m.row(2).transpose())});
}

}  // namespace

Mat3 SensorErrorsTruth::accel_matrix() const {
  return (Mat3::Identity() + accel_misalignment_rad) * (Vec3::Ones() + accel_scale_error).asDiagonal();
}
Mat3 SensorErrorsTruth::gyro_matrix() const {
  return (Mat3::Identity() + gyro_misalignment_rad) * (Vec3::Ones() + gyro_scale_error).asDiagonal();
}

AccelModel equivalent_accel_model(const SensorErrorsTruth& e) {
  const Mat3 D = e.accel_matrix();
  const Mat3 A = (D * D.transpose()).inverse();
  Mat3 P = Mat3::Zero();
  P(0, 2) = P(1, 1) = P(2, 0) = 1.0;
  const Mat3 C = Eigen::LLT<Mat3>(P * A * P).matrixL();
  const Mat3 L = P * C.transpose() * P;
  AccelModel m;
  m.bias_mps2 = e.accel_bias_mps2;
  m.scale = L.diagonal();
  m.misalignment = Vec3(L(1, 0) / m.scale.x(), L(2, 0) / m.scale.x(), L(2, 1) / m.scale.y());
  return m;
}

void CalibrationSimSettings::validate() const {
  constexpr std::string_view what = "calibration simulation";
  require(poses >= 1 && poses <= 1000, what, "poses must be in 1..1000");
  require(pose_duration_s > 0.0 && move_duration_s > 0.0, what, "durations must be > 0");
  require(rate_hz > 0.0, what, "rate_hz must be > 0");
  require(accel_range_g == 4 || accel_range_g == 8 || accel_range_g == 16 || accel_range_g == 30, what,
          "accel_range_g must be 4, 8, 16 or 30");
  require(gyro_range_dps == 500 || gyro_range_dps == 1000 || gyro_range_dps == 2000 || gyro_range_dps == 4000, what,
          "gyro_range_dps must be 500, 1000, 2000 or 4000");
  require(!(max_accel_bias_mps2 < 0 || max_accel_scale_error < 0 || max_accel_misalignment_rad < 0 ||
            max_gyro_bias_radps < 0 || max_gyro_scale_error < 0 || max_gyro_misalignment_rad < 0 ||
            accel_noise_density_mps2_per_rthz < 0 || gyro_noise_density_radps_per_rthz < 0),
          what, "error bounds and noise densities must be >= 0");
}

namespace {

SensorErrorsTruth draw_errors(const CalibrationSimSettings& s, sim::Rng& err_rng) {
  if (s.errors) return *s.errors;
  SensorErrorsTruth e;
  e.accel_bias_mps2 = random_vec(err_rng, s.max_accel_bias_mps2);
  e.accel_scale_error = random_vec(err_rng, s.max_accel_scale_error);
  e.accel_misalignment_rad = random_misalignment(err_rng, s.max_accel_misalignment_rad);
  e.gyro_bias_radps = random_vec(err_rng, s.max_gyro_bias_radps);
  e.gyro_scale_error = random_vec(err_rng, s.max_gyro_scale_error);
  e.gyro_misalignment_rad = random_misalignment(err_rng, s.max_gyro_misalignment_rad);
  return e;
}

/// Pose orientations: the given gravity directions, or a rotated Fibonacci lattice of them; random roll.
std::vector<Quat> pose_orientations(const CalibrationSimSettings& s, sim::Rng& pose_rng) {
  const Quat spin = Quat(pose_rng.normal(), pose_rng.normal(), pose_rng.normal(), pose_rng.normal()).normalized();
  std::vector<Vec3> ups = s.up_sensor;
  if (ups.empty())
    for (const Vec3& d : fibonacci_sphere(s.poses)) ups.push_back(spin * d);
  std::vector<Quat> q_world_sensor;
  for (const Vec3& d : ups) {
    const Vec3 up_sensor = d.normalized();  // world up seen in the sensor frame
    const Quat tilt = Quat::FromTwoVectors(up_sensor, Vec3::UnitZ());
    const Quat yaw(Eigen::AngleAxisd(pose_rng.uniform(-std::numbers::pi, std::numbers::pi), Vec3::UnitZ()));
    q_world_sensor.push_back((yaw * tilt).normalized());
  }
  return q_world_sensor;
}

/// The recording: each pose held still, then a minimum-jerk turn to the next; the sensor's errors,
/// white noise and (with s.quantise) the range's LSB and full scale applied.
void record_poses(SimulatedCalibration& out, const CalibrationSimSettings& s, sim::Rng& noise_rng) {
  const double dt = 1.0 / s.rate_hz;
  const double g = kStandardGravity_mps2;
  const double sigma_a = s.accel_noise_density_mps2_per_rthz * std::sqrt(0.5 * s.rate_hz);
  const double sigma_w = s.gyro_noise_density_radps_per_rthz * std::sqrt(0.5 * s.rate_hz);
  // Datasheet sensitivities (hex_codec.hpp): 1024 LSB/g at ±30 g, 8.2 LSB/dps at ±4000 dps.
  const double lsb_a = g / *io::accel_lsb_per_g(s.accel_range_g);
  const double lsb_w = kDegToRad / *io::gyro_lsb_per_dps(s.gyro_range_dps);
  const Mat3 Da = out.errors.accel_matrix(), Dw = out.errors.gyro_matrix();

  ImuRecording& rec = out.recording;
  rec.source = "simulated calibration, seed " + std::to_string(s.seed);
  rec.format = "simulated";
  rec.nominal_rate_hz = s.rate_hz;
  if (s.quantise) {
    rec.accel_full_scale_mps2 = 32767.0 * lsb_a;
    rec.gyro_full_scale_radps = 32767.0 * lsb_w;
  }
  const auto n_hold = static_cast<std::size_t>(std::round(s.pose_duration_s * s.rate_hz));
  const auto n_move = static_cast<std::size_t>(std::round(s.move_duration_s * s.rate_hz));
  auto emit = [&](const Quat& q, const Vec3& omega) {
    const double t = static_cast<double>(rec.size()) * dt;
    const Vec3 f = q.conjugate() * Vec3(0.0, 0.0, g);
    Vec3 a = Da * f + out.errors.accel_bias_mps2 +
             sigma_a * Vec3(noise_rng.normal(), noise_rng.normal(), noise_rng.normal());
    Vec3 w = Dw * omega + out.errors.gyro_bias_radps +
             sigma_w * Vec3(noise_rng.normal(), noise_rng.normal(), noise_rng.normal());
    if (s.quantise)
      for (int i = 0; i < 3; ++i) {
        a(i) = quantise(a(i), lsb_a);
        w(i) = quantise(w(i), lsb_w);
      }
    rec.t_s.push_back(t);
    rec.accel_mps2.push_back(a);
    rec.gyro_radps.push_back(w);
  };
  for (std::size_t i = 0; i < out.q_world_sensor_pose.size(); ++i) {
    const Quat& q0 = out.q_world_sensor_pose[i];
    out.pose_start_s.push_back(static_cast<double>(rec.size()) * dt);
    for (std::size_t k = 0; k < n_hold; ++k) emit(q0, Vec3::Zero());
    out.pose_end_s.push_back(static_cast<double>(rec.size() - 1) * dt);
    if (i + 1 == out.q_world_sensor_pose.size()) break;
    const Vec3 phi = quat_log(q0.conjugate() * out.q_world_sensor_pose[i + 1]);
    for (std::size_t k = 0; k < n_move; ++k) {
      const double tau = (static_cast<double>(k) + 0.5) / static_cast<double>(n_move);
      const double sv = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
      const double sdot = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / s.move_duration_s;
      emit(q0 * quat_exp(sv * phi), sdot * phi);
    }
  }
}

}  // namespace

SimulatedCalibration simulate_calibration(const CalibrationSimSettings& s) {
  s.validate();
  sim::Rng rng(s.seed);
  sim::Rng err_rng(rng.child_seed()), pose_rng(rng.child_seed()), noise_rng(rng.child_seed());
  SimulatedCalibration out;
  out.errors = draw_errors(s, err_rng);
  out.truth = equivalent_accel_model(out.errors);
  out.q_world_sensor_pose = pose_orientations(s, pose_rng);
  record_poses(out, s, noise_rng);
  return out;
}

SensorErrorsTruth errors_from_sim(const sim::SensorErrors& e) {
  auto split = [](const Mat3& D, Vec3& scale_error, Mat3& misalignment, const char* which) {
    for (int j = 0; j < 3; ++j)
      if (!(std::abs(D(j, j)) > 1e-6))
        throw InputError({}, std::string("sensor errors: the ") + which + " matrix has a zero diagonal entry");
    scale_error = D.diagonal() - Vec3::Ones();
    misalignment = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j) misalignment(i, j) = D(i, j) / D(j, j);
  };
  SensorErrorsTruth t;
  t.accel_bias_mps2 = e.accel_bias_mps2;
  t.gyro_bias_radps = e.gyro_bias_radps;
  split(e.accel_matrix, t.accel_scale_error, t.accel_misalignment_rad, "accelerometer");
  split(e.gyro_matrix, t.gyro_scale_error, t.gyro_misalignment_rad, "gyroscope");
  return t;
}

sim::SensorErrors errors_to_sim(const SensorErrorsTruth& e) {
  sim::SensorErrors s;
  s.accel_bias_mps2 = e.accel_bias_mps2;
  s.gyro_bias_radps = e.gyro_bias_radps;
  s.accel_matrix = e.accel_matrix();
  s.gyro_matrix = e.gyro_matrix();
  return s;
}

CalibrationSimSettings calibration_settings_for(const sim::SensorSettings& sensor, const sim::SensorErrors& errors,
                                                std::uint64_t seed) {
  CalibrationSimSettings s;
  s.seed = seed;
  s.rate_hz = sensor.rate_hz;
  s.accel_range_g = sensor.accel_range_g;
  s.gyro_range_dps = sensor.gyro_range_dps;
  if (sensor.ideal) {
    s.errors = SensorErrorsTruth{};
    s.accel_noise_density_mps2_per_rthz = 0.0;
    s.gyro_noise_density_radps_per_rthz = 0.0;
    s.quantise = false;
  } else {
    s.errors = errors_from_sim(errors);
    s.accel_noise_density_mps2_per_rthz = sensor.accel_noise_density_mps2_per_rthz;
    s.gyro_noise_density_radps_per_rthz = sensor.gyro_noise_density_radps_per_rthz;
  }
  return s;
}

void write_calibration_simulation(const SimulatedCalibration& sim, const CalibrationSimSettings& settings,
                                  const std::filesystem::path& dir) {
  io::AtomicOutputDir out(dir);
  io::write_xio_csv(sim.recording, out.file("recording.xio.csv").string());
  io::write_icm20649_hex(sim.recording, out.file("recording.hex.txt").string(), settings.accel_range_g,
                         settings.gyro_range_dps);
  {
    const std::filesystem::path p = out.file("truth.json");
    std::ofstream f(p);
    f << truth_json(sim, settings).dump(2) << '\n';
    f.close();
    if (!f) throw InputError({p.string(), {}, {}}, "cannot write the calibration truth file");
  }
  out.commit();
}

nlohmann::json truth_json(const SimulatedCalibration& sim, const CalibrationSimSettings& s) {
  nlohmann::json j;
  j["kicktrack_calibration_truth"] = 1;
  j["seed"] = s.seed;
  j["sensor_model"] = "a = (I + A_a) diag(1 + s_a) f + b_a + noise; w = (I + A_w) diag(1 + s_w) omega + b_w + noise";
  j["accel_bias_mps2"] = vec(sim.errors.accel_bias_mps2);
  j["accel_scale_error"] = vec(sim.errors.accel_scale_error);
  j["accel_misalignment_rad"] = mat(sim.errors.accel_misalignment_rad);
  j["gyro_bias_radps"] = vec(sim.errors.gyro_bias_radps);
  j["gyro_scale_error"] = vec(sim.errors.gyro_scale_error);
  j["gyro_misalignment_rad"] = mat(sim.errors.gyro_misalignment_rad);
  j["equivalent_correction"] = {{"bias_mps2", vec(sim.truth.bias_mps2)},
                                {"scale", vec(sim.truth.scale)},
                                {"misalignment_t_yx_t_zx_t_zy", vec(sim.truth.misalignment)}};
  j["accel_noise_density_mps2_per_rthz"] = s.accel_noise_density_mps2_per_rthz;
  j["gyro_noise_density_radps_per_rthz"] = s.gyro_noise_density_radps_per_rthz;
  j["accel_range_g"] = s.accel_range_g;
  j["gyro_range_dps"] = s.gyro_range_dps;
  j["rate_hz"] = s.rate_hz;
  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t i = 0; i < sim.pose_start_s.size(); ++i)
    poses.push_back({{"start_s", sim.pose_start_s[i]}, {"end_s", sim.pose_end_s[i]}});
  j["poses"] = poses;
  return j;
}

}  // namespace kt::calib
