// The SVG plotting layer against geometry that is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "kicktrack/report/plot2d.hpp"
#include "kicktrack/report/plot3d.hpp"
#include "kicktrack/report/svg_document.hpp"
#include "kicktrack/report/ticks.hpp"
#include "support/xml_check.hpp"

namespace kt::report {
namespace {

using test::parse_xml;

std::vector<std::pair<double, double>> points_of(const test::XmlElement& polyline) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.attr("points"));
  std::string pair;
  while (in >> pair) {
    const auto c = pair.find(',');
    out.emplace_back(std::stod(pair.substr(0, c)), std::stod(pair.substr(c + 1)));
  }
  return out;
}

TEST(Ticks, OneTwoFiveSteps) {
  EXPECT_DOUBLE_EQ(nice_ticks({0.0, 1.0}, 5).step, 0.2);
  EXPECT_DOUBLE_EQ(nice_ticks({0.0, 10.0}, 5).step, 2.0);
  EXPECT_DOUBLE_EQ(nice_ticks({-0.37, 0.81}, 6).step, 0.2);
  const auto t = nice_ticks({-0.37, 0.81}, 6);
  ASSERT_EQ(t.values.size(), 6u);  // -0.2 0 0.2 0.4 0.6 0.8
  EXPECT_NEAR(t.values.front(), -0.2, 1e-12);
  EXPECT_NEAR(t.values.back(), 0.8, 1e-12);
  EXPECT_EQ(tick_label(0.8, 0.2), "0.8");
  EXPECT_EQ(tick_label(-0.25, 0.05), "\u22120.25");
  EXPECT_EQ(tick_label(-1e-17, 0.2), "0");
  EXPECT_EQ(tick_label(10.0, 5.0), "10");
  const Range r = rounded_to_ticks({0.13, 0.91}, 5);
  EXPECT_NEAR(r.min, 0.0, 1e-12);
  EXPECT_NEAR(r.max, 1.0, 1e-12);
}

TEST(Ticks, DegenerateRangesBecomeUsable) {
  const Range r = usable_range({2.0, 2.0});
  EXPECT_LT(r.min, 2.0);
  EXPECT_GT(r.max, 2.0);
  const Range n = usable_range({std::nan(""), 1.0});
  EXPECT_LT(n.min, n.max);
}

TEST(SvgDocument, EscapesTextAndIsWellFormed) {
  svg::Document d(100, 50, "t");
  d.text({1, 2}, "a < b & \"c\"", svg::Font());
  d.begin_group("g", d.clip_rect(0, 0, 10, 10));
  d.circle({5, 5}, 2, svg::Stroke(), svg::Fill("#ff0000"));
  d.end_group();
  const auto root = parse_xml(d.str());
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->attr("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root->find_all("text").at(0)->text, "a < b & \"c\"");
  EXPECT_EQ(root->find_all("clipPath").size(), 1u);
  EXPECT_EQ(root->find_all("g").at(0)->attr("clip-path"), "url(#t-clip0)");
}

TEST(Plot2D, AxesLabelsLegendAndEqualAspect) {
  Plot2DSettings s;
  s.id = "p";
  s.title = "T";
  s.x_label = "x (m)";
  s.y_label = "height z (m)";
  s.equal_aspect = true;
  Plot2D p(s);
  Series line;
  line.label = "IMU";
  line.x = {0.0, 1.0};
  line.y = {0.0, 0.5};
  line.css_class = "imu";
  p.add(line);
  p.add(Span{0.2, 0.4, "#cccccc", "phase", 0.5});
  const auto root = parse_xml(p.svg());
  const std::string text = root->all_text();
  EXPECT_NE(text.find("x (m)"), std::string::npos);
  EXPECT_NE(text.find("height z (m)"), std::string::npos);
  EXPECT_NE(text.find("IMU"), std::string::npos);
  ASSERT_EQ(root->with_class("x-axis").size(), 1u);
  EXPECT_GE(root->with_class("x-axis")[0]->find_all("line").size(), 3u);  // ticks
  ASSERT_EQ(root->with_class("imu").size(), 1u);
  const auto pts = points_of(*root->with_class("imu")[0]->find_all("polyline").at(0));
  ASSERT_EQ(pts.size(), 2u);
  // equal aspect: 1 m along x is as many pixels as 1 m along y (y drawn upwards)
  const double dx = pts[1].first - pts[0].first, dy = pts[0].second - pts[1].second;
  EXPECT_NEAR(dy / dx, 0.5, 0.01);
  EXPECT_EQ(root->with_class("span").size(), 1u);
  EXPECT_EQ(root->with_class("legend").size(), 1u);
}

TEST(Plot2D, NonFiniteValuesBreakTheLine) {
  Plot2DSettings s;
  s.id = "gap";
  Plot2D p(s);
  Series line;
  line.x = {0, 1, 2, 3, 4};
  line.y = {0, 1, std::nan(""), 1, 0};
  line.css_class = "imu";
  p.add(line);
  const auto root = parse_xml(p.svg());
  EXPECT_EQ(root->with_class("imu")[0]->find_all("polyline").size(), 2u);
}

TEST(Plot2D, MinMaxDecimationKeepsThePeak) {
  std::vector<double> x, y;
  for (int i = 0; i < 20000; ++i) {
    x.push_back(i * 1e-3);
    y.push_back(i == 12345 ? 10.0 : std::sin(i * 1e-3));
  }
  const auto keep = decimate_min_max(x, y, 500);
  EXPECT_LE(keep.size(), 2u * 500u + 2u);
  EXPECT_NE(std::find(keep.begin(), keep.end(), 12345u), keep.end());
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), 19999u);
}

TEST(Plot3D, VerticalStaysVerticalAndMarkersAreDrawn) {
  Plot3DSettings s;
  s.id = "p3";
  s.azimuth_deg = -50.0;
  s.elevation_deg = 25.0;
  Plot3D p(s);
  Series3 a;
  a.label = "IMU";
  a.p_world_m = {Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0.5, 1)};
  a.css_class = "imu";
  a.marker_px = 4;
  a.draw_line = false;
  p.add(a);
  p.add_triads({Triad{Vec3(0, 0, 0), Quat::Identity()}, Triad{Vec3(1, 0.5, 1), Quat::Identity()}});
  const auto root = parse_xml(p.svg());
  const auto markers = root->with_class("imu");
  ASSERT_EQ(markers.size(), 1u);
  const auto circles = markers[0]->find_all("circle");
  ASSERT_EQ(circles.size(), 3u);
  // orthographic projection: a vertical segment stays vertical and points up
  EXPECT_NEAR(std::stod(circles[0]->attr("cx")), std::stod(circles[1]->attr("cx")), 0.02);
  EXPECT_GT(std::stod(circles[0]->attr("cy")), std::stod(circles[1]->attr("cy")));
  ASSERT_EQ(root->with_class("triads").size(), 1u);
  EXPECT_EQ(root->with_class("triads")[0]->find_all("line").size(), 6u);
  const std::string text = root->all_text();
  for (const char* label : {"x (m)", "y (m)", "z (m)", "sensor axes x, y, z"})
    EXPECT_NE(text.find(label), std::string::npos) << label;
}

}  // namespace
}  // namespace kt::report
