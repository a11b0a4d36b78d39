#include "kicktrack/io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>

#include "kicktrack/core/error.hpp"

namespace kt::io {
namespace {

/// Closes a file descriptor on scope exit (not standard input).
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd > 2) ::close(fd);
  }
};

std::string errno_text(int err) { return std::strerror(err); }

/// Reads to the end into `out`, whose size on entry is the first guess of the length.
void read_all(int fd, const std::string& path, std::string& out) {
  std::size_t used = 0;
  for (;;) {
    if (used == out.size()) out.resize(std::max<std::size_t>(out.size() * 2, 1u << 16));
    const ssize_t n = ::read(fd, out.data() + used, out.size() - used);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {  // a pipe without data yet: wait for it (the writer is there)
        const int flags = ::fcntl(fd, F_GETFL);
        ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
        continue;
      }
      throw InputError({path, {}, {}}, "reading failed (" + errno_text(errno) + ")");
    }
    used += static_cast<std::size_t>(n);
  }
  out.resize(used);
}

}  // namespace

std::string read_input_file(const std::string& path) {
  const bool is_stdin = path == kStdinName;
  const int fd = is_stdin ? 0 : ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    throw InputError({path, {}, {}},
                     "cannot open the file (" + errno_text(errno) + "); an existing, readable file expected");
  const FdCloser closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError({path, {}, {}}, "cannot inspect the file (" + errno_text(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError({path, {}, {}}, "is a directory; a file expected");
  std::string text;
  if (S_ISREG(st.st_mode)) {
    // a regular file never blocks: read it blocking, sized by fstat (it may grow or shrink meanwhile)
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    text.resize(static_cast<std::size_t>(st.st_size) + 1);
  }
  read_all(fd, path, text);
  return text;
}

bool is_readable_input(const std::string& path) {
  if (path == kStdinName) return true;
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode);
}

}  // namespace kt::io
