#include "synthetic.hpp"

#include <unistd.h>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/write_recording.hpp"
#include "kicktrack/sim/simulate.hpp"

namespace kt::bench {
namespace {

std::string slurp_and_remove(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(p);
  return std::move(ss).str();
}

std::filesystem::path temp_path(const char* ext) {
  static int counter = 0;
  return std::filesystem::temp_directory_path() /
         ("kicktrack-speed-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ext);
}

void append(std::string& out, double v) {
  char tmp[40];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 9);
  out.append(tmp, r.ptr);
}

void append_g7(std::string& out, double v) {
  char tmp[40];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 7);
  out.append(tmp, r.ptr);
}

void append_fixed6(std::string& out, double v) {
  char tmp[48];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::fixed, 6);
  out.append(tmp, r.ptr);
}

/// One row of xio_csv_text.
void append_xio_row(std::string& out, const ImuRecording& rec, std::size_t i) {
  append_fixed6(out, rec.t_s[i]);
  for (int k = 0; k < 3; ++k) out += ',', append_g7(out, rec.gyro_radps[i][k] * kRadToDeg);
  for (int k = 0; k < 3; ++k) out += ',', append_g7(out, rec.accel_mps2[i][k] / kStandardGravity_mps2);
  out += '\n';
}

constexpr const char* kXioHeader =
    "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
    "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n";

}  // namespace

std::string xio_csv_text(const ImuRecording& rec) {
  std::string out = kXioHeader;
  out.reserve(rec.size() * 72 + out.size());
  for (std::size_t i = 0; i < rec.size(); ++i) append_xio_row(out, rec, i);
  return out;
}

void write_xio_csv_file(const ImuRecording& rec, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw InputError({path, {}, {}}, "cannot open for writing");
  std::string block = kXioHeader;
  bool ok = true;
  for (std::size_t i = 0; i <= rec.size() && ok; ++i) {
    if (i < rec.size()) append_xio_row(block, rec, i);
    if (block.size() >= (1u << 20) || i == rec.size()) {
      ok = std::fwrite(block.data(), 1, block.size(), f) == block.size();
      block.clear();
    }
  }
  if (std::fclose(f) != 0 || !ok) throw InputError({path, {}, {}}, "write failed (disk full?)");
}

ImuRecording tiled_session(double rate_hz, double duration_s, std::uint64_t seed) {
  sim::SimulationSettings s = sim::scenario_settings("session");
  s.sensor.rate_hz = rate_hz;
  s.validate();
  const ImuRecording one = sim::simulate(seed, s).recording;
  const std::size_t wanted = static_cast<std::size_t>(duration_s * rate_hz + 0.5);
  const double period_s = (one.t_s.back() - one.t_s.front()) + 1.0 / rate_hz;
  ImuRecording rec;
  rec.source = "tiled session";
  rec.format = one.format;
  rec.nominal_rate_hz = one.nominal_rate_hz;
  rec.accel_full_scale_mps2 = one.accel_full_scale_mps2;
  rec.gyro_full_scale_radps = one.gyro_full_scale_radps;
  rec.t_s.reserve(wanted);
  rec.accel_mps2.reserve(wanted);
  rec.gyro_radps.reserve(wanted);
  for (std::size_t copy = 0; rec.t_s.size() < wanted; ++copy) {
    const double offset_s = static_cast<double>(copy) * period_s;
    for (std::size_t i = 0; i < one.size() && rec.t_s.size() < wanted; ++i) {
      rec.t_s.push_back(one.t_s[i] + offset_s);
      rec.accel_mps2.push_back(one.accel_mps2[i]);
      rec.gyro_radps.push_back(one.gyro_radps[i]);
    }
  }
  return rec;
}

std::string as_xio_csv(const ImuRecording& rec) { return xio_csv_text(rec); }

std::string as_icm20649_hex(const ImuRecording& rec) {
  const auto p = temp_path(".txt");
  io::write_icm20649_hex(rec, p.string());
  return slurp_and_remove(p);
}

std::string as_generic_csv(const ImuRecording& rec) {
  std::string out = "t,ax,ay,az,gx,gy,gz\n";
  out.reserve(rec.size() * 80);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    append(out, rec.t_s[i]);
    for (int k = 0; k < 3; ++k) out += ',', append(out, rec.accel_mps2[i][k]);
    for (int k = 0; k < 3; ++k) out += ',', append(out, rec.gyro_radps[i][k]);
    out += '\n';
  }
  return out;
}

}  // namespace kt::bench
