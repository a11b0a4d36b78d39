#include "kicktrack/report/plot2d.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::Point;
using svg::text_width_px;
using Box = std::array<double, 4>;  ///< a text box in px: x0, y0, x1, y1

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

struct LegendItem {
  enum Kind { line, marker, span, band } kind = line;
  const Series* series = nullptr;
  const Span* span_ = nullptr;
  std::string label;
  const Band* band_ = nullptr;
};

std::vector<AxisUnits> variants(const std::vector<AxisUnits>& units, const std::string& label) {
  if (!units.empty()) return units;
  AxisUnits u;
  u.label = label;
  return {u};
}

/// The x and y ranges of everything drawn (series, spans, reference lines, bands, annotations), padded.
std::pair<Range, Range> data_ranges(const std::vector<Series>& series, const std::vector<Span>& spans,
                                    const std::vector<RefLine>& ref_lines, const std::vector<Band>& bands,
                                    const std::vector<Annotation>& annotations, bool y_include_zero) {
  Extent ex, ey;
  for (const auto& s : series) {
    for (double v : s.x) ex.add(v);
    for (double v : s.y) ey.add(v);
  }
  for (const auto& sp : spans) {
    ex.add(sp.x0);
    ex.add(sp.x1);
  }
  for (const auto& r : ref_lines) ey.add(r.y);
  for (const auto& b : bands) {
    for (double v : b.x) ex.add(v);
    for (double v : b.lo) ey.add(v);
    for (double v : b.hi) ey.add(v);
  }
  for (const auto& a : annotations) {
    ex.add(a.x);
    ey.add(a.y);
  }
  if (y_include_zero) ey.add(0.0);
  return {padded(ex.empty() ? Range{0, 1} : Range{ex.lo, ex.hi}, 0.03),
          padded(ey.empty() ? Range{0, 1} : Range{ey.lo, ey.hi}, 0.06)};
}

/// The plot area in px and the data ranges it shows.
struct Area {
  double left = 0.0, top = 0.0, pw = 0.0, ph = 0.0;
  Range xr, yr;
  double px(double x) const { return left + (x - xr.min) / xr.span() * pw; }
  double py(double y) const { return top + ph - (y - yr.min) / yr.span() * ph; }
};

std::vector<LegendItem> legend_items(const std::vector<Span>& spans, const std::vector<Band>& bands,
                                     const std::vector<Series>& series) {
  std::vector<LegendItem> items;
  for (const auto& sp : spans)
    if (!sp.label.empty() && sp.in_legend) items.push_back({LegendItem::span, nullptr, &sp, sp.label});
  for (const auto& b : bands)
    if (!b.label.empty()) items.push_back({LegendItem::band, nullptr, nullptr, b.label, &b});
  for (const auto& s : series)
    if (!s.label.empty()) items.push_back({s.draw_line ? LegendItem::line : LegendItem::marker, &s, nullptr, s.label});
  return items;
}

/// The legend items in rows that fit between `left` and `right_px`.
std::vector<std::vector<std::size_t>> legend_rows(const std::vector<LegendItem>& items, double left, double right_px,
                                                  double f) {
  std::vector<std::vector<std::size_t>> rows(1);
  double x = left;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const double w = 30.0 + text_width_px(items[k].label, f - 1) + 16.0;
    if (x + w > right_px && !rows.back().empty()) {
      rows.emplace_back();
      x = left;
    }
    rows.back().push_back(k);
    x += w;
  }
  return rows;
}

void draw_bands(svg::Document& doc, const std::vector<Band>& bands, const Area& A) {
  for (const auto& b : bands) {
    std::vector<Point> poly;
    const std::size_t n = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(b.x[i]) && std::isfinite(b.hi[i])) poly.push_back({A.px(b.x[i]), A.py(b.hi[i])});
    for (std::size_t i = n; i-- > 0;)
      if (std::isfinite(b.x[i]) && std::isfinite(b.lo[i])) poly.push_back({A.px(b.x[i]), A.py(b.lo[i])});
    if (poly.size() < 3) continue;
    doc.begin_group(b.css_class.empty() ? "band" : "band " + b.css_class);
    doc.polygon(poly, {"none", 0.0}, {b.colour, b.opacity});
    doc.end_group();
  }
}

