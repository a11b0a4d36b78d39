#pragma once
// The pyshoe-vicon trials (data/real/pyshoe-vicon/SOURCE.md): a VN-100 on the
// foot at 200 Hz, walking and running in a Vicon room, with the Vicon
// horizontal position at every sample and PyShoe's own estimate (detector
// thresholds tuned per trial). Scored as PyShoe scores it: the mean
// horizontal distance to Vicon over all samples after the best 2D rigid
// alignment (a rotation about the vertical and a translation; heading and
// origin are not observable by a foot IMU).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::real {

struct PyshoeTrial {
  const char* name;
  const char* motion;  ///< as SOURCE.md and the PyShoe paper describe it
};

inline const std::vector<PyshoeTrial>& pyshoe_trials() {
  static const std::vector<PyshoeTrial> t = {
      {"2017-12-15-17-59-19", "walk"},      {"2017-12-15-17-59-50", "walk"}, {"2017-12-15-18-00-13", "walk"},
      {"2017-12-15-18-00-40", "fast walk"}, {"2017-12-15-18-01-18", "run"},  {"2017-12-15-18-01-51", "walk"},
      {"2017-12-15-18-02-28", "run"},       {"2017-12-15-18-03-05", "run"},  {"2018-02-09-11-29-43", "walk"},
      {"2018-02-09-11-32-01", "walk"},
  };
  return t;
}

/// The IMU file of a trial, read as a user would
/// (`--format csv --columns t,ax,ay,az,gx,gy,gz --accel-unit mps2 --gyro-unit radps`).
inline ImuRecording read_pyshoe(const std::string& root, const std::string& trial) {
  io::ReadSettings s;
  s.format = io::Format::Csv;
  s.columns = "t,ax,ay,az,gx,gy,gz";
  s.accel_unit = io::AccelUnit::Mps2;
  s.gyro_unit = io::GyroUnit::Radps;
  return io::read_recording(root + "/pyshoe-vicon/" + trial + ".imu.csv", s);
}

struct PyshoeTruth {
  std::vector<Vec3> vicon_m;   ///< x, y (z = 0), one per IMU sample
  std::vector<Vec3> pyshoe_m;  ///< PyShoe's estimate, x, y
};

inline PyshoeTruth read_pyshoe_truth(const std::string& root, const std::string& trial) {
  const std::string path = root + "/pyshoe-vicon/" + trial + ".truth.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  PyshoeTruth t;
  std::string line;
  std::getline(in, line);  // header t_s,vicon_x_m,vicon_y_m,pyshoe_x_m,pyshoe_y_m
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    double v[5];
    char comma;
    ss >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4];
    if (!ss) throw std::runtime_error("bad row in " + path + ": " + line);
    t.vicon_m.emplace_back(v[1], v[2], 0.0);
    t.pyshoe_m.emplace_back(v[3], v[4], 0.0);
  }
  return t;
}

/// Mean horizontal distance between `est` and `truth` (same length) after the
/// best rotation about the vertical and translation (least squares: the 2D
/// Procrustes / Kabsch fit without scale).
inline double aligned_mean_horizontal_error_m(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  if (est.size() != truth.size() || est.empty())
    throw std::runtime_error("pyshoe: estimate and truth differ in length");
  const std::size_t n = est.size();
  double ex = 0, ey = 0, tx = 0, ty = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ex += est[i].x(), ey += est[i].y(), tx += truth[i].x(), ty += truth[i].y();
  }
  ex /= n, ey /= n, tx /= n, ty /= n;
  double sxx = 0, sxy = 0;  // sum of dot and cross products of the centred pairs
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = est[i].x() - ex, ay = est[i].y() - ey, bx = truth[i].x() - tx, by = truth[i].y() - ty;
    sxx += ax * bx + ay * by;
    sxy += ax * by - ay * bx;
  }
  const double th = std::atan2(sxy, sxx), c = std::cos(th), s = std::sin(th);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = est[i].x() - ex, ay = est[i].y() - ey;
    sum += std::hypot(c * ax - s * ay - (truth[i].x() - tx), s * ax + c * ay - (truth[i].y() - ty));
  }
  return sum / static_cast<double>(n);
}

}  // namespace kt::real
