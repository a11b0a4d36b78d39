// The kick figures and the page, on the analytic session (analytic_kick.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "kicktrack/core/error.hpp"
#include "kicktrack/report/comparison_figures.hpp"
#include "kicktrack/report/kick_figures.hpp"
#include "kicktrack/report/overlay_frame.hpp"
#include "kicktrack/report/report.hpp"
#include "support/analytic_kick.hpp"
#include "support/temp_dir.hpp"
#include "support/xml_check.hpp"

namespace kt::report {
namespace {

namespace fs = std::filesystem;
using test::parse_xml;

const Figure& by_stem(const std::vector<Figure>& figs, const std::string& stem) {
  for (const auto& f : figs)
    if (f.file_stem == stem) return f;
  throw std::runtime_error("no figure " + stem);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) { return kt::test::fresh_temp_dir("kicktrack-report-test-", name, true); }

/// Validation samples: video = IMU + a known bias and alternating noise on each axis.
ValidationData synthetic_validation(const io::AnalysisDir& a) {
  ValidationData v;
  v.dir = "synthetic";
  const Vec3 bias(0.01, -0.02, 0.005);
  for (std::size_t i = 0; i < a.trajectory.size(); i += 2) {
    const double sign = (i / 2) % 2 ? 1.0 : -1.0;
    v.samples.t_s.push_back(a.trajectory.t_s[i]);
    v.samples.p_imu_m.push_back(a.trajectory.p_world_m[i]);
    v.samples.p_video_m.push_back(a.trajectory.p_world_m[i] - bias + sign * Vec3(0.003, 0.003, 0.003));
    v.samples.v_imu_mps.push_back(a.trajectory.v_world_mps[i]);
    v.samples.v_video_mps.push_back(a.trajectory.v_world_mps[i]);
  }
  return v;
}

TEST(KickFigures, MarkersSitAtTheKnownPeakAndBackswingTop) {
  const auto a = test::analytic_kick_session();
  ASSERT_EQ(a.kicks.size(), 2u);
  ReportSettings s;
  const auto figs = kick_figures(a, 0, nullptr, s);
  for (const char* stem : {"kick1_trajectory_3d", "kick1_side_view", "kick1_top_view", "kick1_speed",
                           "kick1_acceleration", "kick1_angular_rate"})
    EXPECT_NO_THROW(by_stem(figs, stem)) << stem;
  EXPECT_THROW(by_stem(figs, "kick1_bland_altman"), std::runtime_error);  // no validation

  // side view: the backswing marker is the highest point of the IMU path (smallest y in px)
  const auto side = parse_xml(by_stem(figs, "kick1_side_view").svg);
  const auto path = side->with_class("imu").at(0)->find_all("polyline").at(0)->attr("points");
  double min_y = 1e9;
  std::istringstream in(path);
  std::string pt;
  while (in >> pt) min_y = std::min(min_y, std::stod(pt.substr(pt.find(',') + 1)));
  const auto top = side->with_class("backswing-marker").at(0)->find_all("polygon").at(0)->attr("points");
  // triangle marker: first vertex is 1.2 r above the centre
  const double top_y = std::stod(top.substr(top.find(',') + 1)) + 1.2 * 6.5;
  EXPECT_NEAR(top_y, min_y, 0.6);
  const std::string text = side->all_text();
  EXPECT_NE(text.find("along the kick direction (m)"), std::string::npos);
  EXPECT_NE(text.find("height z (m)"), std::string::npos);
  EXPECT_NE(text.find("peak speed"), std::string::npos);
  EXPECT_EQ(side->with_class("peak-marker").size(), 1u);

  // 3D: markers, triads (3 lines each), axis labels
  const auto d3 = parse_xml(by_stem(figs, "kick1_trajectory_3d").svg);
  EXPECT_EQ(d3->with_class("peak-marker").size(), 1u);
  EXPECT_EQ(d3->with_class("backswing-marker").size(), 1u);
  EXPECT_EQ(d3->with_class("triads").at(0)->find_all("line").size(), 3u * static_cast<std::size_t>(s.triads_per_kick));
  EXPECT_EQ(d3->with_class("imu").at(0)->find_all("polyline").size(), 1u);

  // speed: three phases shaded, in order, and units on both axes
  const auto sp = parse_xml(by_stem(figs, "kick1_speed").svg);
  const auto spans = sp->with_class("span");
  ASSERT_EQ(spans.size(), 3u);
  const std::string st = sp->all_text();
  for (const char* l : {"backswing", "forward swing", "follow-through", "time (s)", "speed (m/s)"})
    EXPECT_NE(st.find(l), std::string::npos) << l;
  double last_x = -1;
  for (const auto* g : spans) {
    const double x = std::stod(g->find_all("rect").at(0)->attr("x"));
    EXPECT_GT(x, last_x);
    last_x = x;
  }
}

TEST(KickFigures, SaturatedSamplesAreMarked) {
  const auto a = test::analytic_kick_session();
  ReportSettings s;
  const KickWindow w = kick_window(a, 0, s);
  std::size_t expected = 0;  // saturated accel axis-samples in the window
  for (std::size_t i = w.first; i <= w.last; ++i)
    for (int ax = 0; ax < 3; ++ax) expected += (a.saturated[i] >> ax) & 1u;
  ASSERT_GT(expected, 0u) << "the analytic kick should exceed 16 g somewhere";
  const auto acc = parse_xml(by_stem(kick_figures(a, 0, nullptr, s), "kick1_acceleration").svg);
  const auto sat = acc->with_class("saturated");
  ASSERT_EQ(sat.size(), 1u);
  EXPECT_EQ(sat[0]->find_all("path").size(), expected);
  EXPECT_NE(acc->all_text().find("acceleration (m/s²)"), std::string::npos);
  EXPECT_EQ(acc->with_class("ref-line").size(), 2u);  // +- full scale

  // read back from files the full scale is unknown: the saturated samples give it
  auto b = a;
  b.signals.accel_full_scale_mps2.reset();
  const auto acc_b = parse_xml(by_stem(kick_figures(b, 0, nullptr, s), "kick1_acceleration").svg);
  ASSERT_EQ(acc_b->with_class("ref-line").size(), 2u);
  EXPECT_NE(acc_b->all_text().find("full scale (saturated samples)"), std::string::npos);
  // both lines sit where the known full scale put them
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(acc_b->with_class("ref-line")[i]->find_all("line").at(0)->attr("y1"),
              acc->with_class("ref-line")[i]->find_all("line").at(0)->attr("y1"));
}

TEST(KickFigures, ValidationOverlayAndBlandAltman) {
  const auto a = test::analytic_kick_session();
  const auto v = synthetic_validation(a);
  const auto figs = kick_figures(a, 1, &v, ReportSettings{});
  const auto side = parse_xml(by_stem(figs, "kick2_side_view").svg);
  EXPECT_EQ(side->with_class("video").size(), 1u);
  EXPECT_EQ(side->with_class("imu").size(), 1u);
  const auto ba = parse_xml(by_stem(figs, "kick2_bland_altman").svg);
  EXPECT_EQ(ba->find_all("svg").size(), 4u);  // the figure and three panels
  const std::string text = ba->all_text();
  EXPECT_NE(text.find("bias +0.010 m"), std::string::npos) << text;
  EXPECT_NE(text.find("bias −0.020 m"), std::string::npos);
  EXPECT_NE(text.find("IMU − video z (m)"), std::string::npos);
  EXPECT_FALSE(ba->with_class("ba-points").empty());
  // the time overlay: three panels, IMU and video in each
  const auto ov = parse_xml(by_stem(figs, "kick2_video_overlay").svg);
  EXPECT_EQ(ov->find_all("svg").size(), 4u);
  EXPECT_EQ(ov->with_class("imu").size(), 3u);
  EXPECT_EQ(ov->with_class("video").size(), 3u);
  EXPECT_NE(ov->all_text().find("position z (m)"), std::string::npos);
}

TEST(OverlayFrame, RecoversAKnownTurnAndShift) {
  // the aligned samples are in a frame turned by psi about z and shifted:
  //   p_video_frame = R_z(psi)^T (p_analysis - t)
  const auto a = test::analytic_kick_session(test::one_kick());
  const double psi = 0.7;
  const Vec3 t(0.4, -1.2, 0.05), bias(0.01, -0.02, 0.005);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix();
  ValidationData v;
  for (std::size_t i = 0; i < a.trajectory.size(); i += 3) {
    const Vec3 p_frame = R.transpose() * (a.trajectory.p_world_m[i] - t);
    v.samples.t_s.push_back(a.trajectory.t_s[i]);
    v.samples.p_imu_m.push_back(p_frame);
    v.samples.p_video_m.push_back(p_frame - bias);
  }
  const auto map = prepare_overlay(v, a.trajectory);
  ASSERT_TRUE(map.has_value());
  EXPECT_NEAR(map->yaw_rad, psi, 1e-9);
  EXPECT_NEAR((map->t_m - t).norm(), 0.0, 1e-9);
  EXPECT_LT(map->rms_residual_m, 1e-9);
  ASSERT_EQ(v.samples.p_video_overlay_m.size(), v.samples.size());
  for (std::size_t j = 0; j < v.samples.size(); ++j)
    EXPECT_NEAR((v.samples.p_video_overlay_m[j] - (a.trajectory.p_world_m[3 * j] - R * bias)).norm(), 0.0, 1e-9);
  ASSERT_FALSE(v.notes.empty());
  EXPECT_NE(v.notes.back().find("40.1°"), std::string::npos) << v.notes.back();

  // no overlap in time: no map, and a note saying so
  ValidationData late = v;
  late.notes.clear();
  late.samples.p_video_overlay_m.clear();
  for (double& time : late.samples.t_s) time += 1000.0;
  EXPECT_FALSE(prepare_overlay(late, a.trajectory).has_value());
  EXPECT_TRUE(late.samples.p_video_overlay_m.empty());
  EXPECT_EQ(late.notes.size(), 1u);
}

TEST(ComparisonFigures, MedianPeaksAtZeroAndTheSessionFiguresAreThere) {
  const auto a = test::analytic_kick_session();
  std::vector<KickCurves> curves;
  for (std::size_t k = 0; k < a.kicks.size(); ++k) curves.push_back(kick_curves(a, k));
  const auto figs = comparison_figures(a, ReportSettings{}, curves);
  ASSERT_EQ(figs.size(), 6u);
  for (const char* stem : {"kicks_peak_speed_time", "kicks_backswing_time", "kicks_peak_speed_hist",
                           "kicks_backswing_hist", "kicks_speed", "kicks_height"})
    EXPECT_NO_THROW(parse_xml(by_stem(figs, stem).svg)) << stem;
  const auto sp = parse_xml(by_stem(figs, "kicks_speed").svg);
  // no legend of every kick: the median, the band and the selected kick
  EXPECT_EQ(sp->all_text().find("kick 2"), std::string::npos);
  EXPECT_NE(sp->all_text().find("median of 2 kicks"), std::string::npos);
  EXPECT_NE(sp->all_text().find("time from peak speed (s)"), std::string::npos);
  EXPECT_NE(sp->all_text().find("speed (km/h)"), std::string::npos);
  EXPECT_NE(sp->all_text().find("speed (m/s)"), std::string::npos);
  EXPECT_EQ(sp->with_class("kt-highlight").size(), 1u);
  // the median's highest point (smallest y in px) is at t - t_peak = 0: the x of tick label "0"
  const auto median = sp->with_class("median");
  ASSERT_EQ(median.size(), 1u);
  double best_y = 1e9, best_x = 0;
  for (const auto* pl : median[0]->find_all("polyline")) {
    std::istringstream in(pl->attr("points"));
    std::string pt;
    while (in >> pt) {
      const double y = std::stod(pt.substr(pt.find(',') + 1));
      if (y < best_y) best_y = y, best_x = std::stod(pt.substr(0, pt.find(',')));
    }
  }
  double zero_x = -1;
  for (const auto* g : sp->with_class("x-axis"))
    for (const auto* t : g->find_all("text"))
      if (t->text == "0") zero_x = std::stod(t->attr("x"));
  ASSERT_GT(zero_x, 0);
  EXPECT_NEAR(best_x, zero_x, 8.0);  // one grid step of 10 ms is ~6 px
  // the curves of the page's highlight: one per kick, on the grid
  ASSERT_EQ(curves[0].speed_mps.size(), comparison_grid_s().size());
  const auto peak = std::max_element(curves[0].speed_mps.begin(), curves[0].speed_mps.end());
  EXPECT_NEAR(comparison_grid_s()[static_cast<std::size_t>(peak - curves[0].speed_mps.begin())], 0.0, 0.011);
  EXPECT_NEAR(*peak, a.kicks[0].peak_speed_mps, 0.05 * a.kicks[0].peak_speed_mps);
  // one kick: its own figures say it all
  const auto one = test::analytic_kick_session(test::one_kick());
  EXPECT_TRUE(comparison_figures(one, ReportSettings{}, {kick_curves(one, 0)}).empty());
}

TEST(BlandAltman, KnownBiasAndLimits) {
  // d = 0.01 +- 0.003 alternating: mean 0.01, SD = 0.003 * sqrt(n / (n - 1))
  std::vector<double> imu, video;
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    imu.push_back(1.0 + i * 0.01);
    video.push_back(imu.back() - 0.01 - (i % 2 ? 0.003 : -0.003));
  }
  const auto b = bland_altman(imu, video);
  const double sd = 0.003 * std::sqrt(n / (n - 1.0));
  EXPECT_NEAR(b.bias_m, 0.01, 1e-12);
  EXPECT_NEAR(b.loa_upper_m, 0.01 + 1.96 * sd, 1e-12);
  EXPECT_NEAR(b.loa_lower_m, 0.01 - 1.96 * sd, 1e-12);
  EXPECT_DOUBLE_EQ(*b.outside_pct, 0.0);
}

TEST(Report, SelfContainedPageAndSvgFiles) {
  const auto a = test::analytic_kick_session();
  const fs::path out = fresh_dir("page");
  const auto files = write_report(a, nullptr, out, ReportSettings{});
  EXPECT_EQ(files.svgs.size(), 1u + 6u + 2u * 6u);  // session speed, six session figures, six per kick
  EXPECT_EQ(files.kick_scripts, 0u);
  for (const auto& f : files.svgs) EXPECT_NO_THROW(parse_xml(slurp(f))) << f;
  const std::string html = slurp(files.html);
  EXPECT_LT(html.size(), 1500u * 1024u);
  EXPECT_EQ(html.size(), files.html_bytes);
  // nothing to fetch: no external scripts, styles, images or fonts
  for (const char* bad : {"src=\"http", "href=\"http", "url(http", "@import", "<link", "src=\"//"})
    EXPECT_EQ(html.find(bad), std::string::npos) << bad;
  EXPECT_NE(html.find("id=\"kt-data\""), std::string::npos);
  EXPECT_NE(html.find("class=\"kt-viewer\" data-kick=\"1\""), std::string::npos);
  EXPECT_NE(html.find("window.ktViewers"), std::string::npos);
  EXPECT_NE(html.find("mean ± SD"), std::string::npos);  // the comparison row for two kicks
  EXPECT_NE(html.find("id=\"comparison\""), std::string::npos);
  EXPECT_NE(html.find("kick1_speed.svg</a>"), std::string::npos);  // captions link to the files
  EXPECT_NE(html.find("data-view=\"side\""), std::string::npos);
  // the script data must not be able to close its <script> element early
  const auto data_at = html.find("id=\"kt-data\">");
  const auto data_end = html.find("</script>", data_at);
  EXPECT_EQ(html.substr(data_at, data_end - data_at).find("</"), std::string::npos);
}

TEST(Report, ALongSessionLoadsEachKickDetailOnDemand) {
  const auto a = test::analytic_kick_session();
  const fs::path out = fresh_dir("lazy");
  ReportSettings s;
  s.inline_kicks_max = 1;  // two kicks: more than inline
  const auto files = write_report(a, nullptr, out, s);
  EXPECT_EQ(files.kick_scripts, 2u);
  EXPECT_EQ(files.svgs.size(), 1u + 6u);  // the session's figures only: each kick's are in its script
  const std::string html = slurp(files.html);
  EXPECT_EQ(html.find("id=\"kick1\""), std::string::npos);  // no detail in the page
  EXPECT_NE(html.find("window.ktLazyKicks = true"), std::string::npos);
  EXPECT_NE(html.find("data-kick=\"2\""), std::string::npos);  // the table's row
  const std::string js = slurp(out / "kicks" / "kick2.js");
  ASSERT_EQ(js.rfind("window.ktKickDetail(2, \"", 0), 0u) << js.substr(0, 80);
  EXPECT_NE(js.find("id=\\\"kick2\\\""), std::string::npos);   // the section, as a JSON string
  EXPECT_NE(js.find("{\"id\":\"kick2\""), std::string::npos);  // its 3D view data
  EXPECT_EQ(js.find("</script"), std::string::npos);
  // the same folder with every kick inline: the scripts are gone
  write_report(a, nullptr, out, ReportSettings{});
  EXPECT_FALSE(fs::exists(out / "kicks"));
}

TEST(Report, ARewriteLeavesNoFigureOfTheEarlierReport) {
  const fs::path out = fresh_dir("rewrite");
  write_report(test::analytic_kick_session(), nullptr, out, ReportSettings{});
  ASSERT_TRUE(fs::exists(out / "kick2_speed.svg"));
  std::ofstream(out / "notes.svg") << "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n";  // put into the report's folder
  const auto files = write_report(test::analytic_kick_session(test::one_kick()), nullptr, out, ReportSettings{});
  EXPECT_FALSE(fs::exists(out / "kick2_speed.svg"));
  EXPECT_FALSE(fs::exists(out / "kicks_speed.svg"));  // one kick: no comparison
  EXPECT_TRUE(fs::exists(out / "kick1_speed.svg"));
  EXPECT_FALSE(fs::exists(out / "notes.svg"));  // the folder is replaced whole (io/atomic_dir.hpp)
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(out)) svgs += e.path().extension() == ".svg";
  EXPECT_EQ(svgs, files.svgs.size());

