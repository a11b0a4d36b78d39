#include "kicktrack/report/plot3d.hpp"

#include <array>
#include <tuple>

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::Point;
using svg::text_width_px;

struct Camera {
  Vec3 right, up;
  double scale = 1.0, cx = 0.0, cy = 0.0;  // px per metre and screen offset
  Point operator()(const Vec3& p) const { return {cx + scale * p.dot(right), cy - scale * p.dot(up)}; }
};

using Box = std::array<double, 4>;  ///< a text box in px: x0, y0, x1, y1

/// The box drawn around the data, and its floor corner nearest the camera (tick labels go there) and the far one.
struct Cube {
  Range x, y, z;
  double extent = 0.0;  ///< the largest span before the widening
  double x_near = 0.0, x_far = 0.0, y_near = 0.0, y_far = 0.0;
};

/// The bounds of everything drawn (triad tips excluded: they scale with the box), each axis widened to whole
/// ticks and to at least a quarter of the largest extent.
Cube bounding_cube(const std::vector<Series3>& series, const std::vector<Triad>& triads) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  auto grow = [&](const Vec3& p) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& s : series)
    for (const auto& p : s.p_world_m) grow(p);
  for (const auto& t : triads) grow(t.origin_world_m);
  if ((lo.array() > hi.array()).any()) lo = Vec3::Zero(), hi = Vec3::Ones();
  Range rx = rounded_to_ticks(padded({lo.x(), hi.x()}, 0.05), 5);
  Range ry = rounded_to_ticks(padded({lo.y(), hi.y()}, 0.05), 5);
  Range rz = rounded_to_ticks(padded({lo.z(), hi.z()}, 0.05), 5);
  const double extent = std::max({rx.span(), ry.span(), rz.span()});
  auto widen = [&](Range r) {
    const double min_span = 0.25 * extent;
    if (r.span() >= min_span) return r;
    const double c = 0.5 * (r.min + r.max);
    return rounded_to_ticks({c - 0.5 * min_span, c + 0.5 * min_span}, 5);
  };
  return {widen(rx), widen(ry), widen(rz), extent};
}

/// A legend entry at its place in the rows under the title.
struct Entry {
  std::string label;
  const Series3* series = nullptr;  ///< null: the sensor-axes entry
  double x = 0.0;
  int row = 0;
};

std::vector<Entry> legend_entries(const std::vector<Series3>& series, bool triads, double width_px, double f) {
  std::vector<Entry> entries;
  for (const auto& s : series)
    if (!s.label.empty()) entries.push_back({s.label, &s});
  if (triads) entries.push_back({"sensor axes x, y, z", nullptr});
  double ex = 12.0;
  int rows = entries.empty() ? 0 : 1;
  for (auto& e : entries) {
    const double w = 30.0 + text_width_px(e.label, f - 1) + 16.0;
    if (ex + w > width_px - 12.0 && ex > 12.0) ex = 12.0, ++rows;
    e.x = ex;
    e.row = rows - 1;
    ex += w;
  }
  return entries;
}

/// Sets the camera's scale and offset so that the box's eight corners and the axis labels' anchors beside the
/// floor fill the figure below `top`.
void fit_camera(Camera& cam, const Cube& c, double top, double margin, const Plot3DSettings& S) {
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  std::vector<Vec3> fit;
  for (int k = 0; k < 8; ++k)
    fit.emplace_back((k & 1) ? c.x.max : c.x.min, (k & 2) ? c.y.max : c.y.min, (k & 4) ? c.z.max : c.z.min);
  for (double x : {c.x.min, c.x.max}) fit.emplace_back(x, c.y_near + (c.y_near - c.y_far) * 0.22, c.z.min);
  for (double y : {c.y.min, c.y.max}) fit.emplace_back(c.x_near + (c.x_near - c.x_far) * 0.22, y, c.z.min);
  for (const Vec3& p : fit) {
    u0 = std::min(u0, p.dot(cam.right)), u1 = std::max(u1, p.dot(cam.right));
    v0 = std::min(v0, p.dot(cam.up)), v1 = std::max(v1, p.dot(cam.up));
  }
  const double aw = S.width_px - 2 * margin, ah = S.height_px - top - 2 * margin;
  cam.scale = std::min(aw / (u1 - u0), ah / (v1 - v0));
  cam.cx = margin + 0.5 * aw - cam.scale * 0.5 * (u0 + u1);
  cam.cy = top + margin + 0.5 * ah + cam.scale * 0.5 * (v0 + v1);
}

