// bench_timing: which sample timing and delay gaitmap's NilsPods show against
// motion capture (docs/input-formats.md, "Sample timing").
//
// Two measurements per foot, each a scan of a time shift d of the IMU against
// the mocap (both files start at the same instant, SOURCE.md):
//  * the sensor alone: |gyro|(t + d) against the mocap foot's angular rate |w_m|(t)
//    (the foot frame from the heel, toe and 5th-metatarsal markers, w_m from
//    R(t+h) R(t-h)^T by central difference), no integration involved;
//  * the reconstruction: the smoothed method's speed |v|(t + d) against the speed
//    of the heel/5th-metatarsal midpoint (central difference).
// A sample that is the signal at its time stamp gives d = 0; the mean of the
// interval ending at its stamp gives d = half a sample (2.44 ms at 204.8 Hz);
// a group delay adds to it. Prints the RMS difference per shift and the best shift.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "kicktrack/motion/method.hpp"
#include "support/real_data.hpp"

using namespace kt;

namespace {

/// Linear interpolation of y (on t = i / rate) at time tau; NaN outside.
double at(const std::vector<double>& y, double rate_hz, double tau) {
  const double x = tau * rate_hz;
  if (x < 0.0 || x >= static_cast<double>(y.size() - 1)) return NAN;
  const auto i = static_cast<std::size_t>(x);
  const double a = x - static_cast<double>(i);
  return (1.0 - a) * y[i] + a * y[i + 1];
}

Mat3 foot_frame(const std::array<Vec3, 6>& r, bool left) {
  const Vec3 heel = r[left ? real::Mocap::LHeel : real::Mocap::RHeel],
             toe = r[left ? real::Mocap::LToe : real::Mocap::RToe],
             fm5 = r[left ? real::Mocap::LFm5 : real::Mocap::RFm5];
  const Vec3 x = (toe - heel).normalized();
  const Vec3 z = x.cross(fm5 - heel).normalized();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

struct Scan {
  std::vector<double> shift_ms, rms;
  double best_ms = 0.0, best_rms = HUGE_VAL;
};

/// RMS of truth(t_r) - imu(t_r + d) over the mocap rows where both exist, for d in [-40, 40] ms.
Scan scan(const std::vector<double>& truth, const std::vector<double>& imu, double imu_rate_hz) {
  Scan s;
  for (double d_ms = -40.0; d_ms <= 40.0 + 1e-9; d_ms += 0.5) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < truth.size(); ++r) {
      const double y = at(imu, imu_rate_hz, static_cast<double>(r) / real::kGaitmapMocapRateHz + d_ms * 1e-3);
      if (!std::isfinite(y) || !std::isfinite(truth[r])) continue;
      sum += (y - truth[r]) * (y - truth[r]);
      ++n;
    }
    const double rms = n ? std::sqrt(sum / static_cast<double>(n)) : NAN;
    s.shift_ms.push_back(d_ms);
    s.rms.push_back(rms);
    if (rms < s.best_rms) s.best_rms = rms, s.best_ms = d_ms;
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = KICKTRACK_SHARED_DATA;
  const std::string json_path = argc > 1 ? argv[1] : "bench_timing.json";
  try {
    const real::Mocap mocap = real::read_gaitmap_mocap(root);
    const double h = 1.0 / real::kGaitmapMocapRateHz;
    nlohmann::json out;
    for (int foot = 0; foot < 2; ++foot) {
      const bool left = foot == 0;
      const char* name = left ? "left" : "right";
      // mocap angular rate and marker-midpoint speed per row
      const std::size_t n = mocap.rows.size();
      std::vector<double> w_m(n, NAN), v_m(n, NAN);
      for (std::size_t r = 1; r + 1 < n; ++r) {
        const auto &a = mocap.rows[r - 1], &b = mocap.rows[r + 1];
        bool ok = true;
        for (int k = 0; k < 6; ++k) ok = ok && a[k].allFinite() && b[k].allFinite();
        if (!ok) continue;
        const Eigen::AngleAxisd d(Mat3(foot_frame(b, left) * foot_frame(a, left).transpose()));
        w_m[r] = d.angle() / (2.0 * h);
        const int heel = left ? real::Mocap::LHeel : real::Mocap::RHeel,
                  fm5 = left ? real::Mocap::LFm5 : real::Mocap::RFm5;
        v_m[r] = (0.5 * (b[heel] + b[fm5]) - 0.5 * (a[heel] + a[fm5])).norm() / (2.0 * h);
      }
      ImuRecording rec = real::read_gaitmap(root, left);
      std::vector<double> w_imu(rec.size());
      for (std::size_t k = 0; k < rec.size(); ++k) w_imu[k] = rec.gyro_radps[k].norm();
      const Scan sw = scan(w_m, w_imu, real::kGaitmapRateHz);
      MethodSettings ms;
      ms.method = Method::Smoothed;
      rec.sample_timing = SampleTiming::Instant;
      rec.sensor_delay_s = 0.0;
      const Reconstruction rc = reconstruct(rec, ms);
      std::vector<double> v_imu(rc.trajectory.size());
      for (std::size_t k = 0; k < v_imu.size(); ++k) v_imu[k] = rc.trajectory.v_world_mps[k].norm();
      const Scan sv = scan(v_m, v_imu, real::kGaitmapRateHz);
      std::printf(
          "gaitmap %-5s foot: |gyro| vs mocap |w|: best shift %+5.1f ms (rms %.3f rad/s; at 0 ms %.3f, at +2.44 ms %.3f)\n",
          name, sw.best_ms, sw.best_rms, sw.rms[80], 0.5 * (sw.rms[84] + sw.rms[85]));
      std::printf(
          "gaitmap %-5s foot: speed vs mocap (smoothed, samples as instants): best shift %+5.1f ms (rms %.3f m/s; at 0 ms %.3f)\n",
          name, sv.best_ms, sv.best_rms, sv.rms[80]);
      out[name] = {{"gyro_best_shift_ms", sw.best_ms},
                   {"gyro_rms_radps", sw.rms},
                   {"speed_best_shift_ms", sv.best_ms},
                   {"speed_rms_mps", sv.rms},
                   {"shift_ms", sw.shift_ms}};
    }
    std::ofstream(json_path) << out.dump(1) << "\n";
    std::printf("wrote %s\n", json_path.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_timing: %s\n", e.what());
    return 1;
  }
  return 0;
}