  ReportSettings page_only;
  page_only.write_svg_files = false;  // no SVG files: the page must not link to any
  const auto page =
      write_report(test::analytic_kick_session(test::one_kick()), nullptr, fresh_dir("page-only"), page_only);
  EXPECT_TRUE(page.svgs.empty());
  EXPECT_EQ(slurp(page.html).find(".svg</a>"), std::string::npos);
}

TEST(Report, RejectsBadSettingsAndEmptyTrajectory) {
  ReportSettings s;
  s.view_max_points = 1;
  EXPECT_THROW(s.validate(), InputError);
  io::AnalysisDir empty;
  EXPECT_THROW(write_report(empty, nullptr, fresh_dir("empty"), ReportSettings{}), InputError);
}

TEST(ValidationData, ABatchFillsEveryKick) {
  // a batch of two kicks of one analysis, given out of order: kick 2 first, then kick 1
  const fs::path d = fresh_dir("validation-batch");
  std::ofstream(d / "validation.json") << R"({"kicks": [
      {"kick": 2, "peak_speed_imu_mps": 9.0, "peak_speed_video_mps": 8.0, "peak_speed_error_pct": 12.5,
       "warnings": [{"code": "weak_speed_correlation", "message": "the video speed matches kick 2 only with r = 0.8"}]},
      {"kick": 1, "peak_speed_imu_mps": 7.0, "peak_speed_video_mps": 7.1, "peak_speed_error_pct": -1.4}],
    "summary": {"kicks": 2, "peak_speed_imu_mps": 8.0, "peak_speed_video_mps": 7.55, "peak_speed_abs_error_pct": 7.0}})";
  const std::string head = "t_imu_s,t_video_s,in_kick,x_imu_m,y_imu_m,z_imu_m,x_video_m,y_video_m,z_video_m\n";
  std::ofstream(d / "aligned_1.csv") << head << "2.0,2.1,1,0,0,0,0,0,0\n2.01,2.11,1,0,0,0.1,0,0,0.1\n";
  std::ofstream(d / "aligned_2.csv") << head << "1.0,1.1,1,0,0,0,0,0,0\n";
  const auto v = read_validation_dir(d);
  EXPECT_DOUBLE_EQ(*v.overall.number("peak_speed_abs_error_pct"), 7.0);  // the summary, not dashes
  ASSERT_EQ(v.per_kick_index, (std::vector<std::size_t>{1, 0}));
  ASSERT_NE(v.for_kick(0), nullptr);
  EXPECT_DOUBLE_EQ(*v.for_kick(0)->number("peak_speed_imu_mps"), 7.0);
  EXPECT_DOUBLE_EQ(*v.for_kick(1)->number("peak_speed_imu_mps"), 9.0);
  EXPECT_EQ(v.for_kick(2), nullptr);
  ASSERT_EQ(v.for_kick(1)->warnings.size(), 1u);
  // every aligned_<N>.csv, each row tagged with its entry's kick (0-based)
  ASSERT_EQ(v.samples.size(), 3u);
  EXPECT_EQ(v.samples.kick, (std::vector<int>{1, 1, 0}));
}

