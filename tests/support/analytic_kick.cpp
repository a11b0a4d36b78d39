#include "support/analytic_kick.hpp"

#include <fmt/format.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

namespace kt::test {
namespace {

constexpr double kG = 9.80665;

struct KickShape {
  double t0 = 0.0;                  ///< start time (s)
  Vec3 p0 = Vec3::Zero();           ///< rest position before the kick
  double psi = 0.0;                 ///< kick direction (rad about z)
  double psi_before = 0.0;          ///< heading of the sensor before the kick (turns to psi during it)
  double th_b = 1.403, th_f = 1.0;  ///< backswing and forward-swing angles (rad)
  double L = 0.9, D = 0.6;          ///< leg length, forward step (m)
  double Tb = 0.5, Tf = 0.3, Tt = 0.5;
  double duration() const { return Tb + Tf + Tt; }
};

/// Minimum jerk from a to b over [0, T]: a + (b - a)(10 s^3 - 15 s^4 + 6 s^5).
double min_jerk(double a, double b, double t, double T) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  return a + (b - a) * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

double angle(const KickShape& k, double t) {
  if (t < k.Tb) return min_jerk(0.0, -k.th_b, t, k.Tb);
  if (t < k.Tb + k.Tf) return min_jerk(-k.th_b, k.th_f, t - k.Tb, k.Tf);
  return min_jerk(k.th_f, 0.0, t - k.Tb - k.Tf, k.Tt);
}

struct Pose {
  Vec3 p;
  Quat q;
};

/// Pose at absolute time t of a session made of `kicks` (rest elsewhere).
Pose pose_at(const std::vector<KickShape>& kicks, double t) {
  Vec3 p = Vec3::Zero();
  for (const auto& k : kicks) {
    const double u = t - k.t0;
    if (u <= 0.0) return {k.p0, Quat(Eigen::AngleAxisd(k.psi_before, Vec3::UnitZ()))};
    if (u >= k.duration()) {
      p = k.p0 + rot_z(k.psi) * Vec3(k.D, 0.0, 0.0);
      continue;
    }
    const double th = angle(k, u);
    const double d = min_jerk(0.0, k.D, u, k.duration());
    const double w = 0.08 * std::pow(std::sin(std::numbers::pi * u / k.duration()), 2);
    const Vec3 local(d + k.L * std::sin(th), w, k.L * (1.0 - std::cos(th)));
    const double yaw = min_jerk(k.psi_before, k.psi, u, k.duration());
    const Quat q = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(th, Vec3::UnitY()));
    return {k.p0 + rot_z(k.psi) * local, q};
  }
  return {p, Quat(Eigen::AngleAxisd(kicks.empty() ? 0.0 : kicks.back().psi, Vec3::UnitZ()))};
}

}  // namespace

