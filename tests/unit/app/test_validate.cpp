// The whole chain end to end, through the CLI: `kicktrack simulate --video`
// writes a recording, its truth and Tracker exports of that truth seen by a side
// and a front camera (240 fps, 3 mm tracking noise, the side clock 0.4321 s
// ahead of the IMU, front 0.0123 s after side, each view with its own origin);
// `kicktrack analyze` reconstructs the kick with both methods; `kicktrack
// validate` must recover the clock offset and report metrics that agree with
// what the truth says about each method.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;
using kt::test::slurp;
using nlohmann::json;

namespace {

constexpr double kFrame = 1.0 / 240.0;
// The simulated samples are means over the interval ending at their stamp
// (docs/simulator.md, "Sample timing"); the hex reader takes them so by default
// (docs/clipping-and-timing.md), so the IMU's outputs refer to the true instants and
// the offset found is the video's own. (Read as instants they would run half a
// sample, 5 ms at 100 Hz, late.)
constexpr double kInstantTimingLag_s = 0.0;

class ValidateCli : public ::testing::Test {
 protected:
  static fs::path dir_;
  static void SetUpTestSuite() {
    dir_ = fresh_dir("validate-cli");
    const auto sim = run_cli("simulate --seed 104 --count 2 --video --quiet --out " + dir_.string());
    ASSERT_EQ(sim.status, 0) << sim.out;
    for (const std::string seed : {"104", "105"})
      for (const std::string method : {"paper", "smoothed"}) {
        if (seed == "105" && method == "paper") continue;
        const auto r = run_cli("analyze " + (dir_ / ("kick-" + seed) / "recording.xio.csv").string() + " --method " +
                               method + " -q --out " + (dir_ / ("an-" + seed + "-" + method)).string());
        ASSERT_EQ(r.status, 0) << r.out;
      }
  }
  static fs::path kick(const std::string& seed) { return dir_ / ("kick-" + seed); }
  static std::string views(const std::string& seed) {
    return " --side " + (kick(seed) / "side.txt").string() + " --front " + (kick(seed) / "front.txt").string();
  }
  static kt::test::CliResult validate(const std::string& seed, const std::string& method, const std::string& out,
                                      const std::string& extra = "") {
    return run_cli("validate --imu " + (dir_ / ("an-" + seed + "-" + method)).string() + views(seed) + " --out " +
                   (dir_ / out).string() + " " + extra);
  }
  static json truth(const std::string& seed) { return json::parse(slurp(kick(seed) / "truth.json")); }
  static json video_truth(const std::string& seed) { return json::parse(slurp(kick(seed) / "video-truth.json")); }
};
fs::path ValidateCli::dir_;

TEST_F(ValidateCli, SimulateWritesTrackerExportsOfBothViews) {
  const std::string side = slurp(kick("104") / "side.txt");
  EXPECT_EQ(side.rfind("\tmass_A\t\t\nt\tx\ty\t\n", 0), 0u) << side.substr(0, 40);
  const json vt = video_truth("104");
  EXPECT_DOUBLE_EQ(vt["fps"].get<double>(), 240.0);
  EXPECT_DOUBLE_EQ(vt["time_offset_s"].get<double>(), 0.4321);
  EXPECT_GT(vt["side_frames"].get<int>(), 1000);
}

TEST_F(ValidateCli, SmoothedMethodRecoversTheOffsetAndAgreesWithTheTruth) {
  const auto r = validate("104", "smoothed", "val-smoothed");
  ASSERT_EQ(r.status, 0) << r.out;
  const json j = json::parse(slurp(dir_ / "val-smoothed" / "validation.json"));
  // The contract's names.
  for (const char* key :
       {"time_offset_s", "position_rmse_m", "velocity_rmse_mps", "peak_speed_imu_mps", "peak_speed_video_mps",
        "peak_speed_error_pct", "backswing_height_imu_m", "backswing_height_video_m", "backswing_height_error_pct",
        "path_length_imu_m", "path_length_video_m"})
    ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key;
  for (const char* axis : {"x", "y", "z"})
    for (const char* key : {"bias_m", "loa_lower_m", "loa_upper_m", "outside_pct"})
      ASSERT_TRUE(j["bland_altman"][axis][key].is_number()) << axis << " " << key;
  // The offset to a tenth of a frame (IMU time stamps carry jitter, the video 3 mm noise).
  EXPECT_NEAR(j["time_offset_s"].get<double>(), video_truth("104")["time_offset_s"].get<double>() - kInstantTimingLag_s,
              0.1 * kFrame);
  EXPECT_NEAR(j["video"]["front_minus_side_s"].get<double>(), 0.0123, 0.25 * kFrame);
  // The video agrees with the truth; the IMU's metrics are those of kicks.json
  // (same definitions, same samples); the smoothed IMU agrees with the video within centimetres.
  const json t = truth("104");
  const json& tk = t["kicks"][0];
  EXPECT_NEAR(j["peak_speed_video_mps"].get<double>(), tk["peak_speed_mps"].get<double>(),
              0.02 * tk["peak_speed_mps"].get<double>());
  EXPECT_NEAR(j["backswing_height_video_m"].get<double>(), tk["backswing_height_m"].get<double>(), 0.01);
  const json a = json::parse(slurp(dir_ / "an-104-smoothed" / "kicks.json"));
  EXPECT_NEAR(j["peak_speed_imu_mps"].get<double>(), a["kicks"][0]["peak_speed_mps"].get<double>(),
              1e-4);  // trajectory.csv digits
  EXPECT_NEAR(j["backswing_height_imu_m"].get<double>(), a["kicks"][0]["backswing_height_m"].get<double>(), 0.005);
  EXPECT_LT(j["position_rmse_m"].get<double>(), 0.05);
  EXPECT_LT(j["velocity_rmse_mps"].get<double>(), 0.4);
  EXPECT_LT(std::abs(j["peak_speed_error_pct"].get<double>()), 3.0);
  EXPECT_LT(std::abs(j["backswing_height_error_pct"].get<double>()), 5.0);
  EXPECT_NEAR(j["path_length_imu_m"].get<double>(), j["path_length_video_m"].get<double>(),
              0.03 * j["path_length_video_m"].get<double>());
  for (const char* axis : {"x", "y", "z"}) {
    const json& ba = j["bland_altman"][axis];
    EXPECT_LT(ba["loa_lower_m"].get<double>(), ba["bias_m"].get<double>());
    EXPECT_GT(ba["loa_upper_m"].get<double>(), ba["bias_m"].get<double>());
    EXPECT_LT(ba["loa_upper_m"].get<double>() - ba["loa_lower_m"].get<double>(), 0.1) << axis;
    EXPECT_LE(ba["outside_pct"].get<double>(), 15.0) << axis;
  }
  // The aligned samples: header, one row per IMU sample from the rest before the kick to its end.
  std::istringstream csv(slurp(dir_ / "val-smoothed" / "aligned.csv"));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_imu_s,t_video_s,in_kick,x_imu_m,y_imu_m,z_imu_m,x_video_m", 0), 0u) << header;
  std::size_t rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_GE(rows, static_cast<std::size_t>(j["samples_in_kick"].get<int>()));
}

TEST_F(ValidateCli, ShortVideoAroundTheKick) {
  // A lab films a few seconds: 0.8 s before the kick to 0.8 s after, the IMU records 9.5 s.
  const fs::path d = dir_ / "short";
  auto r = run_cli("simulate --seed 104 --video --video-margin-s 0.8 --video-offset-s 2.5 --quiet --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json vt = json::parse(slurp(d / "kick-104" / "video-truth.json"));
  EXPECT_LT(vt["side_frames"].get<int>(), 900);
  r = run_cli("validate --imu " + (dir_ / "an-104-smoothed").string() + " --side " +
              (d / "kick-104" / "side.txt").string() + " --front " + (d / "kick-104" / "front.txt").string() +
              " --out " + (d / "val").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json j = json::parse(slurp(d / "val" / "validation.json"));
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 2.5 - kInstantTimingLag_s, 0.1 * kFrame);
  EXPECT_LT(j["position_rmse_m"].get<double>(), 0.05);
}

TEST_F(ValidateCli, PaperMethodAndPaperAlignment) {
  // The paper's method drifts after the kick; the offset is still found to within a frame.
  auto r = validate("104", "paper", "val-paper");
  ASSERT_EQ(r.status, 0) << r.out;
  json j = json::parse(slurp(dir_ / "val-paper" / "validation.json"));
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 0.4321, kFrame);
  EXPECT_LT(std::abs(j["peak_speed_error_pct"].get<double>()), 5.0);
  EXPECT_GT(j["position_rmse_m"].get<double>(), 0.0);
  // The paper's alignment at the start of motion, on the smoothed analysis: within two frames.
  r = validate("104", "smoothed", "val-motion-start", "--time-align motion-start");
  ASSERT_EQ(r.status, 0) << r.out;
  j = json::parse(slurp(dir_ / "val-motion-start" / "validation.json"));
  EXPECT_EQ(j["alignment"]["time"], "motion_start");
  EXPECT_NEAR(j["time_offset_s"].get<double>(), 0.4321, 2.0 * kFrame);
}

TEST_F(ValidateCli, BatchPrintsTable1WithRepeatedMeasuresLimits) {
  const fs::path list = dir_ / "kicks.txt";
  std::ofstream(list) << "# IMU_DIR SIDE FRONT [KICK|-] [LABEL]\n"
                      << "an-104-smoothed kick-104/side.txt kick-104/front.txt - seed 104\n"
                      << "an-105-smoothed kick-105/side.txt kick-105/front.txt 1 seed 105\n";
  const auto r = run_cli("validate --batch " + list.string() + " --out " + (dir_ / "val-batch").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("Table 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed 105"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Repeated-measures"), std::string::npos) << r.out;
  const json j = json::parse(slurp(dir_ / "val-batch" / "validation.json"));
  ASSERT_EQ(j["kicks"].size(), 2u);
  EXPECT_EQ(j["summary"]["kicks"], 2);
  for (const char* axis : {"x", "y", "z"}) {
    const json& l = j["summary"]["repeated_measures_loa"][axis];
    EXPECT_LT(l["loa_lower_m"].get<double>(), l["loa_upper_m"].get<double>());
  }
  EXPECT_TRUE(fs::exists(dir_ / "val-batch" / "aligned_2.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "val-batch" / "table1.txt"));
  EXPECT_TRUE(j["failed"].empty());
  // A kick that cannot be validated stops the batch, naming it, unless --keep-going.
  std::ofstream(list, std::ios::app) << "an-104-smoothed kick-104/missing.txt kick-104/front.txt - broken\n";
  auto bad = run_cli("validate --batch " + list.string() + " --out " + (dir_ / "val-batch-bad").string());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("missing.txt"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir_ / "val-batch-bad"));
  bad = run_cli("validate --batch " + list.string() + " --keep-going --out " + (dir_ / "val-batch-bad").string());
  ASSERT_EQ(bad.status, 0) << bad.out;
  EXPECT_NE(bad.out.find("not validated: broken"), std::string::npos) << bad.out;
  const json k = json::parse(slurp(dir_ / "val-batch-bad" / "validation.json"));
  EXPECT_EQ(k["kicks"].size(), 2u);
  ASSERT_EQ(k["failed"].size(), 1u);
  EXPECT_EQ(k["failed"][0]["label"], "broken");
}

TEST_F(ValidateCli, BadInputNamesTheFileAndLine) {
  // An unparseable line: the error names side.txt and the line; nothing is written.
  std::vector<std::string> lines;
  {
    std::istringstream in(slurp(kick("104") / "side.txt"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const fs::path bad = dir_ / "bad-side.txt";
  {
    std::ofstream out(bad);
    for (std::size_t i = 0; i < lines.size(); ++i)
      out << (i == 49 ? lines[i].substr(0, lines[i].find('\t')) + "\tabc\t1.0" : lines[i]) << "\n";
  }
  const std::string imu = " --imu " + (dir_ / "an-104-smoothed").string();
  const std::string front = " --front " + (kick("104") / "front.txt").string();
  auto r = run_cli("validate" + imu + " --side " + bad.string() + front + " --out " + (dir_ / "never-1").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("bad-side.txt:50:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'abc'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "never-1"));
  // Too few frames.
  const fs::path few = dir_ / "few-side.txt";
  {
    std::ofstream out(few);
    for (std::size_t i = 0; i < 12; ++i) out << lines[i] << "\n";
  }
  r = run_cli("validate" + imu + " --side " + few.string() + front + " --out " + (dir_ / "never-2").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("few-side.txt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("marked frames"), std::string::npos) << r.out;
  // Views that disagree in height (the front view calibrated 1.5 times too large).
  r = validate("104", "smoothed", "never-3", "--front-scale 1.5");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("front.txt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("disagree"), std::string::npos) << r.out;
  // A video that does not overlap the IMU recording in time.
  r = validate("104", "smoothed", "never-4", "--time-align fixed --time-offset-s 100");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("side.txt"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("does not cover"), std::string::npos) << r.out;
  // The video of another kick: the speed profiles do not match well enough.
  r = run_cli("validate" + imu + views("105") + " --min-correlation 0.95 --out " + (dir_ / "never-5").string());
  EXPECT_NE(r.status, 0) << r.out;
  for (int k = 1; k <= 5; ++k) EXPECT_FALSE(fs::exists(dir_ / ("never-" + std::to_string(k)))) << k;
}

}  // namespace
