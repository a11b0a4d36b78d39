#pragma once
// The per-format parsers behind parse_recording() (read.hpp), and the row
// loop the two table formats share. Internal to the io module.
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

/// Parses every content row from `first` (the first data row) to the end of
/// the text into rec.t_s (in s, when has_time), rec.accel_mps2 and
/// rec.gyro_radps (and rec.high_g_accel_mps2 when has_high_g; still in the file's units). Throws kt::InputError with
/// the line for a bad field, a wrong number of fields, or time going backwards.
void parse_table_rows(Cursor first, const TableLayout& layout, ImuRecording& rec);

/// "time 1.5 s on this line is before 1.6 s on the previous sample": the
/// backward-time error, shared by all readers.
[[noreturn]] void fail_time_backwards(const std::string& source, std::size_t line, double t_s, double prev_s);

/// Throws the "empty file" error when the text has no content line.
void require_content(std::string_view text, const std::string& source);

}  // namespace kt::io::detail
