// ByteSource::pending (byte_source.hpp): what a pipe holds unread counts, the
// rest of a regular file on standard input does not.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "kicktrack/stream/byte_source.hpp"

namespace kt::stream {
namespace {

/// Standard input replaced by `fd` for the scope's life.
struct StdinFrom {
  int saved = ::dup(STDIN_FILENO);
  explicit StdinFrom(int fd) { ::dup2(fd, STDIN_FILENO); }
  ~StdinFrom() {
    ::dup2(saved, STDIN_FILENO);
    ::close(saved);
  }
};

TEST(ByteSource, PendingCountsTheBytesAPipeHoldsUnread) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  const StdinFrom in(p[0]);
  ByteSource src("-", {});
  EXPECT_EQ(src.pending(), 0u);
  const std::string line = "0.01,1,2,3,4,5,6\n";
  ASSERT_EQ(::write(p[1], line.data(), line.size()), static_cast<ssize_t>(line.size()));
  EXPECT_EQ(src.pending(), line.size());
  std::string buffer;
  ASSERT_EQ(src.read(buffer, 1.0), ByteSource::Status::Data);
  EXPECT_EQ(buffer, line);
  EXPECT_EQ(src.pending(), 0u);
  ::close(p[0]);
  ::close(p[1]);
}

TEST(ByteSource, TheRestOfAFileOnStandardInputIsNotPending) {
  char name[] = "/tmp/kicktrack-byte-source-XXXXXX";
  const int fd = ::mkstemp(name);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "abc\n", 4), 4);
  ::lseek(fd, 0, SEEK_SET);
  {
    const StdinFrom in(fd);
    ByteSource src("-", {});
    EXPECT_EQ(src.pending(), 0u);
  }
  ::close(fd);
  ::unlink(name);
}

}  // namespace
}  // namespace kt::stream
