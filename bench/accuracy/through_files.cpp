#include "through_files.hpp"

#include <fstream>
#include <stdexcept>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/sim/write_simulation.hpp"

namespace kt::bench {
namespace {

/// The high-g range setting, where the reader has one (it is what
/// `--high-g-range-g` sets); a reader without it refuses the columns anyway.
template <class Settings>
void set_high_g_range(Settings& settings, double range_g) {
  if constexpr (requires { settings.high_g_range_g = range_g; }) settings.high_g_range_g = range_g;
}

}  // namespace

std::vector<std::string> file_inputs(const sim::SimulationSettings& settings) {
  std::vector<std::string> inputs = {"xio-csv", "icm20649-hex"};
  if (settings.high_g.enabled && !settings.sensor.ideal) inputs.push_back("highg-csv");
  return inputs;
}

std::string short_name(const std::string& input) {
  if (input == "xio-csv") return "xio";
  if (input == "icm20649-hex") return "hex";
  if (input == "highg-csv") return "highg";
  return input;
}

ImuRecording through_file(const sim::Simulation& sim, const std::string& input, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  io::ReadSettings rs;  // format detected from the content, nothing else known
  std::filesystem::path file;
  if (input == "xio-csv") {
    file = dir / "recording.xio.csv";
    io::write_xio_csv(sim.recording, file.string());
  } else if (input == "icm20649-hex") {
    file = dir / "recording.hex.txt";
    io::write_icm20649_hex(sim.recording, file.string(), sim.settings.sensor.accel_range_g,
                           sim.settings.sensor.gyro_range_dps);
    rs.accel_range_g = sim.settings.sensor.accel_range_g;
    rs.gyro_range_dps = sim.settings.sensor.gyro_range_dps;
  } else if (input == "highg-csv") {
    file = dir / "recording.highg.csv";
    std::ofstream(file) << sim::high_g_csv(sim);
    rs.format = io::Format::Csv;
    rs.columns = "t,ax,ay,az,gx,gy,gz,hax,hay,haz";
    rs.accel_unit = io::AccelUnit::G;
    rs.gyro_unit = io::GyroUnit::Dps;
    rs.accel_range_g = sim.settings.sensor.accel_range_g;
    set_high_g_range(rs, sim.settings.high_g.range_g);
    rs.sample_timing = SampleTiming::IntervalEnd;  // the simulator's causal samples (generic CSV's default is instant)
  } else {
    throw std::logic_error("through_file: unknown input " + input);
  }
  ImuRecording rec = io::read_recording(file.string(), rs);
  std::filesystem::remove(file);
  return rec;
}

}  // namespace kt::bench
