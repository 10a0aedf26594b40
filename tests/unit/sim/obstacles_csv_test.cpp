// `--obstacles FILE.csv`: good files parse into predictions the path-time graph takes;
// bad ones fail with one line naming the file, the line and the field.
#include "sim/io/obstacles_csv.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/temp_files.hpp"

namespace inlane::sim {
namespace {

test_files::TempFiles& files() {
  static test_files::TempFiles files("inlane_obstacles_csv_");
  return files;
}

std::string write_file(const std::string& name, const std::string& text) { return files().write(name, text); }

std::string error_of(const std::string& path) {
  return test_files::error_of([&] { read_obstacles_csv(path); });
}

TEST(ObstaclesCsv, ReadsInterleavedVehiclesInFirstAppearanceOrder) {
  const std::string path = write_file("good.csv",
                                      "id,t,x,y,heading,length,width\r\n"
                                      "lead,0,30,0,0,4.5,1.8\r\n"
                                      "cross,0.0,60,-20,1.5707963,5,2\r\n"
                                      "\r\n"
                                      "lead,0.5, 35 ,0,0,4.5,1.8\r\n"
                                      "cross,1e0,60,-10,1.5707963,5,2\r\n"
                                      "lead,1.0,40,0.25,-0.01,4.5,1.8\r\n");
  const auto vehicles = read_obstacles_csv(path);
  ASSERT_EQ(vehicles.size(), 2u);
  EXPECT_EQ(vehicles[0].id, "lead");
  EXPECT_DOUBLE_EQ(vehicles[0].length, 4.5);
  EXPECT_DOUBLE_EQ(vehicles[0].width, 1.8);
  ASSERT_EQ(vehicles[0].poses.size(), 3u);
  EXPECT_DOUBLE_EQ(vehicles[0].poses[1].t_s, 0.5);
  EXPECT_DOUBLE_EQ(vehicles[0].poses[1].x, 35.0);
  EXPECT_DOUBLE_EQ(vehicles[0].poses[2].y, 0.25);
  EXPECT_DOUBLE_EQ(vehicles[0].poses[2].heading, -0.01);
  EXPECT_EQ(vehicles[1].id, "cross");
  ASSERT_EQ(vehicles[1].poses.size(), 2u);
  EXPECT_DOUBLE_EQ(vehicles[1].poses[1].t_s, 1.0);
  EXPECT_DOUBLE_EQ(vehicles[1].width, 2.0);
}

TEST(ObstaclesCsv, AcceptsColumnsInAnyOrderAndAnEmptyList) {
  const auto permuted = read_obstacles_csv(write_file("permuted.csv", "t,id,width,length,heading,y,x\n0,a,2,5,0,1,3\n"));
  ASSERT_EQ(permuted.size(), 1u);
  EXPECT_DOUBLE_EQ(permuted[0].poses[0].x, 3.0);
  EXPECT_DOUBLE_EQ(permuted[0].poses[0].y, 1.0);
  EXPECT_DOUBLE_EQ(permuted[0].width, 2.0);
  EXPECT_TRUE(read_obstacles_csv(write_file("header_only.csv", "id,t,x,y,heading,length,width\n")).empty());
}

struct BadCase {
  const char* name;
  const char* text;
  const char* expected;  // substring of the message, after "FILE:"
};

TEST(ObstaclesCsv, BadInputNamesTheFileTheLineAndTheField) {
  const BadCase cases[] = {
      {"empty.csv", "", "empty file"},
      {"unknown.csv", "id,t,x,y,yaw,length,width\n", ":1: header: unknown column 'yaw'"},
      {"missing.csv", "id,t,x,y,heading,length\n", ":1: header: missing column 'width'"},
      {"twice.csv", "id,t,x,y,heading,length,width,x\n", ":1: header: column 'x' appears twice"},
      {"fields.csv", "id,t,x,y,heading,length,width\na,0,1,2,0,5\n", ":2: expected 7 fields like the header, got 6"},
      {"number.csv", "id,t,x,y,heading,length,width\na,0,1,2,0,5,1.8\na,1,abc,2,0,5,1.8\n",
       ":3: field 'x': expected a finite number, got 'abc'"},
      {"nan.csv", "id,t,x,y,heading,length,width\na,0,1,nan,0,5,1.8\n", ":2: field 'y': expected a finite number"},
      {"blank.csv", "id,t,x,y,heading,length,width\na,,1,2,0,5,1.8\n", ":2: field 't': expected a finite number, got an empty field"},
      {"width.csv", "id,t,x,y,heading,length,width\na,0,1,2,0,5,-1\n", ":2: field 'width': expected a width in (0, 100] m"},
      {"huge_length.csv", "id,t,x,y,heading,length,width\na,0,1,2,0,1e308,2\n", ":2: field 'length': expected a length in (0, 100] m"},
      {"huge_x.csv", "id,t,x,y,heading,length,width\na,0,1e308,2,0,5,2\n", ":2: field 'x': expected a coordinate of at most"},
      {"huge_t.csv", "id,t,x,y,heading,length,width\na,1e308,1,2,0,5,2\n", ":2: field 't': expected a time of at most"},
      {"degrees.csv", "id,t,x,y,heading,length,width\na,0,1,2,90,5,1.8\n",
       ":2: field 'heading': expected radians in [-2pi, 2pi], counter-clockwise from +x, got 90"},
      {"id.csv", "id,t,x,y,heading,length,width\n,0,1,2,0,5,1.8\n", ":2: field 'id': expected a non-empty vehicle id"},
      {"order.csv", "id,t,x,y,heading,length,width\na,1,1,2,0,5,1.8\nb,0,1,2,0,5,1.8\na,1,2,2,0,5,1.8\n",
       ":4: field 't': expected increasing times for vehicle 'a', got 1 after 1 on line 2"},
      {"length.csv", "id,t,x,y,heading,length,width\na,0,1,2,0,5,1.8\na,1,2,2,0,4,1.8\n",
       ":3: field 'length': vehicle 'a' has length 5 on line 2"},
  };
  for (const BadCase& c : cases) {
    const std::string path = write_file(c.name, c.text);
    const std::string message = error_of(path);
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;  // starts with the file name
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  const std::string missing = (std::filesystem::path(testing::TempDir()) / "does_not_exist.csv").string();
  EXPECT_NE(error_of(missing).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace inlane::sim
