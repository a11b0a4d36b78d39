// x-io CSV (NGIMU, x-IMU3): a header naming the columns, then one sample per
// row. The columns are found by their header names, so their order and any
// further columns (magnetometer, quaternions...) do not matter:
//   Time (s) | Timestamp (us), Gyroscope X|Y|Z (deg/s), Accelerometer X|Y|Z (g)
// Units are those of the header (g, deg/s); --accel-unit/--gyro-unit do not apply.
#include <fmt/format.h>
#include <array>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/read_internal.hpp"
#include "kicktrack/io/recording_checks.hpp"

namespace kt::io::detail {
namespace {

struct NamedColumn {
  std::string_view name;
  int slot;
  double seconds_per_unit;  ///< for time columns
};

constexpr std::array<NamedColumn, 8> kXioColumns = {{
    {"Time (s)", kT, 1.0},
    {"Timestamp (us)", kT, 1e-6},
    {"Gyroscope X (deg/s)", kGx, 0.0},
    {"Gyroscope Y (deg/s)", kGy, 0.0},
    {"Gyroscope Z (deg/s)", kGz, 0.0},
    {"Accelerometer X (g)", kAx, 0.0},
    {"Accelerometer Y (g)", kAy, 0.0},
    {"Accelerometer Z (g)", kAz, 0.0},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '"')) s.remove_suffix(1);
  return s;
}

}  // namespace

TableLayout xio_layout_from_header(std::string_view header, const std::string& source, std::size_t line) {
  TableLayout layout;
  layout.dialect = Dialect{',', false};
  layout.columns_origin = fmt::format("the header on line {}", line);
  std::array<bool, kSlotCount> seen{};
  for (;;) {
    const std::size_t comma = header.find(',');
    const std::string_view name = trim(header.substr(0, comma));
    int slot = kSkip;
    for (const NamedColumn& col : kXioColumns) {
      if (name != col.name) continue;
      if (seen[static_cast<std::size_t>(col.slot)])
        fail_at(source, line, fmt::format("x-io header: column '{}' repeats a quantity already given", name));
      seen[static_cast<std::size_t>(col.slot)] = true;
      slot = col.slot;
      if (col.slot == kT) layout.seconds_per_time_unit = col.seconds_per_unit;
    }
    layout.slot_of_column.push_back(slot);
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  for (int s = 0; s < kMainSlotCount; ++s) {
    if (seen[static_cast<std::size_t>(s)]) continue;
    std::string_view wanted = s == kT ? "Time (s)" : "";
    for (const NamedColumn& col : kXioColumns)
      if (col.slot == s && wanted.empty()) wanted = col.name;
    fail_at(source, line,
            fmt::format("x-io header without a '{}' column; expected 'Time (s),Gyroscope X (deg/s),Gyroscope Y "
                        "(deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)'",
                        wanted));
  }
  layout.n_columns = layout.slot_of_column.size();
  layout.has_time = true;
  return layout;
}

ImuRecording parse_xio_csv(std::string_view text, const std::string& source, const ReadSettings& settings) {
  require_content(text, source);
  ImuRecording rec;
  rec.source = source;
  rec.format = "xio-csv";
  Cursor c{text.data(), text.data() + text.size(), 1};
  skip_to_content(c);
  const TableLayout layout =
      xio_layout_from_header({c.p, static_cast<std::size_t>(line_end(c.p, c.end) - c.p)}, source, c.line);
  c.p = next_line(c.p, c.end);
  ++c.line;
  Cursor first_row = c;
  if (!skip_to_content(first_row))
    fail_at(source, c.line, "x-io header but no data rows; at least one sample expected");
  parse_table_rows(first_row, layout, rec);
  finish_times(rec, settings.rate_hz, settings.gap_warning_periods);
  finish_table_values(rec, settings, AccelUnit::G, "x-io header 'Accelerometer X (g)'", GyroUnit::Dps, false,
                      first_row);
  return rec;
}

}  // namespace kt::io::detail
