#pragma once
// The real recordings (data/real) and their known truths, for the
// real-recording benchmark and the regression tests of the smoothed method.
//  * closed loops (x-io gait tracking, OpenShoe): the walk ends where it started,
//    so the closure error is |p_end - p_start|;
//  * gaitmap: per-stride length and maximum clearance against motion capture.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::real {

inline std::string data_dir(const std::string& root) { return root; }

inline ImuRecording read_xio(const std::string& root, const std::string& name) {
  io::ReadSettings s;
  return io::read_recording(root + "/xio-gait-tracking/" + name + ".csv", s);
}

inline ImuRecording read_openshoe(const std::string& root) {
  io::ReadSettings s;
  s.format = io::Format::Csv;
  s.columns = "ax,ay,az,gx,gy,gz";
  s.accel_unit = io::AccelUnit::Mps2;
  s.gyro_unit = io::GyroUnit::Radps;
  s.rate_hz = 820.0;
  return io::read_recording(root + "/openshoe/OpenShoeDataSet.txt", s);
}

constexpr double kGaitmapRateHz = 204.8;
constexpr double kGaitmapMocapRateHz = 100.0;

/// One foot of gaitmap's imu_sample.csv (columns interleave left, right).
inline ImuRecording read_gaitmap(const std::string& root, bool left) {
  io::ReadSettings s;
  s.format = io::Format::Csv;
  s.columns = left ? "-,ax,-,ay,-,az,-,gx,-,gy,-,gz,-" : "-,-,ax,-,ay,-,az,-,gx,-,gy,-,gz";
  s.accel_unit = io::AccelUnit::Mps2;
  s.gyro_unit = io::GyroUnit::Dps;
  s.rate_hz = kGaitmapRateHz;
  return io::read_recording(root + "/gaitmap/example_data/imu_sample.csv", s);
}

struct Stride {
  bool left = true;
  std::size_t start = 0, end = 0;  ///< IMU sample indices (min_vel to next min_vel)
};

/// Mocap markers per 100 Hz row, in m: L_TOE, R_TOE, L_FCC, R_FCC, R_FM5, L_FM5.
struct Mocap {
  std::vector<std::array<Vec3, 6>> rows;
  enum Marker { LToe = 0, RToe = 1, LHeel = 2, RHeel = 3, RFm5 = 4, LFm5 = 5 };
};

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

inline Mocap read_gaitmap_mocap(const std::string& root) {
  std::ifstream in(root + "/gaitmap/example_data/mocap_sample.csv");
  if (!in) throw std::runtime_error("cannot open gaitmap mocap_sample.csv");
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  Mocap m;
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 19) continue;
    std::array<Vec3, 6> r;
    for (int k = 0; k < 6; ++k)
      r[k] = Vec3(std::stod(f[1 + 3 * k]), std::stod(f[2 + 3 * k]), std::stod(f[3 + 3 * k])) / 1000.0;
    m.rows.push_back(r);
  }
  return m;
}

inline std::vector<Stride> read_gaitmap_strides(const std::string& root) {
  std::ifstream in(root + "/gaitmap/example_data/stride_events_sample.csv");
  if (!in) throw std::runtime_error("cannot open gaitmap stride_events_sample.csv");
  std::string line;
  std::getline(in, line);
  std::vector<Stride> out;
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 4) continue;
    Stride s;
    s.left = f[1] == "left";
    s.start = static_cast<std::size_t>(std::stod(f[2]));
    s.end = static_cast<std::size_t>(std::stod(f[3]));
    out.push_back(s);
  }
  return out;
}

struct StrideErrors {
  std::vector<double> length_error_m;  ///< IMU stride length - mocap (heel/toe mean)
  std::vector<double>
      clearance_error_m;  ///< IMU max rise - mocap rise of the sensor point (mean of heel and 5th metatarsal)
  std::vector<double> toe_clearance_error_m;  ///< IMU max rise - mocap toe rise
  std::vector<double> length_truth_m;
};

