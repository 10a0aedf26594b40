// `inlane attach`: runs inlane-attach, which sits next to this binary. The SUMO side is
// built twice, against libsumo (here) and libtraci (there); one binary cannot hold both.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "sim/cli/commands.hpp"

namespace inlane::cli {

int attach_command(int argc, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::string attach = (self.parent_path() / "inlane-attach").string();
  std::vector<char*> args = {const_cast<char*>(attach.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(attach.c_str(), args.data());
  std::cerr << "inlane attach: cannot run " << attach << ": " << std::strerror(errno) << '\n';
  return 1;
}

}  // namespace inlane::cli
