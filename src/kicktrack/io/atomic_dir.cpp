#include "kicktrack/io/atomic_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "kicktrack/core/error.hpp"

namespace kt::io {

namespace fs = std::filesystem;

namespace {

// ---- the registry a signal handler reads: fixed slots, no allocation ----
constexpr int kSlots = 256;
constexpr std::size_t kPathMax = 4096;
std::array<std::atomic<bool>, kSlots> g_used{};
std::array<std::array<char, kPathMax>, kSlots> g_paths{};
std::atomic<unsigned> g_counter{0};

int register_staging(const fs::path& p) {
  const std::string s = p.string();
  if (s.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_used[i].load() || !g_used[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_paths[i].data(), s.c_str(), s.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    return i;
  }
  return -1;  // more than kSlots at once: this one is only removed by the next run
}

void unregister_staging(int slot) {
  if (slot >= 0) g_used[slot].store(false);
}

/// Removes the tree at `dirfd`/`name` with openat/getdents64/unlinkat (async-signal-safe).
void remove_tree_at(int dirfd, const char* name, int depth) noexcept {
  if (::unlinkat(dirfd, name, 0) == 0 || errno == ENOENT) return;
  const int fd = ::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  // up to three passes: entries removed while the folder is being read may hide others from one pass
  for (int pass = 0; pass < 3 && depth < 16; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    alignas(8) char buf[4096];
    for (long n; (n = ::syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
      for (long off = 0; off < n;) {
        // struct linux_dirent64: u64 ino, s64 off, u16 reclen, u8 type, char name[]
        unsigned short reclen;
        std::memcpy(&reclen, buf + off + 16, sizeof reclen);
        const char* entry = buf + off + 19;
        if (std::strcmp(entry, ".") != 0 && std::strcmp(entry, "..") != 0) remove_tree_at(fd, entry, depth + 1);
        off += reclen;
      }
    }
    if (::unlinkat(dirfd, name, AT_REMOVEDIR) == 0) break;
  }
  ::close(fd);
}

/// Staging and lock names use at most this many characters of the target's
/// name (a 250-character name stays within the 255 allowed with the suffixes).
std::string short_name(const std::string& name) {
  if (name.size() <= 180) return name;
  char hash[20];
  std::snprintf(hash, sizeof hash, "~%016zx", std::hash<std::string>{}(name));
  return name.substr(0, 160) + hash;
}

bool pid_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

/// Removes `.NAME.partial-PID-N` and `.NAME.old-PID-N` folders whose PID is dead.
void remove_stale(const fs::path& parent, const std::string& base) {
  std::error_code ec;
  for (const std::string kind : {".partial-", ".old-"}) {
    const std::string prefix = "." + base + kind;
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string n = it->path().filename().string();
      if (n.rfind(prefix, 0) != 0) continue;
      const long pid = std::strtol(n.c_str() + prefix.size(), nullptr, 10);
      if (pid == ::getpid() || pid_alive(pid)) continue;
      std::error_code rm;
      fs::remove_all(it->path(), rm);
    }
  }
}

/// True when `dir` is missing, empty, or a kicktrack output (holds the marker).
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  if (fs::exists(dir / kOutputMarker, ec)) return true;
  return fs::is_empty(dir, ec) && !ec;
}

std::string errno_text() { return std::strerror(errno); }

/// Opens and flocks `lock` (waiting for its holder). The holder removes the file
/// before it releases the lock, so a lock taken on a file that is no longer at
/// `lock` is taken again on the new one.
int take_lock(const fs::path& lock) {
  for (;;) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw OutputError(lock.string(), "cannot create the lock file (" + errno_text() + ")");
    int rc;
    while ((rc = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {
    }
    if (rc != 0) {
      const std::string why = errno_text();
      ::close(fd);
      throw OutputError(lock.string(), "cannot lock the output (" + why + ")");
    }
    struct stat held {
    }, now{};
    if (::fstat(fd, &held) == 0 && ::stat(lock.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev)
      return fd;
    ::close(fd);  // removed by the previous holder meanwhile
  }
}

}  // namespace

void remove_staging_folders_now() noexcept {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load()) remove_tree_at(AT_FDCWD, g_paths[i].data(), 0);
}

AtomicOutputDir::AtomicOutputDir(fs::path target) {
  if (target.empty()) throw OutputError({}, "no output folder given");
  fs::path abs = fs::absolute(target).lexically_normal();
  if (!abs.has_filename()) abs = abs.parent_path();  // "out/" is "out"
  const std::string shown = target.string();
  if (abs == abs.root_path()) throw OutputError(shown, "the root folder cannot be an output folder");
  std::error_code ec;
  if (fs::exists(abs, ec) && !fs::is_directory(abs, ec)) throw OutputError(shown, "exists and is not a folder");
  const fs::path parent = abs.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw OutputError(parent.string(), "cannot create the folder (" + ec.message() + ")");
  const std::string base = short_name(abs.filename().string());

  lock_ = parent / ("." + base + ".lock");
  lock_fd_ = take_lock(lock_);
  try {
    if (!replaceable(abs))
      throw OutputError(shown, std::string("exists and is not an output of kicktrack (no ") + kOutputMarker +
                                   " in it); give a new or empty folder");
    remove_stale(parent, base);
    staging_ = parent / ("." + base + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter++));
    fs::create_directory(staging_, ec);
    if (ec) throw OutputError(staging_.string(), "cannot create the staging folder (" + ec.message() + ")");
    slot_ = register_staging(staging_);
    const int m = ::open((staging_ / kOutputMarker).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m < 0 || ::close(m) != 0)
      throw OutputError(staging_.string(), "cannot write in the staging folder (" + errno_text() + ")");
  } catch (...) {
    if (!staging_.empty()) fs::remove_all(staging_, ec);
    unregister_staging(slot_);
    ::unlink(lock_.c_str());
    ::close(lock_fd_);
    throw;
  }
  target_ = abs;
}

AtomicOutputDir::~AtomicOutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);  // a failed run's partial files, or after commit() the old output
  unregister_staging(slot_);
  if (lock_fd_ >= 0) {
    ::unlink(lock_.c_str());  // while still held: take_lock() of a waiting run then locks a fresh file
    ::close(lock_fd_);        // releases the flock
  }
}

fs::path AtomicOutputDir::file(const std::string& name) const { return staging_ / name; }

void AtomicOutputDir::commit() {
  if (committed_) return;
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    if (errno != EEXIST && errno != ENOTEMPTY)
      throw OutputError(target_.string(), "cannot move the output into place (" + errno_text() + ")");
    // the target holds an earlier output: exchange the two folders in one step
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS)
        throw OutputError(target_.string(), "cannot replace the earlier output (" + errno_text() + ")");
      // a file system without RENAME_EXCHANGE: move the old aside, then the new in
      const fs::path old = staging_.parent_path() / (staging_.filename().string() + ".old");
      if (::rename(target_.c_str(), old.c_str()) != 0 || ::rename(staging_.c_str(), target_.c_str()) != 0)
        throw OutputError(target_.string(), "cannot replace the earlier output (" + errno_text() + ")");
      std::error_code ec;
      fs::remove_all(old, ec);
    }
  }
  committed_ = true;  // staging_ now names the old output (or nothing); the destructor removes it
}

}  // namespace kt::io
