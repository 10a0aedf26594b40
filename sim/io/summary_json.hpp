#pragma once
// summary.json: written once, to a temporary name and renamed into place.
#include <string>

#include <nlohmann/json.hpp>

#include "sim/io/run_summary.hpp"

namespace inlane::sim {

nlohmann::json to_json(const RunSummary& summary);
void write_summary_json(const std::string& path, const RunSummary& summary);

}  // namespace inlane::sim
