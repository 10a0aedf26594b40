#pragma once
// A command line as one string a user can paste into a shell (runs.csv's `command`
// column) and back into its words, so that what is shown is exactly what is run.
#include <string>
#include <vector>

namespace inlane::sim {

// Words joined by spaces; a word with anything but [A-Za-z0-9_./:=+,%@-] is put in
// single quotes (a quote inside as '\'').
std::string shell_join(const std::vector<std::string>& words);

// The inverse of shell_join for the POSIX shell subset it writes and that people type:
// blanks separate words, 'single' and "double" quotes, backslash escapes outside single
// quotes. Throws std::invalid_argument on an unterminated quote.
std::vector<std::string> shell_split(const std::string& line);

}  // namespace inlane::sim
