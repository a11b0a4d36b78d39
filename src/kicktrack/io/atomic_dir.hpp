#pragma once
// All-or-nothing output folders. A run builds its complete output in a sibling
// staging folder `.NAME.partial-PID-N` and commit() swaps it in with one
// rename: renameat2(RENAME_EXCHANGE) with the old folder, which is then
// removed (or a plain rename when there is no old folder). A reader of the
// target sees the old output or the new one, never a mix, and no file of an
// earlier run survives.
//
// - Concurrent runs into one target: an exclusive flock on the sibling lock
//   file `.NAME.lock`, taken in the constructor; a second run waits for the
//   first. The file exists only while a run holds it.
// - A staging folder of a dead run (its PID no longer exists) is removed when
//   the next run into the same target takes the lock.
// - A target that exists must be a kicktrack output (it holds the marker file
//   `.kicktrack-output` every staging folder gets) or empty: a user's folder of
//   other files is never replaced.
// - remove_staging_folders_now() is async-signal-safe: a SIGINT/SIGTERM handler
//   calls it to remove every staging folder of the process before it dies.
#include <filesystem>
#include <string>

namespace kt::io {

class AtomicOutputDir {
 public:
  /// Takes the target's lock (waiting for another run), removes stale staging
  /// folders of dead runs and creates a fresh staging folder. Throws
  /// kt::OutputError when the target cannot be created or replaced.
  explicit AtomicOutputDir(std::filesystem::path target);
  ~AtomicOutputDir();  ///< removes the staging folder (a failed run) or the old output, releases the lock
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  /// Path in the staging folder to write `name` into.
  std::filesystem::path file(const std::string& name) const;
  /// The staging folder itself (a finished sub-folder written there, e.g. a
  /// report, becomes part of the output).
  const std::filesystem::path& staging() const { return staging_; }
  /// Replaces the target folder (created if missing) by the staging folder.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_;
  int lock_fd_ = -1;
  int slot_ = -1;  ///< index in the signal-handler registry
  bool committed_ = false;
};

/// The marker file in every output folder kicktrack writes.
inline constexpr const char* kOutputMarker = ".kicktrack-output";

/// Removes the staging folders of every live AtomicOutputDir of the process
/// with async-signal-safe system calls only (for a signal handler).
void remove_staging_folders_now() noexcept;

}  // namespace kt::io
