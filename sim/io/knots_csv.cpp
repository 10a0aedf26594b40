#include "sim/io/knots_csv.hpp"

#include <cmath>

#include "sim/io/csv_table.hpp"
#include "sim/io/number_text.hpp"
#include "sim/io/text_excerpt.hpp"

namespace inlane::sim {

std::vector<Point2> read_knots_csv(const std::string& path) {
  int x_column = -1;
  int y_column = -1;
  const CsvTable table =
      CsvTable::read(path, "a header row containing x and y", [&](const CsvTable& header) {
        x_column = header.column("x") >= 0 ? header.column("x") : header.column("X");
        y_column = header.column("y") >= 0 ? header.column("y") : header.column("Y");
        if (x_column < 0 || y_column < 0)
          header.fail(header.header_line(), std::string("header has no '") + (x_column < 0 ? "x" : "y") +
                                                "' column (expected a header row containing x and y, got '" +
                                                text_excerpt(header.header_text()) + "')");
      });
  std::vector<Point2> points;
  points.reserve(table.rows().size());
  const auto coordinate = [&](const CsvRow& row, int column, const char* name) {
    const double value = table.number(row, column, name);
    if (std::abs(value) > kMaxKnotCoordinate_m)
      table.fail_field(row.line, name, "expected a coordinate of at most " + number_text(kMaxKnotCoordinate_m) +
                                           " m in magnitude, got " + number_text(value));
    return value;
  };
  for (const CsvRow& row : table.rows()) points.push_back({coordinate(row, x_column, "x"), coordinate(row, y_column, "y")});
  return points;
}

}  // namespace inlane::sim
