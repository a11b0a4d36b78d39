#include "kicktrack/report/plot2d.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>

#include "kicktrack/report/colours.hpp"
#include "kicktrack/report/svg_document.hpp"

namespace kt::report {
namespace {

using svg::Point;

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

double text_width_px(const std::string& s, double font_px) {
  // average advance of DejaVu Sans is ~0.6 em; count UTF-8 code points
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return 0.6 * font_px * static_cast<double>(n);
}

struct LegendItem {
  enum Kind { line, marker, span, band } kind = line;
  const Series* series = nullptr;
  const Span* span_ = nullptr;
  std::string label;
  const Band* band_ = nullptr;
};

/// The ticks of one labelling of an axis: data values and their labels.
struct AxisTicks {
  std::vector<double> data;
  std::vector<std::string> labels;
};

AxisTicks axis_ticks(const AxisUnits& u, Range data_range, int count) {
  const Range shown{u.scale * data_range.min + u.offset, u.scale * data_range.max + u.offset};
  const Ticks t = u.format == AxisUnits::Format::number ? nice_ticks(shown, count) : time_ticks(shown, count);
  AxisTicks out;
  for (double v : t.values) {
    out.data.push_back((v - u.offset) / u.scale);
    out.labels.push_back(u.format == AxisUnits::Format::number    ? tick_label(v, t.step)
                         : u.format == AxisUnits::Format::elapsed ? elapsed_label(v)
                                                                  : clock_label(v, t.step < 60.0));
  }
  return out;
}

std::vector<AxisUnits> variants(const std::vector<AxisUnits>& units, const std::string& label) {
  if (!units.empty()) return units;
  AxisUnits u;
  u.label = label;
  return {u};
}

}  // namespace

std::string marker_element(Marker m, double x, double y, double r, const std::string& colour, bool filled) {
  const std::string fill = filled ? colour : "none";  // open markers let a marker under them show
  const std::string st = fmt::format(R"(stroke="{}" stroke-width="1.6" fill="{}")", colour, fill);
  using svg::num;
  switch (m) {
    case Marker::circle:
      return fmt::format(R"(<circle cx="{}" cy="{}" r="{}" {}/>)", num(x), num(y), num(r), st);
    case Marker::square:
      return fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" {}/>)", num(x - r), num(y - r), num(2 * r),
                         num(2 * r), st);
    case Marker::triangle:
      return fmt::format(R"(<polygon points="{},{} {},{} {},{}" {}/>)", num(x), num(y - 1.2 * r), num(x - 1.1 * r),
                         num(y + 0.8 * r), num(x + 1.1 * r), num(y + 0.8 * r), st);
    case Marker::diamond:
      return fmt::format(R"(<polygon points="{},{} {},{} {},{} {},{}" {}/>)", num(x), num(y - 1.3 * r), num(x + r),
                         num(y), num(x), num(y + 1.3 * r), num(x - r), num(y), st);
    case Marker::cross:
      return fmt::format(R"(<path d="M{} {}L{} {}M{} {}L{} {}" stroke="{}" stroke-width="2" fill="none"/>)", num(x - r),
                         num(y - r), num(x + r), num(y + r), num(x - r), num(y + r), num(x + r), num(y - r), colour);
  }
  return {};
}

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

Ticks time_ticks(Range r, int target_count) {
  static const double steps[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 14400};
  const Range u = usable_range(r);
  double step = steps[sizeof steps / sizeof steps[0] - 1];
  for (double s : steps)
    if (u.span() / s <= std::max(target_count, 1)) {
      step = s;
      break;
    }
  Ticks t;
  t.step = step;
  for (double v = std::ceil(u.min / step - 1e-9) * step; v <= u.max + 1e-9 * step; v += step) t.values.push_back(v);
  return t;
}

std::string elapsed_label(double t_s) {
  const long s = std::lround(t_s);
  const long a = std::labs(s);
  const std::string sign = s < 0 ? "−" : "";
  if (a >= 3600) return fmt::format("{}{}:{:02d}:{:02d}", sign, a / 3600, (a / 60) % 60, a % 60);
  return fmt::format("{}{}:{:02d}", sign, a / 60, a % 60);
}

