#include "kicktrack/io/column_spec.hpp"

#include <cctype>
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

/// The checks every layout passes: each slot at most once, all of ax..gz, hax..haz all or none.
/// `what` prefixes the messages.
void finish_spec(ColumnSpec& out, const std::string& what, const std::string& source, std::optional<std::size_t> line) {
  std::array<bool, kSlotCount> seen{};
  for (int slot : out.slot_of_column) {
    if (slot == kSkip) continue;
    if (seen[static_cast<std::size_t>(slot)])
      throw InputError({source, line, {}},
                       what + ": column '" + std::string(kSlotNames[static_cast<std::size_t>(slot)]) + "' given twice");
    seen[static_cast<std::size_t>(slot)] = true;
  }
  for (int s = kAx; s <= kGz; ++s)
    if (!seen[static_cast<std::size_t>(s)])
      throw InputError({source, line, {}}, what + ": missing '" + std::string(kSlotNames[static_cast<std::size_t>(s)]) +
                                               "'; all of ax, ay, az, gx, gy, gz are needed (t is optional)");
  const int high_g = seen[kHax] + seen[kHay] + seen[kHaz];
  if (high_g != 0 && high_g != 3)
    throw InputError({source, line, {}}, what + ": the high-g accelerometer needs all of hax, hay, haz (or none)");
  out.has_time = seen[kT];
  out.has_high_g = high_g == 3;
}

/// `name` equals the lower-case `lower`, ignoring the case of its letters.
bool same_ignoring_case(std::string_view name, std::string_view lower) {
  if (name.size() != lower.size()) return false;
  for (std::size_t i = 0; i < name.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(name[i])) != lower[i]) return false;
  return true;
}

}  // namespace

int slot_of_name(std::string_view name) {
  for (int s = 0; s < kSlotCount; ++s)
    if (same_ignoring_case(name, kSlotNames[static_cast<std::size_t>(s)])) return s;
  return kSkip;
}

std::optional<HeaderSpec> column_spec_from_header(const std::vector<std::string>& fields, std::size_t n_columns,
                                                  const std::string& source, std::size_t line) {
  HeaderSpec out;
  bool names_a_slot = false;
  for (std::size_t c = 0; c < fields.size(); ++c) {
    const std::string_view name = trim(fields[c]);
    int slot = slot_of_name(name);
    if (slot == kSkip && same_ignoring_case(name, "time")) slot = kT;  // a header's other name for t
    names_a_slot = names_a_slot || (slot != kSkip && slot != kT);      // a time column alone names no layout
    out.spec.slot_of_column.push_back(slot);
    if (slot == kSkip) out.unknown.push_back("column " + std::to_string(c + 1) + " '" + fields[c] + "'");
  }
  if (!names_a_slot) return std::nullopt;
  const std::string what = "the header names its columns";
  if (fields.size() != n_columns)
    throw InputError({source, line, {}}, what + ", but " + std::to_string(fields.size()) +
                                             " of them where the first data row has " + std::to_string(n_columns) +
                                             "; give every column a name, or the layout with --columns");
  finish_spec(out.spec, what, source, line);
  return out;
}

ColumnSpec parse_column_spec(const std::string& spec) {
  ColumnSpec out;
  std::string_view rest = spec;
  for (;;) {
    const std::size_t comma = rest.find(',');
    const std::string_view name = trim(rest.substr(0, comma));
    int slot = kSkip;
    if (name != "-") {
      slot = slot_of_name(name);
      if (slot == kSkip)
        throw InputError({}, "--columns '" + spec + "': unknown column name '" + std::string(name) +
                                 "'; expected t, ax, ay, az, gx, gy, gz, hax, hay, haz or - (skip)");
    }
    out.slot_of_column.push_back(slot);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  finish_spec(out, "--columns '" + spec + "'", {}, std::nullopt);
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
