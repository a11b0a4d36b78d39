#pragma once
// Runs the kicktrack binary and captures its exit status and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace kt::test {

struct CliResult {
  int status = -1;
  std::string out;  ///< stdout and stderr together
};

/// Runs a shell command line (sh -c), stdout and stderr captured together.
inline CliResult run_shell(const std::string& command_line) {
  const std::string cmd = command_line + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline CliResult run_cli(const std::string& args) { return run_shell(std::string(KICKTRACK_CLI) + " " + args); }

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh empty temporary folder for one test (per process), removed at the
/// end of the process.
inline std::filesystem::path fresh_dir(const std::string& name) {
  return fresh_temp_dir("kicktrack-test-", name, true);
}

}  // namespace kt::test
