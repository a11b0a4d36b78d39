// Applying a calibration to a recording, and the checks that it fits the
// recording (calibration.hpp: apply_calibration, check_compatible,
// load_compatible_calibration, the range setting of a recording).
#include <fmt/format.h>

#include <cmath>

#include "kicktrack/calib/calibration.hpp"
#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/sensor/saturation.hpp"

namespace kt::calib {

std::optional<int> accel_range_g_of(const ImuRecording& rec) {
  if (!rec.accel_full_scale_mps2) return std::nullopt;
  for (int r : {4, 8, 16, 30}) {
    const double fs = 32767.0 / *io::accel_lsb_per_g(r) * kStandardGravity_mps2;
    if (std::abs(*rec.accel_full_scale_mps2 - fs) < 1e-3 * fs) return r;
  }
  return std::nullopt;
}

std::optional<int> gyro_range_dps_of(const ImuRecording& rec) {
  if (!rec.gyro_full_scale_radps) return std::nullopt;
  for (int r : {500, 1000, 2000, 4000}) {
    const double fs = 32767.0 / *io::gyro_lsb_per_dps(r) * kDegToRad;
    if (std::abs(*rec.gyro_full_scale_radps - fs) < 1e-3 * fs) return r;
  }
  return std::nullopt;
}

ImuRecording apply_calibration(const ImuRecording& rec, const Calibration& cal) {
  ImuRecording out = rec;
  // The clip levels are exact only in the raw values: the mask goes along
  // (per raw axis; a calibrated axis is its raw axis plus <= a few % of the others).
  out.saturated_mask = detect_saturation(rec);
  const Mat3 M = cal.accel.matrix();
  for (std::size_t k = 0; k < rec.size(); ++k) {
    out.accel_mps2[k] = M * (rec.accel_mps2[k] - cal.accel.bias_mps2);
    out.gyro_radps[k] = cal.gyro_matrix * (rec.gyro_radps[k] - cal.gyro_bias_radps);
  }
  if (rec.accel_full_scale_mps2) {
    double fs = *rec.accel_full_scale_mps2;
    for (int i = 0; i < 3; ++i)
      fs = std::min(fs, std::abs(M(i, i)) * (*rec.accel_full_scale_mps2 - std::abs(cal.accel.bias_mps2(i))));
    out.accel_full_scale_mps2 = fs;
  }
  if (rec.gyro_full_scale_radps) {
    double fs = *rec.gyro_full_scale_radps;
    for (int i = 0; i < 3; ++i)
      fs = std::min(fs,
                    std::abs(cal.gyro_matrix(i, i)) * (*rec.gyro_full_scale_radps - std::abs(cal.gyro_bias_radps(i))));
    out.gyro_full_scale_radps = fs;
  }
  const std::optional<int> ra = accel_range_g_of(rec);
  if (cal.accel_range_g.has_value() != ra.has_value())
    out.warnings.push_back(Warning{
        "calibration_range_unknown",
        fmt::format("the calibration was made at accelerometer range {} and the recording is at {}: cannot check that "
                    "they match",
                    cal.accel_range_g ? fmt::format("±{} g", *cal.accel_range_g) : "unknown",
                    ra ? fmt::format("±{} g", *ra) : "unknown"),
        std::nullopt});
  return out;
}

void check_compatible(const Calibration& cal, const ImuRecording& rec, const io::ReadSettings& settings) {
  const bool hex = rec.format == "icm20649-hex";
  const std::optional<int> ra = hex ? std::optional<int>(io::hex_accel_range_g(settings)) : accel_range_g_of(rec);
  const std::optional<int> rg = hex ? std::optional<int>(io::hex_gyro_range_dps(settings)) : gyro_range_dps_of(rec);
  if (cal.accel_range_g && ra && *cal.accel_range_g != *ra)
    throw InputError({cal.source, {}, {}},
                     fmt::format("the calibration was made at accelerometer range ±{} g but {} is read at ±{} g; bias "
                                 "and scale differ between ranges: calibrate at ±{} g",
                                 *cal.accel_range_g, rec.source, *ra, *ra));
  if (cal.gyro_range_dps && rg && *cal.gyro_range_dps != *rg)
    throw InputError({cal.source, {}, {}},
                     fmt::format("the calibration was made at gyroscope range ±{} deg/s but {} is read at ±{} deg/s; "
                                 "calibrate at ±{} deg/s",
                                 *cal.gyro_range_dps, rec.source, *rg, *rg));
}

Calibration load_compatible_calibration(const std::string& path, const ImuRecording& rec,
                                        const io::ReadSettings& settings) {
  Calibration cal = load_calibration(path);
  try {
    check_compatible(cal, rec, settings);
  } catch (const InputError& e) {
    throw InputError({path, {}, {}}, e.detail());  // name the calibration file, not the recording it came from
  }
  return cal;
}

}  // namespace kt::calib
