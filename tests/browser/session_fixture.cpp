// A long training session for the report's browser test, as x-io CSV:
//   session_fixture OUT.csv DURATION_S RATE_HZ [SEEDS [FIRST_SEED]]
// Simulated sessions (`kicktrack simulate --scenario session`, SEEDS of them in turn from
// FIRST_SEED on, defaults 12 and 1:
// 3-5 kicks of 5-14 m/s with walking steps and still plant phases, the
// ICM-20649's errors) are joined end to end until DURATION_S. Each seed has its
// own rest pose on the foot; every part is turned so that its first rest has the
// first part's tilt, so the joins are not a sensor that moved on the foot (which
// kicks.json would rightly flag); each seed is its own sensor, so the gyro and
// accelerometer offsets change at every join.
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/sim/simulate.hpp"

int main(int argc, char** argv) {
  if (argc < 4 || argc > 6) {
    std::fprintf(stderr, "usage: session_fixture OUT.csv DURATION_S RATE_HZ [SEEDS [FIRST_SEED]]\n");
    return 2;
  }
  const double duration_s = std::stod(argv[2]), rate_hz = std::stod(argv[3]);
  const std::uint64_t seeds = argc >= 5 ? std::stoull(argv[4]) : 12;
  const std::uint64_t first_seed = argc == 6 ? std::stoull(argv[5]) : 1;
  kt::sim::SimulationSettings s = kt::sim::scenario_settings("session");
  s.sensor.rate_hz = rate_hz;
  s.validate();
  kt::ImuRecording rec;
  kt::Vec3 g_first = kt::Vec3::Zero();
  double offset_s = 0.0;
  bool full = false;
  // `seeds` distinct sessions, repeated (simulating is the slow part). A session that touches the
  // accelerometer's full scale is left out: turned, its clipped samples would no longer sit on a
  // rail, and nothing could tell them from true values.
  std::vector<kt::ImuRecording> parts;
  for (std::uint64_t seed = first_seed; parts.size() < seeds; ++seed) {
    kt::ImuRecording r = kt::sim::simulate(seed, s).recording;
    bool clipped = false;
    for (const kt::Vec3& a : r.accel_mps2) clipped = clipped || a.cwiseAbs().maxCoeff() > 0.9 * 30.0 * 9.80665;
    if (!clipped) parts.push_back(std::move(r));
  }
  for (std::uint64_t i = 0; !full; ++i) {
    const kt::ImuRecording& part = parts[i % seeds];
    kt::Vec3 g = kt::Vec3::Zero();  // the first rest's specific force (the first 0.3 s are still)
    for (std::size_t i = 0; i < part.size() && part.t_s[i] - part.t_s.front() < 0.3; ++i) g += part.accel_mps2[i];
    if (i == 0) {
      g_first = g;
      rec.format = part.format;
      rec.nominal_rate_hz = part.nominal_rate_hz;
    }
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(g, g_first);
    for (std::size_t i = 0; i < part.size(); ++i) {
      const double t = part.t_s[i] - part.t_s.front() + offset_s;
      if (t >= duration_s) {
        full = true;
        break;
      }
      rec.t_s.push_back(t);
      rec.accel_mps2.push_back(turn * part.accel_mps2[i]);
      rec.gyro_radps.push_back(turn * part.gyro_radps[i]);
    }
    offset_s = rec.t_s.back() + 1.0 / rate_hz;
  }
  std::filesystem::create_directories(std::filesystem::path(argv[1]).parent_path());
  kt::io::write_xio_csv(rec, argv[1]);
  std::printf("%s: %zu samples, %.0f s at %.0f Hz\n", argv[1], rec.size(), rec.t_s.back(), rate_hz);
  return 0;
}
