#pragma once
// Reading the data exports of Tracker (Open Source Physics video analysis,
// File > Export > Data File) as Tracker writes them (Tracker 5/6,
// ExportDataDialog):
//
//   mass_A                      <- the track name (Tracker 6 writes it between delimiters: "\tmass_A\t\t")
//   t   x   y                   <- column names; Tracker 6 ends the line with a delimiter
//   0.000000E0  1.245987E-1  -1.328192E-1
//   4.166667E-3 ...             <- empty cells where a frame was not marked
//
// Several tracks exported together start with "#multi:", then a row of track
// names placed above each track's first column, then the columns repeated for
// each track:
//   #multi:
//   \tmass_A\t\tmass_B\t\t
//   t\tx\ty\tx\ty\t
// Values are plain or scientific ("0.000000E0", Java DecimalFormat), the
// decimal separator follows the locale Tracker ran in (a decimal comma with a
// tab or semicolon delimiter), the delimiter is tab (Tracker's default),
// comma, space or semicolon. A file without the name line (data copied from
// the table) is accepted too. Units are the video's calibration units (metres
// after Tracker's calibration stick); `scale` converts them to metres.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace kt::validate {

enum class Delimiter {
  automatic,  ///< from the column-name line: tab if it has one, else semicolon, else comma, else spaces
  tab,
  comma,
  space,  ///< one or more spaces or tabs
  semicolon,
};

enum class DecimalSeparator {
  automatic,  ///< a comma inside a cell is a decimal comma unless the delimiter is a comma
  point,
  comma,
};

struct TrackerReadSettings {
  Delimiter delimiter = Delimiter::automatic;
  DecimalSeparator decimal = DecimalSeparator::automatic;
  /// Track to read; empty: the file's only track (an error when it holds several).
  std::string track;
  std::string x_column = "x";  ///< column of the image-horizontal coordinate
  std::string y_column = "y";  ///< column of the image-vertical coordinate
  /// Multiplies x and y to give metres (1 when Tracker was calibrated in m, 0.01 for cm).
  double scale_to_m = 1.0;

  void validate() const;  ///< throws kt::InputError
};

/// One point-mass track: frames where it was marked, in file order.
struct TrackerTrack {
  std::string source;                       ///< the file, for messages
  std::string name;                         ///< the track's name ("mass_A"), may be empty
  std::vector<std::string> tracks_in_file;  ///< every track name the file holds
  std::vector<double> t_s;                  ///< strictly increasing
  std::vector<double> x_m, y_m;             ///< image-plane coordinates times scale_to_m
  std::vector<std::size_t> line;            ///< 1-based line of each row in the file

  std::size_t size() const { return t_s.size(); }
};

/// Parses the text of an export; `source` names it in errors.
/// Throws kt::InputError (file and line) on anything it cannot read.
TrackerTrack parse_tracker_export(const std::string& text, const std::string& source,
                                  const TrackerReadSettings& settings = {});

/// Reads a Tracker export file.
TrackerTrack read_tracker_export(const std::filesystem::path& file, const TrackerReadSettings& settings = {});

/// "tab", "comma", "space", "semicolon", "auto" <-> Delimiter (InputError on others).
Delimiter parse_delimiter(const std::string& name);

}  // namespace kt::validate
