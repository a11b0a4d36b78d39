// Layout of every figure the report draws for each of the simulator's scenarios
// (sim/scenarios.cpp; each analyzed as `kicktrack analyze` would): every text's
// box lies inside the SVG's viewBox and over no other text, in both labellings
// the page switches between (km/h and m:ss; m/s and clock time). A text's box is
// estimated from its font size (advance 0.62 em per character, ascent 0.8 em,
// descent 0.25 em: DejaVu Sans, the page's font, is at most this wide for the
// labels' characters), its anchor and its rotation.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <set>

#include "kicktrack/io/read_results.hpp"
#include "kicktrack/io/write_results.hpp"
#include "kicktrack/pipeline/analyze.hpp"
#include "kicktrack/report/report.hpp"
#include "kicktrack/sim/simulate.hpp"
#include "support/temp_dir.hpp"
#include "support/xml_check.hpp"

namespace kt::report {
namespace {

struct Box {
  double x0, y0, x1, y1;
  std::string text;
};

std::size_t code_points(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

/// The visible texts' boxes below `e`; groups of a class in `hidden` are not shown.
void collect(const test::XmlElement& e, const std::set<std::string>& hidden, std::vector<Box>& out) {
  for (const std::string& h : hidden)
    if (e.has_class(h)) return;
  if (e.name == "style" || e.name == "title" || e.name == "defs") return;
  if (e.name == "text" && !e.text.empty()) {
    const double x = std::stod(e.attr("x")), y = std::stod(e.attr("y")), f = std::stod(e.attr("font-size"));
    const double w = 0.62 * f * static_cast<double>(code_points(e.text));
    const std::string anchor = e.attr("text-anchor");
    const double left = anchor == "middle" ? x - 0.5 * w : anchor == "end" ? x - w : x;
    Box b{left, y - 0.8 * f, left + w, y + 0.25 * f, e.text};
    const std::string tr = e.attr("transform");
    if (tr.rfind("rotate(", 0) == 0) {
      double deg = 0, cx = 0, cy = 0;
      std::sscanf(tr.c_str(), "rotate(%lf %lf %lf)", &deg, &cx, &cy);
      if (std::abs(std::abs(deg) - 90.0) < 1e-6) {  // a quarter turn about (cx, cy): swap the extents
        const double s = deg > 0 ? 1.0 : -1.0;
        const double ax = cx - s * (b.y0 - cy), bx = cx - s * (b.y1 - cy);
        const double ay = cy + s * (b.x0 - cx), by = cy + s * (b.x1 - cx);
        b = {std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by), b.text};
      }
    }
    out.push_back(b);
  }
  for (const auto& c : e.children) collect(*c, hidden, out);
}

/// Problems of one SVG: texts outside the viewBox or over each other (by more than 1 px both ways).
std::vector<std::string> layout_problems(const std::string& name, const std::string& svg_text) {
  std::vector<std::string> problems;
  const auto root = test::parse_xml(svg_text);
  double vx, vy, vw, vh;
  if (std::sscanf(root->attr("viewBox").c_str(), "%lf %lf %lf %lf", &vx, &vy, &vw, &vh) != 4)
    return {name + ": no viewBox"};
  for (const std::set<std::string>& hidden :
       {std::set<std::string>{"u-mps", "t-clock"}, std::set<std::string>{"u-kmh", "t-elapsed"}}) {
    std::vector<Box> boxes;
    collect(*root, hidden, boxes);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Box& a = boxes[i];
      if (a.x0 < vx - 0.5 || a.y0 < vy - 0.5 || a.x1 > vx + vw + 0.5 || a.y1 > vy + vh + 0.5)
        problems.push_back(fmt::format("{}: \"{}\" [{:.0f},{:.0f}]-[{:.0f},{:.0f}] outside the {:.0f}x{:.0f} viewBox",
                                       name, a.text, a.x0, a.y0, a.x1, a.y1, vw, vh));
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const Box& b = boxes[j];
        const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
        if (w > 1.0 && h > 1.0) problems.push_back(fmt::format("{}: \"{}\" over \"{}\"", name, a.text, b.text));
      }
    }
  }
  return problems;
}

/// Every SVG of a report: the files, and the ones inside kicks/kick<N>.js.
std::vector<std::pair<std::string, std::string>> svgs_of(const RenderedReport& r) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, text] : r.files)
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".svg") == 0)
      out.push_back({name, text.substr(text.find("<svg"))});
  return out;
}

TEST(ReportLayout, EveryFigureOfEveryScenarioHasItsTextsInsideAndApart) {
  const auto dir = test::fresh_temp_dir("kicktrack-layout-", "all", true);
  std::size_t figures = 0, scenarios = 0;
  std::vector<std::string> problems;
  for (const sim::Scenario& sc : sim::scenarios()) {
    const sim::Simulation simulated = sim::simulate(1, sc.settings);
    const Analysis a = analyze(simulated.recording, AnalyzeSettings{});
    io::AnalysisResult r;
    r.method = "smoothed";
    r.sample_rate_hz = a.recording.nominal_rate_hz;
    r.recording = &a.recording;
    r.reconstruction = &a.reconstruction;
    r.kicks = a.kicks;
    r.plausibility = a.plausibility;
    r.session.session_date = "2026-03-01T09:30:00";  // both time labellings
    r.warnings = a.warnings;
    r.write_attitude = r.write_signals = true;
    const auto out = dir / sc.name;
    io::write_analysis(r, out);
    const io::AnalysisDir back = io::read_analysis_dir(out);
    ReportSettings s;
    s.inline_kicks_max = 1000;  // every kick's figures as files
    for (const auto& [name, svg] : svgs_of(render_report(back, nullptr, s))) {
      const auto p = layout_problems(sc.name + "/" + name, svg);
      problems.insert(problems.end(), p.begin(), p.end());
      ++figures;
    }
    ++scenarios;
  }
  EXPECT_GE(scenarios, 7u);
  EXPECT_GE(figures, 7u * 8u);
  std::string all;
  for (std::size_t i = 0; i < std::min<std::size_t>(problems.size(), 40); ++i) all += problems[i] + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems in " << figures << " figures:\n" << all;
}

TEST(ReportLayout, TheCheckFindsAnOverlapAndATextOutside) {
  const std::string svg =
      R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 50" width="100" height="50">)"
      R"(<text x="10" y="20" font-size="12" text-anchor="start">abc</text>)"
      R"(<text x="14" y="22" font-size="12" text-anchor="start">def</text>)"
      R"(<text x="95" y="40" font-size="12" text-anchor="start">cut</text>)"
      R"(<g class="u-mps"><text x="10" y="45" font-size="12" text-anchor="start">hidden in one</text></g></svg>)";
  const auto p = layout_problems("t", svg);
  bool over = false, outside = false;
  for (const auto& s : p) {
    over = over || s.find("\"abc\" over \"def\"") != std::string::npos;
    outside = outside || s.find("\"cut\"") != std::string::npos;
  }
  EXPECT_TRUE(over && outside) << p.size();
}

}  // namespace
}  // namespace kt::report
