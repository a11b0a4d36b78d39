// report_fixture OUT_ANALYSIS_DIR [OUT_VALIDATION_DIR]: writes the analytic
// session (analytic_kick.hpp) as an analysis folder, and optionally a
// validation folder whose video is the truth shifted by a few millimetres, for
// the browser test of the page (tests/report.cmake).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/analytic_kick.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: report_fixture OUT_ANALYSIS_DIR [OUT_VALIDATION_DIR]\n");
    return 2;
  }
  const auto a = kt::test::analytic_kick_session();
  kt::test::write_analysis_files(a, argv[1]);
  if (argc >= 3) {
    const std::filesystem::path v = argv[2];
    std::filesystem::create_directories(v);
    std::ofstream csv(v / "aligned_samples.csv");
    csv << "t_s,imu_x_m,imu_y_m,imu_z_m,video_x_m,video_y_m,video_z_m,imu_vx_mps,imu_vy_mps,imu_vz_mps,"
           "video_vx_mps,video_vy_mps,video_vz_mps\n";
    for (std::size_t i = 0; i < a.trajectory.size(); i += 2) {
      const auto& p = a.trajectory.p_world_m[i];
      const auto& vel = a.trajectory.v_world_mps[i];
      const double t = a.trajectory.t_s[i];
      const double e = 0.004 * std::sin(37.0 * t), f = 0.006 * std::cos(23.0 * t);
      csv << t << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << p.x() - 0.01 * p.z() + e << ',' << p.y() + f
          << ',' << p.z() + 0.5 * e << ',' << vel.x() << ',' << vel.y() << ',' << vel.z() << ',' << vel.x() * 0.97
          << ',' << vel.y() << ',' << vel.z() * 0.97 << '\n';
    }
    nlohmann::json j;
    j["time_offset_s"] = 0.1234;
    j["position_rmse_m"] = 0.012;
    j["velocity_rmse_mps"] = 0.2;
    j["peak_speed_imu_mps"] = a.kicks[0].peak_speed_mps;
    j["peak_speed_video_mps"] = a.kicks[0].peak_speed_mps * 0.97;
    j["peak_speed_error_pct"] = 3.1;
    std::ofstream(v / "validation.json") << j.dump(2) << "\n";
  }
  return 0;
}