TEST(ValidationData, ReadsJsonAndAlignedCsv) {
  const fs::path d = fresh_dir("validation");
  std::ofstream(d / "validation.json") << R"({"time_offset_s": 0.25, "position_rmse_m": 0.07,
    "peak_speed_imu_mps": 7.4, "peak_speed_video_mps": 7.1, "peak_speed_error_pct": 4.2,
    "bland_altman": {"x": {"bias_m": 0.01, "loa_lower_m": -0.02, "loa_upper_m": 0.04, "outside_pct": 4.17},
                     "z": {"bias_m": -0.003, "loa_lower_m": -0.01, "loa_upper_m": 0.004}}})";
  std::ofstream(d / "aligned_samples.csv") << "t_s,imu_x_m,imu_y_m,imu_z_m,video_x_m,video_y_m,video_z_m\n"
                                              "0.0,1,2,3,1.1,2.1,3.1\n0.01,1,2,3,,2,3\n";
  const auto v = read_validation_dir(d);
  EXPECT_DOUBLE_EQ(*v.overall.number("time_offset_s"), 0.25);
  ASSERT_TRUE(v.overall.bland_altman[0].has_value());
  EXPECT_DOUBLE_EQ(*v.overall.bland_altman[0]->outside_pct, 4.17);
  EXPECT_FALSE(v.overall.bland_altman[1].has_value());
  EXPECT_FALSE(v.overall.bland_altman[2]->outside_pct.has_value());
  ASSERT_EQ(v.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(v.samples.p_video_m[0].z(), 3.1);
  EXPECT_TRUE(std::isnan(v.samples.p_video_m[1].x()));
  EXPECT_TRUE(v.samples.v_imu_mps.empty());

  std::ofstream(d / "aligned_samples.csv")
      << "t_s,imu_x_m,imu_y_m,imu_z_m,video_x_m,video_y_m,video_z_m\n0,1,2,3,4,five,6\n";
  try {
    read_validation_dir(d);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2u);
    EXPECT_NE(std::string(e.what()).find("video_y_m"), std::string::npos);
  }
  fs::remove(d / "validation.json");
  EXPECT_THROW(read_validation_dir(d), InputError);
}

}  // namespace
}  // namespace kt::report
