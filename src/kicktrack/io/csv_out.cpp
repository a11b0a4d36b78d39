#include "kicktrack/io/csv_out.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "kicktrack/core/error.hpp"

namespace kt::io {

namespace detail {

char* format_fixed_fmt(char* out, double v, int decimals) { return fmt::format_to(out, "{:.{}f}", v, decimals); }

}  // namespace detail

char* format_fixed(char* out, double v, int decimals) {
  using detail::format_fixed_to;
  switch (decimals) {
    case 0:
      return format_fixed_to<0>(out, v);
    case 1:
      return format_fixed_to<1>(out, v);
    case 2:
      return format_fixed_to<2>(out, v);
    case 3:
      return format_fixed_to<3>(out, v);
    case 4:
      return format_fixed_to<4>(out, v);
    case 5:
      return format_fixed_to<5>(out, v);
    case 6:
      return format_fixed_to<6>(out, v);
    case 7:
      return format_fixed_to<7>(out, v);
    case 8:
      return format_fixed_to<8>(out, v);
    case 9:
      return format_fixed_to<9>(out, v);
    default:
      return detail::format_fixed_fmt(out, v, decimals);
  }
}

TextFile::TextFile(const std::filesystem::path& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
  if (!f_)
    throw OutputError(path.string(), std::string("cannot open the file for writing (") + std::strerror(errno) + ")");
}

TextFile::~TextFile() {
  if (f_) std::fclose(f_);
}

void TextFile::slow_row(const double* values, const int* decimals, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(values[i]))  // an invariant of every writer: the pipeline refuses non-finite results before
      throw std::logic_error(
          fmt::format("{}: a non-finite value ({}) in column {} of a row", path_.string(), values[i], i + 1));
  for (std::size_t i = 0; i < n; ++i)
    fmt::format_to(std::back_inserter(buf_), "{:.{}f}{}", values[i], decimals[i], i + 1 < n ? ',' : '\n');
  if (buf_.size() > kBlock) flush();
}

void TextFile::flush() {
  if (buf_.size() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    throw OutputError(path_.string(), std::string("write failed (") + std::strerror(errno) + ")");
  buf_.clear();
}

void TextFile::close() {
  flush();
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) throw OutputError(path_.string(), std::string("closing the file failed (") + std::strerror(errno) + ")");
}

}  // namespace kt::io
