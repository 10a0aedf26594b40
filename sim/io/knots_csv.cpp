#include "sim/io/knots_csv.hpp"

#include "sim/io/csv_table.hpp"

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
                                                header.header_text() + "')");
      });
  std::vector<Point2> points;
  points.reserve(table.rows().size());
  for (const CsvRow& row : table.rows())
    points.push_back({table.number(row, x_column, "x"), table.number(row, y_column, "y")});
  return points;
}

}  // namespace inlane::sim
