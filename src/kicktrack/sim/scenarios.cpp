// The named scenarios of `kicktrack simulate --scenario` and of bench/accuracy.
// Ranges and their sources: docs/simulator.md. To add a scenario, add one
// entry to the table below.
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {

namespace {

SimulationSettings paper() {
  SimulationSettings s;  // defaults: gentle kicks 5-9 m/s, ICM-20649 at 100 Hz, ±30 g, ±4000 deg/s
  s.scenario = "paper";
  return s;
}

SimulationSettings hard() {
  SimulationSettings s = paper();
  s.scenario = "hard";
  s.motion.kick.peak_speed_mps = {18.0, 30.0};
  s.motion.kick.knee_flexion_deg = {85.0, 115.0};
  s.motion.kick.thigh_extension_deg = {25.0, 40.0};
  s.motion.kick.thigh_contact_deg = {20.0, 35.0};
  s.motion.kick.impact_probability = 0.5;
  // the whip through contact (docs/simulator.md, "Whip")
  s.motion.kick.knee_peak_lead_s = {0.005, 0.015};
  s.motion.kick.knee_contact_rate_share = {0.6, 0.85};
  s.motion.kick.thigh_contact_rate_factor = {2.2, 2.8};
  s.motion.kick.knee_contact_deg = {8.0, 18.0};
  s.motion.kick.knee_lock_deg = {0.0, 4.0};
  s.motion.kick.hip_advance_m = {0.6, 1.2};
  return s;
}

SimulationSettings fast_rate() {
  SimulationSettings s = paper();
  s.scenario = "fast-rate";
  s.sensor.rate_hz = 400.0;
  return s;
}

SimulationSettings any_mount() {
  SimulationSettings s = paper();
  s.scenario = "any-mount";
  s.motion.mount = Mount::Any;
  return s;
}

SimulationSettings session() {
  SimulationSettings s = paper();
  s.scenario = "session";
  s.motion.kicks_min = 3;
  s.motion.kicks_max = 5;
  s.motion.kick.peak_speed_mps = {5.0, 14.0};
  s.sensor.timestamp_jitter_s = 2e-4;
  s.sensor.drop_probability = 0.002;
  return s;
}

/// Kicks out of a run-up: shots, half of them at a ball.
KickRanges runup_kick() {
  KickRanges k;
  k.peak_speed_mps = {10.0, 22.0};
  k.backswing_s = {0.25, 0.40};
  k.knee_flexion_deg = {90.0, 130.0};
  k.hip_advance_m = {0.6, 1.4};
  k.impact_probability = 0.5;
  return k;
}

SimulationSettings runup() {
  SimulationSettings s = paper();
  s.scenario = "runup";
  s.motion.plan = PlanKind::Runup;
  s.motion.lead_still_s = {0.3, 1.0};
  s.motion.runup_kick = runup_kick();
  return s;
}

SimulationSettings training() {
  SimulationSettings s = paper();
  s.scenario = "training";
  s.motion.plan = PlanKind::Training;
  s.motion.lead_still_s = {2.0, 5.0};
  s.motion.kick.peak_speed_mps = {6.0, 20.0};
  s.motion.runup_kick = runup_kick();
  return s;
}

}  // namespace

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> table = {
      {"paper", "gentle instep kicks (5-9 m/s), ICM-20649 errors, 100 Hz, typical mount", paper()},
      {"hard",
       "maximal kicks (18-30 m/s), a whip through contact, 40-190 g past the ±30 g range, half with a ball "
       "impact",
       hard()},
      {"fast-rate", "as paper at 400 Hz (other rates with --rate-hz)", fast_rate()},
      {"any-mount", "as paper with the sensor at a uniformly random orientation on the instep", any_mount()},
      {"session",
       "3-5 kicks (5-14 m/s) with walking steps and still plant phases between them, "
       "time-stamp jitter and dropped samples",
       session()},
      {"runup",
       "2-8 running strides at 3-7 m/s straight into a kick (10-22 m/s, half at a ball), no rest "
       "before it",
       runup()},
      {"training", "2-3 minutes of rests, walks, jogs, sprints and kicks (after a rest, a walk or a run-up)",
       training()},
  };
  return table;
}

SimulationSettings scenario_settings(const std::string& name) {
  std::string names;
  for (const Scenario& s : scenarios()) {
    if (s.name == name) return s.settings;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError({}, "unknown scenario '" + name + "' (expected one of: " + names + ")");
}

}  // namespace kt::sim
