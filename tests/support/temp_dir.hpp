#pragma once
// Temporary folders for tests: per process (ctest runs every test in its own
// process, two at a time, so a shared name would let one remove another's
// files), emptied when made and removed when the process ends.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace kt::test {

struct RemovedAtExit {
  std::vector<std::filesystem::path> dirs;
  ~RemovedAtExit() {
    std::error_code ec;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
  }
};

inline RemovedAtExit& made_temp_dirs() {
  static RemovedAtExit r;
  return r;
}

/// temp/<prefix><name>-<pid>, removed first; created when `create`.
inline std::filesystem::path fresh_temp_dir(const std::string& prefix, const std::string& name, bool create) {
  const auto d = std::filesystem::temp_directory_path() / (prefix + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  made_temp_dirs().dirs.push_back(d);
  if (create) std::filesystem::create_directories(d);
  return d;
}

}  // namespace kt::test
