// Every file of fuzz/regressions/ (findings of the fuzzers, and hand-made
// edge cases) and of the seed corpora, through every reader the fuzz targets
// drive (fuzz/*.cpp): each must give a result or a kt::InputError, never
// another exception, and a returned recording holds only finite samples.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/io/json_text.hpp"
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
    input_error_or_result(e.path(), "parse_tracker_export",
                          [&] { (void)kt::validate::parse_tracker_export(text, "f", {}); });
    input_error_or_result(e.path(), "parse_kicks_json", [&] { (void)kt::io::parse_kicks_json(text, "f"); });
    input_error_or_result(e.path(), "calibration_from_json",
                          [&] { (void)kt::calib::calibration_from_json(kt::io::parse_json_text(text, "f"), "f"); });
  }
  EXPECT_GE(files, 15u);
}

}  // namespace
