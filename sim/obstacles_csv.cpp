#include "sim/obstacles_csv.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace inlane::sim {
namespace {

enum Column { kId, kT, kX, kY, kHeading, kLength, kWidth, kColumnCount };
constexpr std::array<const char*, kColumnCount> kColumnNames = {"id", "t", "x", "y", "heading", "length", "width"};
constexpr const char* kExpectedHeader = "id,t,x,y,heading,length,width";
constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

class CsvError {
 public:
  CsvError(const std::string& path, int line) : where_(path + ":" + std::to_string(line) + ": ") {}
  [[noreturn]] void field(const char* name, const std::string& what) const {
    throw std::runtime_error(where_ + "field '" + name + "': " + what);
  }
  [[noreturn]] void row(const std::string& what) const { throw std::runtime_error(where_ + what); }

 private:
  std::string where_;
};

double parse_number(const std::string& text, const char* name, const CsvError& error) {
  if (text.empty()) error.field(name, "expected a finite number, got an empty field");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    error.field(name, "expected a finite number, got '" + text + "'");
  return value;
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::vector<PredictedVehicle> read_obstacles_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");

  std::string line;
  int line_number = 0;
  std::array<int, kColumnCount> column_of{};
  column_of.fill(-1);
  std::size_t header_fields = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const auto names = split_fields(line);
    header_fields = names.size();
    const CsvError error(path, line_number);
    for (std::size_t c = 0; c < names.size(); ++c) {
      int known = -1;
      for (int k = 0; k < kColumnCount; ++k)
        if (names[c] == kColumnNames[k]) known = k;
      if (known < 0) error.row("header: unknown column '" + names[c] + "', expected " + kExpectedHeader);
      if (column_of[known] >= 0) error.row("header: column '" + names[c] + "' appears twice");
      column_of[known] = static_cast<int>(c);
    }
    for (int k = 0; k < kColumnCount; ++k)
      if (column_of[k] < 0) error.row(std::string("header: missing column '") + kColumnNames[k] + "', expected " + kExpectedHeader);
    break;
  }
  if (header_fields == 0) throw std::runtime_error(path + ": empty file, expected the header " + kExpectedHeader);

  std::vector<PredictedVehicle> vehicles;
  std::unordered_map<std::string, std::size_t> index_of;
  std::vector<int> last_line_of;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const CsvError error(path, line_number);
    const auto fields = split_fields(line);
    if (fields.size() != header_fields)
      error.row("expected " + std::to_string(header_fields) + " fields, got " + std::to_string(fields.size()));
    const std::string& id = fields[column_of[kId]];
    if (id.empty()) error.field("id", "expected a non-empty vehicle id");
    PredictedPose pose;
    pose.t_s = parse_number(fields[column_of[kT]], "t", error);
    pose.x = parse_number(fields[column_of[kX]], "x", error);
    pose.y = parse_number(fields[column_of[kY]], "y", error);
    pose.heading = parse_number(fields[column_of[kHeading]], "heading", error);
    const double length = parse_number(fields[column_of[kLength]], "length", error);
    const double width = parse_number(fields[column_of[kWidth]], "width", error);
    // Degrees (SUMO's angle) are the likely mistake: radians never need more than a turn.
    if (std::abs(pose.heading) > 2.0 * kPi + 1e-9)
      error.field("heading", "expected radians in [-2pi, 2pi], counter-clockwise from +x, got " + number_text(pose.heading));
    if (!(length > 0.0)) error.field("length", "expected a length > 0 m, got " + number_text(length));
    if (!(width > 0.0)) error.field("width", "expected a width > 0 m, got " + number_text(width));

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
        error.field("length", "vehicle '" + id + "' has length " + number_text(vehicle.length) + " on line " +
                                  std::to_string(previous_line) + ", expected the same on every row");
      if (width != vehicle.width)
        error.field("width", "vehicle '" + id + "' has width " + number_text(vehicle.width) + " on line " +
                                 std::to_string(previous_line) + ", expected the same on every row");
      if (!(pose.t_s > vehicle.poses.back().t_s))
        error.field("t", "expected increasing times for vehicle '" + id + "', got " + number_text(pose.t_s) +
                             " after " + number_text(vehicle.poses.back().t_s) + " on line " +
                             std::to_string(previous_line));
    }
    vehicle.poses.push_back(pose);
    last_line_of[it->second] = line_number;
  }
  return vehicles;
}

}  // namespace inlane::sim
