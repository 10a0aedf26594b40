#pragma once
// `inlane attach`: one more TraCI client of a SUMO that someone else runs (started with
// --num-clients N --remote-port P). It connects (libtraci, Simulation::init), takes its
// place in the clients' order (setOrder), and after every step the clients complete
// lets inlane::Controller read the world, plan and command, exactly as `inlane sim` does
// in its own loop; the other client(s) drive the simulation. Built against libtraci only
// (inlane_sim_traci, sim/sumo/traci_namespace.hpp).
#include <csignal>
#include <string>

#include "sim/inlane/controller.hpp"

namespace inlane::sim {

struct AttachOptions {
  std::string host = "localhost";
  int port = 8813;
  int client_order = 2;      // SUMO serves its clients' steps in this order
  int connect_retries = 60;  // one a second: SUMO may still be loading
  double end_s = -1.0;       // leave at this SUMO time (negative: when done or SUMO ends)
  inlane::ControllerOptions controller;  // its out_dir receives the run's files
  // Set (e.g. by a SIGINT handler) to leave after the current step, incomplete.
  const volatile std::sig_atomic_t* stop_requested = nullptr;
};

// Runs until the controlled vehicles are done or the end time (then leaves, and SUMO
// goes on with the other clients), or until SUMO ends the simulation or closes the
// connection (vehicles still driving are then complete). SUMO keeps stepping for the
// clients that remain, so a client that leaves early hands the stepping to the others. Writes the files as run_closed_loop does; never throws.
inlane::RunSummary run_attached(const AttachOptions& options);

}  // namespace inlane::sim
