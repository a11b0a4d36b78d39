// The CLI under careless or hostile use: all-or-nothing output folders
// (replaced whole, locked, never mixed, no staging folder left by a signal),
// pipes and standard input as inputs, closed or full standard output, batch
// outcomes and exit statuses, time gaps reconstructed segment by segment.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;
using kt::test::run_shell;
using kt::test::slurp;

namespace {

const std::string kCli = KICKTRACK_CLI;
const std::string kHex = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";
const std::string kXio = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.xio.csv";
const std::string kBad = std::string(KICKTRACK_SOURCE_DIR) + "/tests/data/bad";

std::size_t csv_rows(const fs::path& f) {
  std::ifstream in(f);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n ? n - 1 : 0;
}

bool any_staging_left(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
  return false;
}

double first_peak_speed(const fs::path& out) {
  const auto j = nlohmann::json::parse(slurp(out / "kicks.json"));
  return j.at("kicks").at(0).at("peak_speed_mps").get<double>();
}

TEST(CliTrust, AnEarlierRunLeavesNoFileBehind) {
  const fs::path out = fresh_dir("replace") / "o";
  ASSERT_EQ(run_cli("analyze " + kHex + " --attitude --signals -q --out " + out.string()).status, 0);
  ASSERT_TRUE(fs::exists(out / "attitude.csv"));
  const auto r = run_cli("analyze " + kXio + " -q --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(out / "attitude.csv"));
  EXPECT_FALSE(fs::exists(out / "signals.csv"));
  EXPECT_TRUE(fs::exists(out / "kicks.json"));
  EXPECT_NE(slurp(out / "kicks.json").find("recording.xio.csv"), std::string::npos);
  EXPECT_FALSE(any_staging_left(out.parent_path()));
}

TEST(CliTrust, AFolderOfOtherFilesIsNeverReplaced) {
  const fs::path out = fresh_dir("precious") / "mine";
  fs::create_directories(out);
  std::ofstream(out / "thesis.tex") << "years of work\n";
  const auto r = run_cli("analyze " + kHex + " -q --out " + out.string());
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_NE(r.out.find("not an output of kicktrack"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(out / "thesis.tex"), "years of work\n");
}

TEST(CliTrust, StaleStagingFoldersOfDeadRunsAreRemoved) {
  const fs::path root = fresh_dir("stale");
  // PID 4194304 is above Linux's pid_max limit: never a live process
  fs::create_directories(root / ".o.partial-4194304-0" / "report");
  std::ofstream(root / ".o.partial-4194304-0" / "kicks.json") << "{";
  ASSERT_EQ(run_cli("analyze " + kHex + " -q --out " + (root / "o").string()).status, 0);
  EXPECT_FALSE(fs::exists(root / ".o.partial-4194304-0"));
}

TEST(CliTrust, ConcurrentRunsIntoOneFolderNeverMixTheirFiles) {
  const fs::path root = fresh_dir("concurrent");
  const fs::path out = root / "o";
  for (int round = 0; round < 3; ++round) {
    const std::string a = kCli + " analyze " + kHex + " --attitude -q --out " + out.string();
    const std::string b = kCli + " analyze " + kXio + " --signals -q --out " + out.string();
    const auto r = run_shell(a + " & p1=$!; " + b + " & p2=$!; wait $p1; s1=$?; wait $p2; s2=$?; exit $((s1 | s2))");
    ASSERT_EQ(r.status, 0) << r.out;
    const std::string k = slurp(out / "kicks.json");
    const bool hex = k.find("recording.hex.txt") != std::string::npos;
    EXPECT_EQ(fs::exists(out / "attitude.csv"), hex);
    EXPECT_EQ(fs::exists(out / "signals.csv"), !hex);
    const auto j = nlohmann::json::parse(k);
    EXPECT_EQ(csv_rows(out / "trajectory.csv"), j.at("samples").get<std::size_t>());
  }
  EXPECT_FALSE(any_staging_left(root));
}

TEST(CliTrust, SigtermRemovesTheStagingFolder) {
  const fs::path root = fresh_dir("sigterm");
  const std::string run = kCli + " simulate --seed 1 --count 40 --quiet --out " + (root / "sims").string();
  // wait until a staging folder exists (a run is writing), then kill it there
  const std::string sims = (root / "sims").string();
  const auto r =
      run_shell(run + " & pid=$!; i=0; until ls -a " + sims + " 2>/dev/null | grep -q partial || [ $i -gt 3000 ]; " +
                "do i=$((i+1)); sleep 0.001; done; kill -TERM $pid; wait $pid; echo status=$?");
  EXPECT_NE(r.out.find("status=143"), std::string::npos) << r.out;  // died of SIGTERM, mid-run
  ASSERT_TRUE(fs::exists(root / "sims"));
  EXPECT_FALSE(any_staging_left(root)) << r.out;
}

TEST(CliTrust, StandardInputAndPipesAreInputs) {
  const fs::path root = fresh_dir("pipes");
  auto r = run_shell(kCli + " analyze - -q --out " + (root / "stdin").string() + " < " + kHex);
  ASSERT_EQ(r.status, 0) << r.out;
  const double direct_peak = [&] {
    EXPECT_EQ(run_cli("analyze " + kHex + " -q --out " + (root / "file").string()).status, 0);
    return first_peak_speed(root / "file");
  }();
  EXPECT_EQ(first_peak_speed(root / "stdin"), direct_peak);
  // a FIFO with a writer: read to its end like a file
  const fs::path fifo = root / "rec.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  r = run_shell("cat " + kHex + " > " + fifo.string() + " & " + kCli + " analyze " + fifo.string() + " -q --out " +
                (root / "fifo").string() + "; s=$?; wait; exit $s");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(first_peak_speed(root / "fifo"), direct_peak);
}

TEST(CliTrust, AFifoWithoutWriterDoesNotBlock) {
  const fs::path root = fresh_dir("fifo-nowriter");
  const fs::path fifo = root / "f.csv";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto r = run_shell("timeout 20 " + kCli + " analyze " + fifo.string() + " --out " + (root / "o").string());
  EXPECT_EQ(r.status, 1) << r.out;  // 124 would be the timeout
  EXPECT_NE(r.out.find("empty"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(root / "o"));
}

TEST(CliTrust, AClosedOrFullStandardOutputIsAnError) {
  const fs::path root = fresh_dir("stdout");
  auto r = run_shell("{ " + kCli + " analyze " + kHex + " --out " + (root / "full").string() + " > /dev/full; }");
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_NE(r.out.find("standard output"), std::string::npos) << r.out;
  r = run_shell("bash -c 'set -o pipefail; " + kCli + " analyze " + kHex + " --out " + (root / "pipe").string() +
                " | true'");
  EXPECT_EQ(r.status, 4) << r.out;  // 141 would be death by SIGPIPE
}

TEST(CliTrust, BatchNameClashIsAUsageErrorBeforeAnythingRuns) {
  const fs::path root = fresh_dir("clash");
  fs::create_directories(root / "a");
  fs::create_directories(root / "b");
  fs::copy_file(kHex, root / "a" / "rec.txt");
  fs::copy_file(kHex, root / "b" / "rec.txt");
  const auto r = run_cli("analyze " + (root / "a" / "rec.txt").string() + " " + (root / "b" / "rec.txt").string() +
                         " --out " + (root / "o").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("would both be written"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(root / "o"));
}

TEST(CliTrust, BatchReportsEachInputAndFailsWhenOneFails) {
  const fs::path root = fresh_dir("batch");
  const auto r = run_cli("analyze " + kHex + " " + kBad + "/nan_field.xio.csv --out " + (root / "o").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("nan_field.xio.csv:102"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 inputs failed"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(root / "o" / "recording.hex" / "kicks.json"));
  EXPECT_FALSE(fs::exists(root / "o" / "nan_field.xio"));
}

TEST(CliTrust, AnOutputFolderHoldingTheInputIsRefused) {
  const fs::path root = fresh_dir("input-inside");
  ASSERT_EQ(run_cli("simulate --seed 2 --quiet --out " + (root / "s").string()).status, 0);
  const fs::path kick = root / "s" / "kick-2";
  const auto r = run_cli("analyze " + (kick / "recording.hex.txt").string() + " --out " + kick.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("is inside the --out folder"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(kick / "recording.hex.txt"));
  EXPECT_EQ(run_cli("analyze " + (kick / "recording.hex.txt").string() + " -q --out " + (kick / "a").string()).status,
            0);
  EXPECT_EQ(run_cli("report --in " + (kick / "a").string() + " --out " + kick.string()).status, 2);
  EXPECT_TRUE(fs::exists(kick / "a" / "kicks.json"));
}

TEST(CliTrust, AReportRefusesTheValidationOfAnotherAnalysis) {
  const fs::path root = fresh_dir("other-validation");
  const std::string s = (root / "s").string();
  ASSERT_EQ(run_cli("simulate --seed 1 --count 2 --video --quiet --out " + s).status, 0);
  for (const std::string k : {"1", "2"})
    ASSERT_EQ(
        run_cli("analyze " + s + "/kick-" + k + "/recording.hex.txt -q --out " + (root / ("a" + k)).string()).status,
        0);
  const auto v = run_cli("validate --imu " + (root / "a1").string() + " --side " + s + "/kick-1/side.txt --front " + s +
                         "/kick-1/front.txt --out " + (root / "v1").string());
  ASSERT_EQ(v.status, 0) << v.out;
  const auto wrong = run_cli("report --in " + (root / "a2").string() + " --validation " + (root / "v1").string() +
                             " --out " + (root / "r2").string());
  EXPECT_EQ(wrong.status, 1) << wrong.out;
  EXPECT_NE(wrong.out.find("a validation of another analysis"), std::string::npos) << wrong.out;
  const auto right = run_cli("report --in " + (root / "a1").string() + " --validation " + (root / "v1").string() +
                             " --out " + (root / "r1").string());
  EXPECT_EQ(right.status, 0) << right.out;
}

TEST(CliTrust, ALinkLoopInAnInputFolderIsSkipped) {
  const fs::path root = fresh_dir("linkloop");
  fs::create_directories(root / "in");
  fs::copy_file(kHex, root / "in" / "rec.txt");
  fs::create_symlink("loop.csv", root / "in" / "loop.csv");  // points at itself
  const auto r = run_cli("analyze " + (root / "in").string() + " -q --out " + (root / "o").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(root / "o" / "rec" / "kicks.json"));
}

TEST(CliTrust, ALongOutputNameWorks) {
  const fs::path out = fresh_dir("longname") / std::string(250, 'n');
  const auto r = run_cli("analyze " + kHex + " -q --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(out / "kicks.json"));
}

TEST(CliTrust, AFailedSimulateLeavesTheEarlierOutput) {
  const fs::path out = fresh_dir("sim-keep") / "s";
  ASSERT_EQ(run_cli("simulate --seed 3 --video --quiet --out " + out.string()).status, 0);
  const std::string before = slurp(out / "kick-3" / "side.txt");
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(run_cli("simulate --seed 3 --video --video-fps 0 --quiet --out " + out.string()).status, 2);
  EXPECT_EQ(slurp(out / "kick-3" / "side.txt"), before);
}

TEST(CliTrust, TwoCalibrateRunsIntoOneFileLeaveValidJson) {
  const fs::path root = fresh_dir("calib-race");
  ASSERT_EQ(run_cli("simulate --seed 5 --scenario calibration --quiet --out " + root.string()).status, 0);
  fs::path rec;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename() == "recording.xio.csv") rec = e.path();
  ASSERT_FALSE(rec.empty());
  const std::string one = kCli + " calibrate " + rec.string() + " --quiet --out " + (root / "c.json").string();
  const auto r = run_shell(one + " & p1=$!; " + one + " & p2=$!; " + one +
                           "; s=$?; wait $p1; s1=$?; wait $p2; exit $((s | s1 | $?))");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(nlohmann::json::accept(slurp(root / "c.json")));
  for (const auto& e : fs::directory_iterator(root))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CliTrust, ATimeGapSplitsTheRecordingIntoSegments) {
  // the example with its time stamps shifted by 100 s from sample 300 (in the rest before the kick)
  const fs::path root = fresh_dir("gap");
  ASSERT_EQ(run_cli("analyze " + kXio + " -q --out " + (root / "plain").string()).status, 0);
  const auto r = run_cli("analyze " + kBad + "/gap_100s_in_rest.xio.csv --out " + (root / "gap").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("reconstructed on their own"), std::string::npos) << r.out;
  const double plain = first_peak_speed(root / "plain"), gap = first_peak_speed(root / "gap");
  EXPECT_NEAR(gap, plain, 0.1 * plain);  // without the split: 106.9 m/s against 7.6
  const std::string traj = slurp(root / "gap" / "trajectory.csv");
  EXPECT_EQ(traj.find("nan"), std::string::npos);
  EXPECT_EQ(traj.find("inf"), std::string::npos);
}

}  // namespace
