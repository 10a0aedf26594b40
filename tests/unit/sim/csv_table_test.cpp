// sim/csv_table: the CSV reading both knots and obstacles files share.
#include "sim/io/csv_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/temp_files.hpp"

namespace inlane::sim {
namespace {

class CsvTableTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& contents) { return files_.write(name, contents); }
  test_files::TempFiles files_{"inlane_csv_table_"};
};
const CsvTable::HeaderCheck kAnyHeader = [](const CsvTable&) {};

std::string error_of(const std::string& path, const CsvTable::HeaderCheck& check = kAnyHeader) {
  return test_files::error_of([&] {
    const CsvTable table = CsvTable::read(path, "a header a,b", check);
    for (const CsvRow& row : table.rows()) (void)table.number(row, 0, "a");
  });
}

TEST_F(CsvTableTest, ReadsHeaderAndRowsWithTheirLineNumbers) {
  const std::string path = write("ok.csv", "\xEF\xBB\xBF\n a , \"b\" ,c\n\n1,\" 2\",x\r\n3,4,\n");
  const CsvTable table = CsvTable::read(path, "a header", kAnyHeader);
  EXPECT_EQ(table.header_line(), 2);
  EXPECT_EQ(table.column("a"), 0);
  EXPECT_EQ(table.column("b"), 1);  // quotes and blanks around a name removed
  EXPECT_EQ(table.column("d"), -1);
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_EQ(table.rows()[0].line, 4);
  EXPECT_EQ(table.rows()[1].line, 5);
  EXPECT_DOUBLE_EQ(table.number(table.rows()[0], 1, "b"), 2.0);
  EXPECT_EQ(table.rows()[1].fields[2], "");  // a trailing comma is an empty last field
}

TEST_F(CsvTableTest, ErrorsNameTheFileTheLineAndTheField) {
  const std::string bad_number = write("number.csv", "a,b\n1,2\nabc,3\n");
  EXPECT_EQ(error_of(bad_number), bad_number + ":3: field 'a': expected a finite number, got 'abc'");
  const std::string blank = write("blank.csv", "a,b\n,2\n");
  EXPECT_EQ(error_of(blank), blank + ":2: field 'a': expected a finite number, got an empty field");
  const std::string infinite = write("inf.csv", "a,b\ninf,2\n");
  EXPECT_EQ(error_of(infinite), infinite + ":2: field 'a': expected a finite number, got 'inf'");
  const std::string ragged = write("ragged.csv", "a,b\n1,2,3\n");
  EXPECT_EQ(error_of(ragged), ragged + ":2: expected 2 fields like the header, got 3");
  const std::string empty = write("empty.csv", "\n \n");
  EXPECT_EQ(error_of(empty), empty + ": empty file, expected a header a,b");
  EXPECT_EQ(error_of("/nonexistent/table.csv"), "/nonexistent/table.csv: cannot open for reading");
  const std::string folder = std::filesystem::temp_directory_path().string();
  EXPECT_EQ(error_of(folder), folder + ": is a folder, expected a CSV file");
}

TEST_F(CsvTableTest, HeaderIsCheckedBeforeAnyRow) {
  // A bad header is the first thing to report, even when a later row is also bad.
  const std::string path = write("header.csv", "a,c\n1,2,3\n");
  const auto needs_b = [](const CsvTable& table) {
    if (table.column("b") < 0) table.fail(table.header_line(), "header has no 'b'");
  };
  EXPECT_EQ(error_of(path, needs_b), path + ":1: header has no 'b'");
}

}  // namespace
}  // namespace inlane::sim
