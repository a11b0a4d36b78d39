#include "kicktrack/io/write_recording.hpp"

#include <fmt/format.h>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/hex_codec.hpp"

namespace kt::io {
namespace {

/// Buffered writer to a FILE*, flushing in large blocks.
class BlockWriter {
 public:
  explicit BlockWriter(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
    if (!f_) throw OutputError(path, std::string("cannot open the file for writing (") + std::strerror(errno) + ")");
    buf_.reserve(kBlock + 256);
  }
  ~BlockWriter() {
    if (f_) std::fclose(f_);
  }
  BlockWriter(const BlockWriter&) = delete;
  BlockWriter& operator=(const BlockWriter&) = delete;

  std::string& buffer() { return buf_; }
  void maybe_flush() {
    if (buf_.size() >= kBlock) flush();
  }
  void close() {
    flush();
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) throw OutputError(path_, std::string("closing the file failed (") + std::strerror(errno) + ")");
  }

 private:
  static constexpr std::size_t kBlock = 1 << 20;
  void flush() {
    if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
      throw OutputError(path_, std::string("write failed (") + std::strerror(errno) + ")");
    buf_.clear();
  }
  std::string path_;
  std::FILE* f_;
  std::string buf_;
};

void append_shortest(std::string& out, double v) {
  char tmp[32];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
  out.append(tmp, r.ptr);
}

void append_general(std::string& out, double v, int digits) {
  char tmp[40];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, digits);
  out.append(tmp, r.ptr);
}

/// No output holds NaN or inf: a non-finite sample is a broken invariant of the caller.
void check_finite(const ImuRecording& rec, const std::string& path) {
  for (std::size_t i = 0; i < rec.t_s.size(); ++i)
    if (!std::isfinite(rec.t_s[i]) || !rec.accel_mps2[i].allFinite() || !rec.gyro_radps[i].allFinite())
      throw std::logic_error(fmt::format("{}: sample {} is not finite", path, i));
}

void check_sizes(const ImuRecording& rec, const std::string& path) {
  if (rec.accel_mps2.size() != rec.t_s.size() || rec.gyro_radps.size() != rec.t_s.size())
    throw InputError({path, {}, {}},
                     fmt::format("recording '{}' has {} times, {} accel and {} gyro samples; equal "
                                 "lengths expected",
                                 rec.source, rec.t_s.size(), rec.accel_mps2.size(), rec.gyro_radps.size()));
  check_finite(rec, path);
}

}  // namespace

void write_xio_csv(const ImuRecording& rec, const std::string& path) {
  check_sizes(rec, path);
  BlockWriter w(path);
  std::string& out = w.buffer();
  out +=
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
      "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n";
  for (std::size_t i = 0; i < rec.t_s.size(); ++i) {
    append_shortest(out, rec.t_s[i]);
    for (int k = 0; k < 3; ++k) {
      out += ',';
      append_general(out, rec.gyro_radps[i][k] * kRadToDeg, 9);
    }
    for (int k = 0; k < 3; ++k) {
      out += ',';
      append_general(out, rec.accel_mps2[i][k] / kStandardGravity_mps2, 9);
    }
    out += '\n';
    w.maybe_flush();
  }
  w.close();
}

void write_icm20649_hex(const ImuRecording& rec, const std::string& path, int accel_range_g, int gyro_range_dps) {
  const auto accel_lsb = accel_lsb_per_g(accel_range_g);
  const auto gyro_lsb = gyro_lsb_per_dps(gyro_range_dps);
  if (!accel_lsb)
    throw InputError({},
                     fmt::format("accelerometer range {} g: the ICM-20649 ranges are 4, 8, 16 or 30 g", accel_range_g));
  if (!gyro_lsb)
    throw InputError(
        {}, fmt::format("gyro range {} deg/s: the ICM-20649 ranges are 500, 1000, 2000 or 4000 deg/s", gyro_range_dps));
  check_sizes(rec, path);
  const double accel_si_per_lsb = kStandardGravity_mps2 / *accel_lsb;
  const double gyro_si_per_lsb = kDegToRad / *gyro_lsb;
  BlockWriter w(path);
  std::string& out = w.buffer();
  char word[5] = "    ";
  for (std::size_t i = 0; i < rec.t_s.size(); ++i) {
    char tmp[48];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, rec.t_s[i], std::chars_format::fixed, 9);
    out.append(tmp, r.ptr);
    for (int k = 0; k < 3; ++k) {
      encode_hex_word(to_raw_clamped(rec.accel_mps2[i][k], accel_si_per_lsb), word + 1);
      out.append(word, 5);
    }
    for (int k = 0; k < 3; ++k) {
      encode_hex_word(to_raw_clamped(rec.gyro_radps[i][k], gyro_si_per_lsb), word + 1);
      out.append(word, 5);
    }
    out += '\n';
    w.maybe_flush();
  }
  w.close();
}

}  // namespace kt::io
