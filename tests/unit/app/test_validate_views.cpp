// validate refuses side and front exports given the wrong way round: the side view
// looks across the kick, so the video's kick runs along its forward axis; swapped,
// it runs about 90 degrees across it (simulate --video, analyze, validate, through the CLI).
#include <gtest/gtest.h>

#include <string>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;

namespace {

TEST(ValidateViews, SwappedSideAndFrontViewsAreRefused) {
  const fs::path dir = fresh_dir("validate-views");
  ASSERT_EQ(run_cli("simulate --seed 105 --video --quiet --out " + dir.string()).status, 0);
  const fs::path kick = dir / "kick-105";
  ASSERT_EQ(run_cli("analyze " + (kick / "recording.hex.txt").string() + " -q --out " + (dir / "a").string()).status,
            0);
  const std::string side = (kick / "side.txt").string(), front = (kick / "front.txt").string();
  const auto right = run_cli("validate --imu " + (dir / "a").string() + " --side " + side + " --front " + front +
                             " --out " + (dir / "v").string());
  EXPECT_EQ(right.status, 0) << right.out;
  const auto swapped = run_cli("validate --imu " + (dir / "a").string() + " --side " + front + " --front " + side +
                               " --out " + (dir / "w").string());
  EXPECT_EQ(swapped.status, 1) << swapped.out;
  EXPECT_NE(swapped.out.find("look swapped"), std::string::npos) << swapped.out;
  EXPECT_FALSE(fs::exists(dir / "w"));
}

}  // namespace
