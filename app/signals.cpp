#include "signals.hpp"

#include <csignal>

#include "kicktrack/io/atomic_dir.hpp"

namespace kt::app {
namespace {

extern "C" void on_fatal_signal(int sig) {
  io::remove_staging_folders_now();  // async-signal-safe
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // die of the signal: the parent sees it
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGPIPE, SIG_IGN);
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

}  // namespace kt::app
