// ICM-20649 raw hex, as Yu et al. 2022 log it: one sample per line, six
// 16-bit words ACCEL_X, ACCEL_Y, ACCEL_Z, GYRO_X, GYRO_Y, GYRO_Z of 4 hex
// digits each (separated by blanks or commas, or 24 digits in a row),
// optionally after a leading time column (decimal, in --time-unit, default s).
// Decoding and sensitivities: hex_codec.hpp.
#include <fmt/format.h>
#include <array>

#include "kicktrack/core/error.hpp"
#include "kicktrack/core/units.hpp"
#include "kicktrack/io/hex_codec.hpp"
#include "kicktrack/io/read_internal.hpp"
#include "kicktrack/io/recording_checks.hpp"

namespace kt::io::detail {
namespace {

constexpr std::size_t kMaxTokens = 8;

struct Token {
  const char* p;
  std::size_t n;
};

/// Splits [p, e) at blanks and commas; returns the token count (up to kMaxTokens + 1).
std::size_t tokenize(const char* p, const char* e, std::array<Token, kMaxTokens + 1>& out) {
  std::size_t n = 0;
  while (p < e) {
    while (p < e && (*p == ' ' || *p == '\t' || *p == ',')) ++p;
    if (p >= e) break;
    const char* s = p;
    while (p < e && *p != ' ' && *p != '\t' && *p != ',') ++p;
    if (n < out.size()) out[n] = {s, static_cast<std::size_t>(p - s)};
    ++n;
    if (n > kMaxTokens) break;
  }
  return n;
}

std::int16_t word_or_fail(const char* p, std::size_t word_index, const std::string& source, std::size_t line) {
  const auto w = decode_hex_word(p);
  if (!w)
    fail_at(source, line,
            fmt::format("hex word {} {} has a character that is not a hex digit; 4 digits 0-9/A-F expected",
                        word_index + 1, quote({p, 4})));
  return *w;
}

}  // namespace

HexRowFormat hex_row_format(std::string_view first_row, const std::string& source, std::size_t line,
                            const ReadSettings& settings) {
  std::array<Token, kMaxTokens + 1> tok;
  const std::size_t n0 = tokenize(first_row.data(), first_row.data() + first_row.size(), tok);
  HexRowFormat f;
  if (n0 == 6 || n0 == 7) {
    f.packed = false;
    f.has_time = n0 == 7;
  } else if (n0 == 1 || n0 == 2) {
    f.packed = true;
    f.has_time = n0 == 2;
  } else {
    fail_at(source, line,
            fmt::format("{} fields; ICM-20649 hex expects six 4-digit hex words (or 24 hex digits in a row), "
                        "optionally after a time column",
                        n0));
  }
  f.first_line = line;
  f.time_unit = settings.time_unit;
  return f;
}

void parse_hex_row(const char* p, const char* e, bool last_line, const HexRowFormat& f, const std::string& source,
                   std::size_t line, double& t_s, std::array<std::int16_t, 6>& raw) {
  std::array<Token, kMaxTokens + 1> tok;
  const std::size_t n_expected = (f.packed ? 1 : 6) + (f.has_time ? 1 : 0);
  const std::size_t n = tokenize(p, e, tok);
  if (n != n_expected)
    fail_at(source, line,
            fmt::format("{} fields but {} expected as on line {} ({}{}){}", n, n_expected, f.first_line,
                        f.has_time ? "time, " : "", f.packed ? "24 hex digits" : "six hex words",
                        last_line && n < n_expected ? "; the last line looks truncated" : ""));
  std::size_t k = 0;
  if (f.has_time) {
    const char* after = parse_number(tok[0].p, tok[0].p + tok[0].n, false, t_s);
    if (after != tok[0].p + tok[0].n || !std::isfinite(t_s))
      fail_at(source, line,
              fmt::format("time field {} is not a finite number; a time in {} expected before the hex words",
                          quote({tok[0].p, tok[0].n}), to_string(f.time_unit)));
    t_s *= seconds_per(f.time_unit);
    k = 1;
  }
  if (!f.packed) {
    for (std::size_t i = 0; i < 6; ++i) {
      const Token& w = tok[k + i];
      if (w.n != 4)
        fail_at(source, line,
                fmt::format("hex word {} {} has {} digit{}; 4 hex digits expected", i + 1, quote({w.p, w.n}), w.n,
                            w.n == 1 ? "" : "s"));
      raw[i] = word_or_fail(w.p, i, source, line);
    }
  } else {
    const Token& w = tok[k];
    if (w.n != 24)
      fail_at(source, line,
              fmt::format("{} has {} hex digits; 24 expected (six 4-digit words in a row)", quote({w.p, w.n}), w.n));
    for (std::size_t i = 0; i < 6; ++i) raw[i] = word_or_fail(w.p + 4 * i, i, source, line);
  }
}

ImuRecording parse_icm20649_hex(std::string_view text, const std::string& source, const ReadSettings& settings) {
  require_content(text, source);
  const int accel_range_g = hex_accel_range_g(settings);
  const double accel_si_per_lsb = kStandardGravity_mps2 / *accel_lsb_per_g(accel_range_g);
  const double gyro_si_per_lsb = kDegToRad / *gyro_lsb_per_dps(hex_gyro_range_dps(settings));
  ImuRecording rec;
  rec.source = source;
  rec.format = "icm20649-hex";
  rec.accel_full_scale_mps2 = 32767.0 * accel_si_per_lsb;
  rec.gyro_full_scale_radps = 32767.0 * gyro_si_per_lsb;

  Cursor c{text.data(), text.data() + text.size(), 1};
  skip_to_content(c);
  const HexRowFormat f =
      hex_row_format({c.p, static_cast<std::size_t>(line_end(c.p, c.end) - c.p)}, source, c.line, settings);
  const std::size_t rows_estimate = estimate_rows(text);
  if (f.has_time) rec.t_s.reserve(rows_estimate);
  rec.accel_mps2.reserve(rows_estimate);
  rec.gyro_radps.reserve(rows_estimate);
  double prev_t = -HUGE_VAL;
  do {
    const char* e = line_end(c.p, c.end);
    double t = 0.0;
    std::array<std::int16_t, 6> raw;
    parse_hex_row(c.p, e, next_line(c.p, c.end) >= c.end, f, source, c.line, t, raw);
    if (f.has_time) {
      if (t < prev_t) fail_time_backwards(source, c.line, t, prev_t);
      prev_t = t;
      rec.t_s.push_back(t);
    }
    rec.accel_mps2.emplace_back(raw[0] * accel_si_per_lsb, raw[1] * accel_si_per_lsb, raw[2] * accel_si_per_lsb);
    rec.gyro_radps.emplace_back(raw[3] * gyro_si_per_lsb, raw[4] * gyro_si_per_lsb, raw[5] * gyro_si_per_lsb);
    c.p = next_line(c.p, c.end);
    ++c.line;
  } while (skip_to_content(c));

  if (!f.has_time) synthesize_times(rec, settings.rate_hz.value_or(kDefaultHexRate_hz));
  finish_times(rec, f.has_time ? settings.rate_hz : settings.rate_hz.value_or(kDefaultHexRate_hz),
               settings.gap_warning_periods);
  const double median_g = median_accel_norm(rec) / kStandardGravity_mps2;
  if (median_g < 0.5 || median_g > 2.0)
    rec.warnings.push_back({"accel_scale",
                            fmt::format("median |a| is {:.3g} g where about 1 g (gravity at rest) is expected: is "
                                        "--accel-range-g {} the range the sensor was set to?",
                                        median_g, accel_range_g),
                            std::nullopt});
  return rec;
}

}  // namespace kt::io::detail
