#pragma once
// Synthetic recordings of any length for the speed benchmarks.
//
// One simulated training session (`kicktrack simulate --scenario session`:
// 3-5 kicks with walking steps and still plant phases, ICM-20649 errors,
// time-stamp jitter, dropped samples) is tiled end to end until the wanted
// length is reached. The simulator keeps one rest pose and one set of sensor
// errors per seed, so the copies join at rest without a jump in attitude or
// bias; only the (unobservable) position restarts. The content is therefore a
// realistic mix of stillness, steps and kicks at every length, which is what
// the methods' cost depends on.
#include <cstdint>
#include <string>

#include "kicktrack/core/types.hpp"

namespace kt::bench {

/// A session recording at `rate_hz`, tiled to at least `duration_s` (then cut to it).
ImuRecording tiled_session(double rate_hz, double duration_s, std::uint64_t seed = 1);

/// x-io CSV as x-io's own software writes it (the real files in data/real/xio-*):
/// the sensor values with 7 significant digits (as "%.7g": what a float32 sample
/// carries), the time in s with 6 decimals (x-io's time stamps count microseconds).
/// About 70 bytes per sample (the real long_walk.csv: 72), 250 MB for 1 h at 1 kHz.
/// (io::write_xio_csv writes 9 significant digits for exact round trips: 83 bytes.)
std::string xio_csv_text(const ImuRecording& rec);
void write_xio_csv_file(const ImuRecording& rec, const std::string& path);

/// The recording as the text of each input format (in memory); x-io CSV as xio_csv_text.
std::string as_xio_csv(const ImuRecording& rec);
std::string as_icm20649_hex(const ImuRecording& rec);
/// Generic CSV: "t,ax,ay,az,gx,gy,gz" in s, m/s^2, rad/s, with a header line, 9 significant digits.
std::string as_generic_csv(const ImuRecording& rec);

}  // namespace kt::bench
