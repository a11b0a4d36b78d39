// Generic CSV or whitespace table (OpenShoe, gaitmap, Arduino prints, phone
// apps). docs/input-formats.md gives the rules; in short:
//  * leading lines that are not all numbers are headers and skipped (gaitmap
//    has two); blank and '#' lines are skipped anywhere;
//  * the separator (';', tab, ',' or blanks) and a decimal comma are sniffed
//    from the first data row;
//  * columns from --columns, else from a header line above the data that names
//    them (t, ax, ..., haz: column_spec.hpp), else 7+ columns = t,ax,ay,az,gx,gy,gz
//    and 6 = ax,ay,az,gx,gy,gz;
//  * an optional high-g accelerometer (hax,hay,haz in --columns) in --high-g-unit
//    (default: the accelerometer's unit);
//  * units from --accel-unit/--gyro-unit/--time-unit, or inferred
//    (recording_checks.hpp) with an "inferred_unit" warning.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/column_spec.hpp"
#include "kicktrack/io/read_internal.hpp"
#include "kicktrack/io/recording_checks.hpp"

namespace kt::io::detail {
namespace {

constexpr std::size_t kMaxHeaderLines = 100;
constexpr double kLowRate_hz = 10.0;

bool is_separator(char ch) { return ch == ',' || ch == ';' || ch == ' ' || ch == '\t' || ch == '\r'; }

/// Every field, split at any separator, is a number (nan/inf count: they are
/// data with an error, reported on their line, not a header).
bool looks_numeric(std::string_view line) {
  std::size_t i = 0, fields = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_separator(line[j])) ++j;
    double v;
    const char* s = line.data() + i;
    const char* e = line.data() + j;
    const char* after = parse_number(s, e, false, v);
    if (after != e) return false;
    ++fields;
    i = j;
  }
  return fields > 0;
}

/// True when every blank-separated token is a decimal-comma number like "-9,81".
bool blank_tokens_use_decimal_comma(std::string_view line) {
  std::size_t i = 0, tokens = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    const std::string_view tok = line.substr(i, j - i);
    const std::size_t comma = tok.find(',');
    if (comma == std::string_view::npos || comma == 0 || comma + 1 == tok.size() ||
        tok.find(',', comma + 1) != std::string_view::npos)
      return false;
    ++tokens;
    i = j;
  }
  return tokens > 1;
}

/// The fields of a header line, split as the data rows are (quotes and blanks around a name dropped).
std::vector<std::string> header_fields(std::string_view line, const Dialect& d) {
  std::vector<std::string> out;
  auto clean = [](std::string_view f) {
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t' || f.front() == '"' || f.front() == '\''))
      f.remove_prefix(1);
    while (!f.empty() &&
           (f.back() == ' ' || f.back() == '\t' || f.back() == '\r' || f.back() == '"' || f.back() == '\''))
      f.remove_suffix(1);
    return std::string(f);
  };
  if (d.whitespace()) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_separator(line[i])) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && !is_separator(line[j])) ++j;
      out.push_back(clean(line.substr(i, j - i)));
      i = j;
    }
    return out;
  }
  for (;;) {
    const std::size_t at = line.find(d.sep);
    out.push_back(clean(line.substr(0, at)));
    if (at == std::string_view::npos) return out;
    line.remove_prefix(at + 1);
  }
}

/// The layout when no --columns is given: a header that names the columns, else by their count.
ColumnSpec layout_without_columns(std::string_view header, std::size_t header_line, const TableLayout& layout,
                                  const std::string& source, std::size_t first_row_line, std::vector<Warning>& warnings,
                                  std::string& origin) {
  if (header_line > 0)
    if (const auto named =
            column_spec_from_header(header_fields(header, layout.dialect), layout.n_columns, source, header_line)) {
      origin = fmt::format("the header, line {}", header_line);
      if (!named->unknown.empty())
        warnings.push_back({"unknown_column",
                            fmt::format("{} of the header (line {}) not read: not one of t, ax, ay, az, gx, "
                                        "gy, gz, hax, hay, haz; name the columns with --columns if it is one of them",
                                        fmt::join(named->unknown, ", "), header_line),
                            std::nullopt});
      return named->spec;
    }
  origin = fmt::format("the first data row, line {}", first_row_line);
  ColumnSpec spec = default_column_spec(layout.n_columns, source, first_row_line);
  if (layout.n_columns > 7)
    warnings.push_back(
        {"unknown_column",
         fmt::format("columns 8 to {} are not read: no header names the columns, so the first 7 are taken as "
                     "t,ax,ay,az,gx,gy,gz; name them in a header or with --columns (hax,hay,haz for a high-g "
                     "accelerometer, - to skip)",
                     layout.n_columns),
         std::nullopt});
  return spec;
}

