// `kicktrack analyze` end to end: the bundled example, the output contract, bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <numbers>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;
using kt::test::slurp;

namespace {

const std::string kExample = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";

void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }

TEST(CliAnalyze, BundledExampleWritesTheContractFiles) {
  for (const std::string method : {"paper", "smoothed"}) {
    const fs::path out = fresh_dir("example-" + method) / "result";
    const auto r = run_cli("analyze " + kExample + " --method " + method + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("kick 1:"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(slurp(out / "kicks.json"));
    EXPECT_EQ(j["method"], method);
    EXPECT_NEAR(j["sample_rate_hz"].get<double>(), 100.0, 1e-6);
    ASSERT_EQ(j["kicks"].size(), 1u) << j.dump(2);
    const auto& k = j["kicks"][0];
    for (const char* key : {"start_s", "end_s", "peak_speed_mps", "peak_speed_time_s", "peak_speed_position_m",
                            "backswing_height_m", "backswing_top_time_s", "backswing_top_position_m", "path_length_m"})
      EXPECT_TRUE(k.contains(key)) << key;
    // A gentle kick: sensible physical values (the simulator's truth is 5-9 m/s).
    EXPECT_GT(k["peak_speed_mps"].get<double>(), 3.0);
    EXPECT_LT(k["peak_speed_mps"].get<double>(), 12.0);
    EXPECT_GT(k["backswing_height_m"].get<double>(), 0.05);
    EXPECT_LT(k["backswing_height_m"].get<double>(), 1.2);
    EXPECT_LT(k["start_s"].get<double>(), k["peak_speed_time_s"].get<double>());
    EXPECT_LT(k["peak_speed_time_s"].get<double>(), k["end_s"].get<double>());
    EXPECT_LE(k["backswing_top_time_s"].get<double>(), k["peak_speed_time_s"].get<double>());
    // trajectory.csv: the exact header and one row per input sample, origin at the first.
    const std::string traj = slurp(out / "trajectory.csv");
    EXPECT_EQ(traj.substr(0, traj.find('\n')), "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps");
    const auto rows = static_cast<std::size_t>(std::count(traj.begin(), traj.end(), '\n')) - 1;
    EXPECT_EQ(rows, j["samples"].get<std::size_t>());
    const std::string row1 =
        traj.substr(traj.find('\n') + 1, traj.find('\n', traj.find('\n') + 1) - traj.find('\n') - 1);
    EXPECT_NE(row1.find(",0.000000,0.000000,0.000000,"), std::string::npos) << row1;
    // No staging folder left next to the output.
    for (const auto& e : fs::directory_iterator(out.parent_path()))
      EXPECT_EQ(e.path().filename().string().find(".result.partial"), std::string::npos);
  }
}

TEST(CliAnalyze, DefaultMethodIsSmoothedAndMatchesTheExampleTruth) {
  const fs::path out = fresh_dir("example-default") / "result";
  const auto r = run_cli("analyze " + kExample + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "kicks.json"));
  EXPECT_EQ(j["method"], "smoothed");
  const auto truth = nlohmann::json::parse(slurp(fs::path(kExample).parent_path() / "truth.json"));
  ASSERT_EQ(j["kicks"].size(), 1u) << j.dump(2);
  const auto& k = j["kicks"][0];
  const auto& t = truth["kicks"][0];
  // The simulator's truth for this kick (8.14 m/s, 0.697 m): the default method within 2 % and 3 %.
  EXPECT_NEAR(k["peak_speed_mps"].get<double>(), t["peak_speed_mps"].get<double>(),
              0.02 * t["peak_speed_mps"].get<double>());
  EXPECT_NEAR(k["backswing_height_m"].get<double>(), t["backswing_height_m"].get<double>(),
              0.03 * t["backswing_height_m"].get<double>());
  EXPECT_NEAR(k["path_length_m"].get<double>(), t["path_length_m"].get<double>(),
              0.05 * t["path_length_m"].get<double>());
}

struct BadInput {
  const char* name;
  const char* content;  ///< nullptr: the file does not exist
  const char* expect;   ///< substring of the message
};
// gtest prints the parameter in the test's name line: its name, not its bytes.
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, IsRejectedWithItsLocationAndNothingIsWritten) {
  const BadInput& b = GetParam();
  const fs::path dir = fresh_dir(std::string("bad-") + b.name);
  const fs::path in = dir / (std::string(b.name) + ".csv");
  if (b.content) write(in, b.content);
  const fs::path out = dir / "out";
  const auto r = run_cli("analyze " + in.string() + " --format xio-csv --out " + out.string());
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(b.expect), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "output written for bad input";
}

const char* kHeader =
    "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y "
    "(g),Accelerometer Z (g)\n";

std::string xio(const std::string& body) { return std::string(kHeader) + body; }

