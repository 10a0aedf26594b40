#pragma once
// "a,b,,c" -> {a, b, c}: the comma-separated list options of suite and sweep.
#include <sstream>
#include <string>
#include <vector>

namespace inlane::cli {

inline std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace inlane::cli