Dialect sniff_dialect(std::string_view line) {
  const bool comma = line.find(',') != std::string_view::npos;
  if (line.find(';') != std::string_view::npos) return {';', comma};
  if (line.find('\t') != std::string_view::npos) return {'\t', comma};
  if (comma) return blank_tokens_use_decimal_comma(line) ? Dialect{' ', true} : Dialect{',', false};
  return {' ', false};
}

}  // namespace

TableLayout csv_layout(Cursor& c, const std::string& source, const ReadSettings& settings,
                       std::vector<Warning>& warnings) {
  auto line_at = [&] { return std::string_view(c.p, static_cast<std::size_t>(line_end(c.p, c.end) - c.p)); };
  // Headers: the leading content lines that are not all numbers.
  std::size_t headers = 0, header_line = 0;
  std::string_view header;  // the last header line, just above the data
  while (skip_to_content(c) && !looks_numeric(line_at())) {
    header = line_at();
    header_line = c.line;
    if (++headers > kMaxHeaderLines)
      fail_at(source, c.line,
              fmt::format("no numeric data row in the first {} lines; rows of numbers expected", kMaxHeaderLines));
    c.p = next_line(c.p, c.end);
    ++c.line;
  }
  if (c.p >= c.end) fail_at(source, c.line, "only header lines and no numeric data rows; rows of numbers expected");

  TableLayout layout;
  layout.dialect = sniff_dialect(line_at());
  {
    const char* p = c.p;
    layout.n_columns = parse_row(p, c.end, layout.dialect, nullptr, 0, nullptr, source, c.line);
  }
  ColumnSpec spec;
  if (!settings.columns.empty()) {
    spec = parse_column_spec(settings.columns);
    if (spec.slot_of_column.size() != layout.n_columns)
      fail_at(source, c.line,
              fmt::format("--columns '{}' names {} columns but this first data row has {} ({}); name every "
                          "column, '-' for those to skip",
                          settings.columns, spec.slot_of_column.size(), layout.n_columns, describe(layout.dialect)));
    layout.columns_origin = fmt::format("the first data row, line {}", c.line);
  } else {
    spec = layout_without_columns(header, header_line, layout, source, c.line, warnings, layout.columns_origin);
  }
  layout.slot_of_column = spec.slot_of_column;
  layout.has_time = spec.has_time;
  layout.has_high_g = spec.has_high_g;
  layout.seconds_per_time_unit = seconds_per(settings.time_unit);
  if (!layout.has_time && !settings.rate_hz)
    throw InputError({source, {}, {}},
                     "the table has no time column (columns ax,ay,az,gx,gy,gz) and no --rate-hz was given; give "
                     "the sample rate with --rate-hz, or a 't' column with --columns");
  return layout;
}

ImuRecording parse_csv(std::string_view text, const std::string& source, const ReadSettings& settings) {
  require_content(text, source);
  ImuRecording rec;
  rec.source = source;
  rec.format = "csv";
  Cursor c{text.data(), text.data() + text.size(), 1};
  const TableLayout layout = csv_layout(c, source, settings, rec.warnings);
  const Cursor first_row = c;
  parse_table_rows(first_row, layout, rec);
  if (!layout.has_time) synthesize_times(rec, *settings.rate_hz);
  finish_times(rec, settings.rate_hz, settings.gap_warning_periods);
  if (layout.has_time && !settings.rate_hz && rec.nominal_rate_hz < kLowRate_hz)
    rec.warnings.push_back({"low_rate",
                            fmt::format("the time column gives {:.3g} Hz, slow for a foot IMU: is it a sample index "
                                        "rather than a time in {}? (see --columns, --time-unit, --rate-hz)",
                                        rec.nominal_rate_hz, to_string(settings.time_unit)),
                            std::nullopt});
  finish_table_values(rec, settings, settings.accel_unit, "--accel-unit " + to_string(settings.accel_unit),
                      settings.gyro_unit, layout.has_high_g, first_row);
  return rec;
}

}  // namespace kt::io::detail
