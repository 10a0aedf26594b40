#pragma once
// `--seeds 1-20` or `--seeds 1-5,9,12-13`: the SUMO seeds of a sweep, in the order given.
#include <string>
#include <vector>

namespace inlane::sim {

// Throws std::invalid_argument("--seeds: ...") naming the bad item: not a number, a
// range whose end is below its start, a negative seed, a seed listed twice, or nothing.
std::vector<int> parse_seed_list(const std::string& text);

// The seeds back as text, runs of consecutive seeds as ranges: {1,2,3,5} -> "1-3,5".
std::string seed_list_text(const std::vector<int>& seeds);

}  // namespace inlane::sim
