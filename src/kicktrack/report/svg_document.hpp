#pragma once
// A minimal SVG writer: shapes in user units (pixels), styles as plain
// structs, text escaped. It knows nothing about data or axes (see plot2d.hpp,
// plot3d.hpp). The output is a standalone SVG 1.1 document that browsers,
// Inkscape and LaTeX (via svg/inkscape) read, and that can also be inlined
// into HTML.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace kt::report::svg {

struct Point {
  double x = 0.0, y = 0.0;
};

struct Stroke {
  std::string colour = "#000000";
  double width_px = 1.0;
  std::string dash;  ///< SVG stroke-dasharray, e.g. "4 3"; empty = solid
  double opacity = 1.0;
  Stroke(std::string c = "#000000", double w = 1.0, std::string d = {}, double o = 1.0)
      : colour(std::move(c)), width_px(w), dash(std::move(d)), opacity(o) {}
};

struct Fill {
  std::string colour = "none";
  double opacity = 1.0;
  Fill(std::string c = "none", double o = 1.0) : colour(std::move(c)), opacity(o) {}
};

enum class Anchor { start, middle, end };

struct Font {
  double size_px = 12.0;
  Anchor anchor = Anchor::start;
  bool bold = false;
  std::string colour = "#222222";
  double rotate_deg = 0.0;  ///< about the text's anchor point
  std::string baseline;     ///< dominant-baseline, e.g. "middle", "hanging"
  bool halo = false;        ///< a white outline under the glyphs, so lines and points never hide the text
  Font(double size = 12.0, Anchor a = Anchor::start, bool b = false, std::string c = "#222222", double rot = 0.0)
      : size_px(size), anchor(a), bold(b), colour(std::move(c)), rotate_deg(rot) {}
};

/// XML-escapes &, <, >, " and '.
std::string escape(const std::string& text);

/// Shortest fixed-point text of a coordinate (at most 2 decimals).
std::string num(double value);

/// Estimated width of a text in px: the average advance of DejaVu Sans is ~0.6 em (UTF-8 code points counted).
inline double text_width_px(const std::string& text, double font_px) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80;
  return 0.6 * font_px * static_cast<double>(n);
}

class Document {
 public:
  /// `id` must be unique among the figures inlined into one page (clip-path ids derive from it).
  Document(double width_px, double height_px, std::string id);

  void line(Point a, Point b, const Stroke& stroke);
  void polyline(const std::vector<Point>& points, const Stroke& stroke);
  void polygon(const std::vector<Point>& points, const Stroke& stroke, const Fill& fill);
  void rect(double x, double y, double w, double h, const Stroke& stroke, const Fill& fill);
  void circle(Point c, double r, const Stroke& stroke, const Fill& fill);
  void text(Point at, const std::string& content, const Font& font);
  /// Opens <g> with optional class and clip-path id (from clip_rect), closed by end_group().
  void begin_group(const std::string& css_class = {}, const std::string& clip_id = {});
  void end_group();
  /// Defines a rectangular clip path and returns its id (unique within the document).
  std::string clip_rect(double x, double y, double w, double h);
  /// Adds a <title> (shown as a tooltip and read by screen readers).
  void title(const std::string& content);
  /// Raw element text (for callers that need an element not covered above).
  void raw(const std::string& element);

  double width() const { return width_px_; }
  double height() const { return height_px_; }
  /// The complete document: <svg xmlns=...> ... </svg>.
  std::string str() const;

 private:
  double width_px_, height_px_;
  std::string id_;
  std::string defs_, body_;
  int open_groups_ = 0;
  int next_id_ = 0;
};

}  // namespace kt::report::svg

namespace kt::report {

enum class Marker { circle, triangle, square, diamond, cross };

/// Draws one marker shape centred at (x, y) px as an SVG element string (open markers let a marker under them show).
std::string marker_element(Marker m, double x_px, double y_px, double r_px, const std::string& colour, bool filled);

}  // namespace kt::report