/// Compares one foot's trajectory with the mocap strides of that foot.
/// Lever arm: stride length is taken at min_vel (foot flat) where every foot
/// point has moved the same; clearance compares the sensor (lateral, mid-foot)
/// with the mid point of the heel and 5th-metatarsal markers.
inline void compare_strides(const Trajectory& tr, const Mocap& mocap, const std::vector<Stride>& strides, bool left,
                            StrideErrors& out) {
  const int toe = left ? Mocap::LToe : Mocap::RToe, heel = left ? Mocap::LHeel : Mocap::RHeel,
            fm5 = left ? Mocap::LFm5 : Mocap::RFm5;
  auto row = [&](std::size_t imu_index) {
    const double t = static_cast<double>(imu_index) / kGaitmapRateHz;
    std::size_t r = static_cast<std::size_t>(std::lround(t * kGaitmapMocapRateHz));
    return std::min(r, mocap.rows.size() - 1);
  };
  for (const Stride& s : strides) {
    if (s.left != left || s.end >= tr.size()) continue;
    const auto& m0 = mocap.rows[row(s.start)];
    const auto& m1 = mocap.rows[row(s.end)];
    const Vec3 d_heel = m1[heel] - m0[heel], d_toe = m1[toe] - m0[toe];
    const double truth = 0.5 * (std::hypot(d_heel.x(), d_heel.y()) + std::hypot(d_toe.x(), d_toe.y()));
    const Vec3 d_imu = tr.p_world_m[s.end] - tr.p_world_m[s.start];
    out.length_error_m.push_back(std::hypot(d_imu.x(), d_imu.y()) - truth);
    out.length_truth_m.push_back(truth);
    double imu_rise = 0.0, mid_rise = 0.0, toe_rise = 0.0;
    const double z0 = tr.p_world_m[s.start].z();
    for (std::size_t i = s.start; i <= s.end; ++i) imu_rise = std::max(imu_rise, tr.p_world_m[i].z() - z0);
    const double mz0 = 0.5 * (m0[heel].z() + m0[fm5].z()), tz0 = m0[toe].z();
    for (std::size_t r = row(s.start); r <= row(s.end); ++r) {
      mid_rise = std::max(mid_rise, 0.5 * (mocap.rows[r][heel].z() + mocap.rows[r][fm5].z()) - mz0);
      toe_rise = std::max(toe_rise, mocap.rows[r][toe].z() - tz0);
    }
    out.clearance_error_m.push_back(imu_rise - mid_rise);
    out.toe_clearance_error_m.push_back(imu_rise - toe_rise);
  }
}

/// The whole walk of one foot against motion capture: the IMU track (sensor
/// point) at the mocap rows against the mid point of the heel and 5th-metatarsal
/// markers, after the best horizontal rigid fit (a rotation about the vertical,
/// which the IMU cannot know, and a translation; 2-D Procrustes in closed form:
/// psi = atan2(sum a x b, sum a . b) over the centred horizontal positions).
/// Unlike stride length, this sees heading drift: a drifting heading bends the
/// track, which no single rotation undoes. The lever arm between the sensor and
/// the mid point (a few cm on a lateral mid-foot sensor) is left in.
struct TrackErrors {
  double horizontal_rmse_m = 0.0, horizontal_max_m = 0.0, vertical_rmse_m = 0.0;
  double heading_fit_rad = 0.0;
  /// Heading of the sensor's x axis against the foot's (heel -> toe marker),
  /// both relative to the first row (the rest): rms and largest |error| over
  /// the walk. The sensor frame here is gaitmap's foot frame (x to the toe).
  double heading_rms_rad = 0.0, heading_max_rad = 0.0;
  std::size_t rows = 0;
  /// Per mocap row with a heading: time (s) and heading error (rad).
  std::vector<double> heading_t_s, heading_error_rad;
};

