#include "sim/io/obstacles_csv.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "sim/io/csv_table.hpp"
#include "sim/io/knots_csv.hpp"
#include "sim/io/number_text.hpp"
#include "sim/io/text_excerpt.hpp"

namespace inlane::sim {
namespace {

enum Column { kId, kT, kX, kY, kHeading, kLength, kWidth, kColumnCount };
constexpr std::array<const char*, kColumnCount> kColumnNames = {"id", "t", "x", "y", "heading", "length", "width"};
constexpr const char* kExpectedHeader = "id,t,x,y,heading,length,width";
constexpr double kPi = 3.14159265358979323846;
// Beyond these a row is a unit or typing mistake, and arithmetic on it overflows.
constexpr double kMaxTime_s = 1e6;
constexpr double kMaxVehicleSize_m = 100.0;


}  // namespace

std::vector<PredictedVehicle> read_obstacles_csv(const std::string& path) {
  std::array<int, kColumnCount> column_of{};
  column_of.fill(-1);
  const CsvTable table = CsvTable::read(path, std::string("the header ") + kExpectedHeader, [&](const CsvTable& header) {
    const auto& names = header.header();
    const int line = header.header_line();
    for (std::size_t c = 0; c < names.size(); ++c) {
      int known = -1;
      for (int k = 0; k < kColumnCount; ++k)
        if (names[c] == kColumnNames[k]) known = k;
      if (known < 0) header.fail(line, "header: unknown column '" + text_excerpt(names[c]) + "', expected " + kExpectedHeader);
      if (column_of[known] >= 0) header.fail(line, "header: column '" + names[c] + "' appears twice");
      column_of[known] = static_cast<int>(c);
    }
    for (int k = 0; k < kColumnCount; ++k)
      if (column_of[k] < 0)
        header.fail(line, std::string("header: missing column '") + kColumnNames[k] + "', expected " + kExpectedHeader);
  });

  std::vector<PredictedVehicle> vehicles;
  std::unordered_map<std::string, std::size_t> index_of;
  std::vector<int> last_line_of;
  for (const CsvRow& row : table.rows()) {
    const int line_number = row.line;
    const auto field = [&](const char* name, const std::string& what) { table.fail_field(line_number, name, what); };
    const auto number = [&](Column c) { return table.number(row, column_of[c], kColumnNames[c]); };
    const std::string& id = row.fields[column_of[kId]];
    if (id.empty()) field("id", "expected a non-empty vehicle id");
    PredictedPose pose;
    pose.t_s = number(kT);
    pose.x = number(kX);
    pose.y = number(kY);
    pose.heading = number(kHeading);
    const double length = number(kLength);
    const double width = number(kWidth);
    // Degrees (SUMO's angle) are the likely mistake: radians never need more than a turn.
    if (std::abs(pose.heading) > 2.0 * kPi + 1e-9)
      field("heading", "expected radians in [-2pi, 2pi], counter-clockwise from +x, got " + number_text(pose.heading));
    if (!(length > 0.0) || length > kMaxVehicleSize_m)
      field("length", "expected a length in (0, " + number_text(kMaxVehicleSize_m) + "] m, got " + number_text(length));
    if (!(width > 0.0) || width > kMaxVehicleSize_m)
      field("width", "expected a width in (0, " + number_text(kMaxVehicleSize_m) + "] m, got " + number_text(width));
    if (std::abs(pose.t_s) > kMaxTime_s)
      field("t", "expected a time of at most " + number_text(kMaxTime_s) + " s in magnitude, got " + number_text(pose.t_s));
    for (const auto& [name, value] : {std::pair<const char*, double>{"x", pose.x}, {"y", pose.y}})
      if (std::abs(value) > kMaxKnotCoordinate_m)
        field(name, "expected a coordinate of at most " + number_text(kMaxKnotCoordinate_m) + " m in magnitude, got " +
                        number_text(value));

    auto [it, inserted] = index_of.emplace(id, vehicles.size());
    if (inserted) {
      PredictedVehicle vehicle;
      vehicle.id = id;
      vehicle.length = length;
      vehicle.width = width;
      vehicles.push_back(std::move(vehicle));
      last_line_of.push_back(line_number);
    }
    PredictedVehicle& vehicle = vehicles[it->second];
    const int previous_line = last_line_of[it->second];
    if (!inserted) {
      if (length != vehicle.length)
        field("length", "vehicle '" + id + "' has length " + number_text(vehicle.length) + " on line " +
                                  std::to_string(previous_line) + ", expected the same on every row");
      if (width != vehicle.width)
        field("width", "vehicle '" + id + "' has width " + number_text(vehicle.width) + " on line " +
                                 std::to_string(previous_line) + ", expected the same on every row");
      if (!(pose.t_s > vehicle.poses.back().t_s))
        field("t", "expected increasing times for vehicle '" + id + "', got " + number_text(pose.t_s) +
                             " after " + number_text(vehicle.poses.back().t_s) + " on line " +
                             std::to_string(previous_line));
    }
    vehicle.poses.push_back(pose);
    last_line_of[it->second] = line_number;
  }
  return vehicles;
}

}  // namespace inlane::sim