/// Writes texts where their box (estimated as text_width_px wide, one font size high) is inside the figure and
/// clear of those placed before: a tick label that would touch one already placed (an axis seen nearly
/// end-on) is left out.
struct TextPlacer {
  svg::Document& doc;
  double width_px, height_px;
  std::vector<Box> placed;

  static Box box_of(Point at, const std::string& t, const svg::Font& font) {
    const double w = text_width_px(t, font.size_px) * 1.05;
    const double x0 = font.anchor == svg::Anchor::middle ? at.x - 0.5 * w
                      : font.anchor == svg::Anchor::end  ? at.x - w
                                                         : at.x;
    return Box{x0 - 1, at.y - 0.8 * font.size_px - 1, x0 + w + 1, at.y + 0.25 * font.size_px + 1};
  }
  bool is_free(const Box& b) const {
    if (b[0] < 0 || b[1] < 0 || b[2] > width_px || b[3] > height_px) return false;
    for (const auto& o : placed)
      if (b[0] < o[2] && o[0] < b[2] && b[1] < o[3] && o[1] < b[3]) return false;
    return true;
  }
  bool place(Point at, const std::string& t, const svg::Font& font, bool always) {
    const auto b = box_of(at, t, font);
    if (!always && !is_free(b)) return false;
    placed.push_back(b);
    doc.text(at, t, font);
    return true;
  }
};

/// The floor grid and the two back walls' edges.
void draw_floor(svg::Document& doc, const Camera& cam, const Cube& c, const Ticks& xt, const Ticks& yt,
                const Ticks& zt) {
  const double z0 = c.z.min;
  doc.begin_group("floor");
  const svg::Stroke grid{"#d9d9d9", 1.0};
  for (double x : xt.values) doc.line(cam({x, c.y.min, z0}), cam({x, c.y.max, z0}), grid);
  for (double y : yt.values) doc.line(cam({c.x.min, y, z0}), cam({c.x.max, y, z0}), grid);
  for (double z : zt.values) {
    doc.line(cam({c.x_far, c.y.min, z}), cam({c.x_far, c.y.max, z}), {"#ececec", 1.0});
    doc.line(cam({c.x.min, c.y_far, z}), cam({c.x.max, c.y_far, z}), {"#ececec", 1.0});
  }
  doc.polygon({cam({c.x.min, c.y.min, z0}), cam({c.x.max, c.y.min, z0}), cam({c.x.max, c.y.max, z0}),
               cam({c.x.min, c.y.max, z0})},
              {colour::frame, 1.0}, {});
  doc.line(cam({c.x_far, c.y_far, z0}), cam({c.x_far, c.y_far, c.z.max}), {colour::frame, 1.0});
  doc.end_group();
}

