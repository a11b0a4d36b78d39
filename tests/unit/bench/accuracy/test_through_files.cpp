// The accuracy benchmark's file rows (bench/accuracy/through_files.hpp): the
// recording read back is the one written, up to the format's resolution; the
// high-g CSV is either read with its high-g columns or refused with an
// InputError (a reader without them), never something else.
#include <gtest/gtest.h>

#include <filesystem>

#include "kicktrack/core/error.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "support/temp_dir.hpp"
#include "through_files.hpp"

namespace kt::bench {
namespace {

TEST(ThroughFiles, RecordingsComeBackAsWritten) {
  sim::SimulationSettings s = sim::scenario_settings("hard");
  s.high_g.enabled = true;
  const sim::Simulation sim = sim::simulate(3, s);
  ASSERT_EQ(file_inputs(s), (std::vector<std::string>{"xio-csv", "icm20649-hex", "highg-csv"}));
  EXPECT_EQ(file_inputs(sim::scenario_settings("paper")).size(), 2u);
  const std::filesystem::path dir = kt::test::fresh_temp_dir("kicktrack-through-files-", "a", true);
  for (const std::string input : {"xio-csv", "icm20649-hex"}) {
    const ImuRecording rec = through_file(sim, input, dir);
    ASSERT_EQ(rec.size(), sim.recording.size()) << input;
    for (std::size_t k = 0; k < rec.size(); ++k) {
      EXPECT_NEAR(rec.t_s[k], sim.recording.t_s[k], 1e-9) << input;
      EXPECT_NEAR((rec.accel_mps2[k] - sim.recording.accel_mps2[k]).norm(), 0.0, 1e-6) << input << " sample " << k;
      EXPECT_NEAR((rec.gyro_radps[k] - sim.recording.gyro_radps[k]).norm(), 0.0, 1e-7) << input << " sample " << k;
    }
    EXPECT_EQ(rec.accel_full_scale_mps2.has_value(), input == "icm20649-hex") << input;
  }
  try {
    const ImuRecording rec = through_file(sim, "highg-csv", dir);
    ASSERT_EQ(rec.size(), sim.recording.size());
    for (std::size_t k = 0; k < rec.size(); ++k)
      EXPECT_NEAR((rec.accel_mps2[k] - sim.recording.accel_mps2[k]).norm(), 0.0, 1e-6) << "sample " << k;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hax"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kt::bench
