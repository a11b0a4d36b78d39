// A session through the CLI: kicks.csv, the kick number from 1 in every output,
// --player/--foot/--session-date, plausibility flags and warnings, and which
// stream carries what (results on stdout, warnings on stderr, -q).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::slurp;

namespace {

const std::string kExample = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";

struct Streams {
  int status = -1;
  std::string out, err;
};

/// Runs the CLI with stdout and stderr in separate files (neither is a terminal).
Streams run_split(const std::string& args, const fs::path& dir) {
  const fs::path o = dir / "stdout.txt", e = dir / "stderr.txt";
  const std::string cmd = std::string(KICKTRACK_CLI) + " " + args + " >" + o.string() + " 2>" + e.string();
  const int st = std::system(cmd.c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split_csv_simple(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) f.push_back(cur), cur.clear();
    else cur += c;
  }
  f.push_back(cur);
  return f;
}

TEST(CliSession, KicksCsvWithPlayerFootAndClockTime) {
  const fs::path dir = fresh_dir("session-csv");
  const auto r = run_split("analyze " + kExample + " --out " + (dir / "a").string() +
                               " --player \"Ana, B.\" --foot left --session-date 2026-03-01T10:15:00",
                           dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto csv = lines(slurp(dir / "a" / "kicks.csv"));
  ASSERT_EQ(csv.size(), 2u) << slurp(dir / "a" / "kicks.csv");
  EXPECT_EQ(csv[0].rfind("kick,start (s),start (mm:ss),clock time,peak speed (m/s),peak speed (km/h),", 0), 0u)
      << csv[0];
  const auto head = split_csv_simple(csv[0]), row = split_csv_simple(csv[1]);
  ASSERT_EQ(head.size(), row.size()) << csv[1];
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return row[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(col("kick"), "1");
  EXPECT_EQ(col("player"), "Ana, B.");
  EXPECT_EQ(col("foot"), "left");
  EXPECT_EQ(col("clock time").rfind("10:15:", 0), 0u) << col("clock time");
  const auto j = nlohmann::json::parse(slurp(dir / "a" / "kicks.json"));
  EXPECT_EQ(j["player"], "Ana, B.");
  EXPECT_EQ(j["foot"], "left");
  EXPECT_EQ(j["session_date"], "2026-03-01T10:15:00");
  EXPECT_EQ(j["kicks"][0]["number"], 1);
  EXPECT_TRUE(j["kicks"][0]["flags"].empty()) << j["kicks"][0].dump();
  // the CSV's numbers are the JSON's
  EXPECT_NEAR(std::stod(col("peak speed (m/s)")), j["kicks"][0]["peak_speed_mps"].get<double>(), 0.006);
  EXPECT_NEAR(std::stod(col("peak speed (km/h)")), 3.6 * j["kicks"][0]["peak_speed_mps"].get<double>(), 0.06);
}

TEST(CliSession, BadSessionOptionsAreRejected) {
  const fs::path dir = fresh_dir("session-bad");
  const auto foot = run_split("analyze " + kExample + " --out " + (dir / "a").string() + " --foot middle", dir);
  EXPECT_EQ(foot.status, 2) << foot.err;
  const auto date =
      run_split("analyze " + kExample + " --out " + (dir / "b").string() + " --session-date 1.3.2026", dir);
  EXPECT_NE(date.status, 0);
  EXPECT_NE(date.err.find("session_date"), std::string::npos) << date.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
}

TEST(CliSession, ResultsOnStdoutWarningsOnStderr) {
  const fs::path dir = fresh_dir("session-streams");
  const auto r = run_split("analyze " + kExample + " --out " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("kick 1:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + (dir / "a" / "kicks.json").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find((dir / "a" / "kicks.csv").string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress bar when stderr is not a terminal";
  const auto q = run_split("analyze " + kExample + " --out " + (dir / "b").string() + " -q", dir);
  ASSERT_EQ(q.status, 0) << q.err;
  EXPECT_TRUE(q.out.empty()) << q.out;
}

/// The simulated session with the sensor turned by 40 deg about its x axis (a
/// re-strapped sensor) from `t_turn_s` on, as an x-io CSV.
void turn_sensor(const fs::path& in, const fs::path& out, double t_turn_s) {
  std::ifstream src(in);
  std::ofstream dst(out);
  std::string line;
  std::getline(src, line);
  dst << line << "\n";
  const double c = std::cos(40.0 * M_PI / 180.0), s = std::sin(40.0 * M_PI / 180.0);
  while (std::getline(src, line)) {
    auto f = split_csv_simple(line);
    ASSERT_EQ(f.size(), 7u) << line;
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = std::stod(f[i]);
    if (v[0] >= t_turn_s)
      for (int b : {1, 4}) {  // gyro (1-3) and accel (4-6): y, z turned about x
        const double y = v[b + 1], z = v[b + 2];
        v[b + 1] = c * y - s * z;
        v[b + 2] = s * y + c * z;
      }
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    dst << buf;
  }
}

TEST(CliSession, ASensorThatMovedOnTheFootIsFlaggedAndWarned) {
  const fs::path dir = fresh_dir("session-moved");
  ASSERT_EQ(run_split("simulate --seed 7 --scenario session --quiet --out " + (dir / "sim").string(), dir).status, 0);
  const fs::path rec = dir / "sim" / "kick-7" / "recording.xio.csv";
  const auto clean = run_split("analyze " + rec.string() + " --out " + (dir / "clean").string(), dir);
  ASSERT_EQ(clean.status, 0) << clean.err;
  const auto j0 = nlohmann::json::parse(slurp(dir / "clean" / "kicks.json"));
  ASSERT_GE(j0["kicks"].size(), 3u);
  for (const auto& k : j0["kicks"]) EXPECT_TRUE(k["flags"].empty()) << "no false alarm: " << k.dump();
  EXPECT_EQ(clean.err.find("moved on the foot"), std::string::npos) << clean.err;
  // turn the sensor in the rest between the second and the third kick
  const double t_turn = 0.5 * (j0["kicks"][1]["end_s"].get<double>() + j0["kicks"][2]["start_s"].get<double>());
  turn_sensor(rec, dir / "turned.csv", t_turn);
  const auto r = run_split("analyze " + (dir / "turned.csv").string() + " --out " + (dir / "turned").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "turned" / "kicks.json"));
  int flagged = 0, first_after = 0;
  for (std::size_t k = 0; k < j["kicks"].size(); ++k) {
    const auto& kk = j["kicks"][k];
    // the turn has no angular rate: the filter may see a motion there, a "kick" across the turn
    if (kk["end_s"].get<double>() > t_turn && !first_after) first_after = static_cast<int>(k) + 1;
    for (const auto& f : kk["flags"])
      if (f == "sensor_moved") {
        ++flagged;
        EXPECT_EQ(kk["number"].get<int>(), first_after) << "the first kick to end after the turn is flagged";
        EXPECT_GT(kk["rest_tilt_change_deg"].get<double>(), 30.0);
      }
  }
  EXPECT_EQ(flagged, 1) << j.dump(1);
  const std::string named = "kick " + std::to_string(first_after) + " (at ";
  EXPECT_NE(r.err.find("warning: " + named), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("moved on the foot"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[sensor_moved]"), std::string::npos) << r.out;
  EXPECT_NE(slurp(dir / "turned" / "kicks.csv").find(",sensor_moved,"), std::string::npos);
  // -q keeps the warning
  const auto q = run_split("analyze " + (dir / "turned.csv").string() + " -q --out " + (dir / "q").string(), dir);
  EXPECT_TRUE(q.out.empty()) << q.out;
  EXPECT_NE(q.err.find("moved on the foot"), std::string::npos) << q.err;
}

TEST(CliSession, ValidateNumbersKicksFromOneAsAnalyzeDoes) {
  const fs::path dir = fresh_dir("session-validate");
  ASSERT_EQ(run_split("simulate --seed 104 --video --quiet --out " + (dir / "sim").string(), dir).status, 0);
  const fs::path k = dir / "sim" / "kick-104";
  ASSERT_EQ(run_split("analyze " + (k / "recording.xio.csv").string() + " --out " + (dir / "a").string(), dir).status,
            0);
  const std::string views = " --side " + (k / "side.txt").string() + " --front " + (k / "front.txt").string();
  const auto r =
      run_split("validate --imu " + (dir / "a").string() + views + " --kick 1 --out " + (dir / "v").string(), dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("kick 1 (IMU ", 0), 0u) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir / "v" / "validation.json"));
  EXPECT_EQ(j["kick"], 1);
  EXPECT_FALSE(j.contains("kick_index"));
  const auto zero =
      run_split("validate --imu " + (dir / "a").string() + views + " --kick 0 --out " + (dir / "v0").string(), dir);
  EXPECT_NE(zero.status, 0);
  const auto two =
      run_split("validate --imu " + (dir / "a").string() + views + " --kick 2 --out " + (dir / "v2").string(), dir);
  EXPECT_NE(two.status, 0);
  EXPECT_NE(two.err.find("there is no kick 2; the analysis has 1 (numbered from 1)"), std::string::npos) << two.err;
}

TEST(CliSession, ReportComparesSessionsSideBySide) {
  const fs::path dir = fresh_dir("session-compare");
  ASSERT_EQ(
      run_split("simulate --seed 11 --count 2 --scenario session --quiet --out " + (dir / "sim").string(), dir).status,
      0);
  for (const auto& [seed, player, foot] : {std::tuple{"11", "Ana", "left"}, std::tuple{"12", "Ben", "right"}})
    ASSERT_EQ(run_split("analyze " + (dir / "sim" / (std::string("kick-") + seed) / "recording.xio.csv").string() +
                            " -q --out " + (dir / player).string() + " --player " + player + " --foot " + foot +
                            " --session-date 2026-03-0" + std::string(seed).substr(1),
                        dir)
                  .status,
              0);
  const auto r = run_split(
      "report --in " + (dir / "Ana").string() + " " + (dir / "Ben").string() + " --out " + (dir / "cmp").string(), dir);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("comparing 2 sessions"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  const std::string page = slurp(dir / "cmp" / "report.html");
  for (const char* s : {"<a href=\"Ana/report.html\">", "<a href=\"Ben/report.html\">", ">left<", ">right<",
                        "2026-03-01", "2026-03-02", "median peak speed", "sessions-peak-speed"})
    EXPECT_NE(page.find(s), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(dir / "cmp" / "Ana" / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "cmp" / "Ben" / "kicks_speed.svg"));
  // every figure the page names is written beside it
  for (std::size_t at = page.find("data-file=\""); at != std::string::npos; at = page.find("data-file=\"", at + 1)) {
    const std::size_t from = at + 11;
    const std::string file = page.substr(from, page.find('"', from) - from);
    EXPECT_TRUE(fs::exists(dir / "cmp" / file)) << file;
  }
  EXPECT_NE(page.find("data-file=\""), std::string::npos);
  // --validation belongs to one session
  const auto bad = run_split("report --in " + (dir / "Ana").string() + " " + (dir / "Ben").string() + " --validation " +
                                 dir.string() + " --out " + (dir / "cmp2").string(),
                             dir);
  EXPECT_EQ(bad.status, 1);
  EXPECT_FALSE(fs::exists(dir / "cmp2"));
}

}  // namespace
