#pragma once
// SUMO's tripinfo output (--tripinfo-output, with --tripinfo-output.write-unfinished and
// --device.emissions.probability 1): one <tripinfo> per vehicle, its <emissions> child
// when the emissions device was on. Read with expat (Debian's libexpat1-dev).
#include <string>
#include <vector>

namespace inlane::sim {

struct TripInfo {
  std::string id, vtype;
  double depart_s = 0.0;
  double arrival_s = -1.0;  // -1: had not arrived by the end (write-unfinished)
  double duration_s = 0.0;
  double route_length_m = 0.0;  // for an unfinished trip, the distance driven so far
  double time_loss_s = 0.0;
  double waiting_time_s = 0.0;
  bool has_emissions = false;
  double fuel_mg = 0.0;  // SUMO 1.15's HBEFA3 fuel_abs: mg
  double co2_mg = 0.0;
  bool arrived() const { return arrival_s >= 0.0; }
};

// Throws std::runtime_error "NAME:LINE: what" for XML that does not parse, a <tripinfo>
// without id, or a number attribute that is not a finite number.
std::vector<TripInfo> parse_tripinfo_text(const std::string& xml, const std::string& name);
// The same for a file; "PATH: cannot open for reading" when it cannot be read.
std::vector<TripInfo> read_tripinfo(const std::string& path);

}  // namespace inlane::sim
