// Every file of fuzz/regressions/ (findings of the fuzzers, and hand-made
// edge cases) and of the seed corpora, through every reader the fuzz targets
// drive (fuzz/*.cpp), the live line parser among them: each must give a result or a kt::InputError, never
// another exception, and a returned recording holds only finite samples.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/json_text.hpp"
#include "kicktrack/io/line_parser.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/read_results.hpp"
#include "kicktrack/validate/tracker_reader.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <typename F>
void input_error_or_result(const fs::path& f, const char* reader, F&& read) {
  try {
    read();
  } catch (const kt::InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << f << " through " << reader << ": " << e.what();
  }
}

/// The line parser as fuzz/fuzz_line_parser.cpp drives it: the first 8 lines are the head, each later line
/// is parsed on its own (a bad line throws kt::InputError and is skipped).
void parse_lines(const std::string& text, const fs::path& f) {
  std::istringstream in(text);
  std::string head, line;
  for (int i = 0; i < 8 && std::getline(in, line); ++i) head += line + "\n";
  kt::io::LineParser parser(head, "f", kt::io::ReadSettings{});
  for (std::size_t n = 9; std::getline(in, line); ++n) {
    kt::io::LineSample sample;
    input_error_or_result(f, "LineParser::parse", [&] {
      if (parser.parse(line, n, sample)) {
        ASSERT_TRUE(std::isfinite(sample.t_s) && sample.accel_mps2.allFinite() && sample.gyro_radps.allFinite())
            << f << " line " << n;
      }
    });
  }
}

TEST(FuzzRegressions, EveryFileGivesAResultOrAnInputError) {
  const fs::path root = fs::path(KICKTRACK_SOURCE_DIR) / "fuzz";
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().parent_path() == root) continue;  // fuzz/*.cpp, CMakeLists.txt
    const std::string text = slurp(e.path());
    ++files;
    for (const kt::io::Format format :
         {kt::io::Format::Auto, kt::io::Format::Icm20649Hex, kt::io::Format::XioCsv, kt::io::Format::Csv}) {
      kt::io::ReadSettings s;
      s.format = format;
      input_error_or_result(e.path(), "parse_recording", [&] {
        const kt::ImuRecording rec = kt::io::parse_recording(text, e.path().string(), s);
        for (std::size_t i = 0; i < rec.size(); ++i)
          ASSERT_TRUE(std::isfinite(rec.t_s[i]) && rec.accel_mps2[i].allFinite() && rec.gyro_radps[i].allFinite())
              << e.path() << " sample " << i;
      });
    }
    input_error_or_result(e.path(), "LineParser", [&] { parse_lines(text, e.path()); });
    input_error_or_result(e.path(), "parse_tracker_export",
                          [&] { (void)kt::validate::parse_tracker_export(text, "f", {}); });
    input_error_or_result(e.path(), "parse_kicks_json", [&] { (void)kt::io::parse_kicks_json(text, "f"); });
    input_error_or_result(e.path(), "calibration_from_json",
                          [&] { (void)kt::calib::calibration_from_json(kt::io::parse_json_text(text, "f"), "f"); });
  }
  EXPECT_GE(files, 15u);
}

}  // namespace
