// The generic table reader takes its columns from a header line that names them
// (t, ax, ay, az, gx, gy, gz, hax, hay, haz; column_spec.hpp), as the simulator's
// recording.highg.csv does, and says so when it cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read.hpp"

namespace kt::io {
namespace {

std::size_t count_warnings(const ImuRecording& rec, const std::string& code) {
  return static_cast<std::size_t>(
      std::count_if(rec.warnings.begin(), rec.warnings.end(), [&](const Warning& w) { return w.code == code; }));
}

ReadSettings si() {
  ReadSettings s;
  s.format = Format::Csv;
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Radps;
  s.high_g_unit = AccelUnit::Mps2;
  return s;
}

/// `header` then 50 rows at 100 Hz; each row's fields are given by name, in the header's order:
/// t = k/100, ax 0.1, ay 0.2, az 9.8, gx 0.01, gy 0.02, gz 0.03, hax 1, hay 2, haz 3, anything else 7.
std::string table(const std::vector<std::string>& names, char sep = ',', const std::string& header = "") {
  std::string out;
  if (header.empty()) {
    for (std::size_t c = 0; c < names.size(); ++c) out += (c ? std::string(1, sep) : "") + names[c];
  } else {
    out += header;
  }
  out += "\n";
  for (int k = 0; k < 50; ++k) {
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string& n = names[c];
      std::string v = n == "t"     ? std::to_string(k / 100.0)
                      : n == "ax"  ? "0.1"
                      : n == "ay"  ? "0.2"
                      : n == "az"  ? "9.8"
                      : n == "gx"  ? "0.01"
                      : n == "gy"  ? "0.02"
                      : n == "gz"  ? "0.03"
                      : n == "hax" ? "1"
                      : n == "hay" ? "2"
                      : n == "haz" ? "3"
                                   : "7";
      out += (c ? std::string(1, sep) : "") + v;
    }
    out += "\n";
  }
  return out;
}

void expect_main_slots(const ImuRecording& rec) {
  ASSERT_EQ(rec.size(), 50u);
  EXPECT_NEAR(rec.t_s[10], 0.1, 1e-9);
  EXPECT_NEAR(rec.accel_mps2[10].x(), 0.1, 1e-12);
  EXPECT_NEAR(rec.accel_mps2[10].y(), 0.2, 1e-12);
  EXPECT_NEAR(rec.accel_mps2[10].z(), 9.8, 1e-12);
  EXPECT_NEAR(rec.gyro_radps[10].x(), 0.01, 1e-12);
  EXPECT_NEAR(rec.gyro_radps[10].y(), 0.02, 1e-12);
  EXPECT_NEAR(rec.gyro_radps[10].z(), 0.03, 1e-12);
}

TEST(CsvHeaderNames, TheSimulatorsHighGHeaderGivesTheHighGChannel) {
  const ImuRecording rec =
      parse_recording(table({"t", "ax", "ay", "az", "gx", "gy", "gz", "hax", "hay", "haz"}), "highg.csv", si());
  expect_main_slots(rec);
  ASSERT_EQ(rec.high_g_accel_mps2.size(), 50u);
  EXPECT_NEAR(rec.high_g_accel_mps2[10].x(), 1.0, 1e-12);
  EXPECT_NEAR(rec.high_g_accel_mps2[10].z(), 3.0, 1e-12);
  EXPECT_EQ(count_warnings(rec, "unknown_column"), 0u);
}

TEST(CsvHeaderNames, ColumnsInAnyOrderAnyCaseQuotedOrBlankSeparated) {
  expect_main_slots(parse_recording(table({"gz", "ax", "t", "gy", "az", "ay", "gx"}), "order.csv", si()));
  const std::vector<std::string> names = {"t", "ax", "ay", "az", "gx", "gy", "gz"};
  expect_main_slots(
      parse_recording(table(names, ';', "\"T\";\"AX\";\"Ay\";\"az\";\"GX\";\"gy\";\"gZ\""), "quoted.csv", si()));
  expect_main_slots(parse_recording(table(names, '\t'), "tabs.tsv", si()));
  expect_main_slots(parse_recording(table(names, ' ', "t  ax ay   az gx gy gz"), "blanks.txt", si()));
  expect_main_slots(parse_recording(table(names, ',', "Time,ax,ay,az,gx,gy,gz"), "time.csv", si()));
}

TEST(CsvHeaderNames, AnUnknownNameIsSkippedWithAWarning) {
  const ImuRecording rec = parse_recording(table({"t", "ax", "ay", "temp", "az", "gx", "gy", "gz"}), "temp.csv", si());
  expect_main_slots(rec);
  ASSERT_EQ(count_warnings(rec, "unknown_column"), 1u);
  const auto w = std::find_if(rec.warnings.begin(), rec.warnings.end(),
                              [](const Warning& x) { return x.code == "unknown_column"; });
  EXPECT_NE(w->message.find("column 4 'temp'"), std::string::npos) << w->message;
}

std::string error_of(const std::string& text) {
  try {
    parse_recording(text, "bad.csv", si());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvHeaderNames, AHeaderThatNamesColumnsWronglyIsRefusedAtItsLine) {
  // fewer names than columns
  std::string text = table({"t", "ax", "ay", "az", "gx", "gy", "gz", "x"}, ',', "t,ax,ay,az,gx,gy,gz");
  std::string e = error_of(text);
  EXPECT_NE(e.find("bad.csv:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("7 of them where the first data row has 8"), std::string::npos) << e;
  // a name twice
  e = error_of(table({"t", "ax", "ay", "az", "gx", "gy", "gz", "ax"}));
  EXPECT_NE(e.find("bad.csv:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("'ax' given twice"), std::string::npos) << e;
  // a gyro axis missing
  e = error_of(table({"t", "ax", "ay", "az", "gx", "gy", "other"}));
  EXPECT_NE(e.find("missing 'gz'"), std::string::npos) << e;
  // part of the high-g accelerometer
  e = error_of(table({"t", "ax", "ay", "az", "gx", "gy", "gz", "hax"}));
  EXPECT_NE(e.find("hax, hay, haz"), std::string::npos) << e;
}

TEST(CsvHeaderNames, AHeaderOfOtherNamesKeepsTheLayoutByCountAndSaysWhatIsLeft) {
  // pyshoe's header: no slot name, 7 columns = t,ax..gz, nothing to say
  const std::vector<std::string> seven = {"t", "ax", "ay", "az", "gx", "gy", "gz"};
  const ImuRecording pyshoe =
      parse_recording(table(seven, ',', "t_s,ax_mps2,ay_mps2,az_mps2,gx_radps,gy_radps,gz_radps"), "p.csv", si());
  expect_main_slots(pyshoe);
  EXPECT_EQ(count_warnings(pyshoe, "unknown_column"), 0u);
  // 10 columns under names it does not know: the last three are not read, and the warning says so
  const ImuRecording ten = parse_recording(
      table({"t", "ax", "ay", "az", "gx", "gy", "gz", "hax", "hay", "haz"}, ',', "time,a1,a2,a3,w1,w2,w3,h1,h2,h3"),
      "ten.csv", si());
  expect_main_slots(ten);
  EXPECT_TRUE(ten.high_g_accel_mps2.empty());
  EXPECT_EQ(count_warnings(ten, "unknown_column"), 1u);
}

TEST(CsvHeaderNames, ColumnsGivenOnTheCommandLineWinOverTheHeader) {
  ReadSettings s = si();
  s.columns = "t,ax,ay,az,gx,gy,gz,-,-,-";  // the high-g columns left out on purpose
  const ImuRecording rec =
      parse_recording(table({"t", "ax", "ay", "az", "gx", "gy", "gz", "hax", "hay", "haz"}), "cli.csv", s);
  expect_main_slots(rec);
  EXPECT_TRUE(rec.high_g_accel_mps2.empty());
}

}  // namespace
}  // namespace kt::io
