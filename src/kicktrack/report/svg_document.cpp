#include "kicktrack/report/svg_document.hpp"

#include <fmt/format.h>
#include <cassert>
#include <cmath>

namespace kt::report::svg {
namespace {

std::string stroke_attrs(const Stroke& s) {
  std::string a = fmt::format(R"( stroke="{}" stroke-width="{}")", s.colour, num(s.width_px));
  if (!s.dash.empty()) a += fmt::format(R"( stroke-dasharray="{}")", s.dash);
  if (s.opacity < 1.0) a += fmt::format(R"( stroke-opacity="{}")", num(s.opacity));
  return a;
}

std::string fill_attrs(const Fill& f) {
  std::string a = fmt::format(R"( fill="{}")", f.colour);
  if (f.opacity < 1.0) a += fmt::format(R"( fill-opacity="{}")", num(f.opacity));
  return a;
}

std::string points_attr(const std::vector<Point>& pts) {
  std::string s;
  s.reserve(pts.size() * 14);
  for (const auto& p : pts) {
    if (!s.empty()) s += ' ';
    s += num(p.x);
    s += ',';
    s += num(p.y);
  }
  return s;
}

}  // namespace

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double value) {
  if (!std::isfinite(value)) return "0";
  std::string s = fmt::format("{:.2f}", value);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

Document::Document(double width_px, double height_px, std::string id)
    : width_px_(width_px), height_px_(height_px), id_(std::move(id)) {}

void Document::line(Point a, Point b, const Stroke& stroke) {
  body_ += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}"{}/>)", num(a.x), num(a.y), num(b.x), num(b.y),
                       stroke_attrs(stroke));
  body_ += '\n';
}

void Document::polyline(const std::vector<Point>& points, const Stroke& stroke) {
  if (points.size() < 2) return;
  // a point within 1 px of the last one kept adds nothing visible under a stroke of
  // 1-2 px: the text stays bounded by the figure's size, whatever the sample rate
  std::vector<Point> kept;
  kept.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool last = i + 1 == points.size();
    const double dx = kept.empty() ? 0.0 : points[i].x - kept.back().x;
    const double dy = kept.empty() ? 0.0 : points[i].y - kept.back().y;
    if (!kept.empty() && !last && dx * dx + dy * dy < 1.0) continue;
    kept.push_back(points[i]);
  }
  body_ += fmt::format(R"(<polyline fill="none" stroke-linejoin="round" points="{}"{}/>)", points_attr(kept),
                       stroke_attrs(stroke));
  body_ += '\n';
}

void Document::polygon(const std::vector<Point>& points, const Stroke& stroke, const Fill& fill) {
  body_ += fmt::format(R"(<polygon points="{}"{}{}/>)", points_attr(points), stroke_attrs(stroke), fill_attrs(fill));
  body_ += '\n';
}

void Document::rect(double x, double y, double w, double h, const Stroke& stroke, const Fill& fill) {
  body_ += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}"{}{}/>)", num(x), num(y), num(std::max(w, 0.0)),
                       num(std::max(h, 0.0)), stroke_attrs(stroke), fill_attrs(fill));
  body_ += '\n';
}

void Document::circle(Point c, double r, const Stroke& stroke, const Fill& fill) {
  body_ += fmt::format(R"(<circle cx="{}" cy="{}" r="{}"{}{}/>)", num(c.x), num(c.y), num(r), stroke_attrs(stroke),
                       fill_attrs(fill));
  body_ += '\n';
}

void Document::text(Point at, const std::string& content, const Font& font) {
  const char* anchor = font.anchor == Anchor::start ? "start" : font.anchor == Anchor::middle ? "middle" : "end";
  std::string attrs = fmt::format(R"( x="{}" y="{}" font-size="{}" text-anchor="{}" fill="{}")", num(at.x), num(at.y),
                                  num(font.size_px), anchor, font.colour);
  if (font.bold) attrs += R"( font-weight="bold")";
  if (!font.baseline.empty()) attrs += fmt::format(R"( dominant-baseline="{}")", font.baseline);
  if (font.halo) attrs += R"( stroke="#ffffff" stroke-width="3" stroke-linejoin="round" paint-order="stroke")";
  if (font.rotate_deg != 0.0)
    attrs += fmt::format(R"~( transform="rotate({} {} {})")~", num(font.rotate_deg), num(at.x), num(at.y));
  body_ += fmt::format("<text{}>{}</text>\n", attrs, escape(content));
}

void Document::begin_group(const std::string& css_class, const std::string& clip_id) {
  std::string attrs;
  if (!css_class.empty()) attrs += fmt::format(R"( class="{}")", escape(css_class));
  if (!clip_id.empty()) attrs += fmt::format(R"~( clip-path="url(#{})")~", clip_id);
  body_ += fmt::format("<g{}>\n", attrs);
  ++open_groups_;
}

void Document::end_group() {
  assert(open_groups_ > 0 && "end_group() without begin_group()");
  body_ += "</g>\n";
  --open_groups_;
}

std::string Document::clip_rect(double x, double y, double w, double h) {
  // Ids must be unique across all figures inlined into one HTML page: they
  // derive from the document's own id.
  const std::string id = fmt::format("{}-clip{}", id_, next_id_++);
  defs_ += fmt::format(R"(<clipPath id="{}"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>)", id, num(x),
                       num(y), num(w), num(h));
  defs_ += '\n';
  return id;
}

void Document::title(const std::string& content) { body_ += fmt::format("<title>{}</title>\n", escape(content)); }

void Document::raw(const std::string& element) {
  body_ += element;
  body_ += '\n';
}

std::string Document::str() const {
  assert(open_groups_ == 0 && "unclosed <g>");
  std::string out = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" id="{}" class="kt-figure" width="{}" height="{}" viewBox="0 0 {} {}" )"
      R"(font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)",
      escape(id_), num(width_px_), num(height_px_), num(width_px_), num(height_px_));
  out += '\n';
  out += fmt::format(R"(<rect x="0" y="0" width="{}" height="{}" fill="#ffffff"/>)", num(width_px_), num(height_px_));
  out += '\n';
  if (!defs_.empty()) out += "<defs>\n" + defs_ + "</defs>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

}  // namespace kt::report::svg

namespace kt::report {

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

}  // namespace kt::report
