// Tracker export parsing: the layouts Tracker 5 and 6 write (tracker_reader.hpp).
#include <gtest/gtest.h>

#include "kicktrack/core/error.hpp"
#include "kicktrack/validate/tracker_reader.hpp"

namespace kt::validate {
namespace {

TEST(TrackerReader, Tracker6TabExportWithTrailingDelimiters) {
  const std::string text =
      "\tmass_A\t\t\n"
      "t\tx\ty\t\n"
      "0.000000E0\t1.245987E-1\t-1.328192E-1\n"
      "4.166667E-3\t1.250000E-1\t-1.300000E-1\n";
  const TrackerTrack t = parse_tracker_export(text, "side.txt");
  EXPECT_EQ(t.name, "mass_A");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t_s[1], 4.166667e-3);
  EXPECT_DOUBLE_EQ(t.x_m[0], 0.1245987);
  EXPECT_DOUBLE_EQ(t.y_m[0], -0.1328192);
  EXPECT_EQ(t.line[1], 4u);
}

TEST(TrackerReader, Tracker5NameLineAndSpaceAlignedColumns) {
  const std::string text =
      "cm_A\n"
      "t                x               y\n"
      "0.000000000E0    1.245986911E1   -1.328191643E1\n"
      "3.200000000E-2   1.164289057E1   -1.262051106E1\n";
  TrackerReadSettings s;
  s.scale_to_m = 0.01;  // calibrated in cm
  const TrackerTrack t = parse_tracker_export(text, "cm.txt", s);
  EXPECT_EQ(t.name, "cm_A");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t.x_m[1], 0.1164289057, 1e-12);
  EXPECT_NEAR(t.y_m[1], -0.1262051106, 1e-12);
}

TEST(TrackerReader, CommaDelimitedPlainNumbers) {
  const std::string text = "mass_A\nt,x,y\n0,0.5,1\n0.01,0.52,1.01\n";
  const TrackerTrack t = parse_tracker_export(text, "a.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.x_m[1], 0.52);
  EXPECT_DOUBLE_EQ(t.y_m[1], 1.01);
}

TEST(TrackerReader, SemicolonWithDecimalComma) {
  const std::string text = "mass_A\nt;x;y\n0,000000E0;1,500000E-1;-2,5\n4,166667E-3;1,6E-1;-2,4\n";
  const TrackerTrack t = parse_tracker_export(text, "de.txt");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t_s[1], 4.166667e-3);
  EXPECT_DOUBLE_EQ(t.x_m[0], 0.15);
  EXPECT_DOUBLE_EQ(t.y_m[1], -2.4);
}

TEST(TrackerReader, TabWithDecimalCommaAndExplicitSettings) {
  const std::string text = "mass_A\nt\tx\ty\n0\t1,25\t2,5\n0,1\t1,5\t2,75\n";
  TrackerReadSettings s;
  s.delimiter = Delimiter::tab;
  s.decimal = DecimalSeparator::comma;
  const TrackerTrack t = parse_tracker_export(text, "de.txt", s);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.x_m[1], 1.5);
  // With a point decimal the comma is not a number.
  s.decimal = DecimalSeparator::point;
  EXPECT_THROW(parse_tracker_export(text, "de.txt", s), InputError);
}

TEST(TrackerReader, ExtraColumnsAndUnmarkedFramesSkipped) {
  const std::string text =
      "\tmass_A\t\t\t\t\n"
      "t\tframe\tx\ty\tv\t\n"
      "0.0E0\t1.0E0\t\t\t\n"  // not marked
      "1.0E-2\t2.0E0\t3.0E-1\t4.0E-1\t5.0E0\n"
      "\n"
      "2.0E-2\t3.0E0\t3.1E-1\t4.1E-1\t\n";
  const TrackerTrack t = parse_tracker_export(text, "f.txt");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t_s[0], 0.01);
  EXPECT_DOUBLE_EQ(t.x_m[1], 0.31);
  EXPECT_EQ(t.line[1], 6u);
}

TEST(TrackerReader, MultiTrackChosenByName) {
  const std::string text =
      "#multi:\n"
      "\tmass_A\t\tmass_B\t\t\n"
      "t\tx\ty\tx\ty\t\n"
      "0.0\t1.0\t2.0\t10.0\t20.0\n"
      "0.1\t1.1\t2.1\t\t\n"
      "0.2\t1.2\t2.2\t10.2\t20.2\n";
  TrackerReadSettings s;
  s.track = "mass_B";
  const TrackerTrack b = parse_tracker_export(text, "m.txt", s);
  EXPECT_EQ(b.name, "mass_B");
  EXPECT_EQ(b.tracks_in_file, (std::vector<std::string>{"mass_A", "mass_B"}));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b.x_m[1], 10.2);
  EXPECT_DOUBLE_EQ(b.y_m[1], 20.2);
  s.track = "mass_A";
  const TrackerTrack a = parse_tracker_export(text, "m.txt", s);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a.y_m[2], 2.2);
  // Several tracks and none chosen, or an unknown name: errors that list the names.
  try {
    parse_tracker_export(text, "m.txt");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mass_B"), std::string::npos) << e.what();
  }
  s.track = "mass_C";
  EXPECT_THROW(parse_tracker_export(text, "m.txt", s), InputError);
}

