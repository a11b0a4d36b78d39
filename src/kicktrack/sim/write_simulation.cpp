#include "kicktrack/sim/write_simulation.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "kicktrack/core/units.hpp"

#include "kicktrack/io/atomic_dir.hpp"
#include "kicktrack/io/csv_out.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/io/write_results.hpp"

namespace kt::sim {

std::string truth_csv(const Simulation& sim) {
  const Trajectory& tr = sim.truth.trajectory;
  // t_s is the recorded time stamp of the sample (as in recording.*, trajectory.csv and
  // truth.json), t_true_s the instant the truth is taken at (they differ by the jitter).
  std::string out = "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,t_true_s\n";
  out.reserve(out.size() + tr.size() * 110);
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const Vec3& p = tr.p_world_m[k];
    const Vec3& v = tr.v_world_mps[k];
    const Quat& q = tr.q_world_sensor[k];
    fmt::format_to(std::back_inserter(out),
                   "{:.6f},{:.7f},{:.7f},{:.7f},{:.6f},{:.6f},{:.6f},{:.9f},{:.9f},{:.9f},{:.9f},{:.7f}\n", tr.t_s[k],
                   p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), q.w(), q.x(), q.y(), q.z(), sim.truth_t_s[k]);
  }
  return out;
}

namespace {

const char* approach_name(Approach a) {
  switch (a) {
    case Approach::Rest:
      return "rest";
    case Approach::Walk:
      return "walk";
    case Approach::Run:
      return "run";
  }
  return "rest";
}

const char* segment_name(SegmentKind k) {
  switch (k) {
    case SegmentKind::Kick:
      return "kick";
    case SegmentKind::Step:
      return "walk_step";
    case SegmentKind::Run:
      return "run";
  }
  return "kick";
}

/// The motions of a run-up or training plan: every segment, and the stances and strides of every run.
void add_motions(const Simulation& sim, nlohmann::json& j) {
  nlohmann::json segments = nlohmann::json::array(), stances = nlohmann::json::array(),
                 strides = nlohmann::json::array();
  int run_index = 0;
  for (const Segment& s : sim.plan.segments) {
    nlohmann::json seg = {{"kind", segment_name(s.kind)}, {"start_s", s.t0_s}, {"end_s", s.end_s()}};
    if (s.kind == SegmentKind::Kick) {
      seg["approach"] = approach_name(s.approach);
      if (s.truth_start_s >= 0.0) seg["truth_start_s"] = s.truth_start_s;
    }
    if (s.kind == SegmentKind::Run) {
      const RunMotion& run = *s.run;
      seg["run"] = run_index;
      seg["ends_in"] = run.end == RunEnd::Kick ? "kick" : "rest";
      for (std::size_t i = 1; i < run.stances.size(); ++i) {
        const Stance& st = run.stances[i];
        const bool stays = i + 1 == run.stances.size() && run.end == RunEnd::Stop;
        nlohmann::json js = {{"run", run_index},
                             {"touchdown_s", s.t0_s + st.touchdown_s},
                             {"flat_s", s.t0_s + st.flat_s},
                             {"heel_off_s", stays ? nlohmann::json(nullptr) : nlohmann::json(s.t0_s + st.heel_off_s)},
                             {"toe_off_s", stays ? nlohmann::json(nullptr) : nlohmann::json(s.t0_s + st.toe_off_s)}};
        stances.push_back(js);
      }
      for (std::size_t i = 0; i < run.strides.size(); ++i) {
        const Stride& sr = run.strides[i];
        strides.push_back({{"run", run_index},
                           {"start_s", s.t0_s + run.stances[i + 1].flat_s},
                           {"end_s", s.t0_s + run.stances[i + 2].flat_s},
                           {"speed_mps", sr.speed_mps},
                           {"length_m", sr.length_m},
                           {"stance_s", sr.stance_s},
                           {"swing_s", sr.swing_s}});
      }
      ++run_index;
    }
    segments.push_back(seg);
  }
  j["truth_segments"] = segments;
  j["truth_stances"] = stances;
  j["truth_strides"] = strides;
}

}  // namespace

