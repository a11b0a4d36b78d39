// The files of `kicktrack simulate`: the contract, byte-for-byte
// reproducibility, read-back through the readers, truth.json vs truth.csv.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "kicktrack/io/read.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/kick/metrics.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "kicktrack/sim/write_simulation.hpp"

namespace kt::sim {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kicktrack-sim-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

int run(const std::string& args) { return std::system((std::string(KICKTRACK_CLI) + " " + args).c_str()); }

TEST(SimulateCli, WritesTheContractFilesReproducibly) {
  const fs::path a = temp_dir("a"), b = temp_dir("b");
  ASSERT_EQ(run("simulate --seed 7 --count 2 --quiet --out " + a.string()), 0);
  ASSERT_EQ(run("simulate --seed 7 --count 2 --quiet --out " + b.string()), 0);
  for (const char* kick : {"kick-7", "kick-8"})
    for (const char* file : {"recording.xio.csv", "recording.hex.txt", "truth.csv", "truth.json"}) {
      ASSERT_TRUE(fs::exists(a / kick / file)) << kick << "/" << file;
      EXPECT_EQ(slurp(a / kick / file), slurp(b / kick / file)) << kick << "/" << file;
    }
  EXPECT_EQ(slurp(a / "kick-7" / "truth.csv").substr(0, 36), "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps");
  EXPECT_NE(slurp(a / "kick-7" / "truth.csv"), slurp(a / "kick-8" / "truth.csv"));
  EXPECT_NE(run("simulate --seed 1 --scenario nonsense --quiet --out " + a.string() + " 2>/dev/null"), 0);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SimulateFiles, ReadBackGivesTheSameRecordingAndTruth) {
  const fs::path dir = temp_dir("c");
  ASSERT_EQ(run("simulate --seed 12 --scenario hard --quiet --out " + dir.string()), 0);
  const Simulation sim = simulate(12, scenario_settings("hard"));
  const fs::path k = dir / "kick-12";

  io::ReadSettings rs;
  const ImuRecording hex = io::read_recording((k / "recording.hex.txt").string(), rs);
  const ImuRecording xio = io::read_recording((k / "recording.xio.csv").string(), rs);
  ASSERT_EQ(hex.size(), sim.recording.size());
  ASSERT_EQ(xio.size(), sim.recording.size());
  for (std::size_t i = 0; i < hex.size(); ++i) {
    EXPECT_NEAR(hex.t_s[i], sim.recording.t_s[i], 1e-9);
    EXPECT_LT((hex.accel_mps2[i] - sim.recording.accel_mps2[i]).norm(), 1e-9) << i;  // exact LSB
    EXPECT_LT((hex.gyro_radps[i] - sim.recording.gyro_radps[i]).norm(), 1e-9) << i;
    EXPECT_LT((xio.accel_mps2[i] - sim.recording.accel_mps2[i]).norm(), 1e-6) << i;
    EXPECT_LT((xio.gyro_radps[i] - sim.recording.gyro_radps[i]).norm(), 1e-6) << i;
  }
  ASSERT_TRUE(hex.accel_full_scale_mps2.has_value());
  EXPECT_NEAR(*hex.accel_full_scale_mps2, *sim.recording.accel_full_scale_mps2, 1e-9);

  // truth.json metrics are kick_metrics of truth.csv
  Reconstruction truth;
  truth.trajectory = io::read_trajectory_csv(k / "truth.csv");
  ASSERT_EQ(truth.trajectory.size(), sim.recording.size());
  const auto j = nlohmann::json::parse(slurp(k / "truth.json"));
  ASSERT_EQ(j["kicks"].size(), sim.kicks.size());
  for (std::size_t i = 0; i < sim.kicks.size(); ++i) {
    const KickMetrics m = kick_metrics(truth, sim.kicks[i].start_index, sim.kicks[i].end_index);
    const auto& jk = j["kicks"][i];
    EXPECT_NEAR(jk["peak_speed_mps"].get<double>(), m.peak_speed_mps, 1e-4);
    EXPECT_NEAR(jk["backswing_height_m"].get<double>(), m.backswing_height_m, 1e-5);
    EXPECT_NEAR(jk["path_length_m"].get<double>(), m.path_length_m, 1e-4);
    EXPECT_NEAR(jk["start_s"].get<double>(), m.start_s, 1e-6);
    EXPECT_NEAR(jk["end_s"].get<double>(), m.end_s, 1e-6);
    EXPECT_GT(jk["saturated_samples"].get<int>(), 0);  // hard kicks saturate
  }
  fs::remove_all(dir);
}

// With time-stamp jitter and dropped samples (session), truth.csv keeps the
// recorded time stamps (like trajectory.csv), so truth.json's times and
// truth.csv agree; t_true_s carries the true instants.
TEST(SimulateFiles, TruthCsvUsesTheRecordedTimeStampsUnderJitter) {
  const fs::path dir = temp_dir("d");
  ASSERT_EQ(run("simulate --seed 3 --scenario session --quiet --out " + dir.string()), 0);
  const Simulation sim = simulate(3, scenario_settings("session"));
  const fs::path k = dir / "kick-3";
  Reconstruction truth;
  truth.trajectory = io::read_trajectory_csv(k / "truth.csv");
  ASSERT_EQ(truth.trajectory.size(), sim.recording.size());
  double max_jitter_s = 0.0;
  for (std::size_t i = 0; i < sim.recording.size(); ++i) {
    EXPECT_NEAR(truth.trajectory.t_s[i], sim.recording.t_s[i], 1e-9);
    max_jitter_s = std::max(max_jitter_s, std::abs(sim.recording.t_s[i] - sim.truth_t_s[i]));
  }
  EXPECT_GT(max_jitter_s, 1e-5);  // the session scenario does jitter
  std::istringstream csv(slurp(k / "truth.csv"));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,t_true_s");
  std::getline(csv, row);
  std::getline(csv, row);  // second sample
  EXPECT_NEAR(std::stod(row.substr(row.rfind(',') + 1)), sim.truth_t_s[1], 1e-7);
  const auto j = nlohmann::json::parse(slurp(k / "truth.json"));
  ASSERT_EQ(j["kicks"].size(), sim.kicks.size());
  ASSERT_GE(sim.kicks.size(), 3u);
  for (std::size_t i = 0; i < sim.kicks.size(); ++i) {
    const KickMetrics m = kick_metrics(truth, sim.kicks[i].start_index, sim.kicks[i].end_index);
    EXPECT_NEAR(j["kicks"][i]["start_s"].get<double>(), m.start_s, 1e-6);
    EXPECT_NEAR(j["kicks"][i]["peak_speed_time_s"].get<double>(), m.peak_speed_time_s, 1e-6);
    EXPECT_NEAR(j["kicks"][i]["peak_speed_mps"].get<double>(), m.peak_speed_mps, 1e-4);
  }
  fs::remove_all(dir);
}

// The runup and training files read back through the readers, and truth.json
// lists every kick (with what it comes out of), every stance and every stride.
TEST(SimulateFiles, RunupAndTrainingReadBackWithTheirMotions) {
  for (const std::string scenario : {"runup", "training"}) {
    const fs::path dir = temp_dir("e-" + scenario);
    ASSERT_EQ(run("simulate --seed 5 --scenario " + scenario + " --quiet --out " + dir.string()), 0);
    const Simulation sim = simulate(5, scenario_settings(scenario));
    const fs::path k = dir / "kick-5";
    io::ReadSettings rs;
    for (const char* file : {"recording.hex.txt", "recording.xio.csv"}) {
      const ImuRecording r = io::read_recording((k / file).string(), rs);
      ASSERT_EQ(r.size(), sim.recording.size()) << scenario << " " << file;
      double worst = 0.0;
      for (std::size_t i = 0; i < r.size(); ++i)
        worst = std::max({worst, (r.accel_mps2[i] - sim.recording.accel_mps2[i]).norm(),
                          (r.gyro_radps[i] - sim.recording.gyro_radps[i]).norm()});
      EXPECT_LT(worst, 1e-6) << scenario << " " << file;
    }
    Reconstruction truth;
    truth.trajectory = io::read_trajectory_csv(k / "truth.csv");
    ASSERT_EQ(truth.trajectory.size(), sim.recording.size());
    const auto j = nlohmann::json::parse(slurp(k / "truth.json"));
    ASSERT_EQ(j["kicks"].size(), sim.kicks.size());
    ASSERT_EQ(j["truth_kicks"].size(), sim.kicks.size());
    std::set<std::string> approaches;
    for (std::size_t i = 0; i < sim.kicks.size(); ++i) {
      const KickMetrics m = kick_metrics(truth, sim.kicks[i].start_index, sim.kicks[i].end_index);
      EXPECT_NEAR(j["kicks"][i]["peak_speed_mps"].get<double>(), m.peak_speed_mps, 1e-4);
      EXPECT_NEAR(j["kicks"][i]["backswing_height_m"].get<double>(), m.backswing_height_m, 1e-5);
      approaches.insert(j["truth_kicks"][i]["approach"].get<std::string>());
    }
    std::size_t strides = 0, stances = 0;
    for (const Segment& s : sim.plan.segments)
      if (s.kind == SegmentKind::Run) {
        strides += s.run->strides.size();
        stances += s.run->stances.size() - 1;
      }
    EXPECT_EQ(j["truth_strides"].size(), strides);
    EXPECT_EQ(j["truth_stances"].size(), stances);
    EXPECT_EQ(j["truth_segments"].size(), sim.plan.segments.size());
    for (const auto& st : j["truth_strides"]) {
      EXPECT_GE(st["speed_mps"].get<double>(), 3.0 - 1e-9);
      EXPECT_LE(st["stance_s"].get<double>(), 0.2 + 1e-9);
    }
    if (scenario == "runup") {
      EXPECT_EQ(approaches, std::set<std::string>{"run"});
    } else {
      EXPECT_EQ(approaches, (std::set<std::string>{"rest", "walk", "run"}));
    }
    fs::remove_all(dir);
  }
}

// The kick scenarios' truth.json keeps its layout: no motion lists.
TEST(SimulateFiles, KickScenariosHaveNoMotionLists) {
  const Simulation sim = simulate(104, scenario_settings("paper"));
  const auto j = nlohmann::json::parse(truth_json(sim));
  EXPECT_FALSE(j.contains("truth_strides"));
  EXPECT_FALSE(j["truth_kicks"][0].contains("approach"));
}

}  // namespace
}  // namespace kt::sim
