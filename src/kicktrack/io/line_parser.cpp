#include "kicktrack/io/line_parser.hpp"

#include <fmt/format.h>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/read_internal.hpp"
#include "kicktrack/io/recording_checks.hpp"

namespace kt::io {

struct LineParser::Impl {
  std::string source;
  Format format = Format::Csv;
  detail::TableLayout table;
  detail::HexRowFormat hex;
  bool has_time = false;
  std::optional<double> rate_hz;  ///< t = n / rate without a time column
  std::size_t samples = 0;
  double accel_si = 1.0, gyro_si = 1.0, high_g_si = 1.0;  ///< file unit -> SI

  bool parse_table(std::string_view line, std::size_t line_number, LineSample& out) const {
    detail::Cursor c{line.data(), line.data() + line.size(), line_number};
    double v[kSlotCount] = {};
    if (!detail::parse_table_row(c, table, v, source)) return false;
    out.t_s = v[kT] * table.seconds_per_time_unit;
    out.accel_mps2 = Vec3(v[kAx], v[kAy], v[kAz]) * accel_si;
    out.gyro_radps = Vec3(v[kGx], v[kGy], v[kGz]) * gyro_si;
    out.has_high_g = table.has_high_g;
    if (table.has_high_g) out.high_g_accel_mps2 = Vec3(v[kHax], v[kHay], v[kHaz]) * high_g_si;
    return true;
  }

  bool parse_hex(std::string_view line, std::size_t line_number, LineSample& out) const {
    if (detail::is_blank_or_comment(line)) return false;
    std::array<std::int16_t, 6> raw;
    detail::parse_hex_row(line.data(), line.data() + line.size(), false, hex, source, line_number, out.t_s, raw);
    out.accel_mps2 = Vec3(raw[0], raw[1], raw[2]) * accel_si;
    out.gyro_radps = Vec3(raw[3], raw[4], raw[5]) * gyro_si;
    out.has_high_g = false;
    return true;
  }
};

namespace {

std::string_view line_at(const detail::Cursor& c) {
  return {c.p, static_cast<std::size_t>(detail::line_end(c.p, c.end) - c.p)};
}

/// The head's data rows as a recording in the file's units (for unit inference).
ImuRecording head_samples(detail::Cursor c, const detail::TableLayout& layout, const std::string& source) {
  ImuRecording rec;
  rec.source = source;
  double v[kSlotCount] = {};
  while (detail::parse_table_row(c, layout, v, source)) {
    rec.t_s.push_back(v[kT] * layout.seconds_per_time_unit);
    rec.accel_mps2.emplace_back(v[kAx], v[kAy], v[kAz]);
    rec.gyro_radps.emplace_back(v[kGx], v[kGy], v[kGz]);
    ++c.line;
  }
  return rec;
}

double si_per(AccelUnit u) { return u == AccelUnit::G ? kStandardGravity_mps2 : 1.0; }
double si_per(GyroUnit u) { return u == GyroUnit::Dps ? kDegToRad : 1.0; }

}  // namespace

LineParser::LineParser(std::string_view raw_head, const std::string& source, const ReadSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  settings.validate();
  std::string storage;
  const std::string_view head = detail::normalize_line_ends(raw_head, storage);
  Impl& m = *impl_;
  m.source = source;
  m.format = settings.format == Format::Auto ? detect_format(head, source) : settings.format;
  detail::Cursor c{head.data(), head.data() + head.size(), 1};
  ImuRecording meta;  // full scales and unit warnings, as the readers set them
  if (m.format == Format::Icm20649Hex) {
    detail::skip_to_content(c);
    m.hex = detail::hex_row_format(line_at(c), source, c.line, settings);
    m.has_time = m.hex.has_time;
    m.rate_hz = settings.rate_hz.value_or(detail::kDefaultHexRate_hz);
    m.accel_si = kStandardGravity_mps2 / *accel_lsb_per_g(hex_accel_range_g(settings));
    m.gyro_si = kDegToRad / *gyro_lsb_per_dps(hex_gyro_range_dps(settings));
    meta.accel_full_scale_mps2 = 32767.0 * m.accel_si;
    meta.gyro_full_scale_radps = 32767.0 * m.gyro_si;
  } else {
    if (m.format == Format::XioCsv) {
      detail::skip_to_content(c);
      m.table = detail::xio_layout_from_header(line_at(c), source, c.line);
      c.p = detail::next_line(c.p, c.end);
      ++c.line;
      if (!detail::skip_to_content(c))
        detail::fail_at(source, c.line, "x-io header but no data rows; at least one sample expected");
      m.accel_si = kStandardGravity_mps2;
      m.gyro_si = kDegToRad;
    } else {
      std::vector<Warning> layout_warnings;
      m.table = detail::csv_layout(c, source, settings, layout_warnings);
      ImuRecording rec = head_samples(c, m.table, source);
      const AccelUnit accel =
          detail::resolve_accel_unit(rec, settings.accel_unit, "--accel-unit " + to_string(settings.accel_unit));
      const GyroUnit gyro = detail::resolve_gyro_unit(rec, settings.gyro_unit, accel);
      m.accel_si = si_per(accel);
      m.gyro_si = si_per(gyro);
      m.high_g_si = si_per(settings.high_g_unit == AccelUnit::Auto ? accel : settings.high_g_unit);
      meta.warnings = std::move(layout_warnings);
      meta.warnings.insert(meta.warnings.end(), rec.warnings.begin(), rec.warnings.end());
    }
    m.has_time = m.table.has_time;
    m.rate_hz = settings.rate_hz;
    detail::set_full_scales(meta, settings);
  }
  first_data_line_ = c.line;
  format_.format = m.format;
  format_.accel_full_scale_mps2 = meta.accel_full_scale_mps2;
  format_.gyro_full_scale_radps = meta.gyro_full_scale_radps;
  if (settings.high_g_range_g) format_.high_g_full_scale_mps2 = *settings.high_g_range_g * kStandardGravity_mps2;
  format_.sample_timing = settings.sample_timing.value_or(default_sample_timing(m.format));
  format_.sensor_delay_s = settings.sensor_delay_s.value_or(0.0);
  format_.warnings = std::move(meta.warnings);
}

LineParser::~LineParser() = default;
LineParser::LineParser(LineParser&&) noexcept = default;
LineParser& LineParser::operator=(LineParser&&) noexcept = default;

bool LineParser::parse(std::string_view line, std::size_t line_number, LineSample& out) {
  Impl& m = *impl_;
  const bool ok =
      m.format == Format::Icm20649Hex ? m.parse_hex(line, line_number, out) : m.parse_table(line, line_number, out);
  if (!ok) return false;
  constexpr double kMaxAccel_mps2 = detail::kMaxPlausibleAccel_g * kStandardGravity_mps2;
  constexpr double kMaxGyro_radps = detail::kMaxPlausibleGyro_dps * kDegToRad;
  if (!(out.accel_mps2.norm() <= kMaxAccel_mps2) || !(out.gyro_radps.norm() <= kMaxGyro_radps))
    detail::fail_at(m.source, line_number,
                    fmt::format("|accel| {:.4g} m/s^2 or |gyro| {:.4g} rad/s beyond any MEMS sensor (up to {:g} g, "
                                "{:g} deg/s); a sample in the stream's units expected",
                                out.accel_mps2.norm(), out.gyro_radps.norm(), detail::kMaxPlausibleAccel_g,
                                detail::kMaxPlausibleGyro_dps));
  if (!m.has_time) out.t_s = static_cast<double>(m.samples) / *m.rate_hz;
  ++m.samples;
  return true;
}

}  // namespace kt::io
