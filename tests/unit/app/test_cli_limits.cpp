// The CLI at the limits of the machine: a 10-hour recording (generated here, not
// stored) when memory runs out in a batch with -j, and an input file that shrinks
// while it is read. Both must end in an exit status and a message, never a signal.
#include <gtest/gtest.h>

#include <string>

#include "support/run_cli.hpp"
#include "support/sanitizers.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_shell;

namespace {

const std::string kCli = KICKTRACK_CLI;
const std::string kHex = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";

/// A shell command printing an x-io CSV of `seconds` at 100 Hz of a sensor at rest.
std::string xio_at_rest(long seconds) {
  return "{ echo 'Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
         "Accelerometer Y (g),Accelerometer Z (g)'; awk 'BEGIN { for (i = 0; i < " +
         std::to_string(seconds * 100) + "; i++) printf \"%.2f,0.1,-0.2,0.1,0.01,-0.02,1.0\\n\", i / 100 }'; }";
}

TEST(CliLimits, TenHoursWithTooLittleMemoryIsAnOutOfMemoryErrorInABatch) {
  if (kt::test::kAddressSanitizer) GTEST_SKIP() << "ASan's shadow memory does not fit in a limited address space";
  const fs::path root = fresh_dir("limits-memory");
  // 3.6 M samples (about 240 MB of text) on standard input beside the example, two workers,
  // in a child limited to 600 MB of address space (RLIMIT_AS): the 10-hour input cannot be
  // held, the example can.
  const auto r = run_shell(xio_at_rest(10 * 3600) + " | (ulimit -v 600000; exec " + kCli + " analyze - " + kHex +
                           " -j 2 -q --out " + (root / "o").string() + ")");
  EXPECT_EQ(r.status, 3) << r.out.substr(0, 2000);  // -1: killed by a signal (SIGABRT from an uncaught bad_alloc)
  EXPECT_NE(r.out.find("out of memory"), std::string::npos) << r.out.substr(0, 2000);
  EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out.substr(0, 2000);
  EXPECT_TRUE(fs::exists(root / "o" / "recording.hex" / "kicks.json")) << r.out.substr(0, 2000);  // the good input
}

TEST(CliLimits, AnInputThatShrinksWhileReadEndsInAStatusNotASignal) {
  const fs::path root = fresh_dir("limits-shrink");
  const fs::path rec = root / "long.xio.csv";
  ASSERT_EQ(run_shell(xio_at_rest(3600) + " > " + rec.string()).status, 0);
  // The file is cut to 1 MB while analyze reads it (the cut may come before, during or after
  // the read): whichever, the result is a recording read whole, or read short and refused
  // (its last line cut), never a SIGBUS of a mapped file.
  for (const char* delay : {"0", "0.02", "0.1"}) {
    const auto r =
        run_shell("cp " + rec.string() + " " + (root / "cut.xio.csv").string() + " && (" + kCli + " analyze " +
                  (root / "cut.xio.csv").string() + " -q --out " + (root / "o").string() + " & p=$!; sleep " + delay +
                  "; truncate -s 1M " + (root / "cut.xio.csv").string() + "; wait $p)");
    EXPECT_TRUE(r.status == 0 || r.status == 1) << "delay " << delay << ": status " << r.status << "\n" << r.out;
    if (r.status == 1) {
      EXPECT_NE(r.out.find("cut.xio.csv"), std::string::npos) << r.out;
    }
    fs::remove_all(root / "o");
  }
}

}  // namespace
