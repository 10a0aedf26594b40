#pragma once
// Whole-file outputs: written to a temporary name beside the target and renamed, so a
// reader never sees a half-written file passed off as complete.
#include <filesystem>
#include <string>

namespace inlane::sim {

// Throws std::runtime_error naming the path when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

}  // namespace inlane::sim
