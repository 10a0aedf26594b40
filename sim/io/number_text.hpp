#pragma once
// A number as people read it in a message ("5", "0.1", "1e+09"): std::ostream's
// default six significant digits, not std::to_string's "5.000000".
#include <sstream>
#include <string>

namespace inlane::sim {

inline std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace inlane::sim