/// The axis labels (placed first: they always show), then the ticks with the labels that find room.
void draw_axes(TextPlacer& text, const Camera& cam, const Cube& c, const Ticks& xt, const Ticks& yt, const Ticks& zt,
               double f) {
  svg::Document& doc = text.doc;
  const double x_near = c.x_near, x_far = c.x_far, y_near = c.y_near, y_far = c.y_far, z0 = c.z.min;
  doc.begin_group("axis-labels");
  const Point a = cam({0.5 * (c.x.min + c.x.max), y_near + (y_near - y_far) * 0.22, z0});
  text.place({a.x, a.y + 0.35 * f}, "x (m)", {f, svg::Anchor::middle, true, colour::axis_x}, true);
  const Point b = cam({x_near + (x_near - x_far) * 0.22, 0.5 * (c.y.min + c.y.max), z0});
  text.place({b.x, b.y + 0.35 * f}, "y (m)", {f, svg::Anchor::middle, true, colour::axis_y}, true);
  const Point top = cam({x_far, y_far, c.z.max});
  text.place({top.x, top.y - 8}, "z (m)", {f, svg::Anchor::middle, true, colour::axis_z}, true);
  doc.end_group();
  const svg::Font tick_font{f - 2, svg::Anchor::middle};
  doc.begin_group("x-axis");
  for (double x : xt.values) {
    const Point p = cam({x, y_near, z0});
    const Point q = cam({x, y_near + (y_near - y_far) * 0.05, z0});
    doc.line(p, q, {colour::frame, 1.0});
    text.place({q.x + (q.x - p.x) * 2.2, q.y + (q.y - p.y) * 2.2 + 0.35 * f}, tick_label(x, xt.step), tick_font, false);
  }
  doc.end_group();
  doc.begin_group("y-axis");
  for (double y : yt.values) {
    const Point p = cam({x_near, y, z0});
    const Point q = cam({x_near + (x_near - x_far) * 0.05, y, z0});
    doc.line(p, q, {colour::frame, 1.0});
    text.place({q.x + (q.x - p.x) * 2.2, q.y + (q.y - p.y) * 2.2 + 0.35 * f}, tick_label(y, yt.step), tick_font, false);
  }
  doc.end_group();
  doc.begin_group("z-axis");
  const bool z_left = cam({x_far, y_far, z0}).x < 0.5 * text.width_px;
  for (double z : zt.values) {
    const Point p = cam({x_far, y_far, z});
    doc.line(p, {p.x + (z_left ? -5 : 5), p.y}, {colour::frame, 1.0});
    text.place({p.x + (z_left ? -8 : 8), p.y + 0.35 * f}, tick_label(z, zt.step),
               {f - 2, z_left ? svg::Anchor::end : svg::Anchor::start}, false);
  }
  doc.end_group();
}

/// The curves' shadows on the floor (at height z0), the curves, the triads and the markers.
void draw_data(svg::Document& doc, const Camera& cam, const std::vector<Series3>& series,
               const std::vector<Triad>& triads, double z0, double triad_m) {
  for (const auto& s : series) {
    if (!s.shadow || !s.draw_line) continue;
    std::vector<Point> pts;
    for (const auto& p : s.p_world_m)
      if (p.allFinite()) pts.push_back(cam({p.x(), p.y(), z0}));
    doc.begin_group("shadow");
    doc.polyline(pts, {"#9a9a9a", 1.2, s.dash, 0.6});
    doc.end_group();
  }
  for (const auto& s : series) {
    if (!s.draw_line) continue;
    doc.begin_group(s.css_class.empty() ? "series" : "series " + s.css_class);
    std::vector<Point> pts;
    for (const auto& p : s.p_world_m) {
      if (!p.allFinite()) {
        doc.polyline(pts, {s.colour, s.width_px, s.dash, 1.0});
        pts.clear();
        continue;
      }
      pts.push_back(cam(p));
    }
    doc.polyline(pts, {s.colour, s.width_px, s.dash, 1.0});
    doc.end_group();
  }
  if (!triads.empty()) {
    doc.begin_group("triads");
    for (const auto& t : triads) {
      const Mat3 R = t.q_world_sensor.normalized().toRotationMatrix();
      for (int a = 0; a < 3; ++a)
        doc.line(cam(t.origin_world_m), cam(t.origin_world_m + triad_m * R.col(a)), {colour::axis(a), 2.0});
    }
    doc.end_group();
  }
  for (const auto& s : series) {
    if (s.marker_px <= 0) continue;
    doc.begin_group(s.css_class.empty() ? "markers" : "markers " + s.css_class);
    for (const auto& p : s.p_world_m)
      if (p.allFinite()) {
        const Point q = cam(p);
        doc.raw(marker_element(s.marker, q.x, q.y, s.marker_px, s.colour, s.marker_filled));
      }
    doc.end_group();
  }
}

