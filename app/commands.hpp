#pragma once
// Each verb of the CLI registers itself on the top-level app. The verbs are
// thin layers over the library: parse options, call the library, print.
#include <CLI/CLI.hpp>

namespace kt::app {

void add_analyze_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_live_command(CLI::App& app);
void add_replay_command(CLI::App& app);

}  // namespace kt::app