inline TrackErrors compare_track(const Trajectory& tr, const Mocap& mocap, bool left) {
  const int heel = left ? Mocap::LHeel : Mocap::RHeel, fm5 = left ? Mocap::LFm5 : Mocap::RFm5,
            toe = left ? Mocap::LToe : Mocap::RToe;
  std::vector<Vec3> a, b;          // IMU, mocap
  std::vector<double> dpsi, tpsi;  // heading IMU - mocap, time
  auto wrap = [](double x) { return std::atan2(std::sin(x), std::cos(x)); };
  for (std::size_t r = 0; r < mocap.rows.size(); ++r) {
    const std::size_t i =
        static_cast<std::size_t>(std::lround(static_cast<double>(r) / kGaitmapMocapRateHz * kGaitmapRateHz));
    if (i >= tr.size()) break;
    const Vec3 m = 0.5 * (mocap.rows[r][heel] + mocap.rows[r][fm5]);
    if (!m.allFinite()) continue;  // a marker lost for a frame
    a.push_back(tr.p_world_m[i]);
    b.push_back(m);
    if (i < tr.q_world_sensor.size()) {
      const Vec3 x = tr.q_world_sensor[i] * Vec3::UnitX(), f = mocap.rows[r][toe] - mocap.rows[r][heel];
      if (f.allFinite()) {
        dpsi.push_back(std::atan2(x.y(), x.x()) - std::atan2(f.y(), f.x()));
        tpsi.push_back(static_cast<double>(r) / kGaitmapMocapRateHz);
      }
    }
  }
  TrackErrors e;
  e.rows = a.size();
  if (a.empty()) return e;
  if (!dpsi.empty()) {
    double h2 = 0.0;
    for (std::size_t k = 0; k < dpsi.size(); ++k) {
      const double err = wrap(dpsi[k] - dpsi.front());
      e.heading_t_s.push_back(tpsi[k]);
      e.heading_error_rad.push_back(err);
      h2 += err * err;
      e.heading_max_rad = std::max(e.heading_max_rad, std::abs(err));
    }
    e.heading_rms_rad = std::sqrt(h2 / static_cast<double>(dpsi.size()));
  }
  Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) ca += a[k], cb += b[k];
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  double sn = 0.0, cs = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec3 p = a[k] - ca, q = b[k] - cb;
    sn += p.x() * q.y() - p.y() * q.x();
    cs += p.x() * q.x() + p.y() * q.y();
  }
  e.heading_fit_rad = std::atan2(sn, cs);
  const double c = std::cos(e.heading_fit_rad), s = std::sin(e.heading_fit_rad);
  double h2 = 0.0, v2 = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const Vec3 p = a[k] - ca, q = b[k] - cb;
    const double dx = c * p.x() - s * p.y() - q.x(), dy = s * p.x() + c * p.y() - q.y(), dz = p.z() - q.z();
    h2 += dx * dx + dy * dy;
    v2 += dz * dz;
    e.horizontal_max_m = std::max(e.horizontal_max_m, std::hypot(dx, dy));
  }
  e.horizontal_rmse_m = std::sqrt(h2 / static_cast<double>(a.size()));
  e.vertical_rmse_m = std::sqrt(v2 / static_cast<double>(a.size()));
  return e;
}

inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
inline double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() < 2 ? 0.0 : std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// |p_end - p_start| of a closed-loop walk.
inline double closure_error_m(const Trajectory& tr) { return (tr.p_world_m.back() - tr.p_world_m.front()).norm(); }

/// Total turn of the sensor's x axis about the vertical (unwrapped), rad: for
/// a loop walked back to its start and pose, a multiple of 2 pi.
inline double total_turn_rad(const Trajectory& tr) {
  double turn = 0.0, prev = 0.0;
  for (std::size_t k = 0; k < tr.q_world_sensor.size(); ++k) {
    const Vec3 x = tr.q_world_sensor[k] * Vec3::UnitX();
    const double h = std::atan2(x.y(), x.x());
    if (k > 0) turn += std::remainder(h - prev, 2.0 * M_PI);
    prev = h;
  }
  return turn;
}

inline double path_length_m(const Trajectory& tr) {
  double s = 0.0;
  for (std::size_t i = 1; i < tr.size(); ++i) s += (tr.p_world_m[i] - tr.p_world_m[i - 1]).norm();
  return s;
}

}  // namespace kt::real
