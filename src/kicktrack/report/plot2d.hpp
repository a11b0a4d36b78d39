#pragma once
// A 2D data plot rendered to SVG: frame, 1-2-5 ticks with labels, axis labels
// with units, a title, lines, markers, shaded x-spans, horizontal reference
// lines, text annotations and a legend. Equal aspect for trajectory views.
// Non-finite values break a line (gaps stay gaps).
#include <string>
#include <utility>
#include <vector>

#include "kicktrack/report/svg_document.hpp"
#include "kicktrack/report/ticks.hpp"

namespace kt::report {

struct Series {
  std::string label;  ///< legend text; empty = not in the legend
  std::vector<double> x, y;
  std::string colour = "#000000";
  double width_px = 1.8;
  std::string dash;  ///< SVG dasharray; empty = solid
  double opacity = 1.0;
  bool draw_line = true;
  double marker_px = 0.0;  ///< > 0 draws markers of this radius at every point
  Marker marker = Marker::circle;
  bool marker_filled = true;
  std::string css_class;  ///< class of the series' <g> (tests and styling find it)
};

struct Span {
  double x0 = 0.0, x1 = 0.0;
  std::string colour;
  std::string label;  ///< legend text and a label inside the span's top
  double opacity = 0.55;
  bool in_legend = true;  ///< false: labelled inside the span only
};

struct RefLine {
  double y = 0.0;
  std::string colour = "#444444";
  std::string label;  ///< written at the right end of the line
  std::string dash = "6 4";
  RefLine(double y_ = 0.0, std::string c = "#444444", std::string l = {}, std::string d = "6 4")
      : y(y_), colour(std::move(c)), label(std::move(l)), dash(std::move(d)) {}
};

struct Annotation {
  double x = 0.0, y = 0.0;  ///< data coordinates
  std::string text;
  double dx_px = 8.0, dy_px = -8.0;
  Annotation(double x_, double y_, std::string t) : x(x_), y(y_), text(std::move(t)) {}
};

/// A shaded band between two curves lo(x) and hi(x) (e.g. the 10-90 % range of many kicks).
struct Band {
  std::string label;  ///< legend text; empty = not in the legend
  std::vector<double> x, lo, hi;
  std::string colour = "#999999";
  double opacity = 0.3;
  std::string css_class;
};

struct Plot2DSettings {
  std::string id;  ///< unique among the figures of one page
  double width_px = 640.0;
  double height_px = 400.0;
  std::string title;
  std::string x_label;  ///< with unit, e.g. "time (s)"
  std::string y_label;
  bool equal_aspect = false;  ///< one metre is as long on both axes
  bool y_include_zero = false;
  double font_px = 13.0;
  int x_ticks = 8, y_ticks = 6;
  std::vector<AxisUnits> x_units, y_units;  ///< empty: one labelling from x_label / y_label
  /// Adds an empty <g class="kt-highlight" data-map="x0 x1 left width y0 y1 top height"> in the
  /// clipped plot area, where the page's script draws the selected kick (data -> px).
  bool highlight_layer = false;
};

class Plot2D {
 public:
  explicit Plot2D(Plot2DSettings settings);

  void add(Series s) { series_.push_back(std::move(s)); }
  void add(Span s) { spans_.push_back(std::move(s)); }
  void add(RefLine r) { ref_lines_.push_back(std::move(r)); }
  void add(Annotation a) { annotations_.push_back(std::move(a)); }
  void add(Band b) { bands_.push_back(std::move(b)); }
  /// Forces an axis range (otherwise from the data, padded).
  void set_x_range(Range r) {
    x_range_ = r;
    x_fixed_ = true;
  }
  void set_y_range(Range r) {
    y_range_ = r;
    y_fixed_ = true;
  }

  std::string svg() const;

 private:
  Plot2DSettings settings_;
  std::vector<Series> series_;
  std::vector<Span> spans_;
  std::vector<RefLine> ref_lines_;
  std::vector<Annotation> annotations_;
  std::vector<Band> bands_;
  Range x_range_, y_range_;
  bool x_fixed_ = false, y_fixed_ = false;
};

/// Indices of the points to keep so that a time series of n points drawn over
/// `columns` pixel columns keeps each column's min and max (in time order) and the
/// series' first and last point: at most 2 columns + 2 points, whatever n.
std::vector<std::size_t> decimate_min_max(const std::vector<double>& x, const std::vector<double>& y,
                                          std::size_t columns);

}  // namespace kt::report
