#pragma once
// Atomic output: write into a fresh temporary folder next to the target, then
// move each finished file into the target. A run that throws leaves the
// target folder as it was (no partial files).
#include <filesystem>
#include <vector>

namespace kt::io {

class AtomicOutputDir {
 public:
  explicit AtomicOutputDir(std::filesystem::path target);
  ~AtomicOutputDir();  ///< removes the staging folder if commit() was not reached
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;

  /// Path in the staging folder to write `name` into.
  std::filesystem::path file(const std::string& name) const;
  /// The staging folder itself (a finished sub-folder written there, e.g. a
  /// report, is moved into place by commit() like a file).
  const std::filesystem::path& staging() const { return staging_; }
  /// Moves every staged file and sub-folder into the target folder (created if
  /// missing); a sub-folder replaces one of the same name.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace kt::io
