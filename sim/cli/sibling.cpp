#include "sim/cli/sibling.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace inlane::cli {

int run_sibling(const char* executable, const char* command, int argc, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::string path = (self.parent_path() / executable).string();
  std::vector<char*> args = {const_cast<char*>(path.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(path.c_str(), args.data());
  std::cerr << "inlane " << command << ": cannot run " << path << ": " << std::strerror(errno) << '\n';
  return 1;
}

}  // namespace inlane::cli
