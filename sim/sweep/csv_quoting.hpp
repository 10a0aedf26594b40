#pragma once
// RFC 4180 quoting for the sweep's CSV files, whose fields (command lines, failure
// reasons) may hold commas and quotes: Python's csv module and pandas read them as is.
#include <string>
#include <vector>

namespace inlane::sim {

// The field as written: in double quotes (inner quotes doubled) when it holds a comma,
// a quote or a line break; unchanged otherwise.
std::string csv_field(const std::string& text);

// One line split into fields, quotes removed. Throws std::invalid_argument on a quote
// that does not close.
std::vector<std::string> csv_split(const std::string& line);

}  // namespace inlane::sim