io::AnalysisDir analytic_kick_session(const AnalyticKickSettings& s) {
  std::vector<KickShape> shapes;
  double t = s.rest_s;
  Vec3 p0 = Vec3::Zero();
  for (int i = 0; i < s.kicks; ++i) {
    KickShape k;
    k.t0 = t;
    k.p0 = p0;
    k.psi = 0.35 * i;  // later kicks turn left
    k.psi_before = shapes.empty() ? 0.0 : shapes.back().psi;
    k.th_b = 1.403 - 0.25 * i;  // and have a lower backswing
    k.Tf = 0.3 + 0.05 * i;
    shapes.push_back(k);
    t += k.duration() + s.rest_s;
    p0 = k.p0 + rot_z(k.psi) * Vec3(k.D, 0.0, 0.0);
  }
  const double total_s = t;
  const double h = 1e-5;
  io::AnalysisDir a;
  a.dir = "analytic";
  a.method = "analytic";
  a.frame = "world";
  a.sample_rate_hz = s.rate_hz;
  const auto n = static_cast<std::size_t>(std::floor(total_s * s.rate_hz)) + 1;
  a.signals.source = "analytic";
  a.signals.format = "simulated";
  a.signals.nominal_rate_hz = s.rate_hz;
  a.signals.accel_full_scale_mps2 = s.accel_full_scale_mps2;
  for (std::size_t i = 0; i < n; ++i) {
    const double ti = static_cast<double>(i) / s.rate_hz;
    const Pose P = pose_at(shapes, ti), Pm = pose_at(shapes, ti - h), Pp = pose_at(shapes, ti + h);
    const Vec3 v = (Pp.p - Pm.p) / (2 * h);
    const Vec3 acc = (Pp.p - 2 * P.p + Pm.p) / (h * h);
    Vec3 f = P.q.conjugate() * (acc + Vec3(0, 0, kG));
    const Vec3 w = quat_log(P.q.conjugate() * Pp.q) / h;
    std::uint8_t sat = 0;
    for (int ax = 0; ax < 3; ++ax)
      if (std::abs(f[ax]) >= s.accel_full_scale_mps2) {
        f[ax] = std::copysign(s.accel_full_scale_mps2, f[ax]);
        sat |= static_cast<std::uint8_t>(1u << ax);
      }
    bool moving = false;
    for (const auto& k : shapes) moving = moving || (ti > k.t0 && ti < k.t0 + k.duration());
    a.trajectory.t_s.push_back(ti);
    a.trajectory.p_world_m.push_back(P.p);
    a.trajectory.v_world_mps.push_back(v);
    a.trajectory.q_world_sensor.push_back(P.q);
    a.signals.t_s.push_back(ti);
    a.signals.accel_mps2.push_back(f);
    a.signals.gyro_radps.push_back(w);
    a.stationary.push_back(moving ? 0 : 1);
    a.saturated.push_back(sat);
  }
  const auto& tr = a.trajectory;
  for (const auto& k : shapes) {
    KickMetrics m;
    m.start_index = static_cast<std::size_t>(std::ceil(k.t0 * s.rate_hz));
    m.end_index = static_cast<std::size_t>(std::floor((k.t0 + k.duration()) * s.rate_hz));
    m.start_s = tr.t_s[m.start_index];
    m.end_s = tr.t_s[m.end_index];
    m.peak_index = m.start_index;
    for (std::size_t i = m.start_index; i <= m.end_index; ++i) {
      if (tr.v_world_mps[i].norm() > tr.v_world_mps[m.peak_index].norm()) m.peak_index = i;
      if (i > m.start_index) m.path_length_m += (tr.p_world_m[i] - tr.p_world_m[i - 1]).norm();
      m.saturated_samples += a.saturated[i] != 0;
    }
    m.backswing_top_index = m.start_index;
    for (std::size_t i = m.start_index; i <= m.peak_index; ++i)
      if (tr.p_world_m[i].z() > tr.p_world_m[m.backswing_top_index].z()) m.backswing_top_index = i;
    m.peak_speed_mps = tr.v_world_mps[m.peak_index].norm();
    m.peak_speed_time_s = tr.t_s[m.peak_index];
    m.peak_speed_position_m = tr.p_world_m[m.peak_index];
    m.backswing_top_time_s = tr.t_s[m.backswing_top_index];
    m.backswing_top_position_m = tr.p_world_m[m.backswing_top_index];
    m.backswing_height_m = m.backswing_top_position_m.z() - k.p0.z();
    m.kick_direction_world = rot_z(k.psi) * Vec3::UnitX();
    a.kicks.push_back(m);
  }
  return a;
}

void write_analysis_files(const io::AnalysisDir& a, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  nlohmann::json j;
  j["method"] = a.method;
  j["frame"] = a.frame;
  j["sample_rate_hz"] = a.sample_rate_hz;
  j["samples"] = a.trajectory.size();
  j["warnings"] = nlohmann::json::array();
  j["kicks"] = nlohmann::json::array();
  for (const auto& m : a.kicks) {
    auto v3 = [](const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
    j["kicks"].push_back({{"start_s", m.start_s},
                          {"end_s", m.end_s},
                          {"peak_speed_mps", m.peak_speed_mps},
                          {"peak_speed_time_s", m.peak_speed_time_s},
                          {"peak_speed_position_m", v3(m.peak_speed_position_m)},
                          {"backswing_height_m", m.backswing_height_m},
                          {"backswing_top_time_s", m.backswing_top_time_s},
                          {"backswing_top_position_m", v3(m.backswing_top_position_m)},
                          {"path_length_m", m.path_length_m},
                          {"saturated_samples", m.saturated_samples},
                          {"kick_direction_world", v3(m.kick_direction_world)}});
  }
  std::ofstream(dir / "kicks.json") << j.dump(2) << "\n";
  std::ofstream tr(dir / "trajectory.csv"), at(dir / "attitude.csv"), sg(dir / "signals.csv");
  tr << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  at << "t_s,qw,qx,qy,qz\n";
  sg << "t_s,ax_mps2,ay_mps2,az_mps2,gx_radps,gy_radps,gz_radps,stationary,saturated\n";
  const auto& T = a.trajectory;
  for (std::size_t i = 0; i < T.size(); ++i) {
    const Vec3& p = T.p_world_m[i];
    const Vec3& v = T.v_world_mps[i];
    const Quat& q = T.q_world_sensor[i];
    tr << fmt::format("{:.6f},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g}\n", T.t_s[i], p.x(), p.y(), p.z(), v.x(), v.y(),
                      v.z());
    at << fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{:.9g}\n", T.t_s[i], q.w(), q.x(), q.y(), q.z());
    const Vec3& f = a.signals.accel_mps2[i];
    const Vec3& w = a.signals.gyro_radps[i];
    sg << fmt::format("{:.6f},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{},{}\n", T.t_s[i], f.x(), f.y(), f.z(), w.x(),
                      w.y(), w.z(), a.stationary[i], a.saturated[i]);
  }
}

}  // namespace kt::test
