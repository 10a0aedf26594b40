#pragma once
// A small CSV file read whole: the header row (the first non-blank line, a UTF-8 BOM
// dropped), then every other non-blank line as a row with as many fields as the header.
// Fields are split at commas, trimmed, and a pair of surrounding double quotes removed
// (no quoted commas). Errors name the file, the line and the field:
// "FILE:LINE: field 'x': expected a finite number, got 'abc'".
#include <functional>
#include <string>
#include <vector>

namespace inlane::sim {

struct CsvRow {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

class CsvTable {
 public:
  // Checks the header as soon as it is read (before any row), throwing via fail().
  using HeaderCheck = std::function<void(const CsvTable&)>;

  // Throws std::runtime_error: "FILE: cannot open for reading", "FILE: empty file,
  // expected <expected_header>", "FILE:LINE: expected N fields like the header, got M",
  // or what check_header throws.
  static CsvTable read(const std::string& path, const std::string& expected_header, const HeaderCheck& check_header);

  const std::string& path() const { return path_; }
  int header_line() const { return header_line_; }
  const std::string& header_text() const { return header_text_; }  // the header line as written
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<CsvRow>& rows() const { return rows_; }

  // Index of the first column named `name`, or -1.
  int column(const std::string& name) const;

  // Throw std::runtime_error("FILE:LINE: what") / ("FILE:LINE: field 'NAME': what").
  [[noreturn]] void fail(int line, const std::string& what) const;
  [[noreturn]] void fail_field(int line, const std::string& name, const std::string& what) const;

  // The row's field in `column` as a finite number, or fail_field naming `name`.
  double number(const CsvRow& row, int column, const std::string& name) const;

 private:
  std::string path_;
  int header_line_ = 0;
  std::string header_text_;
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

}  // namespace inlane::sim
