// The line parser of live streams reads every line as the file readers read the whole file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/line_parser.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "stream_support.hpp"

namespace kt::test {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

/// Parses `text` line by line (the head: its first 64 lines) and compares with read_recording.
void expect_as_reader(const std::string& text, const io::ReadSettings& settings, const std::string& what) {
  const ImuRecording rec = io::parse_recording(text, what, settings);
  const auto lines = lines_of(text);
  std::string head;
  for (std::size_t i = 0; i < std::min<std::size_t>(64, lines.size()); ++i) head += lines[i] + "\n";
  io::LineParser parser(head, what, settings);
  std::size_t n = 0;
  io::LineSample s;
  for (std::size_t i = parser.first_data_line() - 1; i < lines.size(); ++i) {
    if (!parser.parse(lines[i], i + 1, s)) continue;
    ASSERT_LT(n, rec.size()) << what;
    EXPECT_DOUBLE_EQ(s.t_s, rec.t_s[n]) << what << " line " << i + 1;
    EXPECT_LT((s.accel_mps2 - rec.accel_mps2[n]).norm(), 1e-12) << what << " line " << i + 1;
    EXPECT_LT((s.gyro_radps - rec.gyro_radps[n]).norm(), 1e-12) << what << " line " << i + 1;
    ++n;
  }
  EXPECT_EQ(n, rec.size()) << what;
  EXPECT_EQ(parser.format().accel_full_scale_mps2, rec.accel_full_scale_mps2) << what;
  EXPECT_EQ(parser.format().sample_timing, rec.sample_timing) << what;
}

TEST(LineParser, ReadsTheExampleLikeTheReaders) {
  const std::string dir = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/";
  expect_as_reader(slurp(dir + "recording.hex.txt"), {}, "hex");
  expect_as_reader(slurp(dir + "recording.xio.csv"), {}, "xio");
}

TEST(LineParser, ReadsGenericTablesWithInferredOrGivenUnits) {
  const ImuRecording rec = simulated("paper", 5);
  std::string g_dps = "time,ax,ay,az,gx,gy,gz\n", si_tab;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const Vec3 a = rec.accel_mps2[i], w = rec.gyro_radps[i];
    g_dps += fmt::format("{},{},{},{},{},{},{}\n", rec.t_s[i], a.x() / 9.80665, a.y() / 9.80665, a.z() / 9.80665,
                         w.x() * 57.29577951308232, w.y() * 57.29577951308232, w.z() * 57.29577951308232);
    si_tab +=
        fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\n", rec.t_s[i] * 1000.0, a.x(), a.y(), a.z(), w.x(), w.y(), w.z());
  }
  expect_as_reader(g_dps, {}, "csv g deg/s");
  io::ReadSettings ms;
  ms.time_unit = io::TimeUnit::Ms;
  ms.accel_unit = io::AccelUnit::Mps2;
  ms.gyro_unit = io::GyroUnit::Radps;
  expect_as_reader(si_tab, ms, "tab-separated SI in ms");
}

TEST(LineParser, NamesTheLineOfAMalformedOne) {
  const std::string dir = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/";
  const auto lines = lines_of(slurp(dir + "recording.xio.csv"));
  std::string head;
  for (std::size_t i = 0; i < 10; ++i) head += lines[i] + "\n";
  io::LineParser parser(head, "stream", {});
  io::LineSample s;
  for (const std::string bad : {"0.5,1,2", "0.5,abc,0,0,0,0,1", "0.5,1,2,3,4,5,6,7,8,9", "0.5,1e9,0,0,0,0,1"}) {
    try {
      parser.parse(bad, 77, s);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 77u) << bad;
    }
  }
  EXPECT_FALSE(parser.parse("", 78, s));
  EXPECT_FALSE(parser.parse("# a comment", 79, s));
}

}  // namespace
}  // namespace kt::test
