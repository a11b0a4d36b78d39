#pragma once
// Signals of the CLI process: SIGPIPE is ignored (a closed standard output is
// a write error, reported with exit status 4), and SIGINT, SIGTERM and SIGHUP
// remove the staging folders of unfinished outputs (io/atomic_dir.hpp) before
// the process dies of the signal.
namespace kt::app {

void install_signal_handlers();

}  // namespace kt::app
