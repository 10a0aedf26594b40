#pragma once
// Forced first into every source of the libtraci build of the SUMO side (sim/CMakeLists.txt,
// inlane_sim_traci): with LIBTRACI defined, SUMO's headers declare Simulation, Vehicle,
// Lane, ... in namespace libtraci (TraCIDefs.h: LIBSUMO_NAMESPACE) and keep the data
// types (TraCIPosition, TraCIException, constants) in namespace libsumo. Making libtraci's
// classes visible in libsumo lets the same sources (libsumo::Vehicle::setSpeed) talk to a
// SUMO that another process runs, over TraCI: one code, the other library.
#include <libsumo/libtraci.h>

namespace libsumo {
using namespace libtraci;
}  // namespace libsumo
