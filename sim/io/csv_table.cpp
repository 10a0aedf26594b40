#include "sim/io/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/io/text_excerpt.hpp"

namespace inlane::sim {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string unquote(std::string field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"') field = field.substr(1, field.size() - 2);
  return field;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(unquote(trim(field)));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path, const std::string& expected_header, const HeaderCheck& check_header) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw std::runtime_error(path + ": is a folder, expected a CSV file");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  CsvTable table;
  table.path_ = path;
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (line_number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    if (trim(text).empty()) continue;
    if (table.header_.empty()) {
      table.header_ = split(text);
      table.header_line_ = line_number;
      table.header_text_ = text;
      check_header(table);
      continue;
    }
    CsvRow row{line_number, split(text)};
    if (row.fields.size() != table.header_.size())
      table.fail(line_number, "expected " + std::to_string(table.header_.size()) + " fields like the header, got " +
                                  std::to_string(row.fields.size()));
    table.rows_.push_back(std::move(row));
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  if (table.header_.empty()) throw std::runtime_error(path + ": empty file, expected " + expected_header);
  return table;
}

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  return it == header_.end() ? -1 : static_cast<int>(it - header_.begin());
}

void CsvTable::fail(int line, const std::string& what) const {
  throw std::runtime_error(path_ + ":" + std::to_string(line) + ": " + what);
}

void CsvTable::fail_field(int line, const std::string& name, const std::string& what) const {
  fail(line, "field '" + name + "': " + what);
}

double CsvTable::number(const CsvRow& row, int column, const std::string& name) const {
  const std::string& text = row.fields.at(static_cast<std::size_t>(column));
  if (text.empty()) fail_field(row.line, name, "expected a finite number, got an empty field");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    fail_field(row.line, name, "expected a finite number, got '" + text_excerpt(text) + "'");
  return value;
}

}  // namespace inlane::sim
