// read_recording(): the file in one block (memory-mapped), then
// parse_recording(): validate the settings, pick the format, parse.
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/read_internal.hpp"

namespace kt::io {
namespace {

/// A read-only memory map of a whole regular file, unmapped on destruction.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
      throw InputError({path, {}, {}}, std::string("cannot open the file (") + std::strerror(errno) +
                                           "); an existing, readable IMU recording expected");
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      const bool dir = S_ISDIR(st.st_mode);
      ::close(fd);
      throw InputError({path, {}, {}}, dir ? "is a directory; a recording file expected"
                                           : "is not a regular file; a recording file expected");
    }
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ > 0) {
      // MAP_POPULATE: the page tables are filled in this one call (read-ahead included), not by
      // one page fault per 4 KB page (or 16) as the parser walks the file: about 5 % of a whole
      // run of `analyze --method paper` on a 250 MB file (docs/speed.md).
      void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p == MAP_FAILED) {
        const int err = errno;
        ::close(fd);
        throw InputError({path, {}, {}}, std::string("cannot map the file into memory (") + std::strerror(err) + ")");
      }
      data_ = static_cast<const char*>(p);
      ::madvise(p, size_, MADV_SEQUENTIAL);
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view text() const { return {data_ ? data_ : "", size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace

ImuRecording read_recording(const std::string& path, const ReadSettings& settings) {
  settings.validate();
  const MappedFile file(path);
  return parse_recording(file.text(), path, settings);
}

ImuRecording parse_recording(std::string_view text, const std::string& source, const ReadSettings& settings) {
  settings.validate();
  const Format format = settings.format == Format::Auto ? detect_format(text, source) : settings.format;
  ImuRecording rec;
  switch (format) {
    case Format::Icm20649Hex: rec = detail::parse_icm20649_hex(text, source, settings); break;
    case Format::XioCsv: rec = detail::parse_xio_csv(text, source, settings); break;
    case Format::Csv:
    case Format::Auto: rec = detail::parse_csv(text, source, settings); break;
  }
  rec.sample_timing = settings.sample_timing.value_or(default_sample_timing(format));
  rec.sensor_delay_s = settings.sensor_delay_s.value_or(0.0);
  if (!rec.high_g_accel_mps2.empty() && settings.high_g_range_g)
    rec.high_g_full_scale_mps2 = *settings.high_g_range_g * kStandardGravity_mps2;
  return rec;
}

}  // namespace kt::io
