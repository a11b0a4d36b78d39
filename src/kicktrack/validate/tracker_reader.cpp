#include "kicktrack/validate/tracker_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "kicktrack/core/error.hpp"
#include "kicktrack/io/input_file.hpp"

namespace kt::validate {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\v\f\xEF\xBB\xBF");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\v\f");
  return s.substr(b, e - b + 1);
}

struct Line {
  std::size_t number;  // 1-based
  std::string text;
};

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0, number = 1;
  // old Mac line ends: CR only, no LF anywhere
  const char nl = text.find('\n') == std::string::npos && text.find('\r') != std::string::npos ? '\r' : '\n';
  while (start <= text.size()) {
    std::size_t end = text.find(nl, start);
    if (end == std::string::npos) end = text.size();
    std::string s = text.substr(start, end - start);
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (number == 1 && s.rfind("\xEF\xBB\xBF", 0) == 0) s.erase(0, 3);  // UTF-8 byte order mark
    lines.push_back({number, s});
    start = end + 1;
    ++number;
  }
  return lines;
}

char delimiter_char(Delimiter d) {
  switch (d) {
    case Delimiter::tab:
      return '\t';
    case Delimiter::comma:
      return ',';
    case Delimiter::semicolon:
      return ';';
    default:
      return ' ';
  }
}

Delimiter detect_delimiter(const std::string& column_line) {
  if (column_line.find('\t') != std::string::npos) return Delimiter::tab;
  if (column_line.find(';') != std::string::npos) return Delimiter::semicolon;
  if (column_line.find(',') != std::string::npos) return Delimiter::comma;
  return Delimiter::space;
}