/// The spans, each labelled in the strip at the plot's top when the label fits; the labels' boxes go to `taken`.
void draw_spans(svg::Document& doc, const std::vector<Span>& spans, const Area& A, double f, std::vector<Box>& taken) {
  for (const auto& sp : spans) {
    const double x0 = A.px(sp.x0), x1 = A.px(sp.x1);
    doc.begin_group("span");
    doc.rect(x0, A.top, x1 - x0, A.ph, {"none", 0.0}, {sp.colour, sp.opacity});
    // the label, or its number when the span is too narrow for all of it ("kick 4" -> "4")
    std::string label = sp.label;
    const auto last = label.rfind(' ');
    if (x1 - x0 <= text_width_px(label, f - 3) + 4 && last != std::string::npos && last + 1 < label.size() &&
        std::isdigit(static_cast<unsigned char>(label[last + 1])))
      label = label.substr(last + 1);
    if (!label.empty() && x1 - x0 > text_width_px(label, f - 3) + 4) {
      const double cx = 0.5 * (x0 + x1), w = text_width_px(label, f - 3);
      doc.text({cx, A.top + f}, label, {f - 3, svg::Anchor::middle, false, "#555555"});
      taken.push_back({cx - 0.5 * w, A.top + f - 0.8 * (f - 3), cx + 0.5 * w, A.top + f + 0.25 * (f - 3)});
    }
    doc.end_group();
  }
}

/// The zero line (when zero is inside the y range) and the reference lines with their labels.
void draw_ref_lines(svg::Document& doc, const std::vector<RefLine>& ref_lines, const Area& A, double f) {
  const double right = A.left + A.pw;
  if (A.yr.min < 0.0 && A.yr.max > 0.0) doc.line({A.left, A.py(0.0)}, {right, A.py(0.0)}, {"#bbbbbb", 1.0});
  for (const auto& r : ref_lines) {
    doc.begin_group("ref-line");
    doc.line({A.left, A.py(r.y)}, {right, A.py(r.y)}, {r.colour, 1.4, r.dash});
    if (!r.label.empty()) {
      svg::Font font{f - 2, svg::Anchor::end, false, r.colour};
      font.halo = true;
      doc.text({right - 4, A.py(r.y) - 4}, r.label, font);
    }
    doc.end_group();
  }
}

/// Each series' line (decimated to the plot's pixel columns, broken at non-finite points) and markers.
void draw_series(svg::Document& doc, const std::vector<Series>& series, const Area& A) {
  for (const auto& s : series) {
    doc.begin_group(s.css_class.empty() ? "series" : "series " + s.css_class);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.draw_line && n >= 2) {
      std::vector<Point> pts;
      auto flush = [&] {
        doc.polyline(pts, {s.colour, s.width_px, s.dash, s.opacity});
        pts.clear();
      };
      for (std::size_t i : decimate_min_max(s.x, s.y, static_cast<std::size_t>(A.pw))) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          flush();
          continue;
        }
        pts.push_back({A.px(s.x[i]), A.py(s.y[i])});
      }
      flush();
    }
    if (s.marker_px > 0.0)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          doc.raw(marker_element(s.marker, A.px(s.x[i]), A.py(s.y[i]), s.marker_px, s.colour, s.marker_filled));
    doc.end_group();
  }
}

/// Each annotation at the first corner around its point whose text box is inside the plot and
/// clear of the span labels and of the annotations before it.
void place_annotations(svg::Document& doc, const std::vector<Annotation>& annotations, const Area& A, double f,
                       std::vector<Box>& taken) {
  const double left = A.left, top = A.top, pw = A.pw, ph = A.ph;
  for (const auto& a : annotations) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y)) continue;
    const double w = text_width_px(a.text, f - 1);
    svg::Font font{f - 1, svg::Anchor::start, true, colour::text};
    font.halo = true;
    Box box{};
    bool found = false;
    for (const auto& [dx, dy] : {std::pair{a.dx_px, a.dy_px}, std::pair{a.dx_px, -a.dy_px + f},
                                 std::pair{-a.dx_px - w, a.dy_px}, std::pair{-a.dx_px - w, -a.dy_px + f}}) {
      const double x = A.px(a.x) + dx, y = A.py(a.y) + dy;
      box = {x - 1, y - 0.8 * (f - 1) - 1, x + w + 1, y + 0.25 * (f - 1) + 1};
      const bool inside = box[0] >= left && box[2] <= left + pw && box[1] >= top && box[3] <= top + ph;
      const bool clear = std::none_of(taken.begin(), taken.end(), [&](const Box& o) {
        return box[0] < o[2] && o[0] < box[2] && box[1] < o[3] && o[1] < box[3];
      });
      if ((found = inside && clear)) break;
    }
    if (!found) {  // no free corner: above right, moved inside the plot
      const double x = std::clamp(A.px(a.x) + a.dx_px, left + 2, std::max(left + 2, left + pw - w - 2));
      const double y = std::clamp(A.py(a.y) + a.dy_px, top + f, top + ph - 4);
      box = {x - 1, y - 0.8 * (f - 1) - 1, x + w + 1, y + 0.25 * (f - 1) + 1};
    }
    doc.text({box[0] + 1, box[3] - 1 - 0.25 * (f - 1)}, a.text, font);
    taken.push_back(box);
  }
}

