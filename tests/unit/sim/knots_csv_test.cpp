// sim/knots_csv: the input of `inlane smooth`; errors name the file, the line and the field.
#include "sim/io/knots_csv.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/temp_files.hpp"

namespace inlane::sim {
namespace {

class KnotsCsv : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& contents) { return files_.write(name, contents); }
  static std::string error_of(const std::string& path) {
    return test_files::error_of([&] { read_knots_csv(path); });
  }
  test_files::TempFiles files_{"inlane_knots_csv_"};
};
TEST_F(KnotsCsv, ReadsXAndYInAnyOrderIgnoringOtherColumns) {
  const auto path = write("good.csv", "id,y,\"x\",lane\n0,1.5,-2,a\n\n1,  2.5 ,3e1,b\r\n");
  const auto points = read_knots_csv(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].x, -2.0);
  EXPECT_DOUBLE_EQ(points[0].y, 1.5);
  EXPECT_DOUBLE_EQ(points[1].x, 30.0);
  EXPECT_DOUBLE_EQ(points[1].y, 2.5);
  EXPECT_EQ(read_knots_csv(write("upper.csv", "X,Y\n1,2\n")).size(), 1u);
}

TEST_F(KnotsCsv, ErrorsNameFileLineAndField) {
  const auto no_y = write("no_y.csv", "x,z\n1,2\n");
  EXPECT_EQ(error_of(no_y).rfind(no_y + ":1: header has no 'y' column", 0), 0u) << error_of(no_y);
  const auto nan = write("nan.csv", "x,y\n0,0\n1,nan\n");
  EXPECT_EQ(error_of(nan), nan + ":3: field 'y': expected a finite number, got 'nan'");
  const auto huge = write("huge.csv", "x,y\n0,0\n1e308,1\n");
  EXPECT_EQ(error_of(huge), huge + ":3: field 'x': expected a coordinate of at most 1e+07 m in magnitude, got 1e+308");
  // Binary garbage and long fields are quoted short and printable: the message stays one line.
  const auto binary = write("binary.csv", std::string("\x01\xff\n\x1b[2J") + std::string(500, 'z') + "\n");
  const std::string binary_error = error_of(binary);
  EXPECT_NE(binary_error.find("got '\\x01\\xFF'"), std::string::npos) << binary_error;
  const auto long_number = write("long.csv", "x,y\n0,0\n" + std::string(100000, '1') + ",0\n");
  EXPECT_LT(error_of(long_number).size(), 200u);
  const auto text = write("text.csv", "x,y\n0,0\n\nabc,1\n");
  EXPECT_EQ(error_of(text), text + ":4: field 'x': expected a finite number, got 'abc'");
  const auto empty_field = write("empty_field.csv", "x,y\n,1\n");
  EXPECT_NE(error_of(empty_field).find(":2: field 'x'"), std::string::npos);
  const auto ragged = write("ragged.csv", "x,y,z\n0,0\n");
  EXPECT_EQ(error_of(ragged), ragged + ":2: expected 3 fields like the header, got 2");
  const auto empty = write("empty.csv", "");
  EXPECT_NE(error_of(empty).find("empty file"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent/knots.csv").find("/nonexistent/knots.csv: cannot open"), std::string::npos);
}

TEST_F(KnotsCsv, HeaderOnlyMeansNoPoints) {
  EXPECT_TRUE(read_knots_csv(write("header.csv", "x,y\n")).empty());
}

}  // namespace
}  // namespace inlane::sim
