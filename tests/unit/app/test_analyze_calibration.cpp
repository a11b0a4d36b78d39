// `kicktrack analyze --calibration FILE.json` and `kicktrack simulate
// --scenario calibration` end to end: a simulated kick and a calibration
// recording made with the same sensor, both as ICM-20649 hex.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "kicktrack/sim/simulate.hpp"

namespace kt::calib {
namespace {
namespace fs = std::filesystem;

struct CliRun {
  int rc = -1;
  std::string err;
};

CliRun run_cli(const std::string& args, const fs::path& err_file) {
  const std::string cmd = std::string(KICKTRACK_CLI) + " " + args + " > /dev/null 2> " + err_file.string();
  const int rc = std::system(cmd.c_str());
  CliRun r;
  r.rc = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

class AnalyzeCalibrationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("kt_analyze_calib_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliRun cli(const std::string& args) { return run_cli(args, dir_ / "stderr.txt"); }
  fs::path dir_;
};

TEST_F(AnalyzeCalibrationCli, AppliesTheCalibrationAndRejectsBadOnes) {
  // kick-43 and calibration-43 are recorded by the same simulated sensor; the
  // ±16 g calibration by the same sensor at another range setting.
  ASSERT_EQ(cli("simulate --seed 43 --out " + dir_.string()).rc, 0);
  ASSERT_EQ(cli("simulate --scenario calibration --seed 43 --out " + dir_.string()).rc, 0);
  ASSERT_EQ(cli("simulate --scenario calibration --seed 43 --accel-range-g 16 --out " + (dir_ / "r16").string()).rc, 0);
  const std::string kick = (dir_ / "kick-43" / "recording.hex.txt").string();
  ASSERT_EQ(cli("calibrate " + (dir_ / "calibration-43" / "recording.hex.txt").string() + " --out " +
                (dir_ / "cal30.json").string())
                .rc,
            0);
  ASSERT_EQ(cli("calibrate " + (dir_ / "r16" / "calibration-43" / "recording.hex.txt").string() +
                " --accel-range-g 16 --out " + (dir_ / "cal16.json").string())
                .rc,
            0);
  EXPECT_EQ(read_json(dir_ / "cal16.json")["accel_range_g"], 16);

  const CliRun plain = cli("analyze " + kick + " --out " + (dir_ / "plain").string());
  ASSERT_EQ(plain.rc, 0) << plain.err;
  const CliRun cal = cli("analyze " + kick + " --calibration " + (dir_ / "cal30.json").string() + " --out " +
                         (dir_ / "calibrated").string());
  ASSERT_EQ(cal.rc, 0) << cal.err;
  const nlohmann::json ktruth = read_json(dir_ / "kick-43" / "truth.json");
  const nlohmann::json kp = read_json(dir_ / "plain" / "kicks.json");
  const nlohmann::json kc = read_json(dir_ / "calibrated" / "kicks.json");
  ASSERT_EQ(ktruth["kicks"].size(), 1u);
  // Calibrated, the paper method finds the one true kick and its peak speed
  // (measured: 8.47 vs 8.48 m/s); uncalibrated, the residual gravity of the
  // uncorrected bias spoils it (measured: no kick found).
  ASSERT_EQ(kc["kicks"].size(), 1u);
  const double truth = ktruth["kicks"][0]["peak_speed_mps"].get<double>();
  EXPECT_NEAR(kc["kicks"][0]["peak_speed_mps"].get<double>(), truth, 0.3);
  EXPECT_NE(kp.dump(), kc.dump());
  EXPECT_TRUE(fs::exists(dir_ / "calibrated" / "trajectory.csv"));

  // A calibration made at another range: a clear error, nothing written.
  const fs::path out16 = dir_ / "wrong-range";
  const CliRun wrong =
      cli("analyze " + kick + " --calibration " + (dir_ / "cal16.json").string() + " --out " + out16.string());
  EXPECT_EQ(wrong.rc, 1);
  EXPECT_NE(wrong.err.find("cal16.json"), std::string::npos) << wrong.err;
  EXPECT_NE(wrong.err.find("±16 g"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(out16));

  // A broken calibration file: an error naming it, nothing written.
  { std::ofstream(dir_ / "broken.json") << R"({"kicktrack_calibration": 1, "accel": {"scale": [1, 1]}})"; }
  const fs::path outb = dir_ / "broken";
  const CliRun broken =
      cli("analyze " + kick + " --calibration " + (dir_ / "broken.json").string() + " --out " + outb.string());
  EXPECT_EQ(broken.rc, 1);
  EXPECT_NE(broken.err.find("broken.json"), std::string::npos) << broken.err;
  EXPECT_FALSE(fs::exists(outb));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
}

TEST_F(AnalyzeCalibrationCli, SimulateCalibrationScenario) {
  const fs::path out = dir_ / "sims";
  ASSERT_EQ(cli("simulate --scenario calibration --seed 7 --count 2 --out " + out.string()).rc, 0);
  for (const char* seed : {"7", "8"}) {
    const fs::path d = out / (std::string("calibration-") + seed);
    EXPECT_TRUE(fs::exists(d / "recording.hex.txt"));
    EXPECT_TRUE(fs::exists(d / "recording.xio.csv"));
    ASSERT_TRUE(fs::exists(d / "truth.json"));
    const nlohmann::json t = read_json(d / "truth.json");
    EXPECT_EQ(t["seed"], std::stoi(seed));
    EXPECT_EQ(t["poses"].size(), 18u);
  }
  // The sensor is that of kick-7: the same errors.
  const sim::Simulation kick = sim::simulate(7, sim::scenario_settings("paper"));
  const nlohmann::json tj = read_json(out / "calibration-7" / "truth.json");
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(tj["accel_bias_mps2"][i].get<double>(), kick.errors.accel_bias_mps2(i));
    EXPECT_DOUBLE_EQ(tj["gyro_bias_radps"][i].get<double>(), kick.errors.gyro_bias_radps(i));
  }
  // The truth file holds the errors that calibrate recovers.
  const fs::path d = out / "calibration-7";
  ASSERT_EQ(cli("calibrate " + (d / "recording.hex.txt").string() + " --out " + (dir_ / "c7.json").string()).rc, 0);
  const nlohmann::json t = read_json(d / "truth.json")["equivalent_correction"];
  const nlohmann::json c = read_json(dir_ / "c7.json")["accel"];
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(c["bias_mps2"][i].get<double>(), t["bias_mps2"][i].get<double>(), 3e-3 * 9.80665);
    EXPECT_NEAR(c["scale"][i].get<double>(), t["scale"][i].get<double>(), 1e-3);
  }
  EXPECT_EQ(cli("simulate --scenario calibration --seed 7 --impact 0.5 --out " + out.string()).rc, 1);
}

}  // namespace
}  // namespace kt::calib
