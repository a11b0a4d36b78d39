// kicktrack: reconstruct football kicks from one foot-mounted IMU.
// Only this file turns exceptions into messages and exit codes:
//   0 success
//   1 bad input (kt::InputError: a malformed, implausible or unreadable input; nothing is written)
//   2 bad command line (CLI11's errors and UsageError: an unknown option, a bad option value)
//   3 internal error (a broken invariant, out of memory)
//   4 the output could not be written (kt::OutputError: disk full, no permission, a closed standard output)
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "kicktrack/core/error.hpp"
#include "signals.hpp"

namespace {

constexpr int kExitInput = 1, kExitUsage = 2, kExitInternal = 3, kExitOutput = 4;

/// One line on stderr; a very long message (a huge field echoed) is cut.
int fail(const char* kind, const std::string& message, int code) {
  std::fprintf(stderr, "kicktrack: %s: %s\n", kind, kt::app::clip_for_message(message, 600).c_str());
  return code;
}

/// Flushes standard output; a write that failed (disk full, closed pipe) is exit status 4.
int finish(int code) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::fprintf(stderr, "kicktrack: error: cannot write to standard output (%s)\n", std::strerror(err));
    return code == 0 ? kExitOutput : code;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  kt::app::install_signal_handlers();
  CLI::App app{"kicktrack: 3D reconstruction of a football kick from one foot-mounted IMU"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "kicktrack 0.1.0");
  kt::app::add_analyze_command(app);
  kt::app::add_simulate_command(app);
  kt::app::add_calibrate_command(app);
  kt::app::add_validate_command(app);
  kt::app::add_report_command(app);
  kt::app::add_live_command(app);
  kt::app::add_replay_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return finish(code == 0 ? 0 : kExitUsage);
  } catch (const kt::app::UsageError& e) {
    return finish(fail("error", e.what(), kExitUsage));
  } catch (const kt::InputError& e) {
    return finish(fail("error", e.what(), kExitInput));
  } catch (const kt::OutputError& e) {
    return finish(fail("error", std::string("cannot write the output: ") + e.what(), kExitOutput));
  } catch (const std::bad_alloc&) {
    return finish(fail("error", "out of memory", kExitInternal));
  } catch (const std::exception& e) {
    return finish(fail("internal error", e.what(), kExitInternal));
  }
  return finish(0);
}
