// The corpus of broken and awkward recordings (tests/data/bad/): each case of
// cases.tsv is run through the CLI; its exit status and a text of its message
// are asserted, and a failed run must leave no output behind.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.hpp"

namespace fs = std::filesystem;
using kt::test::fresh_dir;
using kt::test::run_cli;

namespace {

const std::string kDir = std::string(KICKTRACK_SOURCE_DIR) + "/tests/data/bad";
const std::string kExample = std::string(KICKTRACK_SOURCE_DIR) + "/examples/gentle-kick/recording.hex.txt";

struct Case {
  std::string name, args, expected_text;
  int status = 0;
};

std::vector<Case> read_cases() {
  std::ifstream in(kDir + "/cases.tsv");
  std::vector<Case> cases;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    Case c;
    std::string status;
    std::getline(f, c.name, '\t');
    std::getline(f, c.args, '\t');
    std::getline(f, status, '\t');
    std::getline(f, c.expected_text);
    c.status = std::stoi(status);
    cases.push_back(c);
  }
  return cases;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
}

TEST(BadCorpus, EveryCaseGivesItsExitStatusAndMessage) {
  const std::vector<Case> cases = read_cases();
  ASSERT_GE(cases.size(), 40u);
  const fs::path root = fresh_dir("bad-corpus");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path out = root / c.name;
    std::string args = c.args;
    replace_all(args, "{dir}", kDir);
    replace_all(args, "{out}", out.string());
    replace_all(args, "{example}", kExample);
    const auto r = kt::test::run_shell("timeout 60 " + std::string(KICKTRACK_CLI) + " " + args);
    EXPECT_EQ(r.status, c.status) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expected_text), std::string::npos) << "expected '" << c.expected_text << "' in:\n" << r.out;
    EXPECT_LT(r.out.size(), 3000u) << "a message should be short:\n" << r.out.substr(0, 2000);
    if (c.status != 0) {
      EXPECT_FALSE(fs::exists(out)) << "a failed run wrote " << out;
    }
  }
  // no staging folder or other leftover of a failed run beside the outputs
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string n = e.path().filename().string();
    EXPECT_EQ(n.find(".partial-"), std::string::npos) << n;
  }
}

}  // namespace
