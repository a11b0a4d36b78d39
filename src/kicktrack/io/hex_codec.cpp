#include "kicktrack/io/hex_codec.hpp"

#include <algorithm>
#include <cmath>

namespace kt::io {

std::optional<double> accel_lsb_per_g(int range_g) {
  switch (range_g) {
    case 4:
      return 8192.0;
    case 8:
      return 4096.0;
    case 16:
      return 2048.0;
    case 30:
      return 1024.0;
    default:
      return std::nullopt;
  }
}

std::optional<double> gyro_lsb_per_dps(int range_dps) {
  switch (range_dps) {
    case 500:
      return 65.5;
    case 1000:
      return 32.8;
    case 2000:
      return 16.4;
    case 4000:
      return 8.2;
    default:
      return std::nullopt;
  }
}

std::int16_t to_raw_clamped(double value_si, double si_per_lsb) {
  const double raw = std::round(value_si / si_per_lsb);
  if (!(raw > -32768.0)) return -32768;  // also NaN -> -32768 (never produced by a valid recording)
  if (raw > 32767.0) return 32767;
  return static_cast<std::int16_t>(raw);
}

}  // namespace kt::io