std::string high_g_csv(const Simulation& sim) {
  const ImuRecording& rec = sim.recording;
  if (sim.high_g_accel_mps2.size() != rec.size())
    throw std::logic_error("high_g_csv: the simulation has no high-g channel");
  std::string out = "t,ax,ay,az,gx,gy,gz,hax,hay,haz\n";
  out.reserve(out.size() + rec.size() * 120);
  const double g = kStandardGravity_mps2;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const Vec3 a = rec.accel_mps2[k] / g, w = rec.gyro_radps[k] * kRadToDeg, h = sim.high_g_accel_mps2[k] / g;
    // 1/1024 g and 0.049 g steps are exact in 10 significant digits; 1/8.2 deg/s to 1e-9
    fmt::format_to(std::back_inserter(out),
                   "{:.6f},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", rec.t_s[k],
                   a.x(), a.y(), a.z(), w.x(), w.y(), w.z(), h.x(), h.y(), h.z());
  }
  return out;
}

std::string truth_json(const Simulation& sim) {
  io::AnalysisResult r;
  r.method = "truth";
  r.sample_rate_hz = sim.settings.sensor.rate_hz;
  r.recording = &sim.recording;
  r.reconstruction = &sim.truth;
  for (const TrueKick& k : sim.kicks) r.kicks.push_back(k.metrics);
  nlohmann::json j = nlohmann::json::parse(io::kicks_json(r));
  j["seed"] = sim.seed;
  j["scenario"] = sim.settings.scenario;
  j["ideal"] = sim.settings.sensor.ideal;
  j["sensor"] = {
      {"lowpass_group_delay_s", sim.settings.sensor.lowpass_group_delay_s},
      {"accel_analog_clip_g",
       {sim.accel_analog_clip_mps2.x() / kStandardGravity_mps2, sim.accel_analog_clip_mps2.y() / kStandardGravity_mps2,
        sim.accel_analog_clip_mps2.z() / kStandardGravity_mps2}},
      {"high_g_range_g", sim.high_g_accel_mps2.empty() ? 0.0 : sim.settings.high_g.range_g}};
  nlohmann::json tk = nlohmann::json::array();
  const bool motions = sim.settings.motion.plan != PlanKind::Kicks;
  for (const TrueKick& k : sim.kicks) {
    nlohmann::json e = {
        {"motion_start_s", k.start_s}, {"motion_end_s", k.end_s}, {"target_peak_speed_mps", k.target_peak_speed_mps}};
    if (motions) e["approach"] = approach_name(k.approach);
    tk.push_back(e);
  }
  j["truth_kicks"] = tk;
  if (motions) add_motions(sim, j);
  return j.dump(2) + "\n";
}

void write_simulation(const Simulation& sim, const std::filesystem::path& dir,
                      const std::function<void(const std::filesystem::path& staging)>& before_commit) {
  io::AtomicOutputDir out(dir);
  io::write_xio_csv(sim.recording, out.file("recording.xio.csv").string());
  io::write_icm20649_hex(sim.recording, out.file("recording.hex.txt").string(), sim.settings.sensor.accel_range_g,
                         sim.settings.sensor.gyro_range_dps);
  if (!sim.high_g_accel_mps2.empty()) {
    io::TextFile f(out.file("recording.highg.csv"));
    f.write(high_g_csv(sim));
    f.close();
  }
  {
    io::TextFile f(out.file("truth.csv"));
    f.write(truth_csv(sim));
    f.close();
  }
  {
    io::TextFile f(out.file("truth.json"));
    f.write(truth_json(sim));
    f.close();
  }
  if (before_commit) before_commit(out.staging());
  out.commit();
}

}  // namespace kt::sim
