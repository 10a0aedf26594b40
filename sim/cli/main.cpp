// `inlane`: thin dispatcher to the subcommands in commands.hpp.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "sim/cli/commands.hpp"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Subcommand kSubcommands[] = {
    {"smooth", inlane::cli::smooth_command, "Phase I: smooth a polyline into a spiral guide line"},
    {"plan", inlane::cli::plan_command, "Phase I + II offline: plan a speed profile along a road"},
    {"sim", inlane::cli::sim_command, "drive a SUMO scenario's ego with the planner or SUMO"},
    {"attach", inlane::cli::attach_command, "drive the ego of a SUMO that another program runs (TraCI)"},
    {"suite", inlane::cli::suite_command, "run every scenario with every controller, write a report"},
    {"sweep", inlane::cli::sweep_command, "many seeds x scenarios x presets, locally or on Slurm, with statistics"},
};

void print_usage(std::ostream& out) {
  out << "usage: inlane <subcommand> [options]   (inlane <subcommand> --help for its options)\n\n"
         "Curvature-aware speed planning for SUMO vehicles (Zhang et al., ITSC 2019).\n\n"
         "subcommands:\n";
  for (const auto& sub : kSubcommands) out << "  " << sub.name << std::string(8 - std::strlen(sub.name), ' ') << sub.summary << '\n';
  out << "\noptions:\n  --help     this text\n  --version  print the version\n"
         "\nexit status: 0 success; 1 a run or plan failed or stopped early; 2 bad options or\n"
         "input; 3 smooth: the line did not converge, suite/sweep: some runs failed (see --help).\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h") {
    print_usage(std::cout);
    return 0;
  }
  if (first == "--version") {
    std::cout << "inlane " << INLANE_VERSION << '\n';
    return 0;
  }
  for (const auto& sub : kSubcommands) {
    if (first == sub.name) {
      try {
        return sub.run(argc - 1, argv + 1);
      } catch (const std::exception& e) {
        std::cerr << "inlane " << sub.name << ": " << e.what() << '\n';
        return 1;
      }
    }
  }
  std::cerr << "inlane: unknown subcommand '" << first << "' (see inlane --help)\n";
  return 2;
}
