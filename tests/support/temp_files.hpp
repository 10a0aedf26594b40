#pragma once
// Input files written by a test (removed when it ends) and the message of what a reader
// throws: the pieces every file-reader test needs.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace inlane::test_files {

class TempFiles {
 public:
  explicit TempFiles(std::string prefix) : prefix_(std::move(prefix)) {}
  ~TempFiles() {
    std::error_code ignored;
    for (const auto& path : written_) std::filesystem::remove(path, ignored);
  }
  TempFiles(const TempFiles&) = delete;
  TempFiles& operator=(const TempFiles&) = delete;

  // Writes contents byte for byte to a fresh file in the temp folder; returns its path.
  std::string write(const std::string& name, const std::string& contents) {
    const auto path =
        std::filesystem::temp_directory_path() / (prefix_ + std::to_string(::getpid()) + "_" + name);
    std::ofstream(path, std::ios::binary) << contents;
    written_.push_back(path);
    return path.string();
  }

 private:
  std::string prefix_;
  std::vector<std::filesystem::path> written_;
};

// What read() throws as std::runtime_error, or "no error".
template <typename Read>
std::string error_of(Read&& read) {
  try {
    read();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace inlane::test_files
