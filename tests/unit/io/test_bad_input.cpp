// Each bad input gives a kt::InputError naming the file, the line and what
// was expected (docs/input-formats.md, "Warnings and errors").
#include <gtest/gtest.h>

#include <string>

#include "kicktrack/io/read.hpp"
#include "support/io_test_util.hpp"

namespace kt::io {
namespace {

using test::expect_input_error;
using test::TempFile;

const std::string kXioHeader =
    "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y (g),"
    "Accelerometer Z (g)\n";
const std::string kXioRow = "0.1,0.5,-0.2,0.1,0.01,-0.02,0.99\n";

std::string xio_rows(int n) {
  std::string s = kXioHeader;
  for (int i = 0; i < n; ++i) s += std::to_string(0.01 * i) + ",0.5,-0.2,0.1,0.01,-0.02,0.99\n";
  return s;
}

void expect_file_error(const std::string& name, const std::string& content, std::size_t line, const std::string& text,
                       const ReadSettings& s = {}) {
  const TempFile f(name, content);
  expect_input_error([&] { (void)read_recording(f.path(), s); }, f.path(), line, text);
}

TEST(BadInput, NonNumericField) {
  expect_file_error("bad.csv", xio_rows(2) + "0.03,0.5,abc,0.1,0.01,-0.02,0.99\n", 4, "field 3 'abc' is not a number");
  ReadSettings s;
  s.rate_hz = 100.0;
  expect_file_error("bad.txt", "0.1 0.2 9.8 0.01 0.02 0.03\n0.1 0.2 9.8 0.01 x0.02 0.03\n", 2,
                    "'x0.02' is not a number", s);
  expect_file_error("bad2.csv", xio_rows(1) + "0.02,0.5,1.5e,0.1,0.01,-0.02,0.99\n", 3, "not a number");
}

TEST(BadInput, WrongNumberOfColumns) {
  expect_file_error("cols.csv",
                    xio_rows(3) + "0.04,0.5,-0.2,0.1,0.01,-0.02,0.99,7\n" + xio_rows(1).substr(kXioHeader.size()), 5,
                    "8 fields but 7 expected");
  ReadSettings s;
  s.rate_hz = 100.0;
  expect_file_error("cols.txt", "1,2,9.8,0,0,0\n1,2,9.8,0,0\n1,2,9.8,0,0,0\n", 2, "5 fields but 6 expected", s);
  expect_file_error("few.txt", "1,2,9.8,0,0\n1,2,9.8,0,0\n", 1, "found 5 numeric columns", s);
}

TEST(BadInput, NanOrInf) {
  expect_file_error("nan.csv", xio_rows(2) + "0.03,nan,-0.2,0.1,0.01,-0.02,0.99\n", 4, "'nan' is NaN, infinite");
  expect_file_error("inf.csv", xio_rows(1) + "0.03,0.5,-0.2,0.1,-inf,-0.02,0.99\n", 3, "'-inf' is NaN, infinite");
  expect_file_error("big.csv", xio_rows(1) + "0.03,0.5,-0.2,0.1,1e999,-0.02,0.99\n", 3, "out of range");
  // a NaN on the first row is data with an error, not a header
  ReadSettings s;
  s.rate_hz = 100.0;
  expect_file_error("nan.txt", "NaN,0,9.8,0,0,0\n0,0,9.8,0,0,0\n", 1, "is NaN", s);
}

TEST(BadInput, HexWordOfWrongLengthOrNotHex) {
  const std::string ok = "0000 0000 0400 0000 0000 0000\n";
  expect_file_error("len.hex", ok + ok + "0000 FFC 0400 0000 0000 0000\n", 3, "hex word 2 'FFC' has 3 digits");
  expect_file_error("len5.hex", ok + "0000 0000 0400 0000 0000 00000\n", 2, "hex word 6 '00000' has 5 digits");
  ReadSettings hex;
  hex.format = Format::Icm20649Hex;
  expect_file_error("chr.hex", ok + ok + ok + "0000 0000 0400 FFG4 0000 0000\n", 4, "'FFG4' has a character", hex);
  expect_file_error("pack.hex", "000000000400000000000000\n00000000040000000000000\n", 2, "23 hex digits; 24 expected");
  expect_file_error("n.hex", ok + "0000 0000 0400 0000 0000\n" + ok, 2, "5 fields but 6 expected", hex);
  expect_file_error("t.hex", "0.00 " + ok + "0.0x1 " + ok, 2, "time field '0.0x1' is not a finite number", hex);
}

TEST(BadInput, TimeGoingBackwards) {
  expect_file_error("back.csv",
                    kXioHeader + "0.00,0,0,0,0,0,1\n0.01,0,0,0,0,0,1\n0.02,0,0,0,0,0,1\n0.015,0,0,0,0,0,1\n", 5,
                    "time 0.015 s is before the previous sample's 0.02 s");
  expect_file_error("back.hex", "0.01 0000 0000 0400 0000 0000 0000\n0.00 0000 0000 0400 0000 0000 0000\n", 2,
                    "is before the previous");
  ReadSettings ms;
  ms.time_unit = TimeUnit::Ms;
  expect_file_error("back.txt", "10 0 0 1 0 0 0\n20 0 0 1 0 0 0\n\n# c\n15 0 0 1 0 0 0\n", 5, "time 0.015 s", ms);
}

TEST(BadInput, EmptyMissingOrDirectory) {
  expect_file_error("empty.csv", "", 0, "empty");
  expect_file_error("blank.csv", "\n  \n# only a comment\n\r\n", 0, "empty");
  const std::string missing = "/nonexistent-kicktrack/none.csv";
  expect_input_error([&] { (void)read_recording(missing, {}); }, missing, 0, "cannot open the file");
  const TempFile f("x.csv", "");
  expect_input_error([&] { (void)read_recording(f.dir(), {}); }, f.dir(), 0, "is a directory");
  expect_file_error("header-only.csv", kXioHeader, 0, "no data rows");
  expect_file_error("words.txt", "sensor,a\naxis,b\n", 0, "only header lines");
}

TEST(BadInput, TruncatedLastLine) {
  expect_file_error("trunc.csv", xio_rows(4) + "0.05,0.5,-0.2", 6, "the last line looks truncated");
  expect_file_error("trunc.hex", "0000 0000 0400 0000 0000 0000\n0000 0000 04", 2, "the last line looks truncated");
}

TEST(BadInput, ValuesThatCannotBeInTheStatedUnit) {
  ReadSettings s;
  s.rate_hz = 100.0;
  s.accel_unit = AccelUnit::G;
  const std::string si = "0.1,0.2,9.8,0.01,0.02,0.03\n0.1,0.2,9.81,0.01,0.02,0.03\n0.1,0.1,9.79,0.01,0.02,0.03\n";
  expect_file_error("si.csv", si, 0, "accelerometer declared in g (--accel-unit g) but the median |a| is 9.8", s);
  s.accel_unit = AccelUnit::Mps2;
  expect_file_error("g.csv", "0.1,0.2,0.98,0.01,0.02,0.03\n0.1,0.2,1.0,0.01,0.02,0.03\n", 0,
                    "declared in m/s^2 (--accel-unit mps2) but the median |a| is 1", s);
  // an x-io file states g in its header; 9.8 there is m/s^2 in disguise
  expect_file_error("xio-si.csv", kXioHeader + "0,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.81\n", 0,
                    "declared in g (x-io header");
  // beyond any MEMS sensor: > 1000 g, > 50 000 deg/s
  s.accel_unit = AccelUnit::Mps2;
  s.gyro_unit = GyroUnit::Dps;
  expect_file_error("huge-a.csv", si + si + "0.1,0.2,20000,0.01,0.02,0.03\n" + si, 7, "beyond any MEMS accelerometer",
                    s);
  expect_file_error("huge-w.csv", si + "0.1,0.2,9.8,60000,0.02,0.03\n", 4, "beyond any MEMS gyroscope", s);
  s.gyro_unit = GyroUnit::Radps;
  expect_file_error("huge-r.csv", si + "0.1,0.2,9.8,1000,0.02,0.03\n", 4, "beyond any MEMS gyroscope", s);
  // neither 1 nor 9.8: the unit cannot be inferred
  ReadSettings a;
  a.rate_hz = 100.0;
  expect_file_error("mid.csv", "0,0,3,0,0,0\n0,0,3,0,0,0\n", 0, "cannot infer the accelerometer unit", a);
}

TEST(BadInput, GenericCsvWithoutTimeNeedsARate) {
  expect_file_error("norate.csv", "0.1,0.2,9.8,0.01,0.02,0.03\n", 0, "no time column");
  ReadSettings s;
  s.columns = "ax,ay,az,gx,gy,gz";
  s.rate_hz = 100.0;
  expect_file_error("spec.csv", "0,0.1,0.2,9.8,0.01,0.02,0.03\n", 1,
                    "--columns 'ax,ay,az,gx,gy,gz' names 6 columns but", s);
}

TEST(BadInput, XioHeaderWithoutAColumn) {
  ReadSettings xio;
  xio.format = Format::XioCsv;
  expect_file_error("hdr.csv",
                    "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
                    "Accelerometer Y (g)\n0,0,0,0,0,0\n",
                    1, "without a 'Accelerometer Z (g)' column", xio);
}

TEST(BadInput, SingleSampleWithoutRate) {
  expect_file_error("one.csv", xio_rows(1), 0, "sample rate cannot be measured");
  ReadSettings s;
  s.rate_hz = 400.0;
  const TempFile f("one-rate.csv", xio_rows(1));
  EXPECT_EQ(read_recording(f.path(), s).size(), 1u);
}

}  // namespace
}  // namespace kt::io
