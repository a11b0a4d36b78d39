#include "kicktrack/io/read_internal.hpp"

#include <fmt/format.h>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/recording_checks.hpp"

namespace kt::io::detail {

void fail_time_backwards(const std::string& source, std::size_t line, double t_s, double prev_s) {
  fail_at(source, line,
          fmt::format("time {:.9g} s is before the previous sample's {:.9g} s; non-decreasing time stamps expected",
                      t_s, prev_s));
}

void require_content(std::string_view text, const std::string& source) {
  Cursor c{text.data(), text.data() + text.size(), 1};
  if (!skip_to_content(c))
    throw InputError({source, {}, {}}, "the file is empty (no data lines); an IMU recording expected");
}

bool parse_table_row(Cursor& c, const TableLayout& layout, double* v, const std::string& source) {
  if (!skip_to_content(c)) return false;
  const std::size_t fields = parse_row(c.p, c.end, layout.dialect, layout.slot_of_column.data(),
                                       layout.slot_of_column.size(), v, source, c.line);
  if (fields != layout.n_columns) {
    const bool last = c.p >= c.end;
    fail_at(
        source, c.line,
        fmt::format("{} field{} but {} expected (as in {}){}", fields, fields == 1 ? "" : "s", layout.n_columns,
                    layout.columns_origin, last && fields < layout.n_columns ? "; the last line looks truncated" : ""));
  }
  return true;
}

void parse_table_rows(Cursor c, const TableLayout& layout, ImuRecording& rec) {
  const std::size_t rows_estimate = estimate_rows({c.p, static_cast<std::size_t>(c.end - c.p)});
  if (layout.has_time) rec.t_s.reserve(rows_estimate);
  rec.accel_mps2.reserve(rows_estimate);
  rec.gyro_radps.reserve(rows_estimate);
  if (layout.has_high_g) rec.high_g_accel_mps2.reserve(rows_estimate);
  const int* slots = layout.slot_of_column.data();
  const std::size_t n_slots = layout.slot_of_column.size();
  const double time_scale = layout.seconds_per_time_unit;
  double prev_t = -HUGE_VAL;
  double v[kSlotCount] = {};
  // Rows of plain numbers separated by a single character take parse_plain_row; a row that
  // starts otherwise (blank, comment, padding) or that it declines goes through
  // skip_to_content and parse_row, which accept every dialect and explain errors.
  const bool plain_rows = !layout.dialect.whitespace() && !layout.dialect.decimal_comma && n_slots == layout.n_columns;
  for (;;) {
    const char* next = nullptr;
    if (plain_rows && c.p < c.end && (static_cast<unsigned>(*c.p - '0') < 10u || *c.p == '-'))
      next = parse_plain_row(c.p, c.end, layout.dialect.sep, slots, layout.n_columns, v);
    if (next != nullptr) {
      c.p = next;
    } else if (!parse_table_row(c, layout, v, rec.source)) {
      break;
    }
    if (layout.has_time) {
      const double t = v[kT] * time_scale;
      if (t < prev_t) fail_time_backwards(rec.source, c.line, t, prev_t);
      prev_t = t;
      rec.t_s.push_back(t);
    }
    rec.accel_mps2.emplace_back(v[kAx], v[kAy], v[kAz]);
    rec.gyro_radps.emplace_back(v[kGx], v[kGy], v[kGz]);
    if (layout.has_high_g) rec.high_g_accel_mps2.emplace_back(v[kHax], v[kHay], v[kHaz]);
    ++c.line;
  }
}

void finish_table_values(ImuRecording& rec, const ReadSettings& settings, AccelUnit accel_declared,
                         const std::string& accel_where, GyroUnit gyro_declared, bool has_high_g, Cursor first_row) {
  const AccelUnit accel = resolve_accel_unit(rec, accel_declared, accel_where);
  const GyroUnit gyro = resolve_gyro_unit(rec, gyro_declared, accel);
  scale_to_si_and_check(rec, accel, gyro, first_row);
  if (has_high_g)
    scale_high_g_to_si(rec, settings.high_g_unit == AccelUnit::Auto ? accel : settings.high_g_unit, first_row);
  set_full_scales(rec, settings);
}

}  // namespace kt::io::detail
