// `kicktrack calibrate` end to end: simulated recordings written in the
// x-io CSV and ICM-20649 hex formats, read back by the CLI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "kicktrack/io/write_recording.hpp"
#include "support/calib_test_util.hpp"

namespace kt::calib {
namespace {
namespace fs = std::filesystem;
using test::kMg;

int run_cli(const std::string& args) {
  const std::string cmd = std::string(KICKTRACK_CLI) + " calibrate " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

class CalibrateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("kt_calib_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CalibrateCli, HexAndXioGiveTheTruth) {
  const SimulatedCalibration s = test::sim(31, 16);
  io::write_icm20649_hex(s.recording, (dir_ / "cal.hex.txt").string());
  io::write_xio_csv(s.recording, (dir_ / "cal.xio.csv").string());
  for (const char* name : {"cal.hex.txt", "cal.xio.csv"}) {
    const fs::path out = dir_ / (std::string(name) + ".json");
    ASSERT_EQ(run_cli((dir_ / name).string() + " --out " + out.string()), 0) << name;
    const nlohmann::json j = read_json(out);
    EXPECT_EQ(j["model"], "full");
    EXPECT_EQ(j["poses_used"], 16);
    EXPECT_TRUE(j["temperature_c"].is_null());
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(j["accel"]["bias_mps2"][i].get<double>(), s.truth.bias_mps2(i), 3.0 * kMg) << name;
      EXPECT_NEAR(j["accel"]["scale"][i].get<double>(), s.truth.scale(i), 1e-3) << name;
    }
    if (std::string(name) == "cal.hex.txt") {
      EXPECT_EQ(j["accel_range_g"], 30);
      EXPECT_EQ(j["gyro_range_dps"], 4000);
    } else {
      EXPECT_TRUE(j["accel_range_g"].is_null());
    }
  }
  const fs::path paper = dir_ / "paper.json";
  ASSERT_EQ(run_cli((dir_ / "cal.hex.txt").string() + " --model paper --out " + paper.string()), 0);
  EXPECT_EQ(read_json(paper)["model"], "paper");
  EXPECT_TRUE(read_json(paper)["accel"].contains("paper_L"));
}

TEST_F(CalibrateCli, ErrorWritesNothing) {
  const SimulatedCalibration s = test::sim(32, 7);
  io::write_xio_csv(s.recording, (dir_ / "few.xio.csv").string());
  const fs::path out = dir_ / "few.json";
  EXPECT_EQ(run_cli((dir_ / "few.xio.csv").string() + " --out " + out.string()), 1);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
  EXPECT_EQ(run_cli((dir_ / "few.xio.csv").string() + " --model ellipse --out " + out.string()), 2);
}

}  // namespace
}  // namespace kt::calib