/// The frame, and every labelling of each axis in its own group (the page shows one: units and time switches).
void draw_axes(svg::Document& doc, const std::vector<AxisUnits>& x_variants, const std::vector<AxisUnits>& y_variants,
               const Area& A, const Plot2DSettings& S) {
  const double f = S.font_px, left = A.left, top = A.top, pw = A.pw, ph = A.ph;
  doc.rect(left, top, pw, ph, {colour::frame, 1.0}, {});
  std::string hidden;
  for (const auto* list : {&x_variants, &y_variants})
    for (std::size_t v = 1; v < list->size(); ++v)
      if (!(*list)[v].css_class.empty()) hidden += (hidden.empty() ? "." : ",.") + (*list)[v].css_class;
  if (!hidden.empty()) doc.raw("<style>" + hidden + "{display:none}</style>");
  doc.begin_group("x-axis");
  for (const AxisUnits& u : x_variants) {
    if (!u.css_class.empty()) doc.begin_group(u.css_class);
    const AxisTicks t = axis_ticks(u, A.xr, S.x_ticks);
    for (std::size_t i = 0; i < t.data.size(); ++i) {
      doc.line({A.px(t.data[i]), top + ph}, {A.px(t.data[i]), top + ph + 5}, {colour::frame, 1.0});
      doc.text({A.px(t.data[i]), top + ph + f + 6}, t.labels[i], {f - 1, svg::Anchor::middle});
    }
    doc.text({left + 0.5 * pw, S.height_px - 8}, u.label, {f, svg::Anchor::middle, false, colour::text});
    if (!u.css_class.empty()) doc.end_group();
  }
  doc.end_group();
  doc.begin_group("y-axis");
  for (const AxisUnits& u : y_variants) {
    if (!u.css_class.empty()) doc.begin_group(u.css_class);
    const AxisTicks t = axis_ticks(u, A.yr, S.y_ticks);
    for (std::size_t i = 0; i < t.data.size(); ++i) {
      doc.line({left - 5, A.py(t.data[i])}, {left, A.py(t.data[i])}, {colour::frame, 1.0});
      doc.text({left - 8, A.py(t.data[i]) + 0.35 * f}, t.labels[i], {f - 1, svg::Anchor::end});
    }
    doc.text({16 + 0.5 * f, top + 0.5 * ph}, u.label, {f, svg::Anchor::middle, false, colour::text, -90.0});
    if (!u.css_class.empty()) doc.end_group();
  }
  doc.end_group();
}

void draw_legend(svg::Document& doc, const std::vector<LegendItem>& items,
                 const std::vector<std::vector<std::size_t>>& rows, double legend_top, double left, double f) {
  doc.begin_group("legend");
  double y = legend_top + 0.5 * f;
  for (const auto& row : rows) {
    double x = left;
    for (std::size_t k : row) {
      const auto& it = items[k];
      if (it.kind == LegendItem::span) {
        doc.rect(x, y - 6, 22, 12, {"none", 0.0}, {it.span_->colour, it.span_->opacity});
      } else if (it.kind == LegendItem::band) {
        doc.rect(x, y - 6, 22, 12, {"none", 0.0}, {it.band_->colour, it.band_->opacity});
      } else if (it.kind == LegendItem::line) {
        doc.line({x, y}, {x + 22, y}, {it.series->colour, std::max(it.series->width_px, 2.0), it.series->dash});
        if (it.series->marker_px > 0)
          doc.raw(marker_element(it.series->marker, x + 11, y, it.series->marker_px, it.series->colour,
                                 it.series->marker_filled));
      } else {
        doc.raw(marker_element(it.series->marker, x + 11, y, std::max(it.series->marker_px, 3.0), it.series->colour,
                               it.series->marker_filled));
      }
      doc.text({x + 28, y + 0.35 * (f - 1)}, it.label, {f - 1});
      x += 30.0 + text_width_px(it.label, f - 1) + 16.0;
    }
    y += f + 6.0;
  }
  doc.end_group();
}

}  // namespace

std::vector<std::size_t> decimate_min_max(const std::vector<double>& x, const std::vector<double>& y,
                                          std::size_t columns) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<std::size_t> keep;
  if (n <= 2 * columns || columns == 0) {
    keep.resize(n);
    for (std::size_t i = 0; i < n; ++i) keep[i] = i;
    return keep;
  }
  const double x0 = x.front(), x1 = x[n - 1];
  const double width = std::max(x1 - x0, 1e-12);
  std::size_t i = 0;
  while (i < n) {
    const auto col = static_cast<std::size_t>((x[i] - x0) / width * static_cast<double>(columns));
    std::size_t j = i, lo = i, hi = i;
    while (j < n && static_cast<std::size_t>((x[j] - x0) / width * static_cast<double>(columns)) == col) {
      if (!std::isfinite(y[j])) break;
      if (y[j] < y[lo]) lo = j;
      if (y[j] > y[hi]) hi = j;
      ++j;
    }
    if (j == i) {  // a non-finite value: keep it so the line breaks there
      keep.push_back(i++);
      continue;
    }
    // the column's extremes in time order: its vertical extent is what a line drawn through it shows
    std::size_t picks[2] = {std::min(lo, hi), std::max(lo, hi)};
    for (std::size_t p : picks)
      if (keep.empty() || keep.back() < p) keep.push_back(p);
    i = j;
  }
  if (keep.front() != 0) keep.insert(keep.begin(), 0);
  if (keep.back() != n - 1) keep.push_back(n - 1);
  return keep;
}