/// Cells of a line, trimmed; empty cells kept except for the space delimiter.
std::vector<std::string> split_cells(const std::string& line, Delimiter d) {
  std::vector<std::string> cells;
  if (d == Delimiter::space) {
    std::istringstream in(line);
    for (std::string cell; in >> cell;) cells.push_back(cell);
    return cells;
  }
  const char c = delimiter_char(d);
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(c, start);
    cells.push_back(trim(line.substr(start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return cells;
}

bool is_blank(const std::string& s) { return trim(s).empty(); }

std::optional<double> parse_number(std::string cell, bool decimal_comma) {
  if (decimal_comma)
    for (char& ch : cell)
      if (ch == ',') ch = '.';
  if (!cell.empty() && cell.front() == '+') cell.erase(0, 1);
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool looks_numeric_row(const std::string& line, Delimiter d) {
  const auto cells = split_cells(line, d);
  return !cells.empty() && parse_number(cells.front(), true).has_value();
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "(none)" : s;
}

/// The export's head: the line naming the tracks (absent when the file starts with the column names, as
/// data copied from Tracker's table do), the column names and the delimiter they use.
struct Head {
  bool multi = false;  ///< a "#multi:" export of several tracks
  const Line* names_line = nullptr;
  const Line* columns_line = nullptr;
  Delimiter delim = Delimiter::automatic;
  bool decimal_comma_allowed = false;
  std::vector<std::string> columns;
};

Head read_head(const std::vector<Line>& lines, const std::string& source, const TrackerReadSettings& settings) {
  const auto where = [&](std::size_t line) { return InputError::Where{source, line, {}}; };
  std::size_t i = 0;
  while (i < lines.size() && is_blank(lines[i].text)) ++i;
  if (i >= lines.size()) throw InputError({source, {}, {}}, "empty file: expected a Tracker data export");
  Head h;
  h.multi = trim(lines[i].text).rfind("#multi:", 0) == 0;
  if (h.multi) ++i;
  if (i + 1 >= lines.size())
    throw InputError(where(lines[i < lines.size() ? i : i - 1].number),
                     "the file ends before the column names of the Tracker export");
  h.names_line = &lines[i];
  h.columns_line = &lines[i + 1];
  Delimiter delim = settings.delimiter;
  const Delimiter first_delim = delim == Delimiter::automatic ? detect_delimiter(lines[i].text) : delim;
  const Delimiter next_delim = delim == Delimiter::automatic ? detect_delimiter(lines[i + 1].text) : delim;
  const std::vector<std::string> first_cells = split_cells(lines[i].text, first_delim);  // empty for "\f\f"
  if (!h.multi && !first_cells.empty() && first_cells.front() == "t" &&
      looks_numeric_row(lines[i + 1].text, next_delim)) {
    h.names_line = nullptr;
    h.columns_line = &lines[i];
  }
  if (delim == Delimiter::automatic) delim = detect_delimiter(h.columns_line->text);
  h.delim = delim;
  h.decimal_comma_allowed = settings.decimal == DecimalSeparator::comma ||
                            (settings.decimal == DecimalSeparator::automatic && delim != Delimiter::comma);
  h.columns = split_cells(h.columns_line->text, delim);
  if (h.columns.empty() || h.columns.front() != "t")
    throw InputError(
        where(h.columns_line->number),
        "expected the column names of a Tracker export starting with 't', got '" + trim(h.columns_line->text) + "'");
  return h;
}

/// The chosen track's name (and the file's track names) into `track`; returns its columns [first, last).
std::pair<std::size_t, std::size_t> choose_track(TrackerTrack& track, const Head& h, const std::string& source,
                                                 const TrackerReadSettings& settings) {
  const auto where = [&](std::size_t line) { return InputError::Where{source, line, {}}; };
  if (h.multi) {
    const std::vector<std::string> names = split_cells(h.names_line->text, h.delim);
    std::vector<std::size_t> starts;
    for (std::size_t c = 0; c < names.size(); ++c)
      if (!names[c].empty()) {
        track.tracks_in_file.push_back(names[c]);
        starts.push_back(c);
      }
    if (track.tracks_in_file.empty())
      throw InputError(where(h.names_line->number), "expected the track names after '#multi:'");
    std::size_t k = track.tracks_in_file.size();
    if (settings.track.empty()) {
      if (track.tracks_in_file.size() > 1)
        throw InputError({source, {}, {}}, "the export holds several tracks (" + join_names(track.tracks_in_file) +
                                               "): choose one by name");
      k = 0;
    } else {
      for (std::size_t n = 0; n < track.tracks_in_file.size(); ++n)
        if (track.tracks_in_file[n] == settings.track) k = n;
      if (k == track.tracks_in_file.size())
        throw InputError(
            where(h.names_line->number),
            "no track named '" + settings.track + "' in the export; it holds " + join_names(track.tracks_in_file));
    }
    track.name = track.tracks_in_file[k];
    return {starts[k], k + 1 < starts.size() ? starts[k + 1] : h.columns.size()};
  }
  if (h.names_line) {
    // One track: its name is the line's only non-empty cell; with spaces as the
    // delimiter the whole line, since Tracker's names hold spaces ("mass A").
    if (h.delim != Delimiter::space)
      for (const auto& cell : split_cells(h.names_line->text, h.delim))
        if (!cell.empty()) {
          track.name = cell;
          break;
        }
    if (track.name.empty()) track.name = trim(h.names_line->text);
    track.tracks_in_file = {track.name};
    if (!settings.track.empty() && settings.track != track.name)
      throw InputError(where(h.names_line->number),
                       "the export holds the track '" + track.name + "', not '" + settings.track + "'");
  }
  return {1, h.columns.size()};
}

/// The marked frames after the column names: time and the x, y columns cx, cy, scaled to metres.
void read_frames(TrackerTrack& track, const std::vector<Line>& lines, const Head& h, std::size_t cx, std::size_t cy,
                 const std::string& source, const TrackerReadSettings& settings) {
  const auto where = [&](std::size_t line) { return InputError::Where{source, line, {}}; };
  const auto number = [&](const std::string& cell, const std::string& column, std::size_t line) {
    const auto v = parse_number(cell, h.decimal_comma_allowed);
    if (!v) throw InputError(where(line), "cannot read '" + cell + "' in column '" + column + "' as a number");
    return *v;
  };
  for (std::size_t n = static_cast<std::size_t>(h.columns_line - lines.data()) + 1; n < lines.size(); ++n) {
    const Line& ln = lines[n];
    if (is_blank(ln.text)) continue;
    const std::vector<std::string> cells = split_cells(ln.text, h.delim);
    if (cells.empty() || cells.front().empty())
      throw InputError(where(ln.number), "expected a time in the first column");
    const double t = number(cells.front(), "t", ln.number);
    const std::string sx = cx < cells.size() ? cells[cx] : std::string();
    const std::string sy = cy < cells.size() ? cells[cy] : std::string();
    if (sx.empty() && sy.empty()) continue;  // frame not marked for this track
    if (sx.empty() || sy.empty())
      throw InputError(where(ln.number), "expected both '" + settings.x_column + "' and '" + settings.y_column +
                                             "' (one of them is empty)");
    if (!track.t_s.empty() && !(t > track.t_s.back()))
      throw InputError(where(ln.number), "time " + cells.front() + " does not increase (previous row " +
                                             std::to_string(track.t_s.back()) + " s)");
    track.t_s.push_back(t);
    track.x_m.push_back(number(sx, settings.x_column, ln.number) * settings.scale_to_m);
    track.y_m.push_back(number(sy, settings.y_column, ln.number) * settings.scale_to_m);
    track.line.push_back(ln.number);
  }
}

}  // namespace

void TrackerReadSettings::validate() const {
  if (!(scale_to_m > 0.0) || !std::isfinite(scale_to_m))
    throw InputError({}, "the Tracker scale factor must be a positive number, got " + std::to_string(scale_to_m));
  if (x_column.empty() || y_column.empty()) throw InputError({}, "the Tracker x and y column names must not be empty");
  if (x_column == y_column) throw InputError({}, "the Tracker x and y columns must differ");
}

Delimiter parse_delimiter(const std::string& name) {
  if (name == "auto") return Delimiter::automatic;
  if (name == "tab") return Delimiter::tab;
  if (name == "comma") return Delimiter::comma;
  if (name == "space") return Delimiter::space;
  if (name == "semicolon") return Delimiter::semicolon;
  throw InputError({}, "unknown delimiter '" + name + "' (expected auto, tab, comma, space or semicolon)");
}

TrackerTrack parse_tracker_export(const std::string& text, const std::string& source,
                                  const TrackerReadSettings& settings) {
  settings.validate();
  const std::vector<Line> lines = split_lines(text);
  const Head h = read_head(lines, source, settings);
  TrackerTrack track;
  track.source = source;
  const auto [first, last] = choose_track(track, h, source, settings);
  std::optional<std::size_t> cx, cy;
  for (std::size_t c = first; c < last && c < h.columns.size(); ++c) {
    if (h.columns[c] == settings.x_column && !cx) cx = c;
    if (h.columns[c] == settings.y_column && !cy) cy = c;
  }
  if (!cx || !cy)
    throw InputError({source, h.columns_line->number, {}},
                     "expected columns '" + settings.x_column + "' and '" + settings.y_column + "'" +
                         (track.name.empty() ? "" : " for track '" + track.name + "'") + ", got '" +
                         trim(h.columns_line->text) + "'");
  read_frames(track, lines, h, *cx, *cy, source, settings);
  if (track.t_s.empty())
    throw InputError({source, {}, {}},
                     "no marked frames" + (track.name.empty() ? "" : " for track '" + track.name + "'"));
  return track;
}

TrackerTrack read_tracker_export(const std::filesystem::path& file, const TrackerReadSettings& settings) {
  return parse_tracker_export(io::read_input_file(file.string()), file.string(), settings);
}

}  // namespace kt::validate
