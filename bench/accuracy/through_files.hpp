#pragma once
// The accuracy benchmark's file rows: a simulated recording written as a user
// would get it from a logger and read back with the project's readers
// (io/read.hpp) before it is analyzed (docs/accuracy-metrics.md, section 8).
//
//   xio-csv       x-io CSV, read with the format detected and no range given:
//                 the reader must infer what it can (clips included)
//   icm20649-hex  ICM-20649 raw hex at the simulated range, read with that range
//   highg-csv     the generic CSV of recording.highg.csv (main part and high-g
//                 part), read as `--format csv --columns t,ax,ay,az,gx,gy,gz,hax,hay,haz
//                 --accel-range-g 30 --high-g-range-g 200`; only for a
//                 simulation with the high-g channel
#include <filesystem>
#include <string>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::bench {

/// The file inputs benchmarked for simulations with these settings (the names above).
std::vector<std::string> file_inputs(const sim::SimulationSettings& settings);
/// The short name of an input in the table ("xio", "hex", "highg").
std::string short_name(const std::string& input);

/// sim's recording written as `input` into `dir` and read back. Throws
/// kt::InputError when the reader refuses the file (e.g. a reader that does
/// not know the high-g columns): the caller reports the row as unavailable.
ImuRecording through_file(const sim::Simulation& sim, const std::string& input, const std::filesystem::path& dir);

}  // namespace kt::bench
