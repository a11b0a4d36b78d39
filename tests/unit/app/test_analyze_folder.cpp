// `kicktrack analyze FOLDER --out DIR`: a folder expands to the recordings in it
// (sorted, *.csv/*.txt/...), each analysed into DIR/<name>/, in parallel.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;
using kt::test::slurp;

const fs::path kExample = fs::path(KICKTRACK_SOURCE_DIR) / "examples/gentle-kick/recording.hex.txt";

TEST(CliAnalyzeFolder, EachRecordingInTheFolderGetsItsOwnOutputFolder) {
  const fs::path root = fresh_dir("folder");
  const fs::path in = root / "in";
  fs::create_directories(in);
  fs::copy_file(kExample, in / "b-player.txt");
  fs::copy_file(kExample, in / "a-player.hex");
  std::ofstream(in / "README.md") << "not a recording\n";
  std::ofstream(in / ".hidden.csv") << "not a recording either\n";
  const fs::path out = root / "out";
  const auto r = run_cli("analyze " + in.string() + " --out " + out.string() + " --method paper -j 2");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name : {"a-player", "b-player"}) {
    const fs::path kicks = out / name / "kicks.json";
    ASSERT_TRUE(fs::exists(kicks)) << kicks;
    const auto j = nlohmann::json::parse(slurp(kicks));
    EXPECT_EQ(j["method"], "paper");
    EXPECT_GT(j["samples"].get<int>(), 0);
    EXPECT_TRUE(fs::exists(out / name / "trajectory.csv"));
  }
  EXPECT_FALSE(fs::exists(out / "README"));
  EXPECT_FALSE(fs::exists(out / ".hidden"));
  // the summaries come in sorted order
  EXPECT_LT(r.out.find("a-player"), r.out.find("b-player")) << r.out;
  fs::remove_all(root);
}

TEST(CliAnalyzeFolder, AFolderOfOneRecordingStillWritesDirSlashName) {
  const fs::path root = fresh_dir("folder-one");
  fs::create_directories(root / "in");
  fs::copy_file(kExample, root / "in" / "only.txt");
  const auto r = run_cli("analyze " + (root / "in").string() + " --out " + (root / "out").string() + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(root / "out" / "only" / "kicks.json"));
  fs::remove_all(root);
}

TEST(CliAnalyzeFolder, AFolderWithoutRecordingsIsAnError) {
  const fs::path root = fresh_dir("folder-empty");
  fs::create_directories(root / "in");
  std::ofstream(root / "in" / "notes.md") << "nothing\n";
  const auto r = run_cli("analyze " + (root / "in").string() + " --out " + (root / "out").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("folder without recordings"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(root / "out"));
  fs::remove_all(root);
}

}  // namespace