Plot2D::Plot2D(Plot2DSettings settings) : settings_(std::move(settings)) {}

std::string Plot2D::svg() const {
  const auto& S = settings_;
  const double f = S.font_px;
  svg::Document doc(S.width_px, S.height_px, S.id);
  if (!S.title.empty()) doc.title(S.title);
  const std::vector<LegendItem> items = legend_items(spans_, bands_, series_);  // they decide the top margin

  const auto [x_data, y_data] = data_ranges(series_, spans_, ref_lines_, bands_, annotations_, S.y_include_zero);
  Range xr = usable_range(x_fixed_ ? x_range_ : x_data);
  Range yr = usable_range(y_fixed_ ? y_range_ : y_data);

  // --- layout
  const std::vector<AxisUnits> x_variants = variants(S.x_units, S.x_label);
  const std::vector<AxisUnits> y_variants = variants(S.y_units, S.y_label);
  double left_label_w = 0.0;
  for (const AxisUnits& u : y_variants)
    for (const std::string& l : axis_ticks(u, yr, S.y_ticks).labels)
      left_label_w = std::max(left_label_w, text_width_px(l, f - 1));
  const double left = 18.0 + f + left_label_w + 8.0;
  const double right = 18.0;
  const double bottom = 2.0 * f + 24.0;
  double top = S.title.empty() ? 12.0 : f + 20.0;
  const double legend_top = top;
  const std::vector<std::vector<std::size_t>> rows = legend_rows(items, left, S.width_px - right, f);
  if (!items.empty()) top += static_cast<double>(rows.size()) * (f + 6.0) + 4.0;
  const double pw = std::max(S.width_px - left - right, 10.0), ph = std::max(S.height_px - top - bottom, 10.0);
  // labelled spans write their label in a strip at the top of the plot: keep the data below it
  const bool span_labels = std::any_of(spans_.begin(), spans_.end(), [](const Span& sp) { return !sp.label.empty(); });
  if (span_labels && !y_fixed_ && !S.equal_aspect) yr.max += yr.span() * (f + 4.0) / std::max(ph - (f + 4.0), 1.0);
  if (S.equal_aspect) {
    const double scale = std::min(pw / xr.span(), ph / yr.span());
    const double cx = 0.5 * (xr.min + xr.max), cy = 0.5 * (yr.min + yr.max);
    xr = {cx - 0.5 * pw / scale, cx + 0.5 * pw / scale};
    yr = {cy - 0.5 * ph / scale, cy + 0.5 * ph / scale};
  }
  const Area A{left, top, pw, ph, xr, yr};

  // --- plot area: grid, bands, spans, reference lines, series (clipped), then the annotations
  std::vector<Box> taken;  // text boxes in the plot area
  doc.begin_group("plot-area", doc.clip_rect(left, top, pw, ph));
  for (double v : axis_ticks(x_variants.front(), xr, S.x_ticks).data)
    doc.line({A.px(v), top}, {A.px(v), top + ph}, {colour::grid, 1.0});
  for (double v : axis_ticks(y_variants.front(), yr, S.y_ticks).data)
    doc.line({left, A.py(v)}, {left + pw, A.py(v)}, {colour::grid, 1.0});
  draw_bands(doc, bands_, A);
  draw_spans(doc, spans_, A, f, taken);
  draw_ref_lines(doc, ref_lines_, A, f);
  draw_series(doc, series_, A);
  if (S.highlight_layer)
    doc.raw(fmt::format(R"(<g class="kt-highlight" data-map="{} {} {} {} {} {} {} {}"></g>)", xr.min, xr.max,
                        svg::num(left), svg::num(pw), yr.min, yr.max, svg::num(top), svg::num(ph)));
  doc.end_group();
  place_annotations(doc, annotations_, A, f, taken);

  // --- frame, ticks, labels, title, legend
  draw_axes(doc, x_variants, y_variants, A, S);
  if (!S.title.empty()) doc.text({left, f + 6}, S.title, {f + 1, svg::Anchor::start, true});
  if (!items.empty()) draw_legend(doc, items, rows, legend_top, left, f);
  return doc.str();
}

}  // namespace kt::report
