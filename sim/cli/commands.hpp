#pragma once
// The `inlane` subcommands. Each parses its own options (Boost.Program_options) and
// calls one library function; argv[0] is the subcommand name.

namespace inlane::cli {

int smooth_command(int argc, char** argv);  // Phase I offline: knots CSV -> guide-line samples
int plan_command(int argc, char** argv);    // Phase I + II offline: the paper's experiments
int sim_command(int argc, char** argv);     // one closed-loop SUMO run
int suite_command(int argc, char** argv);   // every scenario x controller x preset, with report
int sweep_command(int argc, char** argv);
int attach_command(int argc, char** argv);  // runs inlane-attach: a TraCI client of someone else's SUMO   // scenarios x presets x seeds, locally or on Slurm

}  // namespace inlane::cli
