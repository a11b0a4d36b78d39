// `kicktrack report` end to end on a hand-built analysis folder.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/analytic_kick.hpp"
#include "support/temp_dir.hpp"
#include "support/xml_check.hpp"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string output;
};

CliRun run(const std::string& args) {
  // one log per test: ctest runs the tests of this file in parallel processes
  const fs::path log = fs::temp_directory_path() / (std::string("kicktrack-report-cli-") +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                                                    "-" + std::to_string(::getpid()) + ".log");
  const std::string cmd = std::string(KICKTRACK_CLI) + " " + args + " > " + log.string() + " 2>&1";
  CliRun r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  std::ostringstream s;
  s << in.rdbuf();
  r.output = s.str();
  in.close();
  std::error_code ec;
  fs::remove(log, ec);
  return r;
}

fs::path fresh(const std::string& name) { return kt::test::fresh_temp_dir("kicktrack-report-cli-", name, false); }

TEST(ReportCli, WritesPageAndFiguresFromAnAnalysisFolder) {
  const fs::path in = fresh("in"), out = fresh("out");
  kt::test::write_analysis_files(kt::test::analytic_kick_session(), in);
  const CliRun r = run("report --in " + in.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 kicks"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "report.html"));
  for (const char* f : {"session_speed.svg", "kick1_trajectory_3d.svg", "kick2_speed.svg", "kick2_angular_rate.svg"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    std::ifstream svg(out / f);
    std::ostringstream s;
    s << svg.rdbuf();
    EXPECT_NO_THROW(kt::test::parse_xml(s.str())) << f;
  }
}

TEST(ReportCli, WithValidationFolder) {
  const fs::path in = fresh("vin"), val = fresh("val"), out = fresh("vout");
  const auto a = kt::test::analytic_kick_session(kt::test::one_kick());
  kt::test::write_analysis_files(a, in);
  fs::create_directories(val);
  std::ofstream(val / "validation.json") << R"({"position_rmse_m": 0.02, "peak_speed_imu_mps": 9.0,
    "peak_speed_video_mps": 8.8, "peak_speed_error_pct": 2.3})";
  std::ofstream csv(val / "aligned_samples.csv");
  csv << "t_s,imu_x_m,imu_y_m,imu_z_m,video_x_m,video_y_m,video_z_m\n";
  for (std::size_t i = 0; i < a.trajectory.size(); i += 4) {
    const auto& p = a.trajectory.p_world_m[i];
    csv << a.trajectory.t_s[i] << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << p.x() + 0.01 << ',' << p.y()
        << ',' << p.z() - 0.01 << '\n';
  }
  csv.close();
  const CliRun r = run("report --in " + in.string() + " --validation " + val.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "kick1_bland_altman.svg"));
  EXPECT_TRUE(fs::exists(out / "kick1_video_overlay.svg"));
  EXPECT_NE(r.output.find("note: video drawn in the analysis frame"), std::string::npos) << r.output;
  std::ifstream html(out / "report.html");
  std::ostringstream page;
  page << html.rdbuf();
  EXPECT_NE(page.str().find("position RMSE (m)"), std::string::npos);  // validation.json's keys made readable
  EXPECT_NE(page.str().find("video drawn in the analysis frame"), std::string::npos);
}

TEST(ReportCli, BadInputFailsWithTheFileNamed) {
  const fs::path out = fresh("bad-out");
  const CliRun missing = run("report --in /nonexistent/analysis --out " + out.string());
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/analysis"), std::string::npos) << missing.output;
  const fs::path in = fresh("bad-in");
  kt::test::write_analysis_files(kt::test::analytic_kick_session(kt::test::one_kick()), in);
  const CliRun no_val = run("report --in " + in.string() + " --validation /nonexistent/val --out " + out.string());
  EXPECT_EQ(no_val.status, 1) << no_val.output;
  EXPECT_NE(no_val.output.find("validation.json"), std::string::npos) << no_val.output;
}

TEST(ReportCli, AnalyzeWritesTheReportIntoItsFolder) {
  const fs::path out = fresh("analyze");
  const std::string example = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";
  const CliRun r = run("analyze " + example + " --out " + out.string() + " --report");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "kicks.json"));
  ASSERT_TRUE(fs::exists(out / "report" / "report.html")) << r.output;
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(out / "report")) {
    if (e.path().extension() != ".svg") continue;
    ++svgs;
    std::ifstream in(e.path());
    std::ostringstream s;
    s << in.rdbuf();
    EXPECT_NO_THROW(kt::test::parse_xml(s.str())) << e.path();
  }
  EXPECT_GE(svgs, 7u);  // the session and at least one kick's six figures
  EXPECT_TRUE(fs::exists(out / "report" / "kick1_trajectory_3d.svg"));
  // the analysis in the page is the one in the folder
  std::ifstream html(out / "report" / "report.html");
  std::ostringstream page;
  page << html.rdbuf();
  EXPECT_NE(page.str().find("id=\"kick1\""), std::string::npos);
}

TEST(ReportCli, AnalyzeReportFailureLeavesNoPartialReport) {
  // out/report is a file: the report cannot be written; it must fail loudly and
  // leave neither a report folder nor a staging folder behind
  const fs::path out = fresh("analyze-blocked");
  fs::create_directories(out);
  std::ofstream(out / "report") << "in the way\n";
  const std::string example = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";
  const CliRun r = run("analyze " + example + " --out " + out.string() + " --report");
  EXPECT_EQ(r.status, 4) << r.output;  // the output cannot be written
  EXPECT_NE(r.output.find("report"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out / "report"));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".report.partial"), std::string::npos) << e.path();
}

TEST(ReportCli, ReportIntoAFileFailsAndWritesNothing) {
  const fs::path in = fresh("atomic-in"), out = fresh("atomic-out");
  kt::test::write_analysis_files(kt::test::analytic_kick_session(kt::test::one_kick()), in);
  fs::create_directories(out.parent_path());
  std::ofstream(out) << "a file, not a folder\n";
  const CliRun r = run("report --in " + in.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 4) << r.output;  // the output cannot be written
  EXPECT_TRUE(fs::is_regular_file(out));
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial"), std::string::npos) << e.path();
  fs::remove(out);
}

}  // namespace
