#pragma once
// Helpers for the io tests: temporary files and checks of InputError locations.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "kicktrack/core/error.hpp"

namespace kt::io::test {

/// A file in a fresh temporary folder, removed with the folder at scope exit.
/// The folder is named by the process id and a counter: ctest runs every test
/// in its own process, two at a time, so a name that two processes can share
/// (gtest's random seed, from the clock, was one) lets one remove the other's file.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content) {
    dir_ = std::filesystem::temp_directory_path() /
           ("kicktrack-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / name).string();
    std::ofstream(path_, std::ios::binary) << content;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }
  std::string dir() const { return dir_.string(); }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path dir_;
  std::string path_;
};

/// Runs f, which must throw kt::InputError whose message names `file` and,
/// when line > 0, that 1-based line ("file:line: ..."), and contains `expect_text`.
inline void expect_input_error(const std::function<void()>& f, const std::string& file, std::size_t line,
                               const std::string& expect_text) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown; expected one containing '" << expect_text << "'";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file), std::string::npos) << msg;
    EXPECT_EQ(e.where().file, file) << msg;
    if (line > 0) {
      ASSERT_TRUE(e.where().line.has_value()) << msg;
      EXPECT_EQ(*e.where().line, line) << msg;
      EXPECT_NE(msg.find(file + ":" + std::to_string(line) + ":"), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(expect_text), std::string::npos)
        << "message: " << msg << "\nexpected to contain: " << expect_text;
  }
}

}  // namespace kt::io::test
