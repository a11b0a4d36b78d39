#include "kicktrack/io/column_spec.hpp"

#include <string_view>

#include "kicktrack/core/error.hpp"

namespace kt::io {
namespace {

constexpr std::array<std::string_view, kSlotCount> kSlotNames = {"t",  "ax", "ay",  "az",  "gx",
                                                                 "gy", "gz", "hax", "hay", "haz"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

ColumnSpec parse_column_spec(const std::string& spec) {
  ColumnSpec out;
  std::array<bool, kSlotCount> seen{};
  std::string_view rest = spec;
  for (;;) {
    const std::size_t comma = rest.find(',');
    const std::string_view name = trim(rest.substr(0, comma));
    int slot = kSkip;
    if (name != "-") {
      for (int s = 0; s < kSlotCount; ++s)
        if (name == kSlotNames[static_cast<std::size_t>(s)]) slot = s;
      if (slot == kSkip)
        throw InputError({}, "--columns '" + spec + "': unknown column name '" + std::string(name) +
                                 "'; expected t, ax, ay, az, gx, gy, gz, hax, hay, haz or - (skip)");
      if (seen[static_cast<std::size_t>(slot)])
        throw InputError({}, "--columns '" + spec + "': column '" + std::string(name) + "' given twice");
      seen[static_cast<std::size_t>(slot)] = true;
    }
    out.slot_of_column.push_back(slot);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  for (int s = kAx; s <= kGz; ++s)
    if (!seen[static_cast<std::size_t>(s)])
      throw InputError({}, "--columns '" + spec + "': missing '" +
                               std::string(kSlotNames[static_cast<std::size_t>(s)]) +
                               "'; all of ax, ay, az, gx, gy, gz are needed (t is optional)");
  const int high_g = seen[kHax] + seen[kHay] + seen[kHaz];
  if (high_g != 0 && high_g != 3)
    throw InputError({}, "--columns '" + spec + "': the high-g accelerometer needs all of hax, hay, haz (or none)");
  out.has_time = seen[kT];
  out.has_high_g = high_g == 3;
  return out;
}

ColumnSpec default_column_spec(std::size_t n_columns, const std::string& source, std::size_t line) {
  ColumnSpec out;
  if (n_columns >= 7) {
    out.slot_of_column = {kT, kAx, kAy, kAz, kGx, kGy, kGz};
    out.slot_of_column.resize(n_columns, kSkip);
    out.has_time = true;
  } else if (n_columns == 6) {
    out.slot_of_column = {kAx, kAy, kAz, kGx, kGy, kGz};
  } else {
    throw InputError({source, line, {}},
                     "found " + std::to_string(n_columns) +
                         " numeric columns; expected 6 (ax,ay,az,gx,gy,gz) or 7 or more (t,ax,ay,az,gx,gy,gz,...), "
                         "or name them with --columns");
  }
  return out;
}

}  // namespace kt::io
