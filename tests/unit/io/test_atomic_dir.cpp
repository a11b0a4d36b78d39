// io::AtomicOutputDir: nothing reaches the target before commit(), a failed run
// leaves the target as it was, commit() replaces the whole earlier output (no
// file of it survives), a folder kicktrack did not write is refused, and the
// signal-handler cleanup removes the staging folder.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/atomic_dir.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("kicktrack-atomic-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }
std::string read(const fs::path& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicOutputDir, NothingArrivesBeforeCommitAndAFailureLeavesTheTargetAsItWas) {
  const fs::path target = fresh_dir("fail");
  fs::create_directories(target);
  write(target / kt::io::kOutputMarker, "");
  write(target / "kicks.json", "old");
  try {
    kt::io::AtomicOutputDir out(target);
    write(out.file("kicks.json"), "new");
    EXPECT_EQ(read(target / "kicks.json"), "old");
    throw std::runtime_error("the run fails before commit");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read(target / "kicks.json"), "old");
  for (const auto& e : fs::directory_iterator(target.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("." + target.filename().string() + ".partial-"), std::string::npos)
        << "staging folder left behind: " << e.path();
  fs::remove_all(target);
}

TEST(AtomicOutputDir, AStagedSubFolderReplacesThePreviousOne) {
  const fs::path target = fresh_dir("sub");
  fs::create_directories(target / "report");
  write(target / kt::io::kOutputMarker, "");
  write(target / "report" / "stale.svg", "stale");
  write(target / "attitude.csv", "of an earlier run");
  {
    kt::io::AtomicOutputDir out(target);
    write(out.file("kicks.json"), "k");
    fs::create_directory(out.staging() / "report");
    write(out.staging() / "report" / "report.html", "fresh");
    out.commit();
  }
  EXPECT_EQ(read(target / "kicks.json"), "k");
  EXPECT_EQ(read(target / "report" / "report.html"), "fresh");
  EXPECT_FALSE(fs::exists(target / "report" / "stale.svg"));
  EXPECT_FALSE(fs::exists(target / "attitude.csv"));
  EXPECT_TRUE(fs::exists(target / kt::io::kOutputMarker));
  fs::remove_all(target);
}

TEST(AtomicOutputDir, AFolderKicktrackDidNotWriteIsNeverReplaced) {
  const fs::path target = fresh_dir("foreign");
  fs::create_directories(target);
  write(target / "notes.txt", "mine");
  EXPECT_THROW(kt::io::AtomicOutputDir out(target), kt::OutputError);
  EXPECT_EQ(read(target / "notes.txt"), "mine");
  fs::remove_all(target);
  fs::create_directories(target);  // an empty folder is fine
  {
    kt::io::AtomicOutputDir out(target);
    write(out.file("kicks.json"), "k");
    out.commit();
  }
  EXPECT_EQ(read(target / "kicks.json"), "k");
  fs::remove_all(target);
}

TEST(AtomicOutputDir, TheSignalCleanupRemovesTheStagingFolder) {
  const fs::path target = fresh_dir("signal");
  kt::io::AtomicOutputDir out(target);
  fs::create_directories(out.staging() / "report" / "deeper");
  write(out.file("kicks.json"), "k");
  write(out.staging() / "report" / "deeper" / "a.svg", "svg");
  const fs::path staging = out.staging();
  ASSERT_TRUE(fs::exists(staging));
  kt::io::remove_staging_folders_now();
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(target));
}

}  // namespace
