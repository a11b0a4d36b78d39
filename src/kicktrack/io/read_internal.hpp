#pragma once
// The per-format parsers behind parse_recording() (read.hpp), and the row
// loop the two table formats share. Internal to the io module.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "kicktrack/core/types.hpp"
#include "kicktrack/io/read.hpp"
#include "kicktrack/io/text_scan.hpp"

namespace kt::io::detail {

ImuRecording parse_icm20649_hex(std::string_view text, const std::string& source, const ReadSettings& settings);
ImuRecording parse_xio_csv(std::string_view text, const std::string& source, const ReadSettings& settings);
ImuRecording parse_csv(std::string_view text, const std::string& source, const ReadSettings& settings);

/// How to read the rows of a table.
struct TableLayout {
  Dialect dialect;
  std::vector<int> slot_of_column;  ///< Slot (column_spec.hpp) per column, kSkip for ignored ones
  std::size_t n_columns = 0;        ///< every row must have exactly this many fields
  bool has_time = false;
  bool has_high_g = false;  ///< slots kHax..kHaz are filled: rows go to rec.high_g_accel_mps2 too
  double seconds_per_time_unit = 1.0;
  std::string columns_origin;  ///< for messages: "the header (line 1)", "--columns", ...
};

/// The layout of an x-io CSV table from its header line (at `line`); throws
/// kt::InputError for a missing or repeated quantity.
TableLayout xio_layout_from_header(std::string_view header, const std::string& source, std::size_t line);

/// The layout of a generic CSV table: skips the header lines from `c` (left at
/// the first data row, whose separator, decimal mark and field count define
/// the table) and applies --columns / --time-unit. Throws kt::InputError (no
/// data row, a --columns that does not fit, no time column and no --rate-hz).
/// Without --columns, a header that names the columns gives the layout (else
/// their count does); what it cannot read is added to `warnings`.
TableLayout csv_layout(Cursor& c, const std::string& source, const ReadSettings& settings,
                       std::vector<Warning>& warnings);

/// Parses the next content row at or after `c` into v[slot] (values in the
/// file's units, time not scaled); `c` moves past it. Returns false at the end
/// of the text. Throws kt::InputError with the line for a bad field or a wrong
/// number of fields. The one rule of a table row, for files and streams.
bool parse_table_row(Cursor& c, const TableLayout& layout, double* v, const std::string& source);

/// The ICM-20649 hex rows' shape, from the first data row.
struct HexRowFormat {
  bool packed = false;         ///< one token of 24 digits (else six of 4)
  bool has_time = false;       ///< a leading decimal time column
  std::size_t first_line = 1;  ///< the row the shape was taken from (for messages)
  TimeUnit time_unit = TimeUnit::S;
};
inline constexpr double kDefaultHexRate_hz = 100.0;

/// Throws kt::InputError when the row has neither shape.
HexRowFormat hex_row_format(std::string_view first_row, const std::string& source, std::size_t line,
                            const ReadSettings& settings);

/// Parses one hex row [p, e) (at `line`; `last_line` for the truncation hint)
/// into its time (s, when f.has_time) and six raw words. Throws kt::InputError.
void parse_hex_row(const char* p, const char* e, bool last_line, const HexRowFormat& f, const std::string& source,
                   std::size_t line, double& t_s, std::array<std::int16_t, 6>& raw);

/// Parses every content row from `first` (the first data row) to the end of
/// the text into rec.t_s (in s, when has_time), rec.accel_mps2 and
/// rec.gyro_radps (and rec.high_g_accel_mps2 when has_high_g; still in the file's units). Throws kt::InputError with
/// the line for a bad field, a wrong number of fields, or time going backwards.
void parse_table_rows(Cursor first, const TableLayout& layout, ImuRecording& rec);

/// The last steps of a table reader, after finish_times: the units resolved (declared, or inferred from
/// the values; `accel_where` names the accelerometer unit's origin for messages), the values scaled to SI
/// and checked (the high-g channel too, in settings.high_g_unit or else the accelerometer's, when the table
/// has one), and the full scales of --accel-range-g / --gyro-range-dps.
void finish_table_values(ImuRecording& rec, const ReadSettings& settings, AccelUnit accel_declared,
                         const std::string& accel_where, GyroUnit gyro_declared, bool has_high_g, Cursor first_row);

/// "time 1.5 s on this line is before 1.6 s on the previous sample": the
/// backward-time error, shared by all readers.
[[noreturn]] void fail_time_backwards(const std::string& source, std::size_t line, double t_s, double prev_s);

/// Throws the "empty file" error when the text has no content line.
void require_content(std::string_view text, const std::string& source);

}  // namespace kt::io::detail