std::string clock_label(double clock_s, bool seconds) {
  long s = std::lround(clock_s);
  s = ((s % 86400) + 86400) % 86400;
  return seconds ? fmt::format("{:02d}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                 : fmt::format("{:02d}:{:02d}", s / 3600, (s / 60) % 60);
}

Plot2D::Plot2D(Plot2DSettings settings) : settings_(std::move(settings)) {}

std::string Plot2D::svg() const {
  const auto& S = settings_;
  const double f = S.font_px;
  svg::Document doc(S.width_px, S.height_px, S.id);
  if (!S.title.empty()) doc.title(S.title);

  // --- legend rows (they decide the top margin)
  std::vector<LegendItem> items;
  for (const auto& sp : spans_)
    if (!sp.label.empty() && sp.in_legend) items.push_back({LegendItem::span, nullptr, &sp, sp.label});
  for (const auto& b : bands_)
    if (!b.label.empty()) items.push_back({LegendItem::band, nullptr, nullptr, b.label, &b});
  for (const auto& s : series_)
    if (!s.label.empty()) items.push_back({s.draw_line ? LegendItem::line : LegendItem::marker, &s, nullptr, s.label});

  // --- data extents
  Extent ex, ey;
  for (const auto& s : series_) {
    for (double v : s.x) ex.add(v);
    for (double v : s.y) ey.add(v);
  }
  for (const auto& sp : spans_) {
    ex.add(sp.x0);
    ex.add(sp.x1);
  }
  for (const auto& r : ref_lines_) ey.add(r.y);
  for (const auto& b : bands_) {
    for (double v : b.x) ex.add(v);
    for (double v : b.lo) ey.add(v);
    for (double v : b.hi) ey.add(v);
  }
  for (const auto& a : annotations_) {
    ex.add(a.x);
    ey.add(a.y);
  }
  if (S.y_include_zero) ey.add(0.0);
  Range xr = x_fixed_ ? x_range_ : padded(ex.empty() ? Range{0, 1} : Range{ex.lo, ex.hi}, 0.03);
  Range yr = y_fixed_ ? y_range_ : padded(ey.empty() ? Range{0, 1} : Range{ey.lo, ey.hi}, 0.06);
  xr = usable_range(xr);
  yr = usable_range(yr);

  // --- layout
  const std::vector<AxisUnits> x_variants = variants(S.x_units, S.x_label);
  const std::vector<AxisUnits> y_variants = variants(S.y_units, S.y_label);
  const double left_label_w = [&] {
    double w = 0.0;
    for (const AxisUnits& u : y_variants)
      for (const std::string& l : axis_ticks(u, yr, S.y_ticks).labels) w = std::max(w, text_width_px(l, f - 1));
    return w;
  }();
  const double left = 18.0 + f + left_label_w + 8.0;
  const double right = 18.0;
  const double bottom = 2.0 * f + 24.0;
  double top = S.title.empty() ? 12.0 : f + 20.0;
  const double legend_top = top;
  std::vector<std::vector<std::size_t>> rows(1);
  {
    double x = left;
    for (std::size_t k = 0; k < items.size(); ++k) {
      const double w = 30.0 + text_width_px(items[k].label, f - 1) + 16.0;
      if (x + w > S.width_px - right && !rows.back().empty()) {
        rows.emplace_back();
        x = left;
      }
      rows.back().push_back(k);
      x += w;
    }
  }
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
  auto px = [&](double x) { return left + (x - xr.min) / xr.span() * pw; };
  auto py = [&](double y) { return top + ph - (y - yr.min) / yr.span() * ph; };
  const AxisTicks xt = axis_ticks(x_variants.front(), xr, S.x_ticks);
  const AxisTicks yt = axis_ticks(y_variants.front(), yr, S.y_ticks);

  std::vector<std::array<double, 4>> taken;  // text boxes in the plot area (x0, y0, x1, y1)
  // --- plot area: grid, spans, reference lines, series (clipped)
  const std::string clip = doc.clip_rect(left, top, pw, ph);
  doc.begin_group("plot-area", clip);
  for (double v : xt.data) doc.line({px(v), top}, {px(v), top + ph}, {colour::grid, 1.0});
  for (double v : yt.data) doc.line({left, py(v)}, {left + pw, py(v)}, {colour::grid, 1.0});
  for (const auto& b : bands_) {
    std::vector<Point> poly;
    const std::size_t n = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(b.x[i]) && std::isfinite(b.hi[i])) poly.push_back({px(b.x[i]), py(b.hi[i])});
    for (std::size_t i = n; i-- > 0;)
      if (std::isfinite(b.x[i]) && std::isfinite(b.lo[i])) poly.push_back({px(b.x[i]), py(b.lo[i])});
    if (poly.size() < 3) continue;
    doc.begin_group(b.css_class.empty() ? "band" : "band " + b.css_class);
    doc.polygon(poly, {"none", 0.0}, {b.colour, b.opacity});
    doc.end_group();
  }
  for (const auto& sp : spans_) {
    doc.begin_group("span");
    doc.rect(px(sp.x0), top, px(sp.x1) - px(sp.x0), ph, {"none", 0.0}, {sp.colour, sp.opacity});
    // the label, or its number when the span is too narrow for all of it ("kick 4" -> "4")
    std::string label = sp.label;
    const auto last = label.rfind(' ');
    if (px(sp.x1) - px(sp.x0) <= text_width_px(label, f - 3) + 4 && last != std::string::npos &&
        last + 1 < label.size() && std::isdigit(static_cast<unsigned char>(label[last + 1])))
      label = label.substr(last + 1);
    if (!label.empty() && px(sp.x1) - px(sp.x0) > text_width_px(label, f - 3) + 4) {
      const double cx = 0.5 * (px(sp.x0) + px(sp.x1)), w = text_width_px(label, f - 3);
      doc.text({cx, top + f}, label, {f - 3, svg::Anchor::middle, false, "#555555"});
      taken.push_back({cx - 0.5 * w, top + f - 0.8 * (f - 3), cx + 0.5 * w, top + f + 0.25 * (f - 3)});
    }
    doc.end_group();
  }
  if (yr.min < 0.0 && yr.max > 0.0) doc.line({left, py(0.0)}, {left + pw, py(0.0)}, {"#bbbbbb", 1.0});
  for (const auto& r : ref_lines_) {
    doc.begin_group("ref-line");
    doc.line({left, py(r.y)}, {left + pw, py(r.y)}, {r.colour, 1.4, r.dash});
    if (!r.label.empty()) {
      svg::Font font{f - 2, svg::Anchor::end, false, r.colour};
      font.halo = true;
      doc.text({left + pw - 4, py(r.y) - 4}, r.label, font);
    }
    doc.end_group();
  }
  for (const auto& s : series_) {
    doc.begin_group(s.css_class.empty() ? "series" : "series " + s.css_class);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.draw_line && n >= 2) {
      std::vector<Point> pts;
      auto flush = [&] {
        doc.polyline(pts, {s.colour, s.width_px, s.dash, s.opacity});
        pts.clear();
      };
      for (std::size_t i : decimate_min_max(s.x, s.y, static_cast<std::size_t>(pw))) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          flush();
          continue;
        }
        pts.push_back({px(s.x[i]), py(s.y[i])});
      }
      flush();
    }
    if (s.marker_px > 0.0)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          doc.raw(marker_element(s.marker, px(s.x[i]), py(s.y[i]), s.marker_px, s.colour, s.marker_filled));
    doc.end_group();
  }
  if (S.highlight_layer)
    doc.raw(fmt::format(R"(<g class="kt-highlight" data-map="{} {} {} {} {} {} {} {}"></g>)", xr.min, xr.max,
                        svg::num(left), svg::num(pw), yr.min, yr.max, svg::num(top), svg::num(ph)));
  doc.end_group();
  // annotations: the first corner around the point whose text box is inside the plot and
  // clear of the span labels and of the annotations before it
  for (const auto& a : annotations_) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y)) continue;
    const double w = text_width_px(a.text, f - 1);
    svg::Font font{f - 1, svg::Anchor::start, true, colour::text};
    font.halo = true;
    std::array<double, 4> box{};
    bool found = false;
    for (const auto& [dx, dy] : {std::pair{a.dx_px, a.dy_px}, std::pair{a.dx_px, -a.dy_px + f},
                                 std::pair{-a.dx_px - w, a.dy_px}, std::pair{-a.dx_px - w, -a.dy_px + f}}) {
      const double x = px(a.x) + dx, y = py(a.y) + dy;
      box = {x - 1, y - 0.8 * (f - 1) - 1, x + w + 1, y + 0.25 * (f - 1) + 1};
      const bool inside = box[0] >= left && box[2] <= left + pw && box[1] >= top && box[3] <= top + ph;
      const bool clear = std::none_of(taken.begin(), taken.end(), [&](const std::array<double, 4>& o) {
        return box[0] < o[2] && o[0] < box[2] && box[1] < o[3] && o[1] < box[3];
      });
      if ((found = inside && clear)) break;
    }
    if (!found) {  // no free corner: above right, moved inside the plot
      const double x = std::clamp(px(a.x) + a.dx_px, left + 2, std::max(left + 2, left + pw - w - 2));
      const double y = std::clamp(py(a.y) + a.dy_px, top + f, top + ph - 4);
      box = {x - 1, y - 0.8 * (f - 1) - 1, x + w + 1, y + 0.25 * (f - 1) + 1};
    }
    doc.text({box[0] + 1, box[3] - 1 - 0.25 * (f - 1)}, a.text, font);
    taken.push_back(box);
  }

  // --- frame, ticks, labels
  doc.rect(left, top, pw, ph, {colour::frame, 1.0}, {});
  // every labelling of an axis in its own group (the page shows one: units and time switches)
  std::string hidden;
  for (const auto* list : {&x_variants, &y_variants})
    for (std::size_t v = 1; v < list->size(); ++v)
      if (!(*list)[v].css_class.empty()) hidden += (hidden.empty() ? "." : ",.") + (*list)[v].css_class;
  if (!hidden.empty()) doc.raw("<style>" + hidden + "{display:none}</style>");
  doc.begin_group("x-axis");
  for (const AxisUnits& u : x_variants) {
    if (!u.css_class.empty()) doc.begin_group(u.css_class);
    const AxisTicks t = axis_ticks(u, xr, S.x_ticks);
    for (std::size_t i = 0; i < t.data.size(); ++i) {
      doc.line({px(t.data[i]), top + ph}, {px(t.data[i]), top + ph + 5}, {colour::frame, 1.0});
      doc.text({px(t.data[i]), top + ph + f + 6}, t.labels[i], {f - 1, svg::Anchor::middle});
    }
    doc.text({left + 0.5 * pw, S.height_px - 8}, u.label, {f, svg::Anchor::middle, false, colour::text});
    if (!u.css_class.empty()) doc.end_group();
  }
  doc.end_group();
  doc.begin_group("y-axis");
  for (const AxisUnits& u : y_variants) {
    if (!u.css_class.empty()) doc.begin_group(u.css_class);
    const AxisTicks t = axis_ticks(u, yr, S.y_ticks);
    for (std::size_t i = 0; i < t.data.size(); ++i) {
      doc.line({left - 5, py(t.data[i])}, {left, py(t.data[i])}, {colour::frame, 1.0});
      doc.text({left - 8, py(t.data[i]) + 0.35 * f}, t.labels[i], {f - 1, svg::Anchor::end});
    }
    doc.text({16 + 0.5 * f, top + 0.5 * ph}, u.label, {f, svg::Anchor::middle, false, colour::text, -90.0});
    if (!u.css_class.empty()) doc.end_group();
  }
  doc.end_group();
  if (!S.title.empty()) doc.text({left, f + 6}, S.title, {f + 1, svg::Anchor::start, true});

  // --- legend
  if (!items.empty()) {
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
  return doc.str();
}

}  // namespace kt::report
