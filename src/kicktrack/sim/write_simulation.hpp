#pragma once
// The folder `kicktrack simulate` writes for one seed (the CLI contract):
//   recording.xio.csv   x-io CSV (deg/s, g)
//   recording.hex.txt   ICM-20649 raw hex at the simulated full-scale setting
//   recording.highg.csv only with the high-g channel (SimulationSettings::high_g):
//                       generic CSV "t,ax,ay,az,gx,gy,gz,hax,hay,haz", t in s,
//                       accelerometers in g (main part, then the high-g part),
//                       gyro in deg/s; the same samples as the other recordings
//   truth.csv           t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,t_true_s
//                       one row per recorded sample, output frame (simulate.hpp);
//                       t_s the recorded time stamp (as in trajectory.csv), t_true_s
//                       the true instant of the sample (differs by the time-stamp jitter)
//   truth.json          kicks.json layout (io::kicks_json) with method "truth":
//                       {"kicks": [...]} with exactly the metric names of kicks.json,
//                       plus "seed", "scenario" and "truth_kicks" (true start/end times,
//                       target peak speed)
// Written atomically (io::AtomicOutputDir).
#include <filesystem>
#include <functional>
#include <string>

#include "kicktrack/sim/simulate.hpp"

namespace kt::sim {

/// truth.csv text.
std::string truth_csv(const Simulation& sim);
/// truth.json text.
std::string truth_json(const Simulation& sim);
/// recording.highg.csv text (throws std::logic_error when the channel is off).
std::string high_g_csv(const Simulation& sim);
/// Writes the files into `dir` (created; an earlier output there is replaced as
/// a whole). `before_commit`, when given, writes more files into the staging
/// folder before the output is moved into place (all or nothing).
void write_simulation(const Simulation& sim, const std::filesystem::path& dir,
                      const std::function<void(const std::filesystem::path& staging)>& before_commit = {});

}  // namespace kt::sim