TEST(TrackerReader, MultiTrackCommaWithNamesWithSpaces) {
  const std::string text = "#multi:\n,cm A,,cm B,,\nt,x,y,x,y,\n0.032,30.47,23.79,-26.66,22.55\n";
  TrackerReadSettings s;
  s.track = "cm B";
  const TrackerTrack t = parse_tracker_export(text, "m.csv", s);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_DOUBLE_EQ(t.x_m[0], -26.66);
}

TEST(TrackerReader, DefaultNameWithSpaceFrameAndPixelColumnsCrlfBom) {
  // Tracker's default point-mass name is "mass A"; exports may carry frame and
  // pixel columns; Windows line ends and a byte-order mark.
  const std::string text =
      "\xEF\xBB\xBF,mass A,,,,,\r\n"
      "t,frame,x,y,pixelx,pixely,\r\n"
      "0.000000E0,1.200000E1,1.500000E-1,-2.000000E-2,6.400000E2,3.600000E2,\r\n"
      "8.333333E-3,1.400000E1,,,,,\r\n"
      "1.666667E-2,1.600000E1,1.600000E-1,-1.000000E-2,6.500000E2,3.500000E2,\r\n";
  TrackerReadSettings s;
  s.track = "mass A";
  const TrackerTrack t = parse_tracker_export(text, "e.csv", s);
  EXPECT_EQ(t.name, "mass A");
  ASSERT_EQ(t.size(), 2u);  // the frame without a mark is skipped
  EXPECT_DOUBLE_EQ(t.t_s[1], 1.666667e-2);
  EXPECT_DOUBLE_EQ(t.x_m[1], 0.16);
  EXPECT_DOUBLE_EQ(t.y_m[0], -0.02);
  EXPECT_EQ(t.line[1], 5u);
  // Space-delimited: the name keeps its space.
  const TrackerTrack sp = parse_tracker_export("mass A\nt x y\n0 1 2\n", "s.txt", s);
  EXPECT_EQ(sp.name, "mass A");
}

TEST(TrackerReader, CopiedTableWithoutNameLine) {
  const TrackerTrack t = parse_tracker_export("t\tx\ty\n0\t1\t2\n1\t3\t4\n", "copy.txt");
  EXPECT_TRUE(t.name.empty());
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.y_m[1], 4.0);
}

TEST(TrackerReader, ErrorsNameFileAndLine) {
  const auto line_of = [](const std::string& text) -> std::size_t {
    try {
      parse_tracker_export(text, "bad.txt");
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "bad.txt");
      return e.where().line.value_or(0);
    }
    return 9999;
  };
  EXPECT_EQ(line_of("mass_A\nt\tx\ty\n0\t1\t2\n0.1\tabc\t2\n"), 4u);  // unparseable
  EXPECT_EQ(line_of("mass_A\nt\tx\ty\n0\t1\t2\n0\t1\t2\n"), 4u);      // time does not increase
  EXPECT_EQ(line_of("mass_A\nt\tx\ty\n0\t1\t2\n0.1\t1\t\n"), 4u);     // half a point
  EXPECT_EQ(line_of("mass_A\ntime\tx\ty\n0\t1\t2\n"), 2u);            // not a Tracker header
  EXPECT_EQ(line_of("mass_A\nt\tu\tv\n0\t1\t2\n"), 2u);               // no x, y columns
  EXPECT_THROW(parse_tracker_export("", "empty.txt"), InputError);
  EXPECT_THROW(parse_tracker_export("mass_A\nt\tx\ty\n", "none.txt"), InputError);  // no frames
  TrackerReadSettings s;
  s.scale_to_m = 0.0;
  EXPECT_THROW(parse_tracker_export("mass_A\nt\tx\ty\n0\t1\t2\n", "s.txt", s), InputError);
}

TEST(TrackerReader, OtherColumnNamesAndMissingFile) {
  TrackerReadSettings s;
  s.x_column = "pixelx";
  s.y_column = "pixely";
  const TrackerTrack t = parse_tracker_export("mass_A\nt,x,y,pixelx,pixely\n0,1,2,300,400\n", "p.csv", s);
  EXPECT_DOUBLE_EQ(t.x_m[0], 300.0);
  EXPECT_THROW(read_tracker_export("/nonexistent/side.txt"), InputError);
}

}  // namespace
}  // namespace kt::validate
