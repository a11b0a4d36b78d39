#pragma once
// The --columns specification of the generic CSV reader: a comma-separated
// list of t, ax, ay, az, gx, gy, gz, the optional high-g accelerometer hax, hay,
// haz, and "-" (skip this column), in file order,
// e.g. "-,ax,-,ay,-,az,-,gx,-,gy,-,gz,-" for the left foot of gaitmap's file.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kt::io {

/// Destination slots of a parsed row: time, then accel x..z, then gyro x..z
/// (the kMainSlotCount every table has), then the high-g accelerometer x..z.
enum Slot : int { kSkip = -1, kT = 0, kAx, kAy, kAz, kGx, kGy, kGz, kHax, kHay, kHaz, kSlotCount };
inline constexpr int kMainSlotCount = kHax;

struct ColumnSpec {
  std::vector<int> slot_of_column;  ///< one Slot per file column
  bool has_time = false;
  bool has_high_g = false;  ///< hax, hay, haz given (all three or none)
};

/// Parses "t,ax,...". Throws kt::InputError (no location) on an unknown name,
/// a duplicate, or missing accelerometer / gyroscope axes.
ColumnSpec parse_column_spec(const std::string& spec);

/// The slot a column name stands for (t, ax, ..., haz; case ignored), or kSkip.
/// The one list of the names, for --columns and for a header line.
int slot_of_name(std::string_view name);

/// A header line that names its columns (the line just above the first data row,
/// its fields split like the data's): when at least one field is a slot name, the
/// layout it gives, with its other fields skipped and listed in `unknown`
/// ("column 8 'temp'"); nothing when no field is a slot name (the header then
/// says nothing the reader understands). Throws kt::InputError at `source`:`line`
/// when it names a slot but not as many columns as the data has, names one twice,
/// misses one of ax..gz, or gives only part of hax, hay, haz.
struct HeaderSpec {
  ColumnSpec spec;
  std::vector<std::string> unknown;
};
std::optional<HeaderSpec> column_spec_from_header(const std::vector<std::string>& fields, std::size_t n_columns,
                                                  const std::string& source, std::size_t line);

/// The default layout for a table with `n_columns` numeric columns:
/// 7 or more -> t,ax,ay,az,gx,gy,gz (the rest ignored); 6 -> ax..gz.
/// Throws kt::InputError for fewer than 6.
ColumnSpec default_column_spec(std::size_t n_columns, const std::string& source, std::size_t line);

}  // namespace kt::io
