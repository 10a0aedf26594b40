#pragma once
// One libsumo simulation: start it from the user's .sumocfg plus pass-through options,
// step it, close it. libsumo allows one simulation per process; errors from SUMO come
// out as SumoError with SUMO's own message.
#include <stdexcept>
#include <string>
#include <vector>

namespace inlane::sim {

class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SumoSessionOptions {
  std::string config_path;             // the scenario's .sumocfg
  std::vector<std::string> sumo_args;  // passed to SUMO unchanged (after `--` on the CLI)
  int default_seed = 42;               // used only when neither the config nor sumo_args set one
  double default_step_length_s = 0.1;  // likewise for --step-length
  // Non-empty: SUMO's traffic-level outputs go there: DIR/tripinfo.xml with the
  // unfinished trips and every vehicle's emissions device (sim/io/traffic_level.hpp).
  std::string traffic_outputs_dir;
  // The program: libsumo ignores it; libtraci starts it ("sumo-gui" for inlane sim --gui).
  std::string binary = "sumo";
};

// The full SUMO command line: -c CONFIG, our defaults for what the user left unset
// (--step-length 0.1, --step-method.ballistic true, --seed 42), the traffic outputs
// (--tripinfo-output DIR/tripinfo.xml --tripinfo-output.write-unfinished true
// --device.emissions.probability 1) when asked, then the user's args (which win).
// Throws std::invalid_argument naming the file when the config cannot be read.
std::vector<std::string> sumo_command_line(const SumoSessionOptions& options);

class SumoSession {
 public:
  explicit SumoSession(const SumoSessionOptions& options);  // starts SUMO; throws SumoError
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  void step();                   // one SUMO step; throws SumoError
  double time_s() const;         // current simulation time
  double step_length_s() const;  // SUMO's delta T
  double end_time_s() const;     // the config's end time, or a negative value if unset
  void close();
  bool is_open() const { return open_; }

 private:
  bool open_ = false;
  double step_length_s_ = 0.1;
};

}  // namespace inlane::sim