const std::string kNonNumeric = xio("0,0,0,0,0,0,1\n0.01,0,abc,0,0,0,1\n");
const std::string kColumns = xio("0,0,0,0,0,0,1\n0.01,0,0,0,0,1\n");
const std::string kNan = xio("0,0,0,0,0,0,1\n0.01,0,0,nan,0,0,1\n");
const std::string kBackwards = xio("0,0,0,0,0,0,1\n0.02,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n");

INSTANTIATE_TEST_SUITE_P(Each, CliBadInput,
                         ::testing::Values(BadInput{"missing", nullptr, "missing.csv"},
                                           BadInput{"empty", "", "empty.csv"},
                                           BadInput{"nonnumeric", kNonNumeric.c_str(), "nonnumeric.csv:3"},
                                           BadInput{"columns", kColumns.c_str(), "columns.csv:3"},
                                           BadInput{"nan", kNan.c_str(), "nan.csv:3"},
                                           BadInput{"backwards", kBackwards.c_str(), "backwards.csv:4"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(CliAnalyze, AFailedRunLeavesAnExistingOutputFolderAsItWas) {
  const fs::path dir = fresh_dir("keep");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  write(out / "kicks.json", "old");
  write(dir / "bad.csv", kNonNumeric);
  const auto r = run_cli("analyze " + (dir / "bad.csv").string() + " --out " + out.string());
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(slurp(out / "kicks.json"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // bad.csv and out only
}

TEST(CliAnalyze, ARecordingWithoutAKickGivesZeroKicksAndAWarning) {
  const fs::path dir = fresh_dir("nokick");
  std::string body;
  for (int k = 0; k < 700; ++k) body += std::to_string(k * 0.01) + ",0.01,-0.02,0.01,0.001,0.002,0.999\n";
  write(dir / "still.csv", xio(body));
  const auto r = run_cli("analyze " + (dir / "still.csv").string() + " --method paper --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "kicks.json"));
  EXPECT_EQ(j["kicks"].size(), 0u);
  bool warned = false;
  for (const auto& w : j["warnings"]) warned |= w["code"] == "no_kick";
  EXPECT_TRUE(warned) << j.dump(2);
}

TEST(CliAnalyze, SignalsCsvOnlyWithTheSignalsOption) {
  const std::string xio_example = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.xio.csv";
  const fs::path dir = fresh_dir("signals");
  // By default: the contract files only, no attitude.csv, no signals.csv.
  const auto plain = run_cli("analyze " + xio_example + " --method paper -q --out " + (dir / "plain").string());
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_TRUE(fs::exists(dir / "plain" / "kicks.json"));
  EXPECT_TRUE(fs::exists(dir / "plain" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "plain" / "attitude.csv"));
  EXPECT_FALSE(fs::exists(dir / "plain" / "signals.csv"));
  EXPECT_TRUE(fs::exists(dir / "plain" / "kicks.csv"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "plain"), fs::directory_iterator()), 4);  // + .kicktrack-output
  // --signals: the input in SI units, one row per sample, and the same other files.
  const auto with = run_cli("analyze " + xio_example + " --method paper -q --signals --out " + (dir / "with").string());
  ASSERT_EQ(with.status, 0) << with.out;
  EXPECT_EQ(slurp(dir / "with" / "trajectory.csv"), slurp(dir / "plain" / "trajectory.csv"));
  const std::string sig = slurp(dir / "with" / "signals.csv");
  EXPECT_EQ(sig.substr(0, sig.find('\n')),
            "t_s,ax_mps2,ay_mps2,az_mps2,gx_radps,gy_radps,gz_radps,stationary,saturated,still_test,stance_test");
  const auto j = nlohmann::json::parse(slurp(dir / "with" / "kicks.json"));
  EXPECT_EQ(static_cast<std::size_t>(std::count(sig.begin(), sig.end(), '\n')) - 1, j["samples"].get<std::size_t>());
  // Row 1 is the file's first sample (0, 0.853658537 deg/s, ..., -0.436523438 g, ...) in SI units.
  const std::string row1 = sig.substr(sig.find('\n') + 1, sig.find('\n', sig.find('\n') + 1) - sig.find('\n') - 1);
  double v[9];
  ASSERT_EQ(std::sscanf(row1.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                        &v[6], &v[7], &v[8]),
            9)
      << row1;
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[1], -0.436523438 * 9.80665, 1e-5);
  EXPECT_NEAR(v[4], 0.853658537 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_TRUE(v[7] == 0.0 || v[7] == 1.0);
  // --report implies it: the report's acceleration and angular-rate figures are drawn from it.
  const auto rep = run_cli("analyze " + xio_example + " --method paper -q --report --out " + (dir / "rep").string());
  ASSERT_EQ(rep.status, 0) << rep.out;
  EXPECT_EQ(slurp(dir / "rep" / "signals.csv"), sig);
  EXPECT_TRUE(fs::exists(dir / "rep" / "report" / "kick1_acceleration.svg"));
  EXPECT_TRUE(fs::exists(dir / "rep" / "attitude.csv"));  // --report implies --attitude too
}

TEST(CliAnalyze, AttitudeCsvOnlyWithTheAttitudeOption) {
  const std::string xio_example = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.xio.csv";
  const fs::path dir = fresh_dir("attitude");
  for (const std::string method : {"paper", "smoothed"}) {
    const fs::path plain = dir / (method + "-plain"), with = dir / (method + "-with");
    ASSERT_EQ(run_cli("analyze " + xio_example + " --method " + method + " -q --out " + plain.string()).status, 0);
    EXPECT_FALSE(fs::exists(plain / "attitude.csv")) << method;
    const auto r = run_cli("analyze " + xio_example + " --method " + method + " -q --attitude --out " + with.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_FALSE(fs::exists(with / "signals.csv")) << method;
    // The other files do not change with the option.
    EXPECT_EQ(slurp(with / "trajectory.csv"), slurp(plain / "trajectory.csv")) << method;
    EXPECT_EQ(slurp(with / "kicks.json"), slurp(plain / "kicks.json")) << method;
    // attitude.csv: the header, one row per sample, unit quaternions; the first row is the first sample's time.
    const std::string att = slurp(with / "attitude.csv");
    ASSERT_FALSE(att.empty()) << method;
    EXPECT_EQ(att.substr(0, att.find('\n')), "t_s,qw,qx,qy,qz");
    const auto j = nlohmann::json::parse(slurp(with / "kicks.json"));
    EXPECT_EQ(static_cast<std::size_t>(std::count(att.begin(), att.end(), '\n')) - 1, j["samples"].get<std::size_t>());
    const std::string row1 = att.substr(att.find('\n') + 1, att.find('\n', att.find('\n') + 1) - att.find('\n') - 1);
    double v[5];
    ASSERT_EQ(std::sscanf(row1.c_str(), "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]), 5) << row1;
    EXPECT_EQ(v[0], 0.0);
    EXPECT_NEAR(v[1] * v[1] + v[2] * v[2] + v[3] * v[3] + v[4] * v[4], 1.0, 1e-6) << row1;
  }
}

TEST(CliAnalyze, UnknownMethodIsAUsageError) {
  const auto r = run_cli("analyze " + kExample + " --method magic --out /tmp/never-written-kt");
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(fs::exists("/tmp/never-written-kt"));
}

}  // namespace

namespace {

// The level-ground prior can be turned off (stairs, slopes): the result changes
// (it is in use by default) and stays a sensible kick; a negative sigma is refused.
TEST(CliAnalyze, LevelGroundPriorCanBeTurnedOff) {
  const fs::path on = fresh_dir("level-on") / "r", off = fresh_dir("level-off") / "r";
  ASSERT_EQ(run_cli("analyze " + kExample + " -q --out " + on.string()).status, 0);
  const auto r = run_cli("analyze " + kExample + " -q --smoothed-level-ground-sigma-m 0 --out " + off.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(slurp(on / "trajectory.csv"), slurp(off / "trajectory.csv"));
  const auto j = nlohmann::json::parse(slurp(off / "kicks.json"));
  ASSERT_EQ(j["kicks"].size(), 1u);
  EXPECT_NEAR(j["kicks"][0]["peak_speed_mps"].get<double>(), 8.14, 0.2);  // the example's truth
  const fs::path bad = fresh_dir("level-bad") / "r";
  const auto b = run_cli("analyze " + kExample + " --smoothed-level-ground-sigma-m -1 --out " + bad.string());
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.out.find("level_ground_sigma_m"), std::string::npos) << b.out;
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace

namespace {

// The running-stride rule from the command line: the example's kick peaks at far more than
// 4x the foot's mean horizontal speed, never at 1000x; a negative ratio is refused.
TEST(CliAnalyze, PeakToMeanSpeedRuleFromTheCommandLine) {
  const fs::path out = fresh_dir("ratio") / "r";
  const auto r = run_cli("analyze " + kExample + " -q --kick-min-peak-to-mean-speed 1000 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "kicks.json"));
  EXPECT_EQ(j["kicks"].size(), 0u);
  bool stride = false;
  for (const auto& w : j["warnings"])
    stride |= w["code"] == "no_kick" && w["message"].get<std::string>().find("strid") != std::string::npos;
  EXPECT_TRUE(stride) << j.dump(2);
  const fs::path bad = fresh_dir("ratio-bad") / "r";
  const auto b = run_cli("analyze " + kExample + " --kick-min-peak-to-mean-speed -1 --out " + bad.string());
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.out.find("min_peak_to_mean_speed"), std::string::npos) << b.out;
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace
