#include "sim/sweep/seed_list.hpp"

#include <cctype>
#include <climits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace inlane::sim {
namespace {

constexpr long long kMaxSeeds = 100000;

[[noreturn]] void fail(const std::string& item, const std::string& what) {
  throw std::invalid_argument("--seeds: '" + item + "' " + what + " (expected e.g. 1-20 or 1-5,9)");
}

int parse_seed(const std::string& text, const std::string& item) {
  if (text.empty() || text.size() > 9) fail(item, "is not a seed");
  for (const char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) fail(item, "is not a seed (a whole number >= 0)");
  return std::stoi(text);
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::vector<int> parse_seed_list(const std::string& text) {
  std::vector<int> seeds;
  std::set<int> seen;
  std::stringstream in(text);
  for (std::string raw; std::getline(in, raw, ',');) {
    const std::string item = trimmed(raw);
    if (item.empty()) fail(raw, "is empty");
    const auto dash = item.find('-', 1);  // a leading '-' is a negative number, refused below
    const int first = parse_seed(trimmed(item.substr(0, dash)), item);
    const int last = dash == std::string::npos ? first : parse_seed(trimmed(item.substr(dash + 1)), item);
    if (last < first) fail(item, "ends below its start");
    // 0-999999999 would fill gigabytes (and plan a billion runs) before anything else.
    if (static_cast<long long>(last) - first + static_cast<long long>(seeds.size()) >= kMaxSeeds)
      fail(item, "makes more than " + std::to_string(kMaxSeeds) + " seeds");
    for (int seed = first; seed <= last; ++seed) {
      if (!seen.insert(seed).second) fail(item, "repeats seed " + std::to_string(seed));
      seeds.push_back(seed);
    }
  }
  if (seeds.empty()) fail(text, "lists no seed");
  return seeds;
}

std::string seed_list_text(const std::vector<int>& seeds) {
  std::string text;
  for (size_t i = 0; i < seeds.size();) {
    size_t last = i;
    while (last + 1 < seeds.size() && seeds[last + 1] == seeds[last] + 1) ++last;
    text += (text.empty() ? "" : ",") + std::to_string(seeds[i]);
    if (last > i) text += "-" + std::to_string(seeds[last]);
    i = last + 1;
  }
  return text;
}

}  // namespace inlane::sim
