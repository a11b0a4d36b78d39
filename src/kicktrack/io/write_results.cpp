#include "kicktrack/io/write_results.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "kicktrack/io/atomic_dir.hpp"
#include "kicktrack/io/csv_out.hpp"

namespace kt::io {

namespace {

using json = nlohmann::ordered_json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

/// JSON has no NaN: a non-finite number becomes null.
json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json warning_json(const Warning& w) {
  json j = {{"code", w.code}, {"message", w.message}};
  j["time_s"] = w.time_s ? num(*w.time_s) : json(nullptr);
  return j;
}

json kick_json(const KickMetrics& k, std::size_t number, const KickPlausibility* p) {
  json j;
  j["number"] = number;
  j["start_s"] = num(k.start_s);
  j["end_s"] = num(k.end_s);
  j["peak_speed_mps"] = num(k.peak_speed_mps);
  j["peak_speed_time_s"] = num(k.peak_speed_time_s);
  j["peak_speed_position_m"] = vec(k.peak_speed_position_m);
  j["backswing_height_m"] = num(k.backswing_height_m);
  j["backswing_top_time_s"] = num(k.backswing_top_time_s);
  j["backswing_top_position_m"] = vec(k.backswing_top_position_m);
  j["path_length_m"] = num(k.path_length_m);
  j["duration_s"] = num(k.end_s - k.start_s);
  j["saturated_samples"] = k.saturated_samples;
  j["peak_speed_sigma_mps"] = k.peak_speed_sigma_mps ? num(*k.peak_speed_sigma_mps) : json(nullptr);
  j["backswing_height_sigma_m"] = k.backswing_height_sigma_m ? num(*k.backswing_height_sigma_m) : json(nullptr);
  j["kick_direction_world"] = vec(k.kick_direction_world);
  j["flags"] = p ? json(p->flags) : json::array();
  j["rest_tilt_change_deg"] = p && p->rest_tilt_change_deg ? num(*p->rest_tilt_change_deg) : json(nullptr);
  return j;
}

}  // namespace

std::string kick_json_text(const KickMetrics& k, std::size_t number, const KickPlausibility* p) {
  return kick_json(k, number, p).dump();
}

std::string kicks_json(const AnalysisResult& r) {
  json j;
  j["method"] = r.method;
  j["sample_rate_hz"] = num(r.sample_rate_hz);
  j["samples"] = r.recording ? r.recording->size() : 0;
  j["frame"] = r.frame;
  auto text_or_null = [](const std::string& t) { return t.empty() ? json(nullptr) : json(t); };
  j["player"] = text_or_null(r.session.player);
  j["foot"] = text_or_null(r.session.foot);
  j["session_date"] = text_or_null(r.session.session_date);
  if (r.recording) {
    j["source"] = r.recording->source;
    j["format"] = r.recording->format;
    j["duration_s"] = r.recording->size() ? num(r.recording->t_s.back() - r.recording->t_s.front()) : json(0.0);
  }
  j["warnings"] = json::array();
  for (const Warning& w : r.warnings) j["warnings"].push_back(warning_json(w));
  j["kicks"] = json::array();
  for (std::size_t i = 0; i < r.kicks.size(); ++i)
    j["kicks"].push_back(kick_json(r.kicks[i], i + 1, i < r.plausibility.size() ? &r.plausibility[i] : nullptr));
  return j.dump(2) + "\n";
}

void write_trajectory_csv(const Trajectory& tr, const std::filesystem::path& file) {
  TextFile f(file);
  f.write("t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n");
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const Vec3& p = tr.p_world_m[k];
    const Vec3& v = tr.v_world_mps[k];
    f.fixed_row<6, 6, 6, 6, 5, 5, 5>({tr.t_s[k], p.x(), p.y(), p.z(), v.x(), v.y(), v.z()});
  }
  f.close();
}

namespace {

void write_attitude_csv(const Trajectory& tr, const std::filesystem::path& file) {
  TextFile f(file);
  f.write("t_s,qw,qx,qy,qz\n");
  for (std::size_t k = 0; k < tr.q_world_sensor.size(); ++k) {
    const Quat& q = tr.q_world_sensor[k];
    f.fixed_row<6, 7, 7, 7, 7>({tr.t_s[k], q.w(), q.x(), q.y(), q.z()});
  }
  f.close();
}

void write_signals_csv(const ImuRecording& rec, const Reconstruction& recon, const std::filesystem::path& file) {
  TextFile f(file);
  f.write("t_s,ax_mps2,ay_mps2,az_mps2,gx_radps,gy_radps,gz_radps,stationary,saturated,still_test,stance_test\n");
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const Vec3& a = rec.accel_mps2[k];
    const Vec3& g = rec.gyro_radps[k];
    const int still = k < recon.stationary.size() ? recon.stationary[k] : 0;
    const int sat = k < recon.saturated.size() ? recon.saturated[k] : 0;
    // the flags are small integers: 0 decimals gives the same text as "{}"
    // the detector's statistics over its threshold (core/types.hpp); -1 when the method has none
    const double still_test = k < recon.still_test.size() ? recon.still_test[k] : -1.0;
    const double stance_test = k < recon.stance_test.size() ? recon.stance_test[k] : -1.0;
    f.fixed_row<6, 5, 5, 5, 6, 6, 6, 0, 0, 3, 3>(
        {rec.t_s[k], a.x(), a.y(), a.z(), g.x(), g.y(), g.z(), double(still), double(sat), still_test, stance_test});
  }
  f.close();
}

}  // namespace

void write_analysis(const AnalysisResult& r, const std::filesystem::path& dir,
                    const std::function<void(const std::filesystem::path& staging)>& before_commit) {
  AtomicOutputDir out(dir);
  {
    TextFile f(out.file("kicks.json"));
    f.write(kicks_json(r));
    f.close();
  }
  {
    TextFile f(out.file("kicks.csv"));
    f.write(kicks_csv(r));
    f.close();
  }
  if (r.reconstruction) {
    write_trajectory_csv(r.reconstruction->trajectory, out.file("trajectory.csv"));
    if (r.write_attitude && !r.reconstruction->trajectory.q_world_sensor.empty())
      write_attitude_csv(r.reconstruction->trajectory, out.file("attitude.csv"));
    if (r.write_signals && r.recording) write_signals_csv(*r.recording, *r.reconstruction, out.file("signals.csv"));
  }
  if (before_commit) before_commit(out.staging());
  out.commit();
}

}  // namespace kt::io