/// Each annotation at the first free corner around its point; with none free, above-right moved inside the figure.
void place_annotations(TextPlacer& text, const Camera& cam, const std::vector<Annotation3>& annotations, double top,
                       double f) {
  for (const auto& a : annotations) {
    const Point q = cam(a.p_world_m);
    bool done = false;
    for (const auto& [dx, dy, anchor] :
         {std::tuple{10.0, -10.0, svg::Anchor::start}, std::tuple{10.0, 10.0 + f, svg::Anchor::start},
          std::tuple{-10.0, -10.0, svg::Anchor::end}, std::tuple{-10.0, 10.0 + f, svg::Anchor::end}}) {
      svg::Font font{f - 1, anchor, true};
      font.halo = true;
      if ((done = text.place({q.x + dx, q.y + dy}, a.text, font, false))) break;
    }
    if (!done) {
      svg::Font font{f - 1, svg::Anchor::start, true};
      font.halo = true;
      const double w = text_width_px(a.text, f - 1);
      text.place({std::clamp(q.x + 10, 2.0, text.width_px - w - 2), std::clamp(q.y - 10, top + f, text.height_px - 4)},
                 a.text, font, true);
    }
  }
}

void draw_legend(svg::Document& doc, const std::vector<Entry>& entries, double legend_top, double f) {
  doc.begin_group("legend");
  for (const auto& e : entries) {
    const double y = legend_top + 0.5 * f + e.row * (f + 6.0), x = e.x;
    if (!e.series) {
      for (int a = 0; a < 3; ++a)
        doc.raw(fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="{3}" stroke-width="3"/>)",
                            svg::num(x + 3 + 8 * a), svg::num(y + 6), svg::num(y - 6), colour::axis(a)));
    } else if (e.series->draw_line) {
      doc.raw(fmt::format(R"(<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="{3}" stroke-width="2.5"{4}/>)",
                          svg::num(x), svg::num(y), svg::num(x + 22), e.series->colour,
                          e.series->dash.empty() ? "" : fmt::format(R"( stroke-dasharray="{}")", e.series->dash)));
    } else {
      doc.raw(marker_element(e.series->marker, x + 11, y, std::max(e.series->marker_px, 3.0), e.series->colour,
                             e.series->marker_filled));
    }
    doc.text({x + 28, y + 0.35 * (f - 1)}, e.label, {f - 1});
  }
  doc.end_group();
}

}  // namespace

Plot3D::Plot3D(Plot3DSettings settings) : settings_(std::move(settings)) {}

std::string Plot3D::svg() const {
  const auto& S = settings_;
  const double f = S.font_px;
  svg::Document doc(S.width_px, S.height_px, S.id);
  if (!S.title.empty()) doc.title(S.title);
  Cube cube = bounding_cube(series_, triads_);
  const double triad_m = S.triad_length_m > 0 ? S.triad_length_m : 0.1 * cube.extent;

  const double az = S.azimuth_deg * std::numbers::pi / 180.0, el = S.elevation_deg * std::numbers::pi / 180.0;
  Camera cam;
  cam.right = Vec3(-std::sin(az), std::cos(az), 0.0);
  cam.up = Vec3(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  // legend entries in rows under the title: they decide the top margin
  const std::vector<Entry> entries = legend_entries(series_, !triads_.empty(), S.width_px, f);
  const int rows = entries.empty() ? 0 : entries.back().row + 1;
  const double legend_top = S.title.empty() ? 8.0 : f + 18.0;
  const double top = legend_top + rows * (f + 6.0) + 6.0, margin = 3.2 * f;
  const Vec3 d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  cube.x_near = d.x() > 0 ? cube.x.max : cube.x.min, cube.x_far = d.x() > 0 ? cube.x.min : cube.x.max;
  cube.y_near = d.y() > 0 ? cube.y.max : cube.y.min, cube.y_far = d.y() > 0 ? cube.y.min : cube.y.max;
  fit_camera(cam, cube, top, margin, S);

  const Ticks xt = nice_ticks(cube.x, 5), yt = nice_ticks(cube.y, 5), zt = nice_ticks(cube.z, 5);
  TextPlacer text{doc, S.width_px, S.height_px, {}};
  draw_floor(doc, cam, cube, xt, yt, zt);
  draw_axes(text, cam, cube, xt, yt, zt, f);
  draw_data(doc, cam, series_, triads_, cube.z.min, triad_m);
  text.placed.push_back({0, 0, S.width_px, top - 2});  // the title and legend rows are taken
  place_annotations(text, cam, annotations_, top, f);
  if (!S.title.empty()) doc.text({12, f + 6}, S.title, {f + 1, svg::Anchor::start, true});
  draw_legend(doc, entries, legend_top, f);
  return doc.str();
}

}  // namespace kt::report
