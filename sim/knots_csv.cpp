#include "sim/knots_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace inlane::sim {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  std::string field = text.substr(first, last - first + 1);
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"') field = field.substr(1, field.size() - 2);
  return field;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

double parse(const std::string& text, const char* name, const std::string& path, int line) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    fail(path, line, std::string("field '") + name + "': expected a finite number, got '" + text + "'");
  return value;
}

}  // namespace

std::vector<Point2> read_knots_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::string text;
  int line_number = 0;
  // Header: the first non-blank line.
  std::vector<std::string> header;
  while (std::getline(in, text)) {
    ++line_number;
    if (line_number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    if (!trim(text).empty()) {
      header = split(text);
      break;
    }
  }
  if (header.empty()) throw std::runtime_error(path + ": empty file, expected a header row containing x and y");
  int x_column = -1;
  int y_column = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string name = header[c] == "X" ? "x" : header[c] == "Y" ? "y" : header[c];
    if (name == "x" && x_column < 0) x_column = static_cast<int>(c);
    if (name == "y" && y_column < 0) y_column = static_cast<int>(c);
  }
  if (x_column < 0 || y_column < 0)
    fail(path, line_number, std::string("header has no '") + (x_column < 0 ? "x" : "y") +
                                "' column (expected a header row containing x and y, got '" + text + "')");
  std::vector<Point2> points;
  while (std::getline(in, text)) {
    ++line_number;
    if (trim(text).empty()) continue;
    const std::vector<std::string> fields = split(text);
    if (fields.size() != header.size())
      fail(path, line_number, "expected " + std::to_string(header.size()) + " fields like the header, got " +
                                  std::to_string(fields.size()));
    points.push_back({parse(fields[x_column], "x", path, line_number), parse(fields[y_column], "y", path, line_number)});
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return points;
}

}  // namespace inlane::sim
